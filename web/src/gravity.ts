// Pure gravity maths: tilt → gravity, the low-pass filter, pointer drag, arrow-key rotation.
// Physics axes throughout (metres or m/s², y up) unless a name says Css (CSS px, y down).

export interface Vec2 {
  readonly x: number;
  readonly y: number;
}

/** Standard gravity: the tilt reading that means "1× the chosen planet". */
export const STANDARD_GRAVITY_MPS2 = 9.81;

const DEG_TO_RAD = Math.PI / 180;

/**
 * Gravity in physics (screen) axes from a DeviceMotion `accelerationIncludingGravity` sample.
 * The sensor reports the reaction to gravity, so gravity is its negation in device axes;
 * rotating by +screenAngleDeg (counter-clockwise, y up) takes device axes to screen axes.
 * `gScale` = |g| / 9.81 scales an Earth reading to the chosen planet.
 */
export function tiltToGravity(
  axMps2: number,
  ayMps2: number,
  screenAngleDeg: number,
  invert: boolean,
  gScale: number,
): Vec2 {
  const angleRad = screenAngleDeg * DEG_TO_RAD;
  const cos = Math.cos(angleRad);
  const sin = Math.sin(angleRad);
  const gx = -axMps2;
  const gy = -ayMps2;
  const sign = invert ? -1 : 1;
  return {
    x: sign * gScale * (gx * cos - gy * sin),
    y: sign * gScale * (gx * sin + gy * cos),
  };
}

/** First-order low-pass filter with a time constant, stepped by the frame's dt (not per event). */
export class LowPass2 {
  private value: Vec2 | null = null;

  constructor(private readonly tauSecs: number) {}

  /** Moves toward `sample` by 1 − exp(−dt/τ) of the gap; the first sample is taken as is. */
  update(sample: Vec2, dtSecs: number): Vec2 {
    if (this.value === null || !(dtSecs >= 0)) {
      this.value = sample;
      return sample;
    }
    const alpha = 1 - Math.exp(-dtSecs / this.tauSecs);
    this.value = {
      x: this.value.x + alpha * (sample.x - this.value.x),
      y: this.value.y + alpha * (sample.y - this.value.y),
    };
    return this.value;
  }

  current(): Vec2 | null {
    return this.value;
  }

  reset(): void {
    this.value = null;
  }
}

/**
 * Gravity pointing from the pivot toward the pointer with magnitude `gMagMps2`;
 * null when the pointer is on the pivot (no direction).
 */
export function pointerGravity(pivotCss: Vec2, pointerCss: Vec2, gMagMps2: number): Vec2 | null {
  const dx = pointerCss.x - pivotCss.x;
  const dy = -(pointerCss.y - pivotCss.y); // CSS y down → physics y up
  const length = Math.hypot(dx, dy);
  if (!(length > 1e-9)) return null;
  return { x: (gMagMps2 * dx) / length, y: (gMagMps2 * dy) / length };
}

/** Rotates a vector counter-clockwise by `angleDeg`, keeping its magnitude. */
export function rotateVec(v: Vec2, angleDeg: number): Vec2 {
  const angleRad = angleDeg * DEG_TO_RAD;
  const cos = Math.cos(angleRad);
  const sin = Math.sin(angleRad);
  return { x: v.x * cos - v.y * sin, y: v.x * sin + v.y * cos };
}

/** Unit vector of `v`, or `fallback` when `v` is (nearly) zero or not finite. */
export function unitOr(v: Vec2, fallback: Vec2): Vec2 {
  const length = Math.hypot(v.x, v.y);
  if (!(length > 1e-9) || !Number.isFinite(length)) return fallback;
  return { x: v.x / length, y: v.y / length };
}

export const DOWN: Vec2 = Object.freeze({ x: 0, y: -1 });
