// The page's side of the many-pendulum worker (pendulums.worker.ts): one promise per request,
// answered in order. A refusal comes back as a rejected promise with Rust's words; a panic, or a
// worker that could not start, rejects every pending and later request with its message.
import { errorMessage } from '../errors';
import type { CpuEngine, WorkerApi, WorkerReply, WorkerRequest } from './protocol';

export type { CpuEngine, WorkerApi } from './protocol';

/** A request without its id (the client numbers them). */
type Request = WorkerRequest extends infer R ? (R extends { id: number } ? Omit<R, 'id'> : never) : never;

/** One mode's side of the worker: its requests, typed by its own API (`modes/<mode>/worker-api.ts`). */
export interface ModeChannel<A extends WorkerApi<A>> {
  /** Which build steps the pendulums. */
  readonly engine: CpuEngine;
  /** Request `kind` of the mode's handler; rejects with the worker's message (Rust's words, or a panic's). */
  call<K extends keyof A & string>(kind: K, args: A[K]['args']): Promise<A[K]['result']>;
  /** Whether run `run` (a start's) is still the one the worker holds, by its last answer. */
  holds(run: number): boolean;
}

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
  /** The run the worker held at its last answer. */
  #latestRun = 0;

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
      const loaded = (await client.#request({ kind: 'load', forceScalar: options.forceScalar === true })) as { engine: CpuEngine };
      client.#engine = loaded.engine;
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

  /** The requests of mode `mode` (the name of its folder, where its handler is). */
  forMode<A extends WorkerApi<A>>(mode: string): ModeChannel<A> {
    return {
      engine: this.#engine,
      // The handler's answer is its API's result for `kind` (the worker sends back what it returned).
      call: (kind, args) => this.#request({ kind: 'mode', mode, request: kind, args }),
      holds: (run) => run === this.#latestRun,
    };
  }

  /** Stops the worker; pending requests reject. */
  terminate(): void {
    this.#worker.terminate();
    this.#fail(new Error('the many-pendulum worker was terminated'));
  }

  #request(request: Request): Promise<unknown> {
    if (this.#failure !== null) return Promise.reject(this.#failure);
    const id = this.#nextId++;
    return new Promise<unknown>((resolve, reject) => {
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
    this.#latestRun = Math.max(this.#latestRun, reply.latestRun);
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
