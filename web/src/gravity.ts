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
 * The result is at the reading's own scale (1× Earth); the session scales it to the planet.
 */
export function tiltToGravity(axMps2: number, ayMps2: number, screenAngleDeg: number, invert: boolean): Vec2 {
  const angleRad = screenAngleDeg * DEG_TO_RAD;
  const cos = Math.cos(angleRad);
  const sin = Math.sin(angleRad);
  const gx = -axMps2;
  const gy = -ayMps2;
  const sign = invert ? -1 : 1;
  return {
    x: sign * (gx * cos - gy * sin),
    y: sign * (gx * sin + gy * cos),
  };
}

export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/**
 * What a device at rest reports as `accelerationIncludingGravity` (m/s², device axes: x to the
 * screen's right, y up the screen, z out of the screen) at the attitude `beta`, `gamma` (degrees)
 * of a `deviceorientation` event, as the W3C DeviceOrientation spec defines both.
 *
 * Derivation. The spec's attitude is the intrinsic Z-X'-Y'' rotation R = Rz(α) · Rx(β) · Ry(γ),
 * which takes device coordinates to Earth coordinates (X east, Y north, Z up): v_earth = R v_dev.
 * At rest the sensor reports the reaction to gravity, +g up: (0, 0, g) in Earth axes (the spec:
 * lying flat, screen up, gives z ≈ +9.81). In device axes that is Rᵀ (0, 0, g) = g × the third
 * row of R. Rz(α)'s third row is (0, 0, 1), so α drops out, and the third row of Rx(β) · Ry(γ) is
 * (0, sin β, cos β) · Ry(γ) = (−cos β sin γ, sin β, cos β cos γ), with
 * Rx(β) = [1 0 0; 0 cβ −sβ; 0 sβ cβ] and Ry(γ) = [cγ 0 sγ; 0 1 0; −sγ 0 cγ]. Hence
 *
 *   accelerationIncludingGravity = g · (−cos β sin γ,  sin β,  cos β cos γ)
 *
 * Checks: upright portrait (β = 90°, γ = 0) gives (0, +g, 0), the spec's example; lying flat
 * (0, 0) gives (0, 0, +g); γ = +90° is the right edge down (Ry(γ) turns device +x toward Earth
 * −Z) and gives (−g, 0, 0): the reaction points to the left edge, as in tiltToGravity's
 * "right edge down sends gravity toward +x".
 */
export function orientationToAccIncG(betaDeg: number, gammaDeg: number): Vec3 {
  const beta = betaDeg * DEG_TO_RAD;
  const gamma = gammaDeg * DEG_TO_RAD;
  const g = STANDARD_GRAVITY_MPS2;
  return {
    x: -g * Math.cos(beta) * Math.sin(gamma),
    y: g * Math.sin(beta),
    z: g * Math.cos(beta) * Math.cos(gamma),
  };
}

/** A `devicemotion` sample: accelerationIncludingGravity, m/s², device axes (z NaN if absent). */
export interface MotionReading {
  readonly axMps2: number;
  readonly ayMps2: number;
  readonly azMps2: number;
  /** The event's timeStamp, ms. */
  readonly timeMs: number;
}

/** A `deviceorientation` sample with real beta and gamma, degrees. */
export interface OrientationReading {
  readonly betaDeg: number;
  readonly gammaDeg: number;
  readonly timeMs: number;
}

/** The sign check's thresholds. */
export const SIGN_CHECK = Object.freeze({
  /** A verdict must hold this long (motion timestamps) while the phone is held still. */
  holdMs: 500,
  /** …over at least this many samples. */
  minSamples: 5,
  /** The in-screen part of both vectors must be at least this fraction of g (tilt ≥ ~17°). */
  minPlaneFraction: 0.3,
  /** |cos| of the angle between them at least this (≤ ~37° from agreeing or opposite). */
  cosAgree: 0.8,
  /** Held still: |accelerationIncludingGravity| within this fraction of g… */
  stillFraction: 0.25,
  /** …and neither vector moved more than this fraction of g since the run began (~14°). */
  steadyFraction: 0.25,
  /** A motion and an orientation sample further apart than this are not compared. */
  pairMs: 250,
  /** A gap this long between the motion samples the loop sees starts the run over. */
  gapMs: 1000,
  /** One stream newer than the other by more than this: the other has stopped. */
  freshMs: 500,
});

/**
 * How the sign check reads one motion sample against the attitude: +1 when the motion's
 * in-screen (x, y) part points the way the attitude says it should (within ~37°), −1 when it
 * points the other way, 0 when it cannot tell (either part too small: the phone near flat, or
 * the two at an angle). Only x and y are compared: they are what steers gravity.
 */
export function signVerdict(motion: Vec2, expected: Vec2): 1 | -1 | 0 {
  const minPlane = SIGN_CHECK.minPlaneFraction * STANDARD_GRAVITY_MPS2;
  const m = Math.hypot(motion.x, motion.y);
  const e = Math.hypot(expected.x, expected.y);
  if (!(m >= minPlane) || !(e >= minPlane)) return 0;
  const cos = (motion.x * expected.x + motion.y * expected.y) / (m * e);
  if (cos >= SIGN_CHECK.cosAgree) return 1;
  if (cos <= -SIGN_CHECK.cosAgree) return -1;
  return 0;
}

/**
 * The automatic decision, in the words of `data-reason`:
 * - `unchecked`: motion steers with the spec's sign; no orientation to check it against.
 * - `checking`: both streams flow, no verdict yet: orientation steers meanwhile.
 * - `agrees`: motion checked against orientation; it follows the spec.
 * - `inverted`: motion points the other way than the attitude says: it is negated.
 * - `orientation`: only orientation flows (or motion stopped): beta and gamma steer.
 */
