// `Renderer`: the page's typed handle on the picture of a pendulum on one canvas, wrapping the
// generated `Renderer` (WebGPU or WebGL2, whichever build is loaded).
import type {
  Backend,
  GpuButterfly as RawGpuButterfly,
  GpuMap as RawGpuMap,
  Renderer as RawRenderer,
} from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { Vec2 } from '../gravity';
import { layoutReader } from './constants';
import { bindings } from './loader';
import { rawSimulation, type Pendulum } from './pendulum';
import type { MapGravityMode } from './map-grid';

export type { Backend };

/** Where the last frame put the pivot O on the canvas (CSS px from its top-left, y down), and the scale. */
export interface Framing {
  readonly originCss: Vec2;
  readonly pxPerMCss: number;
}

/** The canvas's size in CSS px and the device pixel ratio. */
export interface CanvasSize {
  readonly cssWidth: number;
  readonly cssHeight: number;
  readonly devicePixelRatio: number;
}

/** The square the maps are drawn in, CSS px from the canvas's top-left. */
export interface MapSquare {
  readonly leftCss: number;
  readonly topCss: number;
  readonly sideCss: number;
  /** The colour bar's strip beside the square, CSS px (zero-sized: no room for a legend). */
  readonly strip: { readonly leftCss: number; readonly topCss: number; readonly widthCss: number; readonly heightCss: number };
  /** Whether the strip stands at the right of the square (else it lies below). */
  readonly stripRight: boolean;
}

/** How the map is coloured: by time to the first flip, or by the links' present angles. */
export type MapColouring = 'flip' | 'angles';

/** A GPU map's start: its cells a side, the window of start angles from down (rad), its step, colour scale and gravity mode. */
export interface GpuMapStart {
  readonly size: number;
  readonly phiAMinRad: number;
  readonly phiAMaxRad: number;
  readonly phiBMinRad: number;
  readonly phiBMaxRad: number;
  readonly dtSecs: number;
  readonly tMaxSecs: number;
  readonly gravity: MapGravityMode;
}

/** One pixel of the GPU map read back: its pendulum now and each link's first flip (null: none yet). */
export interface GpuMapPixel {
  readonly thetaARad: number;
  readonly thetaBRad: number;
  readonly omegaARadps: number;
  readonly omegaBRadps: number;
  readonly flipASecs: number | null;
  readonly flipBSecs: number | null;
}

/** Where the map and its legend go on a `widthCss × heightCss` picture (Rust's MapLayout). */
export function mapLayoutFor(widthCss: number, heightCss: number): MapSquare {
  return mapSquareOf(bindings().mapLayout(widthCss, heightCss));
}

/** The smallest picture, CSS px, that holds a `sideCss` map with its legend (Rust's MapLayout). */
export function mapPictureSize(sideCss: number): { widthCss: number; heightCss: number } {
  const [widthCss = Number.NaN, heightCss = Number.NaN] = bindings().mapPictureSize(sideCss);
  return { widthCss, heightCss };
}

function mapSquareOf(numbers: ArrayLike<number>): MapSquare {
  const [
    leftCss = Number.NaN,
    topCss = Number.NaN,
    sideCss = Number.NaN,
    stripLeft = 0,
    stripTop = 0,
    stripWidth = 0,
    stripHeight = 0,
    right = 1,
  ] = Array.from(numbers);
  return {
    leftCss,
    topCss,
    sideCss,
    strip: { leftCss: stripLeft, topCss: stripTop, widthCss: stripWidth, heightCss: stripHeight },
    stripRight: right === 1,
  };
}

/** Where each named number sits in the build's framing. */
const framingIndices = layoutReader((c) => c.framingFields, ['origin_x_css', 'origin_y_css', 'px_per_m_css']);

const NO_GPU_MAP = 'no GPU map has been started';
const NO_GPU_BUTTERFLY = 'no GPU butterfly has been started';

export class Renderer {
  /** The last CPU map picture, kept to upload again to a new device (its texture died with the old). */
  private picture: { readonly size: number; readonly rgba: Uint8Array; uploaded: boolean } | null = null;
  /** The GPU map's run while one runs (its pipelines and buffers live on this renderer's device). */
  private gpuMap: RawGpuMap | null = null;
  /** The GPU butterfly's copies while they run. */
  private gpuButterfly: RawGpuButterfly | null = null;

