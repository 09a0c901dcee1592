// The chaos map's grid as Rust defines it (crates/core ensemble/grid.rs): where a cell starts,
// and how deep f32 lets the map zoom.
import { bindings } from './loader';

/** A rectangle of start angles, rad. */
export interface MapWindow {
  readonly thetaAMinRad: number;
  readonly thetaAMaxRad: number;
  readonly thetaBMinRad: number;
  readonly thetaBMaxRad: number;
}

/** Every start: both angles over [−π, π]. */
export const FULL_WINDOW: MapWindow = Object.freeze({
  thetaAMinRad: -Math.PI,
  thetaAMaxRad: Math.PI,
  thetaBMinRad: -Math.PI,
  thetaBMaxRad: Math.PI,
});

/** The start (θa₀, θb₀), rad, at rest, of column i, row j of a `size`-cell map over `window`. */
export function cellStart(size: number, window: MapWindow, i: number, j: number): { thetaA0: number; thetaB0: number } {
  const w = window;
  const [thetaA0 = Number.NaN, thetaB0 = Number.NaN] = bindings().mapCellStart(
    size,
    w.thetaAMinRad,
    w.thetaAMaxRad,
    w.thetaBMinRad,
    w.thetaBMaxRad,
    i,
    j,
  );
  return { thetaA0, thetaB0 };
}

/** Whether f32 still tells the cells of a `size`-cell map over `window` apart. */
export function windowResolves(size: number, window: MapWindow): boolean {
  const w = window;
  return bindings().mapWindowResolves(size, w.thetaAMinRad, w.thetaAMaxRad, w.thetaBMinRad, w.thetaBMaxRad);
}