export type TiltReason = 'unchecked' | 'checking' | 'agrees' | 'inverted' | 'orientation';

export interface TiltChoice {
  readonly source: 'motion' | 'orientation';
  /** The platform's sign for motion samples: −1 where the browser reports them inverted. */
  readonly platformSign: 1 | -1;
  readonly reason: TiltReason;
}

interface SignRun {
  readonly verdict: 1 | -1;
  readonly startMs: number;
  readonly expected: Vec3;
  readonly measured: Vec2;
  count: number;
  lastMs: number;
}

/**
 * Decides, from the latest motion and orientation samples (read once per frame by the loop),
 * which one steers and with which sign. A verdict (see `signVerdict`) that holds for
 * `SIGN_CHECK.holdMs` of motion samples while the phone is held still decides the platform's
 * sign; a later run of the other verdict can overturn it. With motion only nothing is ever
 * decided (the spec's sign). Pure: no DOM, no clock but the samples' own timestamps.
 */
export class TiltSignCheck {
  private decided: 1 | -1 | null = null;
  private run: SignRun | null = null;
  private lastMotionMs = Number.NEGATIVE_INFINITY;

  /** The platform sign decided so far (null: not yet). */
  decision(): 1 | -1 | null {
    return this.decided;
  }

  update(motion: MotionReading | null, orientation: OrientationReading | null): TiltChoice | null {
    if (motion !== null && orientation !== null && motion.timeMs !== this.lastMotionMs) {
      this.lastMotionMs = motion.timeMs;
      this.observe(motion, orientation);
    }
    return this.choose(motion, orientation);
  }

  private observe(motion: MotionReading, orientation: OrientationReading): void {
    const g = STANDARD_GRAVITY_MPS2;
    if (Math.abs(motion.timeMs - orientation.timeMs) > SIGN_CHECK.pairMs) {
      this.run = null;
      return;
    }
    const expected = orientationToAccIncG(orientation.betaDeg, orientation.gammaDeg);
    const measured = { x: motion.axMps2, y: motion.ayMps2 };
    const magnitude = Number.isFinite(motion.azMps2)
      ? Math.hypot(motion.axMps2, motion.ayMps2, motion.azMps2)
      : Math.hypot(motion.axMps2, motion.ayMps2);
    const still = Number.isFinite(motion.azMps2)
      ? Math.abs(magnitude - g) <= SIGN_CHECK.stillFraction * g
      : magnitude <= (1 + SIGN_CHECK.stillFraction) * g;
    const verdict = still ? signVerdict(measured, expected) : 0;
    const run = this.run;
    const steady =
      run !== null &&
      motion.timeMs - run.lastMs <= SIGN_CHECK.gapMs &&
      Math.hypot(expected.x - run.expected.x, expected.y - run.expected.y, expected.z - run.expected.z) <= SIGN_CHECK.steadyFraction * g &&
      Math.hypot(measured.x - run.measured.x, measured.y - run.measured.y) <= SIGN_CHECK.steadyFraction * g;
    if (verdict === 0) {
      this.run = null;
      return;
    }
    if (run?.verdict !== verdict || !steady) {
      this.run = { verdict, startMs: motion.timeMs, expected, measured, count: 1, lastMs: motion.timeMs };
      return;
    }
    run.count += 1;
    run.lastMs = motion.timeMs;
    if (run.count >= SIGN_CHECK.minSamples && motion.timeMs - run.startMs >= SIGN_CHECK.holdMs) {
      this.decided = verdict;
    }
  }

  private choose(motion: MotionReading | null, orientation: OrientationReading | null): TiltChoice | null {
    const platformSign = this.decided ?? 1;
    const decidedReason: TiltReason = this.decided === null ? 'unchecked' : this.decided === 1 ? 'agrees' : 'inverted';
    if (motion === null) {
      return orientation === null ? null : { source: 'orientation', platformSign, reason: 'orientation' };
    }
    if (orientation === null || orientation.timeMs < motion.timeMs - SIGN_CHECK.freshMs) {
      return { source: 'motion', platformSign, reason: decidedReason };
    }
    if (motion.timeMs < orientation.timeMs - SIGN_CHECK.freshMs) {
      return { source: 'orientation', platformSign, reason: 'orientation' };
    }
    if (this.decided === null) return { source: 'orientation', platformSign, reason: 'checking' };
    return { source: 'motion', platformSign, reason: decidedReason };
  }
}

/**
 * Gravity (screen axes, 1× Earth, m/s²) from the source `choice` names. Motion samples are
 * multiplied by the platform's sign; orientation gives the spec's accelerationIncludingGravity
 * for its attitude (`orientationToAccIncG`), and both then go through `tiltToGravity`. The manual
 * "Invert tilt axes" flips on top of the automatic decision, whatever the source.
 */
export function chosenTiltGravity(
  choice: TiltChoice,
  motion: MotionReading | null,
  orientation: OrientationReading | null,
  screenAngleDeg: number,
  manualInvert: boolean,
): Vec2 | null {
  if (choice.source === 'motion') {
    if (motion === null) return null;
    const s = choice.platformSign;
    return tiltToGravity(s * motion.axMps2, s * motion.ayMps2, screenAngleDeg, manualInvert);
  }
  if (orientation === null) return null;
  const acc = orientationToAccIncG(orientation.betaDeg, orientation.gammaDeg);
  return tiltToGravity(acc.x, acc.y, screenAngleDeg, manualInvert);
}

/**
 * A first-order low-pass filter of a 2-D vector (each component filtered alike) with a time
 * constant, stepped by the frame's dt (not per event).
 */
export class LowPassVec2 {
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
