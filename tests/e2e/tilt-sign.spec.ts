// Tilt that is right on every phone, without a switch: synthetic sensor streams shaped like each
// platform, 60 events a second, as a phone held by a hand sends them (a little jitter):
// - spec-conforming (Android Chrome): accelerationIncludingGravity upright = (0, +9.81, 0);
// - inverted (older iOS Safari): the same with x, y (and z) negated;
// - orientation only: deviceorientation's beta and gamma, no devicemotion.
// In each, a phone held upright ends with gravity down the screen within 1 s, the automatic
// decision is shown in words (#tilt-check, data-reason), and a rotation of the screen mid-session
// keeps gravity down. With motion alone nothing is inverted (the spec's sign stays).
import type { Page } from '@playwright/test';
import { SEED, expect, poll, test, type TwoLinks } from './fixtures';

const G = SEED.gMag;
/** "Down the screen": within this many m/s² of (0, −|g|) (about 1.5°). */
const DOWN_TOLERANCE = 0.25;

interface Attitude {
  readonly beta: number;
  readonly gamma: number;
}
interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}
interface Stream {
  readonly motion: Vec3 | null;
  readonly orientation: Attitude | null;
}

const UPRIGHT: Attitude = { beta: 90, gamma: 0 };
/** Turned a quarter counter-clockwise (top to the left, landscape-primary): device +x is up. */
const LANDSCAPE: Attitude = { beta: 0, gamma: -90 };

type Platform = 'spec' | 'inverted' | 'orientation-only';

/** What each platform sends for an attitude (W3C: upright gives y = +9.81; the left edge down x = +9.81). */
function streamFor(platform: Platform, attitude: Attitude): Stream {
  const spec: Vec3 = attitude === UPRIGHT ? { x: 0, y: 9.81, z: 0 } : { x: 9.81, y: 0, z: 0 };
  switch (platform) {
    case 'spec':
      return { motion: spec, orientation: attitude };
    case 'inverted':
      return { motion: { x: -spec.x, y: -spec.y, z: -spec.z }, orientation: attitude };
    case 'orientation-only':
      return { motion: null, orientation: attitude };
  }
}

/**
 * Starts (or changes) the page's sensor stream: every 16 ms an orientation event, then a motion
 * event, each with a small jitter. `t0` (performance.now()) is when this stream began.
 */
async function stream(page: Page, next: Stream): Promise<number> {
  return page.evaluate((s) => {
    const w = window as unknown as { __tiltStream?: typeof s; __tiltTimer?: number };
    w.__tiltStream = s;
    if (w.__tiltTimer === undefined) {
      let k = 0;
      w.__tiltTimer = window.setInterval(() => {
        const { motion, orientation } = w.__tiltStream ?? { motion: null, orientation: null };
        k += 1;
        const j = 0.04 * Math.sin(k / 3);
        if (orientation !== null) {
          window.dispatchEvent(
            new DeviceOrientationEvent('deviceorientation', {
              alpha: 0,
              beta: orientation.beta + j,
              gamma: Math.max(-90, Math.min(90, orientation.gamma - j)),
              absolute: false,
            }),
          );
        }
        if (motion !== null) {
          window.dispatchEvent(
            new DeviceMotionEvent('devicemotion', {
              accelerationIncludingGravity: { x: motion.x + j, y: motion.y - j, z: motion.z + j },
              interval: 16,
            }),
          );
        }
      }, 16);
    }
    return performance.now();
  }, next);
}

/**
 * Records gravity every frame for `durationMs` from now and returns how long after `t0` it
 * settled within DOWN_TOLERANCE of `target` for good (null if it had not by the end), and when
 * each automatic decision (#tilt-check data-reason) was first shown, ms after `t0`.
 */
