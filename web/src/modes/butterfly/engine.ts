// What the butterfly's two engines (engine-cpu.ts, engine-gpu.ts) start and report.
import type { EngineKind } from '../mode';

export interface ButterflySpec {
  readonly copies: number;
  readonly epsilonRad: number;
}

export interface ButterflyReport {
  readonly count: number;
  readonly engine: EngineKind;
  readonly spreadRad: number;
  readonly ftlePerSec: number | null;
  /** The butterfly's time since its copies started, s. */
  readonly tSecs: number;
}
