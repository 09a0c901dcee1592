// The pure tilt maths (web/src/gravity.ts): the attitude → accelerationIncludingGravity formula,
// the sign verdict, the sign check over synthetic sample streams, and how the manual switch
// combines with it; the screen rotation, the low-pass filter, pointer steering and arrow-key turns.
import { describe, expect, test } from 'vitest';
import {
  DOWN,
  LowPassVec2,
  STANDARD_GRAVITY_MPS2 as G,
  SIGN_CHECK,
  TiltSignCheck,
  chosenTiltGravity,
  orientationToAccIncG,
  pointerGravity,
  rotateVec,
  signVerdict,
  tiltToGravity,
  unitOr,
  type MotionReading,
  type OrientationReading,
  type TiltChoice,
} from '../../web/src/gravity';

interface Vec {
  x: number;
  y: number;
  z?: number;
}

function expectVec(actual: Vec | null, expected: Vec, digits = 9): void {
  if (actual === null) throw new Error(`expected (${expected.x}, ${expected.y}), got null`);
  expect(actual.x).toBeCloseTo(expected.x, digits);
  expect(actual.y).toBeCloseTo(expected.y, digits);
  if (expected.z !== undefined) expect(actual.z).toBeCloseTo(expected.z, digits);
}

describe('orientationToAccIncG: the spec attitude → what the sensor reports at rest', () => {
  test('the spec examples: upright, flat, right edge down, left edge down, upside down', () => {
    expectVec(orientationToAccIncG(90, 0), { x: 0, y: G, z: 0 }); // upright portrait: y ≈ +9.81
    expectVec(orientationToAccIncG(0, 0), { x: 0, y: 0, z: G }); // flat, screen up: z ≈ +9.81
    expectVec(orientationToAccIncG(0, 90), { x: -G, y: 0, z: 0 }); // right edge down
    expectVec(orientationToAccIncG(0, -90), { x: G, y: 0, z: 0 }); // left edge down (landscape-primary)
    expectVec(orientationToAccIncG(-90, 0), { x: 0, y: -G, z: 0 }); // upside down
    expectVec(orientationToAccIncG(180, 0), { x: 0, y: 0, z: -G }); // flat, screen down
    const s = Math.SQRT1_2 * G;
    expectVec(orientationToAccIncG(45, 0), { x: 0, y: s, z: s }); // tipped back 45°
  });

  test('always |g| long, for any attitude', () => {
    for (let beta = -180; beta <= 180; beta += 15) {
      for (let gamma = -90; gamma <= 90; gamma += 15) {
        const a = orientationToAccIncG(beta, gamma);
        expect(Math.hypot(a.x, a.y, a.z)).toBeCloseTo(G, 9);
      }
    }
  });

  test('through tiltToGravity: upright gives gravity down the screen; right edge down gives +x', () => {
    const upright = orientationToAccIncG(90, 0);
    expectVec(tiltToGravity(upright.x, upright.y, 0, false), { x: 0, y: -G });
    const right = orientationToAccIncG(0, 90);
    expectVec(tiltToGravity(right.x, right.y, 0, false), { x: G, y: 0 });
    // Landscape-primary (screen angle 90): the phone's left edge is down; gravity down the screen.
    const landscape = orientationToAccIncG(0, -90);
    expectVec(tiltToGravity(landscape.x, landscape.y, 90, false), { x: 0, y: -G });
    // Upright, rolled 30° clockwise (right edge down) is β = 60°, γ = 90° in the spec's angles:
    // gravity leans 30° toward +x.
    const rolled = orientationToAccIncG(60, 90);
    expectVec(rolled, { x: -G / 2, y: G * Math.cos(Math.PI / 6), z: 0 });
    expectVec(tiltToGravity(rolled.x, rolled.y, 0, false), { x: G / 2, y: -G * Math.cos(Math.PI / 6) });
  });
});

