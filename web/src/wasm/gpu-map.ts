// `GpuMap`: the page's typed handle on one chaos map computed on the GPU (WebGPU compute),
// wrapping the generated `GpuMap`. Its pipelines and buffers live on its renderer's device:
// the renderer frees it when that device is lost, and every call after that throws.
import type { GpuMap as RawGpuMap } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { MapGravityMode, MapQuantity } from './map-grid';
import { rawPendulum, type Pendulum } from './pendulum';
import { adoptOnDevice, forgetOnDevice, rawRenderer, type MapColouring, type Renderer } from './renderer';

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
  readonly quantity: MapQuantity;
}

/** One pixel of the GPU map read back: its pendulum now and each link's first flip (null: none yet). */
export interface GpuMapPixel {
  readonly thetaARad: number;
  readonly thetaBRad: number;
  readonly omegaARadps: number;
  readonly omegaBRadps: number;
  readonly flipASecs: number | null;
  readonly flipBSecs: number | null;
  /** A Lyapunov map's λ_T so far, s⁻¹; null for a flip map or before the first step. */
  readonly lyapunovPerSec: number | null;
}

export class GpuMap {
  private raw: RawGpuMap | null;

  private constructor(
    private readonly renderer: Renderer,
    raw: RawGpuMap,
  ) {
    this.raw = raw;
  }

  /** Starts a chaos map on `renderer`'s GPU for the pendulum's model and gravity now; throws, naming the problem. */
  static start(renderer: Renderer, pendulum: Pendulum, start: GpuMapStart): GpuMap {
    const raw = rawRenderer(renderer).startGpuMap(
      rawPendulum(pendulum),
      start.size,
      start.phiAMinRad,
      start.phiAMaxRad,
      start.phiBMinRad,
      start.phiBMaxRad,
      start.dtSecs,
      start.tMaxSecs,
      start.gravity,
      start.quantity,
    );
    const map = new GpuMap(renderer, raw);
    adoptOnDevice(renderer, map);
    return map;
  }

  /** Steps towards `targetSecs` within `budget` pendulum-steps; the pendulum-steps submitted. */
  advance(budget: number, targetSecs: number): number {
    return this.running().advance(budget, targetSecs);
  }

  /** The map's time, s (every pixel has reached it). */
  timeSecs(): number {
    return this.running().timeSecs();
  }

  /** Pixels the energy bound proves never flip (black, not integrated). */
  neverFlipping(): number {
    return this.running().neverFlipping();
  }

  /** Gravity for the next steps, m/s² (a map that follows the tilt); throws for a held map. */
  setGravity(gravity: { readonly x: number; readonly y: number }): void {
    this.running().setGravity(gravity.x, gravity.y);
  }

  draw(colouring: MapColouring): void {
    this.running().draw(rawRenderer(this.renderer), colouring);
  }

  /** Reads back how many pixels have flipped. */
  flippedCount(): Promise<number> {
    return this.running().flippedCount();
  }

  /** Every pixel's first flip, s, at j·size + i: NaN none yet, −1 never (the energy bound). */
  flipTimes(): Promise<Float32Array> {
    return this.running().flipTimes();
  }

  /** The map as shown, one pixel per cell (size² RGBA8, top row first), read back for a PNG. */
  export(colouring: MapColouring): Promise<Uint8Array> {
    return this.running().export(rawRenderer(this.renderer), colouring);
  }

  /** A Lyapunov map's λ_T per pixel, s⁻¹, at j·size + i (NaN before a pixel's first step); throws for a flip map. */
  lyapunovExponents(): Promise<Float32Array> {
    return this.running().lyapunovExponents();
  }

  /** λ_T at the top of the Lyapunov colouring, s⁻¹ (0 for a flip map). */
  lyapunovTopPerSec(): number {
    return this.running().lyapunovTopPerSec;
  }

  /** Reads pixel (i, j) back from the GPU. */
  async pixel(i: number, j: number): Promise<GpuMapPixel> {
    const [thetaARad, thetaBRad, omegaARadps, omegaBRadps, flipA, flipB, lambda] = await this.running().pixel(i, j);
    const flip = (t: number | undefined): number | null => (t === undefined || t < 0 ? null : t);
    return {
      thetaARad: thetaARad ?? Number.NaN,
      thetaBRad: thetaBRad ?? Number.NaN,
      omegaARadps: omegaARadps ?? Number.NaN,
      omegaBRadps: omegaBRadps ?? Number.NaN,
      flipASecs: flip(flipA),
      flipBSecs: flip(flipB),
      lyapunovPerSec: lambda === undefined || Number.isNaN(lambda) ? null : lambda,
    };
  }

  /** Drops the map (its buffers go with it); later calls throw. */
  free(): void {
    this.raw?.free();
    this.raw = null;
    forgetOnDevice(this.renderer, this);
  }

  private running(): RawGpuMap {
    if (this.raw === null) throw new Error('this GPU map has stopped (or its device was lost)');
    return this.raw;
  }
}
