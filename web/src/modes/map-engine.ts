// Who computes the chaos map: the GPU (WebGPU compute, the states never leave it) or the CPU (a
// worker on the physics-only wasm, its pictures drawn as a texture). Both take a frame's share
// of work and report the same numbers, so the map mode does not know which one runs.
import type { CpuEngine, EnsembleClient } from '../worker/ensemble-client';
import type { ParamsObject } from '../wasm/constants';
import type { Pendulum } from '../wasm/pendulum';
import type { MapGravityMode, MapWindow } from '../wasm/map-grid';
import type { MapColouring, Renderer } from '../wasm/renderer';

/** Which engine computes a many-pendulum view, as the test API reports it. */
export type EnsembleEngine = 'gpu' | CpuEngine;

/** One run of the map: its grid, the model and gravity it starts under, its step, colour scale and gravity mode. */
export interface MapRun {
  readonly size: number;
  readonly window: MapWindow;
  readonly pendulum: Pendulum;
  readonly params: ParamsObject;
  readonly dtSecs: number;
  readonly tMaxSecs: number;
  readonly gravity: MapGravityMode;
}

export interface MapEngine {
  readonly kind: EnsembleEngine;
  /** Starts a map over any earlier one; rejects naming the problem. */
  start(run: MapRun, colouring: MapColouring): Promise<void>;
  /** This frame: work towards `targetSecs` within the engine's budget, then draw (unless `draw` is false). */
  frame(renderer: Renderer, targetSecs: number, colouring: MapColouring, nowMs: number, draw: boolean): void;
  /** The map's time: every pixel has reached it, s. */
  readonly tSecs: number;
  readonly flippedCount: number;
  /** Pixels the energy bound proves never flip (black, not integrated). */
  readonly neverFlipping: number;
  /** Gravity for every pixel's steps to come, m/s² (only a run that follows the tilt is given it). */
  setGravity(gravity: { readonly x: number; readonly y: number }): void;
  /** The first flip of pixel (i, j), s, or null for none yet. */
  pixelFlipSecs(i: number, j: number): Promise<number | null>;
  /** Pendulum-steps per second of wall time, recently. */
  readonly stepsPerSec: number;
  /** The picture as shown, one pixel per cell: size² RGBA8, the top row (largest φb₀) first. */
  picture(colouring: MapColouring): Promise<Uint8Array>;
  /** Every pixel's first flip so far, s, at j·size + i: NaN none yet, −1 never (the energy bound). */
  flipTimes(): Promise<Float32Array>;
  stop(): void;
}

/**
 * The GPU is falling behind when the flipped count, read back every COUNT_READ_MS, takes more
 * than BACKLOG_FACTOR × its usual time (plus BACKLOG_SLACK_MS) to come back: work is piling up
 * in its queue, so the budget shrinks. Its usual time is the quickest read lately (it rises by
 * BACKLOG_BASE_RISE of the gap per read, so it follows a device that got slower). This measures
 * the map's own load, not the frame time, so a device that draws slowly anyway (a software GPU
 * at 8 fps, its queue always a few frames deep) still grows its budget.
 */
const BACKLOG_FACTOR = 1.5;
const BACKLOG_SLACK_MS = 20;
const BACKLOG_BASE_RISE = 0.05;
/** Pendulum-steps a frame starts with on the GPU (a fast GPU grows it within a second). */
const GPU_START_BUDGET = 1 << 18;
const GPU_MIN_BUDGET = 1 << 12;
const GPU_MAX_BUDGET = 2 ** 34;
/** How often the flipped count is read back from the GPU, ms (four bytes, not every frame). */
const COUNT_READ_MS = 250;
/** Worker time per CPU update, ms: leaves the worker's core time to post and the page its frames. */
const CPU_BUDGET_MS = 25;

/** Pendulum-steps per second over the last second or so. */
class RateMeter {
  private windowStartMs: number | null = null;
  private steps = 0;
  rate = 0;

  add(steps: number, nowMs: number): void {
    if (this.windowStartMs === null) this.windowStartMs = nowMs;
    this.steps += steps;
    const elapsedMs = nowMs - this.windowStartMs;
    if (elapsedMs >= 1000) {
      this.rate = (this.steps * 1000) / elapsedMs;
      this.windowStartMs = nowMs;
      this.steps = 0;
    }
  }
}

/** The map on the GPU: states in a storage buffer, stepped in bands within a per-frame budget. */
export class GpuMapEngine implements MapEngine {
  readonly kind = 'gpu';
  private budget = GPU_START_BUDGET;
  private size = 0;
  private countPending = false;
  private lastCountMs = -Infinity;
  private run = 0;
  private readonly meter = new RateMeter();
  /** How long a count read back usually takes, ms (the quickest lately). */
  private usualReadMs: number | null = null;
  /** Whether the last count read back came late (work is piling up in the GPU's queue). */
  private backlogged = false;
  flippedCount = 0;
  neverFlipping = 0;
  tSecs = 0;

