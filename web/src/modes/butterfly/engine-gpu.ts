// The butterfly's copies on the GPU (WebGPU compute, f32), beyond what the worker steps: the
// renderer steps and draws them, and their spread is read back four bytes at a time.
import { errorMessage } from '../../errors';
import { constants } from '../../wasm/constants';
import { GpuButterfly as GpuCopies } from '../../wasm/gpu-butterfly';
import type { Pendulum } from '../../wasm/pendulum';
import type { Renderer } from '../../wasm/renderer';
import type { ButterflyReport, ButterflySpec } from './engine';

/** The GPU copies' spread is read back this often, ms (four bytes each time). */
const SPREAD_READ_MS = 250;

export class GpuButterfly {
  private readonly copies: GpuCopies;
  private spreadRad: number;
  private readPending = false;
  private lastReadMs = -Infinity;

  /** Starts `spec`'s copies around `pendulum` on the GPU; refused by name where the renderer does not compute. */
  constructor(
    renderer: Renderer,
    pendulum: Pendulum,
    private readonly spec: ButterflySpec,
    private readonly onError: (message: string) => void,
  ) {
    if (!renderer.supportsCompute()) {
      throw new Error(
        `more than ${constants().butterfly.copiesMaxCpu} copies need a GPU that computes (WebGPU), and this page draws with WebGL2 (got ${spec.copies})`,
      );
    }
    this.copies = GpuCopies.start(renderer, pendulum, spec.copies, spec.epsilonRad);
    this.spreadRad = spec.epsilonRad;
  }

  /** Steps the copies to `sinceStartSecs` after their start, draws them under `pendulum`, reads the spread when due. */
  frame(pendulum: Pendulum, sinceStartSecs: number, nowMs: number): void {
    this.copies.advance(pendulum, sinceStartSecs);
    this.copies.draw(pendulum);
    if (this.readPending || nowMs - this.lastReadMs < SPREAD_READ_MS) return;
    this.readPending = true;
    this.lastReadMs = nowMs;
    this.copies
      .spread()
      .then((spreadRad) => (this.spreadRad = spreadRad))
      .catch((error: unknown) => this.onError(errorMessage(error)))
      .finally(() => (this.readPending = false));
  }

  report(): ButterflyReport {
    const tSecs = this.copies.timeSecs();
    const { spreadRad, spec } = this;
    return {
      count: spec.copies,
      engine: 'gpu',
      spreadRad,
      ftlePerSec: tSecs > 0 && spreadRad > 0 ? Math.log(spreadRad / spec.epsilonRad) / tSecs : null,
      tSecs,
    };
  }

  /** Frees the copies on the GPU. */
  stop(): void {
    this.copies.free();
  }
}
