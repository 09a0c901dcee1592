// The chaos map in the many-pendulum worker, on the CPU (wasm, SIMD where the browser has it):
// each update steps within a time budget and sends its picture, drawn here as a texture.
import type { MapColouring, Renderer } from '../../wasm/renderer';
import type { CpuEngine, ModeChannel } from '../../worker/client';
import { RateMeter, type MapEngine, type MapRunSpec } from './engine';
import type { MapWorkerApi } from './worker-api';

/** Worker time per CPU update, ms: leaves the worker's core time to post and the page its frames. */
const CPU_BUDGET_MS = 25;

/** The map in a worker on the CPU: each update steps within a time budget and sends a picture. */
export class WorkerMapEngine implements MapEngine {
  private size = 0;
  private run = 0;
  private inFlight = false;
  private lastPicture: Uint8Array | null = null;
  private pictureFresh = false;
  private flipSecs: Float32Array | null = null;
  private lyapunovPerSec: Float32Array | null = null;
  lyapunovTopPerSec = 0;
  private readonly meter = new RateMeter();
  private failure: string | null = null;
  flippedCount = 0;
  neverFlipping = 0;
  tSecs = 0;
  /** Updates received in the last second. */
  updatesPerSec = 0;
  private updates = 0;
  private updatesSinceMs: number | null = null;

  constructor(
    private readonly client: ModeChannel<MapWorkerApi>,
    private readonly onError: (message: string) => void,
  ) {}

  get kind(): CpuEngine {
    return this.client.engine;
  }

  get stepsPerSec(): number {
    return this.meter.rate;
  }

  async start(run: MapRunSpec, colouring: MapColouring): Promise<void> {
    this.run += 1;
    this.size = 0;
    this.lastPicture = null;
    this.flipSecs = null;
    this.lyapunovPerSec = null;
    this.tSecs = 0;
    this.flippedCount = 0;
    this.lyapunovTopPerSec = 0;
    const started = await this.client.call('start', {
      size: run.size,
      window: run.window,
      params: run.params,
      dtSecs: run.dtSecs,
      tMaxSecs: run.tMaxSecs,
      colouring,
      gravity: run.gravity,
      quantity: run.quantity,
    });
    this.gravity = null;
    this.lyapunovTopPerSec = started.lyapunovTopPerSec;
    this.size = run.size;
  }

  frame(renderer: Renderer, targetSecs: number, colouring: MapColouring, nowMs: number, draw: boolean): void {
    if (this.size > 0 && !this.inFlight && targetSecs > this.tSecs) this.request(targetSecs, colouring);
    if (draw) this.draw(renderer);
    this.countUpdates(nowMs);
  }

  /** The newest picture (uploaded only when new), or black before the first. */
  private draw(renderer: Renderer): void {
    if (this.lastPicture === null) {
      renderer.drawPicture(1, BLACK_PIXEL);
      return;
    }
    if (this.pictureFresh) renderer.drawPicture(this.size, this.lastPicture);
    else renderer.redrawPicture();
    this.pictureFresh = false;
  }

  private colouring: MapColouring | null = null;
  /** Gravity to send with the next update (a run that follows the tilt), or null for none new. */
  private gravity: { x: number; y: number } | null = null;

  setGravity(gravity: { readonly x: number; readonly y: number }): void {
    this.gravity = { x: gravity.x, y: gravity.y };
  }

  private request(targetSecs: number, colouring: MapColouring): void {
    if (colouring !== this.colouring) {
      this.client.call('setColouring', colouring).catch(() => undefined);
      this.colouring = colouring;
    }
    this.inFlight = true;
    const run = this.run;
    const gravity = this.gravity;
    this.gravity = null;
    this.client
      .call('step', { maxSimSecs: targetSecs - this.tSecs, budgetMs: CPU_BUDGET_MS, gravity })
      .then((frame) => {
        if (run !== this.run) return;
        this.tSecs = frame.tSecs;
        this.lastPicture = frame.rgba;
        this.pictureFresh = true;
        this.flipSecs = frame.flipSecs;
        this.lyapunovPerSec = frame.lyapunovPerSec;
        this.lyapunovTopPerSec = frame.lyapunovTopPerSec;
        this.flippedCount = frame.flippedCount;
        this.neverFlipping = frame.skippedCount;
        this.meter.add(frame.pendulumSteps, performance.now());
        this.updates += 1;
      })
      .catch((error: unknown) => {
        const message = error instanceof Error ? error.message : String(error);
        if (message !== this.failure) this.onError(message);
        this.failure = message;
      })
      .finally(() => (this.inFlight = false));
  }

  private countUpdates(nowMs: number): void {
    this.updatesSinceMs ??= nowMs;
    if (nowMs - this.updatesSinceMs >= 1000) {
      this.updatesPerSec = (this.updates * 1000) / (nowMs - this.updatesSinceMs);
      this.updates = 0;
      this.updatesSinceMs = nowMs;
    }
  }

  picture(): Promise<Uint8Array> {
    if (this.lastPicture === null) return Promise.reject(new Error('the map has no picture yet'));
    return Promise.resolve(this.lastPicture.slice());
  }

  flipTimes(): Promise<Float32Array> {
    if (this.flipSecs === null) return Promise.reject(new Error('the map has no flip times yet'));
    return Promise.resolve(this.flipSecs.slice());
  }

  lyapunovExponents(): Promise<Float32Array> {
    if (this.lyapunovPerSec === null) return Promise.reject(new Error('the map has no Lyapunov exponents (a flip map, or none yet)'));
    return Promise.resolve(this.lyapunovPerSec.slice());
  }

  pixelLyapunovPerSec(i: number, j: number): Promise<number | null> {
    const lambda = this.lyapunovPerSec?.[j * this.size + i];
    return Promise.resolve(lambda === undefined || Number.isNaN(lambda) ? null : lambda);
  }

  pixelFlipSecs(i: number, j: number): Promise<number | null> {
    const t = this.flipSecs?.[j * this.size + i];
    // NaN: none yet; negative: none ever (the energy bound).
    return Promise.resolve(t === undefined || Number.isNaN(t) || t < 0 ? null : t);
  }

  stop(): void {
    this.run += 1;
    this.size = 0;
  }
}

/** Drawn before the worker's first picture: a black square. */
const BLACK_PIXEL = new Uint8Array([0, 0, 0, 255]);
