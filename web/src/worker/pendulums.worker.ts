// The many-pendulum worker: the CPU path of the chaos map and the butterfly, off
// the main thread. It loads the SIMD physics build where wasm-feature-detect says the browser runs
// wasm SIMD, else the scalar one, and answers client.ts's requests (protocol.ts). Each
// step request runs within its time budget, then the frame's buffers are transferred, not copied.
// Errors are answered with their message; a Rust panic leaves the module unusable, so every later
// request is answered with the panic's message.
import { simd } from 'wasm-feature-detect';
import { errorMessage } from '../errors';
import { loadPhysics, type ButterflyRun, type MapRun, type PhysicsModule } from '../wasm/physics';
import type {
  CpuButterflyFrame,
  CpuButterflyStart,
  CpuEngine,
  CpuMapFrame,
  CpuMapStart,
  MapColouring,
  WorkerReply,
  WorkerRequest,
  WorkerResults,
} from './protocol';

/** The worker's global scope, typed for what it uses (the project's lib is DOM's, not WebWorker's). */
const scope = self as unknown as {
  postMessage(message: WorkerReply, transfer: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkerRequest>) => void) | null;
};

let physics: PhysicsModule | null = null;
let engine: CpuEngine | null = null;
/** Set once the module panicked: it is unusable, and every request gets this message. */
let panicked: string | null = null;
let runs = 0;

interface MapState {
  run: number;
  sim: MapRun;
  dtSecs: number;
  tMaxSecs: number;
  colouring: MapColouring;
}
interface ButterflyState {
  run: number;
  sim: ButterflyRun;
  gravity: { x: number; y: number };
}
let map: MapState | null = null;
let butterfly: ButterflyState | null = null;

function loaded(): PhysicsModule {
  if (physics === null) throw new Error('the many-pendulum worker has not loaded its physics yet (load first)');
  return physics;
}

function finite(name: string, value: number, min: number): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value < min) {
    throw new Error(`${name} must be a finite number ≥ ${min} (got ${String(value)})`);
  }
  return value;
}

/** Frees whatever run there is: a new run supersedes any. */
function supersede(): void {
  map?.sim.free();
  map = null;
  butterfly?.sim.free();
  butterfly = null;
}

/**
 * Calls `advance(n)` in chunks until `wanted` steps are done, or the budget (ms since
 * `startMs`) is spent, or `advance` says it is done (returns fewer than asked); at least one
 * step. Chunks are sized by the measured step time so the budget is not overrun by much.
 */
function stepWithin(wanted: number, budgetMs: number, startMs: number, advance: (steps: number) => number): number {
  let done = 0;
  let steppingMs = 0;
  while (done < wanted) {
    let chunk = 1;
    if (done > 0) {
      const leftMs = budgetMs - (performance.now() - startMs);
      const perStepMs = steppingMs / done;
      if (leftMs < perStepMs) break;
      // Half of what the rest of the budget holds, so a slower patch does not overrun it.
      chunk = Math.max(1, Math.floor(leftMs / perStepMs / 2));
    }
    chunk = Math.min(chunk, wanted - done);
    const chunkStartMs = performance.now();
    const taken = advance(chunk);
    steppingMs += performance.now() - chunkStartMs;
    done += taken;
    if (taken < chunk) break;
  }
  return done;
}

async function load(forceScalar: boolean): Promise<WorkerResults['load']> {
  if (physics === null) {
    const useSimd = !forceScalar && (await simd());
    physics = await loadPhysics(useSimd ? 'physics-simd' : 'physics-scalar');
    engine = useSimd ? 'cpu-simd' : 'cpu';
  }
  return { engine: engine ?? 'cpu' };
}

function startMap(start: CpuMapStart): WorkerResults['startMap'] {
  const { MapRun } = loaded();
  const { window: w } = start;
  // Validated before the old run goes, so a refused start leaves it running.
  const tMaxSecs = finite('tMaxSecs', start.tMaxSecs, Number.MIN_VALUE);
  const sim = new MapRun(start.params, start.size, w.phiAMinRad, w.phiAMaxRad, w.phiBMinRad, w.phiBMaxRad, start.dtSecs, start.gravity);
  supersede();
  runs += 1;
  map = { run: runs, sim, dtSecs: start.dtSecs, tMaxSecs, colouring: start.colouring };
  return { run: runs };
}