  private constructor(private readonly raw: RawRenderer) {}

  /** Starts drawing on `canvas` with the loaded build's backend; rejects with the reason in words. */
  static async create(canvas: HTMLCanvasElement): Promise<Renderer> {
    return new Renderer(await bindings().Renderer.create(canvas));
  }

  backend(): Backend {
    return this.raw.backend();
  }

  /** Why the GPU device was lost, once it has been; null while it works. */
  deviceLost(): string | null {
    return this.raw.deviceLost() ?? null;
  }

  /** Destroys the GPU device, as a driver reset would (the fault test of recovery). */
  loseDevice(): void {
    this.raw.loseDevice();
  }

  /**
   * After a loss: asks for a new device on `canvas` (the one this renderer draws on) and draws
   * through it from now on, with the same view; rejects with the reason in words.
   */
  async recover(canvas: HTMLCanvasElement): Promise<void> {
    this.raw.recoverFrom(await bindings().Renderer.create(canvas));
    if (this.picture !== null) this.picture.uploaded = false;
    // What ran on the lost device went with it: started again on first use.
    this.stopGpuMap();
    this.stopGpuButterfly();
  }

  /** Follows the canvas's CSS size and the device pixel ratio. */
  resize(size: CanvasSize): void {
    this.raw.resize(size.cssWidth, size.cssHeight, size.devicePixelRatio);
  }

  /** Draws the pendulum's links, trace and gravity. */
  draw(pendulum: Pendulum): void {
    this.raw.draw(rawSimulation(pendulum));
  }

  framing(): Framing {
    const v = this.raw.framing();
    const at = framingIndices();
    return {
      originCss: { x: v[at.origin_x_css] ?? Number.NaN, y: v[at.origin_y_css] ?? Number.NaN },
      pxPerMCss: v[at.px_per_m_css] ?? Number.NaN,
    };
  }

  /**
   * Composes the seed's icon figure for the pendulum's run over `durationSecs` (recomputed only
   * when something it depends on changed); returns the markers per path. Throws when refused.
   */
  composeIcon(pendulum: Pendulum, durationSecs: number): number {
    return this.raw.composeIcon(rawSimulation(pendulum), durationSecs);
  }

  /** Draws the composed icon; `framing()` is then the icon's. */
  drawIcon(): void {
    this.raw.drawIcon();
  }

  /** The composed icon as a `sidePx` square: RGBA8 rows, top to bottom. */
  exportIcon(sidePx: number): Promise<Uint8Array> {
    return this.raw.exportIcon(sidePx);
  }

  /** Whether this renderer can compute the chaos map (WebGPU). */
  supportsCompute(): boolean {
    return this.raw.supportsCompute();
  }

  /** Draws the pendulum with the butterfly's copies under it (θa, θb per copy, rad). */
  drawButterfly(pendulum: Pendulum, anglesRad: Float64Array): void {
    this.raw.drawButterfly(rawSimulation(pendulum), anglesRad);
  }

  /** Forgets the copies' traces. */
  clearButterfly(): void {
    this.raw.clearButterfly();
    this.gpuButterfly?.clearTraces();
  }

  /** Where the maps are drawn. */
  mapSquare(): MapSquare {
    return mapSquareOf(this.raw.mapPlacement());
  }

  /** Every GPU map pixel's first flip, s, at j·size + i: NaN none yet, −1 never (the energy bound). */
  gpuMapFlipTimes(): Promise<Float32Array> {
    return this.runningMap().flipTimes();
  }

  /** The GPU map as shown, one pixel per cell (size² RGBA8, top row first), read back for a PNG. */
  exportGpuMap(colouring: MapColouring): Promise<Uint8Array> {
    return this.runningMap().export(this.raw, colouring);
  }

  /** Draws a CPU-coloured map: `size × size` RGBA8 sRGB pixels, top row first. */
  drawPicture(size: number, rgba: Uint8Array): void {
    this.raw.drawPicture(size, rgba);
    this.picture = { size, rgba, uploaded: true };
  }

  /** Draws the last CPU map picture again (uploading it first to a device that never had it). */
  redrawPicture(): void {
    if (this.picture !== null && !this.picture.uploaded) this.drawPicture(this.picture.size, this.picture.rgba);
    else this.raw.redrawPicture();
  }

