// Chaos by energy's requests to the many-pendulum worker (its handler: worker.ts; the page's
// side: engine.ts), and what it answers.
import type { ParamsObject } from '../../wasm/physics';

/** A run: `energies` energies from `fromJ` to `toJ` (null: the core's default ends), `samples` starts each. */
export interface ChaosByEnergyStart {
  params: ParamsObject;
  fromJ: number | null;
  toJ: number | null;
  energies: number;
  samples: number;
  /** Starts per energy per pass: the first pass is the coarse curve. */
  batch: number;
  durationSecs: number;
}

/** What a started run knows before any start is integrated. */
export interface ChaosByEnergyStarted {
  run: number;
  energiesJ: Float64Array;
  marks: { minimumJ: number; outerFlipJ: number; innerFlipJ: number; maximumJ: number };
  defaultThresholdPerSec: number;
  swingTimeSecs: number;
  startsTotal: number;
}

/** The curve so far against a threshold (null: the default 2·ln(T/τ)/T). */
export interface ChaosByEnergyCurve {
  run: number;
  /** Per energy with a start so far: E (J), M, chaotic count, fraction, its standard error, mean λ_T (s⁻¹). */
  rows: Float64Array;
  startsDone: number;
  /** Worker ms spent on this request. */
  workMs: number;
}

/** Chaos by energy's requests: each kind's argument and result (null: no run, another mode's superseded it). */
export interface EnergyWorkerApi {
  start: { args: ChaosByEnergyStart; result: ChaosByEnergyStarted };
  step: { args: { budgetMs: number; thresholdPerSec: number | null }; result: ChaosByEnergyCurve | null };
  curve: { args: { thresholdPerSec: number | null }; result: ChaosByEnergyCurve | null };
}
