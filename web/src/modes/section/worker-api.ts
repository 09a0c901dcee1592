// The section's requests to the many-pendulum worker (its handler: worker.ts; the page's side:
// index.ts), and the frames it answers with.
import type { ParamsObject } from '../../wasm/physics';

/** A section run: `orbits` orbits from the core's seeds at `energyJ`, each to make `crossings` crossings. */
export interface SectionStart {
  params: ParamsObject;
  energyJ: number;
  orbits: number;
  crossings: number;
}

/** What a started run is: its plot's window and scales. */
export interface SectionStarted {
  /** Which run (the worker counts them from 1): a frame of a superseded run is stale. */
  run: number;
  energyJ: number;
  /** [θb min, θb max, p_b min, p_b max]: rad from down, J·s. */
  window: [number, number, number, number];
  /** The section's least energy for these links, J. */
  leastEnergyJ: number;
  /** What the energy's error is measured against, J: max(|E|, the potential well's depth). */
  energyScaleJ: number;
  /** λ_T at the top of the colours, s⁻¹ (before any step: the Lyapunov map's, 0.75 per τ). */
  lyapunovTopPerSec: number;
  /** The pendulum's time unit τ, s. */
  tauSecs: number;
  orbits: number;
  crossings: number;
  /** Each orbit's start, [θb, p_b] after another: rad from down, J·s. */
  seeds: number[];
}

/** A step of run `run`: as many steps as `budgetMs` holds, then the picture at `side` px a side. */
export interface SectionStep {
  /** The run it is for: one superseded since is not stepped (its crossings would be lost). */
  run: number;
  budgetMs: number;
  side: number;
}

/** One section update. */
export interface SectionFrame {
  run: number;
  /** The new crossings, five numbers each: orbit, θb (rad from down), p_b (J·s), E (J), t (s). */
  crossings: Float64Array;
  /** Each orbit's λ_T so far, s⁻¹ (NaN before its first step). */
  lyapunovPerSec: Float64Array;
  /** side·side·4 bytes, RGBA, top row = the largest p_b. */
  rgba: Uint8Array;
  side: number;
  /** Every orbit has made its crossings. */
  done: boolean;
  /** λ_T at the top of the colours now, s⁻¹ (the largest so far, rounded up). */
  lyapunovTopPerSec: number;
  steps: number;
  workMs: number;
}

/** An orbit added at a point of the section. */
export interface SectionAdd {
  thetaBRad: number;
  pB: number;
}

/** The added orbit: its index and its full state there (θa at down, ωa > 0). */
export interface SectionAdded {
  run: number;
  orbit: number;
  /** [θa, θb, ωa, ωb]: rad from +x, rad/s. */
  state: [number, number, number, number];
}

/** The section's requests: each kind's argument and result. */
export interface SectionWorkerApi {
  start: { args: SectionStart; result: SectionStarted };
  step: { args: SectionStep; result: SectionFrame };
  add: { args: SectionAdd; result: SectionAdded };
}
