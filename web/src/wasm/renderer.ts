// `Renderer`: the page's typed handle on the picture of a pendulum on one canvas, wrapping the
// generated `Renderer` (WebGPU or WebGL2, whichever build is loaded).
import type { Backend, Renderer as RawRenderer } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { Vec2 } from '../gravity';
import { layoutReader } from './constants';
import { bindings } from './loader';
import { rawPendulum, type Pendulum } from './pendulum';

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
export type MapColouring = 'flip' | 'angles' | 'lyapunov';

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

/** What a GPU feature's handle (wasm/gpu-map.ts, wasm/gpu-butterfly.ts) keeps on a renderer's device. */
interface OnDevice {
  free(): void;
}

/** Each renderer's generated handle, for the GPU features' handles in this folder (not a public member). */
const raws = new WeakMap<Renderer, RawRenderer>();
/** The features' handles alive on each renderer's device, freed with it. */
const onDevice = new WeakMap<Renderer, Set<OnDevice>>();

/** The generated renderer behind `renderer`: for the GPU features' handles, which draw through it. */
export function rawRenderer(renderer: Renderer): RawRenderer {
  const raw = raws.get(renderer);
  if (raw === undefined) throw new Error('this renderer has been freed');
  return raw;
}

/** Frees `handle` when `renderer`'s device is lost or the renderer is freed: what ran there went with it. */
export function adoptOnDevice(renderer: Renderer, handle: OnDevice): void {
  onDevice.get(renderer)?.add(handle);
}

/** `handle` was freed by its owner: the renderer need not free it. */
export function forgetOnDevice(renderer: Renderer, handle: OnDevice): void {
  onDevice.get(renderer)?.delete(handle);
}

export class Renderer {
  /** The last CPU map picture, kept to upload again to a new device (its texture died with the old). */
  private picture: { readonly size: number; readonly rgba: Uint8Array; uploaded: boolean } | null = null;
  /** The corner the page's read-out covers, as last told to Rust (coverCorner). */
  private coveredCss: readonly [number, number] = [0, 0];

  private constructor(private readonly raw: RawRenderer) {
    raws.set(this, raw);
    onDevice.set(this, new Set());
  }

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
    this.raw.recover(await bindings().Renderer.create(canvas));
    if (this.picture !== null) this.picture.uploaded = false;
    // What ran on the lost device went with it: started again on first use.
    this.freeOnDevice();
  }

  /** Keeps the map and its legend clear of the canvas's top-left corner `[width, height]`, CSS px, that the page's read-out covers. */
  coverCorner([widthCss, heightCss]: readonly [number, number]): void {
    if (widthCss === this.coveredCss[0] && heightCss === this.coveredCss[1]) return;
    this.coveredCss = [widthCss, heightCss];
    this.raw.setCoveredCorner(widthCss, heightCss);
  }

  /** Follows the canvas's CSS size and the device pixel ratio. */
  resize(size: CanvasSize): void {
    this.raw.resize(size.cssWidth, size.cssHeight, size.devicePixelRatio);
  }

  /** Draws the pendulum's links, trace and gravity. */
  draw(pendulum: Pendulum): void {
    this.raw.draw(rawPendulum(pendulum));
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
    return this.raw.composeIcon(rawPendulum(pendulum), durationSecs);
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
    this.raw.drawButterfly(rawPendulum(pendulum), anglesRad);
  }

  /** Forgets the CPU copies' traces. */
  clearButterfly(): void {
    this.raw.clearButterfly();
  }

  /** Where the maps are drawn. */
  mapSquare(): MapSquare {
    return mapSquareOf(this.raw.mapPlacement());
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

  free(): void {
    this.freeOnDevice();
    this.raw.free();
    raws.delete(this);
  }

  private freeOnDevice(): void {
    const handles = onDevice.get(this);
    if (handles === undefined) return;
    for (const handle of [...handles]) handle.free();
    handles.clear();
  }
}
