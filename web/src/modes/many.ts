// The many-pendulum modes, the butterfly and the chaos map, with the CPU path's worker client:
// one chunk of their own, which main.ts fetches after the first frame (before it only when the
// page opens on one of these modes), so the live pendulum's first load does not carry them
// (docs/BENCHMARKS.md, page weight). Until it arrives, a switch to either waits for it
// (CanvasModes.expect).
import type { CommandQueue } from '../commands';
import type { StatusView } from '../ui/status';
import type { Renderer } from '../wasm/renderer';
import { EnsembleClient } from '../worker/ensemble-client';
import { ButterflyMode } from './butterfly';
import { MapMode } from './map';

export interface ManyModes {
  readonly butterfly: ButterflyMode;
  readonly map: MapMode;
}

export interface ManyModeParts {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: Renderer;
  readonly status: StatusView;
  readonly commands: CommandQueue;
}

/** The two modes, sharing one worker client (started when a mode first needs it). */
export function startManyModes({ canvas, renderer, status, commands }: ManyModeParts): ManyModes {
  const cpuClient = lazyEnsembleClient();
  return {
    butterfly: new ButterflyMode(cpuClient, status, renderer),
    map: new MapMode({
      canvas,
      renderer,
      status,
      cpuClient,
      openStart: (thetaARad, thetaBRad) => commands.push({ kind: 'openStart', thetaARad, thetaBRad }),
    }),
  };
}

/** The worker of the CPU path, started once, when a mode first needs it. */
function lazyEnsembleClient(): () => Promise<EnsembleClient> {
  let client: Promise<EnsembleClient> | null = null;
  return () => {
    if (client !== null) return client;
    const starting = EnsembleClient.start();
    // A worker that failed to start may be tried again next time.
    starting.catch(() => (client = null));
    client = starting;
    return starting;
  };
}