  /** Starts a chaos map on the GPU for the pendulum's model and gravity now; throws, naming the problem. */
  startGpuMap(pendulum: Pendulum, start: GpuMapStart): void {
    this.stopGpuMap();
    this.gpuMap = this.raw.startGpuMap(
      rawSimulation(pendulum),
      start.size,
      start.phiAMinRad,
      start.phiAMaxRad,
      start.phiBMinRad,
      start.phiBMaxRad,
      start.dtSecs,
      start.tMaxSecs,
      start.gravity,
    );
  }

  /** Gravity for the GPU map's next steps, m/s² (a map that follows the tilt); throws for a held map. */
  setGpuMapGravity(gravity: { readonly x: number; readonly y: number }): void {
    this.runningMap().setGravity(gravity.x, gravity.y);
  }

  /** Drops the GPU map (its buffers go with it). */
  stopGpuMap(): void {
    this.gpuMap?.free();
    this.gpuMap = null;
  }

  /** Steps the GPU map towards `targetSecs` within `budget` pendulum-steps; the pendulum-steps submitted. */
  advanceGpuMap(budget: number, targetSecs: number): number {
    return this.runningMap().advance(budget, targetSecs);
  }

  /** The GPU map's time, s (every pixel has reached it). */
  gpuMapTimeSecs(): number {
    return this.runningMap().timeSecs();
  }

  /** Pixels the energy bound proves never flip (black, not integrated). */
  gpuMapNeverFlipping(): number {
    return this.runningMap().neverFlipping();
  }

  drawGpuMap(colouring: MapColouring): void {
    this.runningMap().draw(this.raw, colouring);
  }

  /** Reads pixel (i, j) back from the GPU. */
  async gpuMapPixel(i: number, j: number): Promise<GpuMapPixel> {
    const [thetaARad, thetaBRad, omegaARadps, omegaBRadps, flipA, flipB] = await this.runningMap().pixel(i, j);
    const flip = (t: number | undefined): number | null => (t === undefined || t < 0 ? null : t);
    return {
      thetaARad: thetaARad ?? Number.NaN,
      thetaBRad: thetaBRad ?? Number.NaN,
      omegaARadps: omegaARadps ?? Number.NaN,
      omegaBRadps: omegaBRadps ?? Number.NaN,
      flipASecs: flip(flipA),
      flipBSecs: flip(flipB),
    };
  }

  /** Starts `copies` butterfly copies within `epsilonRad` of `pendulum` on the GPU; throws the refusal. */
  startGpuButterfly(pendulum: Pendulum, copies: number, epsilonRad: number): void {
    // A refusal keeps the copies that run; new ones replace them.
    const started = this.raw.startGpuButterfly(rawSimulation(pendulum), copies, epsilonRad);
    this.stopGpuButterfly();
    this.gpuButterfly = started;
  }

  /** Steps the GPU copies toward `elapsedSecs` since they started, under `pendulum`'s gravity; returns the steps. */
  advanceGpuButterfly(pendulum: Pendulum, elapsedSecs: number): number {
    return this.runningButterfly().advance(rawSimulation(pendulum), elapsedSecs);
  }

  /** The GPU copies' time since they started, s (NaN: none run). */
  gpuButterflyTimeSecs(): number {
    return this.gpuButterfly?.timeSecs() ?? Number.NaN;
  }

  /** Draws `pendulum` with the GPU copies under it. */
  drawGpuButterfly(pendulum: Pendulum): void {
    this.runningButterfly().draw(this.raw, rawSimulation(pendulum));
  }

  /** Reads back the GPU copies' spread, rad. */
  gpuButterflySpread(): Promise<number> {
    return this.runningButterfly().spread();
  }

  /** Stops the GPU copies and frees their buffers. */
  stopGpuButterfly(): void {
    this.gpuButterfly?.free();
    this.gpuButterfly = null;
  }

  /** Reads back how many pixels of the GPU map have flipped. */
  gpuMapFlippedCount(): Promise<number> {
    return this.runningMap().flippedCount();
  }

  free(): void {
    this.stopGpuMap();
    this.stopGpuButterfly();
    this.raw.free();
  }

  private runningMap(): RawGpuMap {
    if (this.gpuMap === null) throw new Error(NO_GPU_MAP);
    return this.gpuMap;
  }

  private runningButterfly(): RawGpuButterfly {
    if (this.gpuButterfly === null) throw new Error(NO_GPU_BUTTERFLY);
    return this.gpuButterfly;
  }
}
