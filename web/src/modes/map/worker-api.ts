// The chaos map's requests to the many-pendulum worker (its handler: worker.ts; the page's side:
// engine-worker.ts), and the frames it answers with.
import type { MapGravityMode, MapQuantity, MapWindow } from '../../wasm/map-grid';
import type { ParamsObject } from '../../wasm/physics';
import type { MapColouring } from '../../wasm/renderer';

/** A chaos map run, started under the params' g_x, g_y; `follow` takes each step request's gravity. */
export interface CpuMapStart {
  size: number;
  window: MapWindow;
  params: ParamsObject;
  dtSecs: number;
  /** The flip time at the top of the viridis, s. */
  tMaxSecs: number;
  colouring: MapColouring;
  gravity: MapGravityMode;
  quantity: MapQuantity;
}

/** One map update. */
export interface CpuMapFrame {
  /** Which run (the worker counts them from 1): a frame of a superseded run is stale. */
  run: number;
  tSecs: number;
  size: number;
  /** size·size·4 bytes, RGBA, image rows top = largest θb. */
  rgba: Uint8Array;
  /** First flip time per cell, s, at j·size + i; NaN: none yet; −1: never (the energy bound). */
  flipSecs: Float32Array;
  flippedCount: number;
  /** Cells the energy bound proved never flip (not integrated, black). */
  skippedCount: number;
  /** A Lyapunov map's λ_T per cell so far, s⁻¹, at j·size + i (NaN before its first step); null for a flip map. */
  lyapunovPerSec: Float32Array | null;
  /** λ_T at the top of the Lyapunov colouring, s⁻¹ (0 for a flip map). */
  lyapunovTopPerSec: number;
  /** Pendulum-steps done for this frame (steps × cells stepped). */
  pendulumSteps: number;
  /** Worker time for this frame, ms: stepping, colouring and copying out. */
  workMs: number;
  /** Steps of dtSecs taken for this frame. */
  steps: number;
}

/** A map step: up to `maxSimSecs` of map time within `budgetMs`, under `gravity` (null: none new). */
export interface CpuMapStep {
  maxSimSecs: number;
  budgetMs: number;
  gravity: { x: number; y: number } | null;
}

/** The map's requests: each kind's argument and result. */
export interface MapWorkerApi {
  /** The run, and the λ_T at the top of a Lyapunov map's colours, s⁻¹. */
  start: { args: CpuMapStart; result: { run: number; lyapunovTopPerSec: number } };
  setColouring: { args: MapColouring; result: null };
  step: { args: CpuMapStep; result: CpuMapFrame };
}
