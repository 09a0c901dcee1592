// The messages between the page (client.ts) and the many-pendulum worker
// (pendulums.worker.ts). Every request carries an id; the worker answers each with the same id,
// `ok: true` and its result, or `ok: false` and the message (the Rust refusal's words, or a
// panic's). Frames' buffers travel as transferables (no SharedArrayBuffer: a static host cannot
// set COOP/COEP).
import type { MapGravityMode } from '../wasm/map-grid';
import type { ParamsObject } from '../wasm/physics';

export type { MapGravityMode, ParamsObject };

/** Which CPU build steps the pendulums: wasm SIMD (f64x2 lanes) or scalar. */
export type CpuEngine = 'cpu-simd' | 'cpu';

/** The rectangle of start angles from down a map covers, rad. */
export interface MapWindowRad {
  phiAMinRad: number;
  phiAMaxRad: number;
  phiBMinRad: number;
  phiBMaxRad: number;
}

/** `flip`: time to first flip on log viridis (grey: not yet, black: never); `angles`: the present angles. */
export type MapColouring = 'flip' | 'angles';

/** A chaos map run, started under the params' g_x, g_y; `follow` takes each step request's gravity. */
export interface CpuMapStart {
  size: number;
  window: MapWindowRad;
  params: ParamsObject;
  dtSecs: number;
  /** The flip time at the top of the viridis, s. */
  tMaxSecs: number;
  colouring: MapColouring;
  gravity: MapGravityMode;
}

/** One map update. */
export interface CpuMapFrame {
  /** Which run (startMap counts them from 1): a frame of a superseded run is stale. */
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
  /** Pendulum-steps done for this frame (steps × cells stepped). */
  pendulumSteps: number;
  /** Worker time for this frame, ms: stepping, colouring and copying out. */
  workMs: number;
  /** Steps of dtSecs taken for this frame. */
  steps: number;
}

/** A butterfly run: the twin at `start` and `copies` copies ε away. */
export interface CpuButterflyStart {
  start: { thetaARad: number; thetaBRad: number; omegaARadps: number; omegaBRadps: number };
  params: ParamsObject;
  copies: number;
  epsilonRad: number;
  dtSecs: number;
}

/** One butterfly update. */
export interface CpuButterflyFrame {
  run: number;
  tSecs: number;
  /** [θa, θb] per pendulum, twin first, rad. */
  angles: Float64Array;
  spreadRad: number;
  /** ln(spread/ε)/t, 1/s; null before any time has passed or while the spread is 0. */
  ftlePerSec: number | null;
  pendulumSteps: number;
  workMs: number;
  steps: number;
}

/** What the page asks. */
export type WorkerRequest =
  | { id: number; kind: 'load'; forceScalar: boolean }
  | { id: number; kind: 'startMap'; start: CpuMapStart }
  | { id: number; kind: 'setMapColouring'; colouring: MapColouring }
  | { id: number; kind: 'stepMap'; maxSimSecs: number; budgetMs: number; gravity: { x: number; y: number } | null }
  | { id: number; kind: 'startButterfly'; start: CpuButterflyStart }
  | { id: number; kind: 'stepButterfly'; toTSecs: number; gravity: { x: number; y: number }; budgetMs: number };

/** The result of each request kind. */
export interface WorkerResults {
  load: { engine: CpuEngine };
  startMap: { run: number };
  setMapColouring: null;
  stepMap: CpuMapFrame;
  startButterfly: { run: number };
  stepButterfly: CpuButterflyFrame;
}

/** What the worker answers. */
export type WorkerReply =
  | { [K in keyof WorkerResults]: { id: number; ok: true; kind: K; result: WorkerResults[K] } }[keyof WorkerResults]
  | { id: number; ok: false; message: string };