async function track(
  page: Page,
  t0: number,
  target: { x: number; y: number },
  durationMs = 1500,
): Promise<{ settled: number | null; reasons: Record<string, number> }> {
  return page.evaluate(
    async ([t0, target, durationMs, tolerance]) => {
      const samples: { t: number; off: number }[] = [];
      const reasons: Record<string, number> = {};
      const end = performance.now() + durationMs;
      for (;;) {
        const now = await new Promise<number>((resolve) => requestAnimationFrame(resolve));
        const g = window.twolinks.gravity();
        samples.push({ t: now - t0, off: Math.hypot(g.x - target.x, g.y - target.y) });
        const reason = document.getElementById('tilt-check')?.dataset['reason'] ?? 'none';
        reasons[reason] ??= Math.round(now - t0);
        if (now >= end) break;
      }
      let settled: number | null = null;
      for (const sample of samples) {
        if (sample.off > tolerance) settled = null;
        else settled ??= sample.t;
      }
      return { settled, reasons };
    },
    [t0, target, durationMs, DOWN_TOLERANCE] as const,
  );
}

async function settleTime(page: Page, t0: number, target: { x: number; y: number }, label: string): Promise<number | null> {
  const { settled, reasons } = await track(page, t0, target);
  test.info().annotations.push({
    type: label,
    description: `gravity down after ${settled?.toFixed(0)} ms; decisions first shown at ${JSON.stringify(reasons)}`,
  });
  return settled;
}

/** Points gravity up and to the right with a tap on the background: a start that is not "down". */
async function pointGravityAway(app: TwoLinks, page: Page): Promise<void> {
  const target = await app.backgroundPoint({ x: 1, y: -1 });
  await page.mouse.click(target.x, target.y);
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await app.expectGravity({ x: G / Math.SQRT2, y: G / Math.SQRT2 }, 1e-6);
}

const reason = (page: Page) => page.locator('#tilt-check');
const DOWN = { x: 0, y: -G };

const CASES: readonly { platform: Platform; decided: string }[] = [
  { platform: 'spec', decided: 'agrees' },
  { platform: 'inverted', decided: 'inverted' },
  { platform: 'orientation-only', decided: 'orientation' },
];

for (const { platform, decided } of CASES) {
  test(`${platform}: held upright, gravity is down the screen within 1 s; a rotation keeps it down`, async ({ app, page }) => {
    await pointGravityAway(app, page);
    await expect(page.locator('#hud-tilt')).toBeHidden();

    const t0 = await stream(page, streamFor(platform, UPRIGHT));
    const settled = await settleTime(page, t0, DOWN, `${platform}: held upright`);
    expect(settled, 'gravity settles down the screen').not.toBeNull();
    expect(settled ?? Infinity).toBeLessThan(1000);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await expect(reason(page)).toHaveAttribute('data-reason', decided);
    await expect(page.locator('#hud-tilt')).toBeVisible();
    if (platform === 'inverted') {
      await expect(reason(page)).toHaveText('motion, inverted automatically');
      await expect(page.locator('#message')).toHaveAttribute('data-reason', 'tilt-inverted');
    }

    // Mid-session rotation: the phone turns a quarter counter-clockwise (gravity now points to
    // the screen's left edge, as it physically does), then the screen follows it.
    await stream(page, streamFor(platform, LANDSCAPE));
    await app.expectGravity({ x: -G, y: 0 }, DOWN_TOLERANCE, 'turned, screen not yet: gravity to the left edge');
    const turned = await page.evaluate(() => {
      Object.defineProperty(screen.orientation, 'angle', { get: () => 90, configurable: true });
      screen.orientation.dispatchEvent(new Event('change'));
      window.dispatchEvent(new Event('orientationchange'));
      return performance.now();
    });
    const afterTurn = await settleTime(page, turned, DOWN, `${platform}: after the screen rotated`);
    expect(afterTurn, 'gravity down the rotated screen').not.toBeNull();
    expect(afterTurn ?? Infinity).toBeLessThan(1000);
    // The decision stands through the rotation.
    await expect(reason(page)).toHaveAttribute('data-reason', decided);
  });
}

