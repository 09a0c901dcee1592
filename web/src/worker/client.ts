// The page's side of the many-pendulum worker (pendulums.worker.ts): one promise per request,
// answered in order. A refusal comes back as a rejected promise with Rust's words; a panic, or a
// worker that could not start, rejects every pending and later request with its message.
import { errorMessage } from '../errors';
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

export type {
  CpuButterflyFrame,
  CpuButterflyStart,
  CpuEngine,
  CpuMapFrame,
  CpuMapStart,
  MapColouring,
  MapWindowRad,
  ParamsObject,
} from './protocol';

/** A request without its id (the client numbers them). */
type Request = WorkerRequest extends infer R ? (R extends { id: number } ? Omit<R, 'id'> : never) : never;

interface Pending {
  resolve(result: unknown): void;
  reject(error: Error): void;
}

/** Options for `PendulumWorker.start`. */
export interface PendulumWorkerOptions {
  /** Load the scalar build even where wasm SIMD runs (the benchmark and tests compare them). */
  forceScalar?: boolean;
}

export class PendulumWorker {
  readonly #worker: Worker;
  readonly #pending = new Map<number, Pending>();
  #nextId = 1;
  /** Set when the worker failed as a whole: every request is refused with it. */
  #failure: Error | null = null;
  #engine: CpuEngine = 'cpu';

  private constructor(worker: Worker) {
    this.#worker = worker;
    worker.onmessage = (event: MessageEvent<WorkerReply>) => this.#answer(event.data);
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.#fail(new Error(`the many-pendulum worker failed: ${event.message || 'it could not start'}`));
    };
    worker.onmessageerror = () => this.#fail(new Error('the many-pendulum worker sent a message that could not be read'));
  }

  /** Spawns the worker and loads the SIMD build where wasm SIMD runs, else the scalar one. */
  static async start(options: PendulumWorkerOptions = {}): Promise<PendulumWorker> {
    const worker = new Worker(new URL('./pendulums.worker.ts', import.meta.url), { type: 'module', name: 'twolinks-pendulums' });
    const client = new PendulumWorker(worker);
    try {
      const { engine } = await client.#request<'load'>({ kind: 'load', forceScalar: options.forceScalar === true });
      client.#engine = engine;
    } catch (error) {
      client.terminate();
      throw error;
    }
    return client;
  }

  /** Which build steps the pendulums. */
  get engine(): CpuEngine {
    return this.#engine;
  }

  /** Starts a map run (superseding any run); rejects with the Rust message on bad input. */
  async startMap(start: CpuMapStart): Promise<void> {
    await this.#request<'startMap'>({ kind: 'startMap', start });
  }

  /** The colouring of the map's frames from the next one on (a bad value fails that frame). */
  setMapColouring(colouring: MapColouring): void {
    this.#request<'setMapColouring'>({ kind: 'setMapColouring', colouring }).catch(() => undefined);
  }

  /**
   * Steps the map until `maxSimSecs` of map time are done or `budgetMs` of worker time is spent
   * (at least one step), then colours it and transfers the frame.
   */
  stepMap(maxSimSecs: number, budgetMs: number, gravity: { x: number; y: number } | null): Promise<CpuMapFrame> {
    return this.#request<'stepMap'>({ kind: 'stepMap', maxSimSecs, budgetMs, gravity });
  }

  /** Starts a butterfly run (superseding any run); rejects with the Rust message on bad input. */
  async startButterfly(start: CpuButterflyStart): Promise<void> {
    await this.#request<'startButterfly'>({ kind: 'startButterfly', start });
  }

  /** Applies `gravity` (m/s², y up), steps toward `toTSecs` within `budgetMs`, transfers the angles. */
  stepButterfly(toTSecs: number, gravity: { x: number; y: number }, budgetMs: number): Promise<CpuButterflyFrame> {
    return this.#request<'stepButterfly'>({ kind: 'stepButterfly', toTSecs, gravity: { x: gravity.x, y: gravity.y }, budgetMs });
  }

  /** Stops the worker; pending requests reject. */
  terminate(): void {
    this.#worker.terminate();
    this.#fail(new Error('the many-pendulum worker was terminated'));
  }

  #request<K extends keyof WorkerResults>(request: Request & { kind: K }): Promise<WorkerResults[K]> {
    if (this.#failure !== null) return Promise.reject(this.#failure);
    const id = this.#nextId++;
    return new Promise<WorkerResults[K]>((resolve, reject) => {
      this.#pending.set(id, { resolve, reject });
      try {
        this.#worker.postMessage({ ...request, id });
      } catch (error) {
        this.#pending.delete(id);
        reject(new Error(`could not send to the many-pendulum worker: ${errorMessage(error)}`));
      }
    });
  }

  #answer(reply: WorkerReply): void {
    const pending = this.#pending.get(reply.id);
    if (pending === undefined) return;
    this.#pending.delete(reply.id);
    if (reply.ok) pending.resolve(reply.result);
    else pending.reject(new Error(reply.message));
  }

  #fail(error: Error): void {
    this.#failure ??= error;
    for (const pending of this.#pending.values()) pending.reject(this.#failure);
    this.#pending.clear();
  }
}

let shared: Promise<PendulumWorker> | null = null;

/**
 * The page's one worker, which the butterfly and the map share: started when a mode first
 * needs it. A worker that failed to start is tried again next time.
 */
export function sharedPendulumWorker(): Promise<PendulumWorker> {
  if (shared !== null) return shared;
  const starting = PendulumWorker.start();
  starting.catch(() => (shared = null));
  shared = starting;
  return starting;
}
