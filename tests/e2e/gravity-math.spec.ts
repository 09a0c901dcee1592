// Unit tests of the pure tilt maths (web/src/gravity.ts) and the locale helper (web/src/locale.ts),
// run in Node (no page): the attitude → accelerationIncludingGravity formula, the sign verdict,
// the sign check over synthetic sample streams, and how the manual switch combines with it.
import { expect, test } from '@playwright/test';
import {
  STANDARD_GRAVITY_MPS2 as G,
  SIGN_CHECK,
  TiltSignCheck,
  chosenTiltGravity,
  orientationToAccIncG,
  signVerdict,
  tiltToGravity,
  type MotionReading,
  type OrientationReading,
  type TiltChoice,
} from '../../web/src/gravity';
import { FALLBACK_LOCALE, isValidLocale, safeLocale } from '../../web/src/locale';

// Pure maths: once is enough (the projects differ only in the browser's backend).
test.beforeEach(({}, info) => test.skip(info.project.name !== 'webgl2', 'pure maths: run in one project'));

function expectVec(actual: { x: number; y: number; z?: number }, expected: { x: number; y: number; z?: number }, digits = 9): void {
  expect(actual.x).toBeCloseTo(expected.x, digits);
  expect(actual.y).toBeCloseTo(expected.y, digits);
  if (expected.z !== undefined) expect(actual.z).toBeCloseTo(expected.z, digits);
}

test.describe('orientationToAccIncG: the spec attitude → what the sensor reports at rest', () => {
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

test.describe('TiltSignCheck over synthetic platform streams', () => {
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
    expect(decidedAtMs).not.toBeNull();
    expect(decidedAtMs!).toBeGreaterThanOrEqual(SIGN_CHECK.holdMs);
    expect(decidedAtMs!).toBeLessThan(SIGN_CHECK.holdMs + 150);
  });

  test('inverted (older iOS): inverted after the hold time; gravity still down the screen', () => {
    const check = new TiltSignCheck();
    const { choice, decidedAtMs } = runStream(check, 1000, (t) => ({
      motion: { axMps2: -jitter(t), ayMps2: -G - jitter(t + 3), azMps2: -jitter(t + 5) },
      orientation: UPRIGHT,
    }));
    expect(choice).toEqual({ source: 'motion', platformSign: -1, reason: 'inverted' });
    expect(decidedAtMs!).toBeLessThan(SIGN_CHECK.holdMs + 150);
    const motion = { axMps2: 0, ayMps2: -G, azMps2: 0, timeMs: 0 };
    expectVec(chosenTiltGravity(choice!, motion, null, 0, false)!, { x: 0, y: -G });
    // The manual switch flips on top of the automatic decision.
    expectVec(chosenTiltGravity(choice!, motion, null, 0, true)!, { x: 0, y: G });
  });

  test('orientation only: beta and gamma steer, nothing to decide', () => {
    const check = new TiltSignCheck();
    const { choice } = runStream(check, 600, () => ({ motion: null, orientation: UPRIGHT }));
    expect(choice).toEqual({ source: 'orientation', platformSign: 1, reason: 'orientation' });
    expect(check.decision()).toBeNull();
    const orientation = { ...UPRIGHT, timeMs: 0 };
    expectVec(chosenTiltGravity(choice!, null, orientation, 0, false)!, { x: 0, y: -G });
    expectVec(chosenTiltGravity(choice!, null, orientation, 0, true)!, { x: 0, y: G });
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
    runStream(check, 800, () => ({ motion: { axMps2: a.x, ayMps2: a.y, azMps2: a.z }, orientation: { betaDeg: 40, gammaDeg: 25 } }), 50, 5000);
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

test('safeLocale: a valid tag is kept (canonical), anything else is "en"', () => {
  expect(FALLBACK_LOCALE).toBe('en');
  expect(safeLocale('de-DE')).toBe('de-DE');
  expect(safeLocale('en-us')).toBe('en-US');
  expect(safeLocale('C')).toBe('en');
  expect(safeLocale('C.UTF-8')).toBe('en');
  expect(safeLocale('')).toBe('en');
  expect(safeLocale(null)).toBe('en');
  expect(safeLocale(42)).toBe('en');
  expect(isValidLocale('C')).toBe(false);
  expect(isValidLocale('fr')).toBe(true);
  expect(() => new Intl.NumberFormat(safeLocale('C')).format(1.5)).not.toThrow();
});
