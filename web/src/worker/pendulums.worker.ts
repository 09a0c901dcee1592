// The many-pendulum worker: the CPU path of the modes that step many pendulums, off the main
// thread. It loads the SIMD physics build where wasm-feature-detect says the browser runs wasm
// SIMD, else the scalar one, and hands every other request to the handler of the mode that
// asked, found by convention in that mode's folder (modes/<mode>/worker.ts, exporting
// `worker`): this file names no mode. Errors are answered with their message; a Rust panic
// leaves the module unusable, so every later request is answered with the panic's message.
import { simd } from 'wasm-feature-detect';
import { errorMessage } from '../errors';
import { loadPhysics, type PhysicsModule } from '../wasm/physics';
import type { Answer, ModeWorker, WorkerLoan } from './handler';
import type { CpuEngine, WorkerReply, WorkerRequest } from './protocol';

/** The worker's global scope, typed for what it uses (the project's lib is DOM's, not WebWorker's). */
const scope = self as unknown as {
  postMessage(message: WorkerReply, transfer: Transferable[]): void;
  onmessage: ((event: MessageEvent<WorkerRequest>) => void) | null;
};

/** A handler as the worker holds it: its requests' arguments are checked by the handler itself. */
type AnyModeWorker = ModeWorker<Record<string, { args: never; result: unknown }>>;

/** Each mode's handler, by the name of its folder (the mode's name). */
const HANDLERS: ReadonlyMap<string, AnyModeWorker> = new Map(
  Object.entries(import.meta.glob<AnyModeWorker>('../modes/*/worker.ts', { eager: true, import: 'worker' })).map(([path, handler]) => [
    path.split('/').at(-2) ?? path,
    handler,
  ]),
);

let physics: PhysicsModule | null = null;
let engine: CpuEngine | null = null;
/** Set once the module panicked: it is unusable, and every request gets this message. */
let panicked: string | null = null;
let runs = 0;

function loaded(): PhysicsModule {
  if (physics === null) throw new Error('the many-pendulum worker has not loaded its physics yet (load first)');
  return physics;
}

async function load(forceScalar: boolean): Promise<{ engine: CpuEngine }> {
  if (physics === null) {
    const useSimd = !forceScalar && (await simd());
    physics = await loadPhysics(useSimd ? 'physics-simd' : 'physics-scalar');
    engine = useSimd ? 'cpu-simd' : 'cpu';
  }
  return { engine: engine ?? 'cpu' };
}

/** Request `name` of `mode`'s handler. */
function modeRequest(mode: string, name: string, args: unknown, startMs: number): Answer<unknown> {
  const handler = HANDLERS.get(mode);
  if (handler === undefined) throw new Error(`no mode called ${mode} has a worker handler (modes/${mode}/worker.ts)`);
  const handle = Object.hasOwn(handler.handle, name) ? handler.handle[name] : undefined;
  if (handle === undefined) throw new Error(`the ${mode} worker handler has no request called ${name}`);
  const loan: WorkerLoan = {
    physics: loaded,
    newRun: () => {
      for (const other of HANDLERS.values()) other.supersede();
      runs += 1;
      return runs;
    },
    startMs,
  };
  return handle(args as never, loan);
}

async function handle(request: WorkerRequest, startMs: number): Promise<{ reply: WorkerReply; transfer: Transferable[] }> {
  const { id } = request;
  if (request.kind === 'load') return { reply: { id, latestRun: runs, ok: true, result: await load(request.forceScalar) }, transfer: [] };
  const { result, transfer = [] } = modeRequest(request.mode, request.request, request.args, startMs);
  return { reply: { id, latestRun: runs, ok: true, result }, transfer: [...transfer] };
}

// One request at a time, in order: a step waits for the start before it.
let queue: Promise<void> = Promise.resolve();

scope.onmessage = (event) => {
  const request = event.data;
  queue = queue.then(async () => {
    const startMs = performance.now();
    if (panicked !== null) {
      scope.postMessage({ id: request.id, latestRun: runs, ok: false, message: panicked }, []);
      return;
    }
    try {
      const { reply, transfer } = await handle(request, startMs);
      scope.postMessage(reply, transfer);
    } catch (error) {
      const panic = physics?.panicMessage();
      if (panic !== undefined) panicked = panic;
      scope.postMessage({ id: request.id, latestRun: runs, ok: false, message: panic ?? errorMessage(error) }, []);
    }
  });
};
