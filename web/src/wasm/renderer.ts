// `Renderer`: the page's typed handle on the picture of a pendulum on one canvas, wrapping the
// generated `Renderer` (WebGPU or WebGL2, whichever build is loaded).
import type { Backend, Renderer as RawRenderer } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { Vec2 } from '../gravity';
import { layoutReader } from './constants';
import { bindings } from './loader';
import { rawSimulation, type Pendulum } from './pendulum';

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

/** Where each named number sits in the build's framing. */
const framingIndices = layoutReader((c) => c.framingFields, ['origin_x_css', 'origin_y_css', 'px_per_m_css']);

export class Renderer {
  private constructor(private readonly raw: RawRenderer) {}

  /** Starts drawing on `canvas` with the loaded build's backend; rejects with the reason in words. */
  static async create(canvas: HTMLCanvasElement): Promise<Renderer> {
    return new Renderer(await bindings().Renderer.create(canvas));
  }

  backend(): Backend {
    return this.raw.backend();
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

  free(): void {
    this.raw.free();
  }
}