test('signVerdict: agrees, opposes, cannot tell', () => {
  expect(signVerdict({ x: 0, y: G }, { x: 0, y: G })).toBe(1);
  expect(signVerdict({ x: 0, y: -G }, { x: 0, y: G })).toBe(-1);
  expect(signVerdict({ x: 0.1, y: -0.1 }, { x: 0, y: G })).toBe(0); // lying flat: too small
  expect(signVerdict({ x: G, y: 0 }, { x: 0, y: G })).toBe(0); // at right angles
  expect(signVerdict({ x: 0, y: G }, { x: 0, y: 0.01 })).toBe(0); // the attitude says flat
});

/** `value`, failing the test in words if it is null. */
function given<T>(value: T | null, what: string): T {
  if (value === null) throw new Error(`${what}: null`);
  return value;
}

/** A synthetic stream: one orientation and one motion sample every 16 ms, fed to the check once per `frameMs`. */
function runStream(
  check: TiltSignCheck,
  durationMs: number,
  sample: (tMs: number) => { motion: Omit<MotionReading, 'timeMs'> | null; orientation: Omit<OrientationReading, 'timeMs'> | null },
  frameMs = 50,
  startMs = 1000,
): { choice: TiltChoice | null; decidedAtMs: number | null } {
  let motion: MotionReading | null = null;
  let orientation: OrientationReading | null = null;
  let choice: TiltChoice | null = null;
  let decidedAtMs: number | null = null;
  let nextFrame = startMs;
  for (let t = startMs; t <= startMs + durationMs; t += 16) {
    const s = sample(t - startMs);
    if (s.orientation !== null) orientation = { ...s.orientation, timeMs: t };
    if (s.motion !== null) motion = { ...s.motion, timeMs: t + 1 };
    if (t >= nextFrame) {
      nextFrame += frameMs;
      choice = check.update(motion, orientation);
      if (decidedAtMs === null && check.decision() !== null) decidedAtMs = t - startMs;
    }
  }
  return { choice, decidedAtMs };
}

const UPRIGHT = { betaDeg: 90, gammaDeg: 0 };
const jitter = (t: number): number => 0.05 * Math.sin(t / 7);

