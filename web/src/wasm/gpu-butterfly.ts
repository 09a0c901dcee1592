// `GpuButterfly`: the page's typed handle on the butterfly's copies on the GPU (WebGPU compute),
// wrapping the generated `GpuButterfly`. Its buffers live on its renderer's device: the renderer
// frees it when that device is lost, and every call after that throws.
import type { GpuButterfly as RawGpuButterfly } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import { rawPendulum, type Pendulum } from './pendulum';
import { adoptOnDevice, forgetOnDevice, rawRenderer, type Renderer } from './renderer';

export class GpuButterfly {
  private raw: RawGpuButterfly | null;

  private constructor(
    private readonly renderer: Renderer,
    raw: RawGpuButterfly,
  ) {
    this.raw = raw;
  }

  /** Starts `copies` copies within `epsilonRad` of `pendulum` on `renderer`'s GPU; throws the refusal. */
  static start(renderer: Renderer, pendulum: Pendulum, copies: number, epsilonRad: number): GpuButterfly {
    const raw = rawRenderer(renderer).startGpuButterfly(rawPendulum(pendulum), copies, epsilonRad);
    const butterfly = new GpuButterfly(renderer, raw);
    adoptOnDevice(renderer, butterfly);
    return butterfly;
  }

  /** Steps the copies toward `elapsedSecs` since they started, under `pendulum`'s gravity; returns the steps. */
  advance(pendulum: Pendulum, elapsedSecs: number): number {
    return this.running().advance(rawPendulum(pendulum), elapsedSecs);
  }

  /** The copies' time since they started, s (NaN once stopped). */
  timeSecs(): number {
    return this.raw?.timeSecs() ?? Number.NaN;
  }

  /** Draws `pendulum` with the copies under it. */
  draw(pendulum: Pendulum): void {
    this.running().draw(rawRenderer(this.renderer), rawPendulum(pendulum));
  }

  /** Reads back the copies' spread, rad. */
  spread(): Promise<number> {
    return this.running().spread();
  }

  /** Stops the copies and frees their buffers; later calls throw. */
  free(): void {
    this.raw?.free();
    this.raw = null;
    forgetOnDevice(this.renderer, this);
  }

  private running(): RawGpuButterfly {
    if (this.raw === null) throw new Error('these GPU copies have stopped (or their device was lost)');
    return this.raw;
  }
}
