// The chaos map's grid as Rust defines it (crates/core ensemble/grid.rs): both start angles are
// measured from "down", the direction of the gravity the map starts under, so the rest pose is
// the middle of the full window; where a cell starts, and how deep f32 lets the map zoom.
import type { ParamsObject } from './constants';
import { bindings } from './loader';

/** A rectangle of start angles from down, rad: φa across, φb up. */
export interface MapWindow {
  readonly phiAMinRad: number;
  readonly phiAMaxRad: number;
  readonly phiBMinRad: number;
  readonly phiBMaxRad: number;
}

/** A window as a link carries it: its centre (φa, φb) and its width, rad. */
export interface MapWindowView {
  readonly centreA: number;
  readonly centreB: number;
  readonly widthRad: number;
}

/** The window of a view. */
export function windowOfView(view: MapWindowView): MapWindow {
  const half = view.widthRad / 2;
  return {
    phiAMinRad: view.centreA - half,
    phiAMaxRad: view.centreA + half,
    phiBMinRad: view.centreB - half,
    phiBMaxRad: view.centreB + half,
  };
}

/** The view of a window (square: its θa width is its width). */
export function viewOfWindow(w: MapWindow): MapWindowView {
  return {
    centreA: (w.phiAMinRad + w.phiAMaxRad) / 2,
    centreB: (w.phiBMinRad + w.phiBMaxRad) / 2,
    widthRad: w.phiAMaxRad - w.phiAMinRad,
  };
}

/** Every start: both angles from down over [−π, π]. */
export const FULL_WINDOW: MapWindow = Object.freeze({
  phiAMinRad: -Math.PI,
  phiAMaxRad: Math.PI,
  phiBMinRad: -Math.PI,
  phiBMaxRad: Math.PI,
});

/** Whether a running map's gravity follows the tilt (every pixel feels it) or is held. */
export type MapGravityMode = 'follow' | 'hold';
export const MAP_GRAVITY_MODES: readonly MapGravityMode[] = ['follow', 'hold'];

/** What a map's pixels measure: the first flip time, or the finite-time Lyapunov exponent λ_T. */
export type MapQuantity = 'flip' | 'lyapunov';
export const MAP_QUANTITIES: readonly MapQuantity[] = ['flip', 'lyapunov'];

/** The direction of down for gravity (x, y), rad: what a map started under it measures from. */
export function downRad(gravity: { readonly x: number; readonly y: number }): number {
  return bindings().mapDownRad(gravity.x, gravity.y);
}

/**
 * A map's RK4 step under `params` (gravity included), s: the page's 2 ms, or a whole fraction of
 * it for links faster than the seed's (their fastest rate at the potential's maximum).
 */
export function mapStepSecs(params: Partial<ParamsObject>): number {
  return bindings().mapStepSecs(params);
}

/**
 * The start (θa₀, θb₀), rad in the seed's absolute convention, at rest, of column i, row j of a
 * `size`-cell map over `window` measured from `downRadians`.
 */
export function cellStart(
  size: number,
  window: MapWindow,
  downRadians: number,
  i: number,
  j: number,
): { thetaA0: number; thetaB0: number } {
  const w = window;
  const [thetaA0 = Number.NaN, thetaB0 = Number.NaN] = bindings().mapCellStart(
    size,
    w.phiAMinRad,
    w.phiAMaxRad,
    w.phiBMinRad,
    w.phiBMaxRad,
    downRadians,
    i,
    j,
  );
  return { thetaA0, thetaB0 };
}

/**
 * Whether floats of `bits` (32: the GPU's, 64: the CPU's) still tell the cells of a `size`-cell
 * map over `window` (from `downRadians`) apart.
 */
export function windowResolves(size: number, window: MapWindow, downRadians: number, bits: 32 | 64): boolean {
  const w = window;
  return bindings().mapWindowResolves(size, w.phiAMinRad, w.phiAMaxRad, w.phiBMinRad, w.phiBMaxRad, downRadians, bits);
}