describe('TiltSignCheck over synthetic platform streams', () => {
  test('spec-conforming (Android): checking, then agrees after the hold time', () => {
    const check = new TiltSignCheck();
    // A first pair, long before the stream (a gap of more than gapMs: the run starts over).
    const first = check.update({ axMps2: 0, ayMps2: G, azMps2: 0, timeMs: -4999 }, { ...UPRIGHT, timeMs: -5000 });
    expect(first).toEqual({ source: 'orientation', platformSign: 1, reason: 'checking' });
    const { choice, decidedAtMs } = runStream(check, 1000, (t) => ({
      motion: { axMps2: jitter(t), ayMps2: G + jitter(t + 3), azMps2: jitter(t + 5) },
      orientation: UPRIGHT,
    }));
    expect(choice).toEqual({ source: 'motion', platformSign: 1, reason: 'agrees' });
    expect(given(decidedAtMs, 'decided')).toBeGreaterThanOrEqual(SIGN_CHECK.holdMs);
    expect(given(decidedAtMs, 'decided')).toBeLessThan(SIGN_CHECK.holdMs + 150);
  });

  test('inverted (older iOS): inverted after the hold time; gravity still down the screen', () => {
    const check = new TiltSignCheck();
    const { choice, decidedAtMs } = runStream(check, 1000, (t) => ({
      motion: { axMps2: -jitter(t), ayMps2: -G - jitter(t + 3), azMps2: -jitter(t + 5) },
      orientation: UPRIGHT,
    }));
    expect(choice).toEqual({ source: 'motion', platformSign: -1, reason: 'inverted' });
    expect(given(decidedAtMs, 'decided')).toBeLessThan(SIGN_CHECK.holdMs + 150);
    const motion = { axMps2: 0, ayMps2: -G, azMps2: 0, timeMs: 0 };
    expectVec(chosenTiltGravity(given(choice, 'choice'), motion, null, 0, false), { x: 0, y: -G });
    // The manual switch flips on top of the automatic decision.
    expectVec(chosenTiltGravity(given(choice, 'choice'), motion, null, 0, true), { x: 0, y: G });
  });

  test('orientation only: beta and gamma steer, nothing to decide', () => {
    const check = new TiltSignCheck();
    const { choice } = runStream(check, 600, () => ({ motion: null, orientation: UPRIGHT }));
    expect(choice).toEqual({ source: 'orientation', platformSign: 1, reason: 'orientation' });
    expect(check.decision()).toBeNull();
    const orientation = { ...UPRIGHT, timeMs: 0 };
    expectVec(chosenTiltGravity(given(choice, 'choice'), null, orientation, 0, false), { x: 0, y: -G });
    expectVec(chosenTiltGravity(given(choice, 'choice'), null, orientation, 0, true), { x: 0, y: G });
  });

  test('motion only: never decided, the spec sign (even for data that looks inverted)', () => {
    const check = new TiltSignCheck();
    const { choice } = runStream(check, 2000, () => ({ motion: { axMps2: 0, ayMps2: -G, azMps2: 0 }, orientation: null }));
    expect(choice).toEqual({ source: 'motion', platformSign: 1, reason: 'unchecked' });
  });

  test('no decision while the phone moves, lies flat, or the streams are not comparable', () => {
    // Shaken: |a| swings between 0.5 g and 1.5 g.
    const shaken = new TiltSignCheck();
    runStream(shaken, 2000, (t) => ({
      motion: { axMps2: 0, ayMps2: -G * (1 + 0.5 * Math.sin(t / 30)), azMps2: 0 },
      orientation: UPRIGHT,
    }));
    expect(shaken.decision()).toBeNull();
    // Turning: the attitude sweeps 60° a second, never steady for the hold time.
    const turning = new TiltSignCheck();
    runStream(turning, 2000, (t) => {
      const gamma = -60 + 0.06 * t;
      const a = orientationToAccIncG(30, gamma);
      return { motion: { axMps2: -a.x, ayMps2: -a.y, azMps2: -a.z }, orientation: { betaDeg: 30, gammaDeg: gamma } };
    });
    expect(turning.decision()).toBeNull();
    // Flat on a table: x and y too small to tell.
    const flat = new TiltSignCheck();
    runStream(flat, 2000, () => ({ motion: { axMps2: 0.02, ayMps2: -0.03, azMps2: -G }, orientation: { betaDeg: 0, gammaDeg: 0 } }));
    expect(flat.decision()).toBeNull();
  });

  test('a still phone at any tilt decides; a later contrary run overturns it', () => {
    const check = new TiltSignCheck();
    const a = orientationToAccIncG(40, 25);
    runStream(check, 800, () => ({ motion: { axMps2: -a.x, ayMps2: -a.y, azMps2: -a.z }, orientation: { betaDeg: 40, gammaDeg: 25 } }));
    expect(check.decision()).toBe(-1);
    runStream(
      check,
      800,
      () => ({ motion: { axMps2: a.x, ayMps2: a.y, azMps2: a.z }, orientation: { betaDeg: 40, gammaDeg: 25 } }),
      50,
      5000,
    );
    expect(check.decision()).toBe(1);
  });

  test('a stream that stops hands over to the other; stale orientation never preempts motion', () => {
    const check = new TiltSignCheck();
    const motion = { axMps2: 0, ayMps2: G, azMps2: 0, timeMs: 5000 };
    // Orientation last heard 2 s before the motion: motion steers, unchecked.
    expect(check.update(motion, { ...UPRIGHT, timeMs: 3000 })).toEqual({ source: 'motion', platformSign: 1, reason: 'unchecked' });
    // Motion stopped 2 s before the newest orientation: orientation steers.
    expect(check.update(motion, { ...UPRIGHT, timeMs: 7000 })).toEqual({ source: 'orientation', platformSign: 1, reason: 'orientation' });
    expect(check.update(null, null)).toBeNull();
  });
});