  constructor(private readonly renderer: Renderer) {}

  get stepsPerSec(): number {
    return this.meter.rate;
  }

  start(run: MapRun): Promise<void> {
    const w = run.window;
    this.renderer.startGpuMap(run.pendulum, {
      size: run.size,
      phiAMinRad: w.phiAMinRad,
      phiAMaxRad: w.phiAMaxRad,
      phiBMinRad: w.phiBMinRad,
      phiBMaxRad: w.phiBMaxRad,
      dtSecs: run.dtSecs,
      tMaxSecs: run.tMaxSecs,
      gravity: run.gravity,
    });
    this.run += 1;
    this.size = run.size;
    this.tSecs = 0;
    this.flippedCount = 0;
    this.neverFlipping = this.renderer.gpuMapNeverFlipping();
    return Promise.resolve();
  }

  frame(renderer: Renderer, targetSecs: number, colouring: MapColouring, nowMs: number, draw: boolean): void {
    if (this.size === 0) return;
    // Grow while the GPU keeps up and the map is behind; back off when its work piles up.
    if (this.backlogged) {
      this.budget = Math.max(GPU_MIN_BUDGET, this.budget * 0.7);
      this.backlogged = false;
    } else if (this.tSecs < targetSecs) this.budget = Math.min(GPU_MAX_BUDGET, this.budget * 1.1 + this.size);
    const done = renderer.advanceGpuMap(this.budget, targetSecs);
    this.meter.add(done, nowMs);
    this.tSecs = renderer.gpuMapTimeSecs();
    if (draw) renderer.drawGpuMap(colouring);
    if (!this.countPending && nowMs - this.lastCountMs >= COUNT_READ_MS) {
      this.countPending = true;
      this.lastCountMs = nowMs;
      const run = this.run;
      const askedMs = performance.now();
      renderer
        .gpuMapFlippedCount()
        .then((count) => {
          if (run === this.run) this.flippedCount = count;
          const readMs = performance.now() - askedMs;
          const usual = this.usualReadMs;
          this.usualReadMs = usual === null || readMs < usual ? readMs : usual + BACKLOG_BASE_RISE * (readMs - usual);
          this.backlogged = usual !== null && readMs > BACKLOG_FACTOR * usual + BACKLOG_SLACK_MS;
        })
        .catch(() => undefined)
        .finally(() => (this.countPending = false));
    }
  }

  setGravity(gravity: { readonly x: number; readonly y: number }): void {
    if (this.size > 0) this.renderer.setGpuMapGravity(gravity);
  }

  picture(colouring: MapColouring): Promise<Uint8Array> {
    return this.renderer.exportGpuMap(colouring);
  }

  flipTimes(): Promise<Float32Array> {
    return this.renderer.gpuMapFlipTimes();
  }

  async pixelFlipSecs(i: number, j: number): Promise<number | null> {
    const pixel = await this.renderer.gpuMapPixel(i, j);
    const flips = [pixel.flipASecs, pixel.flipBSecs].filter((t): t is number => t !== null);
    return flips.length === 0 ? null : Math.min(...flips);
  }

  stop(): void {
    if (this.size === 0) return;
    this.size = 0;
    this.run += 1;
    this.renderer.stopGpuMap();
  }
}

/** The map in a worker on the CPU: each update steps within a time budget and sends a picture. */
export class CpuMapEngine implements MapEngine {
  private size = 0;
  private run = 0;
  private inFlight = false;
  private lastPicture: Uint8Array | null = null;
  private pictureFresh = false;
  private flipSecs: Float32Array | null = null;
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
    private readonly client: EnsembleClient,
    private readonly onError: (message: string) => void,
  ) {}

  get kind(): CpuEngine {
    return this.client.engine;
  }

  get stepsPerSec(): number {
    return this.meter.rate;
  }

  async start(run: MapRun, colouring: MapColouring): Promise<void> {
    this.run += 1;
    this.size = 0;
    this.lastPicture = null;
    this.flipSecs = null;
    this.tSecs = 0;
    this.flippedCount = 0;
    await this.client.startMap({
      size: run.size,
      window: run.window,
      params: run.params,
      dtSecs: run.dtSecs,
      tMaxSecs: run.tMaxSecs,
      colouring,
      gravity: run.gravity,
    });
    this.gravity = null;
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
      this.client.setMapColouring(colouring);
      this.colouring = colouring;
    }
    this.inFlight = true;
    const run = this.run;
    const gravity = this.gravity;
    this.gravity = null;
    this.client
      .stepMap(targetSecs - this.tSecs, CPU_BUDGET_MS, gravity)
      .then((frame) => {
        if (run !== this.run) return;
        this.tSecs = frame.tSecs;
        this.lastPicture = frame.rgba;
        this.pictureFresh = true;
        this.flipSecs = frame.flipSecs;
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
    if (this.updatesSinceMs === null) this.updatesSinceMs = nowMs;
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
