// A lost GPU device (a driver reset, a browser reclaiming the GPU of a background tab): drawing
// stops, a new device is asked for on the same canvas, and drawing goes on through it. The
// simulation never stops, and nothing but what lived on the GPU is lost: the chaos map moves
// to the CPU (map.ts), the butterfly's copies and the trace are drawn again from the next frame.
import { errorMessage } from './errors';
import type { StatusView } from './ui/status';
import type { Renderer } from './wasm/renderer';

export interface RecoveryParts {
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  readonly status: StatusView;
  /** Told once per loss, before the new device is asked for (the map leaves the GPU). */
  readonly onLost: (why: string) => void;
}

export class DeviceRecovery {
  private state: 'working' | 'recovering' | 'failed' = 'working';

  constructor(private readonly parts: RecoveryParts) {}

  /** Whether the renderer can draw now; the first call after a loss starts the recovery. */
  canDraw(): boolean {
    if (this.state !== 'working') return false;
    const { renderer, canvas, status, onLost } = this.parts;
    const why = renderer.deviceLost();
    if (why === null) return true;
    this.state = 'recovering';
    onLost(why);
    status.notify(`The GPU stopped (${why}): starting it again…`, 'gpu-lost');
    renderer.recover(canvas).then(
      () => {
        this.state = 'working';
        status.notify(`The GPU stopped (${why}) and was started again; the chaos map is computed on the CPU from now on.`, 'gpu-lost');
      },
      (error: unknown) => {
        this.state = 'failed';
        status.notify(
          `The GPU stopped (${why}) and could not be started again (${errorMessage(error)}): the pendulum runs on undrawn. Reload the page to see it.`,
          'gpu-lost',
        );
      },
    );
    return false;
  }
}