describe('tiltToGravity: a devicemotion sample → gravity in screen axes', () => {
  test('gravity is the negated reading, turned by the screen angle, flipped when inverted', () => {
    expectVec(tiltToGravity(0, G, 0, false), { x: 0, y: -G });
    expectVec(tiltToGravity(0, G, 0, true), { x: 0, y: G });
    // The screen turned 90° counter-clockwise: device −y (gravity) is screen +x.
    expectVec(tiltToGravity(0, G, 90, false), { x: G, y: 0 });
    expectVec(tiltToGravity(0, G, 180, false), { x: 0, y: G });
    expectVec(tiltToGravity(0, G, 270, false), { x: -G, y: 0 });
    expectVec(tiltToGravity(3, 4, 37, false), rotateVec({ x: -3, y: -4 }, 37));
  });

  test('the reading’s own scale is kept at any angle', () => {
    for (let angle = -360; angle <= 360; angle += 30) {
      const g = tiltToGravity(1.5, -2, angle, angle > 0);
      expect(Math.hypot(g.x, g.y)).toBeCloseTo(2.5, 12);
    }
  });
});

describe('LowPassVec2: the tilt filter, stepped by the frame’s dt', () => {
  test('the first sample is taken as is; then 1 − exp(−dt/τ) of the gap a step', () => {
    const filter = new LowPassVec2(0.1);
    expect(filter.current()).toBeNull();
    expect(filter.update({ x: 1, y: 2 }, 0.016)).toEqual({ x: 1, y: 2 });
    const alpha = 1 - Math.exp(-0.05 / 0.1);
    expectVec(filter.update({ x: 3, y: -2 }, 0.05), { x: 1 + 2 * alpha, y: 2 - 4 * alpha }, 12);
    // One time constant of steps closes 1 − 1/e of the gap, however it is cut up.
    const coarse = new LowPassVec2(0.2);
    const fine = new LowPassVec2(0.2);
    coarse.update({ x: 0, y: 0 }, 0);
    fine.update({ x: 0, y: 0 }, 0);
    coarse.update({ x: 1, y: 0 }, 0.2);
    for (let i = 0; i < 20; i += 1) fine.update({ x: 1, y: 0 }, 0.01);
    expect(given(coarse.current(), 'coarse').x).toBeCloseTo(1 - Math.exp(-1), 12);
    expect(given(fine.current(), 'fine').x).toBeCloseTo(1 - Math.exp(-1), 12);
  });

  test('a negative or NaN dt restarts from the sample; reset forgets', () => {
    const filter = new LowPassVec2(0.1);
    filter.update({ x: 0, y: 0 }, 0);
    expect(filter.update({ x: 5, y: 5 }, -1)).toEqual({ x: 5, y: 5 });
    expect(filter.update({ x: 1, y: 1 }, Number.NaN)).toEqual({ x: 1, y: 1 });
    filter.reset();
    expect(filter.current()).toBeNull();
  });
});

describe('pointer steering and arrow-key turns', () => {
  test('pointerGravity points from the pivot to the pointer (CSS y down), |g| long', () => {
    const pivot = { x: 100, y: 100 };
    expectVec(pointerGravity(pivot, { x: 100, y: 150 }, 9.8), { x: 0, y: -9.8 });
    expectVec(pointerGravity(pivot, { x: 130, y: 60 }, 5), { x: 3, y: 4 });
    expect(pointerGravity(pivot, pivot, 9.8)).toBeNull();
  });

  test('rotateVec turns counter-clockwise and keeps the length', () => {
    expectVec(rotateVec({ x: 1, y: 0 }, 90), { x: 0, y: 1 });
    expectVec(rotateVec(DOWN, -5), { x: -Math.sin(5 * (Math.PI / 180)), y: -Math.cos(5 * (Math.PI / 180)) });
    const turned = rotateVec({ x: 3, y: 4 }, 123);
    expect(Math.hypot(turned.x, turned.y)).toBeCloseTo(5, 12);
  });

  test('unitOr: a unit vector, or the fallback for zero and non-finite input', () => {
    expectVec(unitOr({ x: 3, y: -4 }, DOWN), { x: 0.6, y: -0.8 });
    expect(unitOr({ x: 0, y: 0 }, DOWN)).toBe(DOWN);
    expect(unitOr({ x: Number.NaN, y: 1 }, DOWN)).toBe(DOWN);
    expect(unitOr({ x: Number.POSITIVE_INFINITY, y: 1 }, DOWN)).toBe(DOWN);
  });
});
