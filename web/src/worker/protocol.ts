// The messages between the page (client.ts) and the many-pendulum worker (pendulums.worker.ts).
// The worker's own request is `load`; every other request is a mode's, answered by the handler
// in that mode's folder (modes/<mode>/worker.ts), so the protocol is the union of the modes' own
// APIs, each declared beside its handler as a `WorkerApi`. Every request carries an id; the
// worker answers each with the same id, `ok: true` and its result, or `ok: false` and the message
// (the Rust refusal's words, or a panic's). Frames' buffers travel as transferables (no
// SharedArrayBuffer: a static host cannot set COOP/COEP).

/** Which CPU build steps the pendulums: wasm SIMD (f64x2 lanes) or scalar. */
export type CpuEngine = 'cpu-simd' | 'cpu';

/** A mode's requests to the worker (`A` is one when each kind names its argument and result). */
export type WorkerApi<A> = { readonly [K in keyof A]: { readonly args: unknown; readonly result: unknown } };

/** What the page asks: the worker's own `load`, or request `request` of mode `mode`'s handler. */
export type WorkerRequest =
  { id: number; kind: 'load'; forceScalar: boolean } | { id: number; kind: 'mode'; mode: string; request: string; args: unknown };

/** What the worker answers. */
/**
 * An answer to a request. `latestRun` is the run the worker holds after it (each mode's start
 * takes a new one and frees every other mode's): a mode whose run it is can carry on with it.
 */
export type WorkerReply = { id: number; latestRun: number } & ({ ok: true; result: unknown } | { ok: false; message: string });