test('inverted, motion arriving before orientation: briefly wrong, down within 1 s', async ({ app, page }) => {
  await pointGravityAway(app, page);
  const t0 = await stream(page, { motion: { x: 0, y: -9.81, z: 0 }, orientation: null });
  await page.waitForTimeout(150);
  await stream(page, streamFor('inverted', UPRIGHT));
  const settled = await settleTime(page, t0, DOWN, 'inverted, motion first');
  expect(settled).not.toBeNull();
  expect(settled ?? Infinity).toBeLessThan(1000);
  await expect(reason(page)).toHaveAttribute('data-reason', 'inverted');
});

test('checking: orientation steers while motion is compared, then motion takes over', async ({ app, page }) => {
  // A shaken phone (|a| far from g) is never "held still": no verdict, orientation steers.
  await stream(page, { motion: { x: 0, y: -16, z: 0 }, orientation: UPRIGHT });
  await expect(reason(page)).toHaveAttribute('data-reason', 'checking');
  await expect(reason(page)).toHaveText('orientation, checking motion');
  await app.expectGravity(DOWN, DOWN_TOLERANCE);
  await page.waitForTimeout(800);
  await expect(reason(page)).toHaveAttribute('data-reason', 'checking');
  // Held still: decided.
  await stream(page, streamFor('inverted', UPRIGHT));
  await expect(reason(page)).toHaveAttribute('data-reason', 'inverted');
  await app.expectGravity(DOWN, DOWN_TOLERANCE);
});

test('"Invert tilt axes" flips on top of the automatic decision', async ({ app, page }) => {
  await stream(page, streamFor('inverted', UPRIGHT));
  await expect(reason(page)).toHaveAttribute('data-reason', 'inverted');
  await app.expectGravity(DOWN, DOWN_TOLERANCE);
  await page.locator('#invert-axes').check();
  await app.expectGravity({ x: 0, y: G }, DOWN_TOLERANCE);
  await expect(reason(page)).toHaveAttribute('data-manual', 'inverted');
  await expect(reason(page)).toHaveText('motion, inverted automatically, flipped by hand');
  // Orientation-steered tilt is flipped by the switch too.
  await stream(page, streamFor('orientation-only', UPRIGHT));
  await page.waitForTimeout(700); // motion is stale after freshMs (500 ms): orientation steers
  await expect(reason(page)).toHaveAttribute('data-reason', 'orientation');
  await app.expectGravity({ x: 0, y: G }, DOWN_TOLERANCE);
  await page.locator('#invert-axes').uncheck();
  await app.expectGravity(DOWN, DOWN_TOLERANCE);
  await expect(reason(page)).toHaveAttribute('data-manual', 'off');
});

test('motion only, even data that looks inverted: nothing is inverted automatically', async ({ app, page }) => {
  await stream(page, { motion: { x: 0, y: -9.81, z: 0 }, orientation: null });
  await expect(page.locator('#gravity-source')).toHaveText('tilt');
  await app.expectGravity({ x: 0, y: G }, DOWN_TOLERANCE);
  await page.waitForTimeout(1200);
  await expect(reason(page)).toHaveAttribute('data-reason', 'unchecked');
  await expect(reason(page)).toHaveText('motion, sign unchecked');
  await app.expectGravity({ x: 0, y: G }, DOWN_TOLERANCE);
  await expect(page.locator('#message')).not.toHaveAttribute('data-reason', 'tilt-inverted');
});

test('orientation events of nulls (a desktop without a sensor) change nothing', async ({ app, page }) => {
  await page.evaluate(() =>
    window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: null, beta: null, gamma: null })),
  );
  await app.waitFrames(4);
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
  await expect(page.locator('#hud-tilt')).toBeHidden();
  await poll(async () => (await app.gravity()).y).toBe(-G);
});