function stepMap(
  maxSimSecs: number,
  budgetMs: number,
  gravity: { x: number; y: number } | null,
  startMs: number,
): { frame: CpuMapFrame; transfer: Transferable[] } {
  if (map === null) throw new Error('there is no map run to step (startMap first)');
  finite('maxSimSecs', maxSimSecs, 0);
  finite('budgetMs', budgetMs, 0);
  const { sim } = map;
  // Gravity now, for every cell's steps to come (a held map refuses a change by name).
  if (gravity !== null) sim.setGravity(gravity.x, gravity.y);
  const wanted = Math.max(1, Math.round(maxSimSecs / map.dtSecs));
  const live = sim.liveCount;
  const steps = stepWithin(wanted, budgetMs, startMs, (n) => {
    sim.advance(n);
    return n;
  });
  const size = sim.size;
  const rgba = new Uint8Array(size * size * 4);
  sim.colour(rgba, map.colouring, map.tMaxSecs);
  const flipSecs = new Float32Array(size * size);
  sim.flipTimes(flipSecs);
  const frame: CpuMapFrame = {
    run: map.run,
    tSecs: sim.tSecs,
    size,
    rgba,
    flipSecs,
    flippedCount: sim.flippedCount,
    skippedCount: sim.skippedCount,
    pendulumSteps: steps * live,
    workMs: performance.now() - startMs,
    steps,
  };
  return { frame, transfer: [rgba.buffer, flipSecs.buffer] };
}

function startButterfly(start: CpuButterflyStart): WorkerResults['startButterfly'] {
  const { ButterflyRun } = loaded();
  const s = start.start;
  const sim = new ButterflyRun(
    start.params,
    s.thetaARad,
    s.thetaBRad,
    s.omegaARadps,
    s.omegaBRadps,
    start.copies,
    start.epsilonRad,
    start.dtSecs,
  );
  supersede();
  runs += 1;
  butterfly = { run: runs, sim, gravity: { x: start.params.g_x, y: start.params.g_y } };
  return { run: runs };
}

function stepButterfly(
  toTSecs: number,
  gravity: { x: number; y: number },
  budgetMs: number,
  startMs: number,
): { frame: CpuButterflyFrame; transfer: Transferable[] } {
  if (butterfly === null) throw new Error('there is no butterfly run to step (startButterfly first)');
  finite('budgetMs', budgetMs, 0);
  const { sim } = butterfly;
  if (gravity.x !== butterfly.gravity.x || gravity.y !== butterfly.gravity.y) {
    sim.setGravity(gravity.x, gravity.y);
    butterfly.gravity = { x: gravity.x, y: gravity.y };
  }
  const count = sim.len;
  // advanceTo refuses a non-finite target in Rust's words; it stops at the target itself.
  const steps = stepWithin(Number.MAX_SAFE_INTEGER, budgetMs, startMs, (n) => sim.advanceTo(toTSecs, n));
  const angles = new Float64Array(2 * count);
  sim.angles(angles);
  const ftle = sim.ftlePerSec;
  const frame: CpuButterflyFrame = {
    run: butterfly.run,
    tSecs: sim.tSecs,
    angles,
    spreadRad: sim.spreadRad,
    ftlePerSec: Number.isNaN(ftle) ? null : ftle,
    pendulumSteps: steps * count,
    workMs: performance.now() - startMs,
    steps,
  };
  return { frame, transfer: [angles.buffer] };
}

async function handle(request: WorkerRequest, startMs: number): Promise<{ reply: WorkerReply; transfer: Transferable[] }> {
  const { id } = request;
  switch (request.kind) {
    case 'load':
      return { reply: { id, ok: true, kind: 'load', result: await load(request.forceScalar) }, transfer: [] };
    case 'startMap':
      return { reply: { id, ok: true, kind: 'startMap', result: startMap(request.start) }, transfer: [] };
    case 'setMapColouring':
      if (map !== null) map.colouring = request.colouring;
      return { reply: { id, ok: true, kind: 'setMapColouring', result: null }, transfer: [] };
    case 'stepMap': {
      const { frame, transfer } = stepMap(request.maxSimSecs, request.budgetMs, request.gravity, startMs);
      return { reply: { id, ok: true, kind: 'stepMap', result: frame }, transfer };
    }
    case 'startButterfly':
      return { reply: { id, ok: true, kind: 'startButterfly', result: startButterfly(request.start) }, transfer: [] };
    case 'stepButterfly': {
      const { frame, transfer } = stepButterfly(request.toTSecs, request.gravity, request.budgetMs, startMs);
      return { reply: { id, ok: true, kind: 'stepButterfly', result: frame }, transfer };
    }
  }
}

// One request at a time, in order: a step waits for the start before it.
let queue: Promise<void> = Promise.resolve();

scope.onmessage = (event) => {
  const request = event.data;
  queue = queue.then(async () => {
    const startMs = performance.now();
    if (panicked !== null) {
      scope.postMessage({ id: request.id, ok: false, message: panicked }, []);
      return;
    }
    try {
      const { reply, transfer } = await handle(request, startMs);
      scope.postMessage(reply, transfer);
    } catch (error) {
      const panic = physics?.panicMessage();
      if (panic !== undefined) panicked = panic;
      scope.postMessage({ id: request.id, ok: false, message: panic ?? errorMessage(error) }, []);
    }
  });
};
