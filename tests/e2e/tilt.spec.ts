// Tilt: synthetic devicemotion events steer gravity. gravity = −accelerationIncludingGravity (x, y),
// rotated by screen.orientation.angle, × −1 when inverted, × |g| / 9.81, low-pass filtered.
import { expect, test, SEED } from './fixtures';

/** 9.81 m/s² on the sensor is 1× the chosen planet's |g| (9.8 for the seed). */
const G = SEED.gMag;

// Gravity starts as (0, −|g|), which is also what an upright phone gives: so each test waits
// for the source to read "tilt" (the first sample is applied unfiltered in that same frame)
// before it checks a value that equals the start.

test.describe('tilt steers gravity', () => {
  test('upright phone: gravity straight down the screen, source tilt', async ({ app, page }) => {
    await app.motion(0, 9.81, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -G });
    // Motion alone: the spec's sign, nothing to check it against (tilt-sign.spec.ts has the rest).
    await expect(page.locator('#tilt-check')).toHaveAttribute('data-reason', 'unchecked');
  });

  test('right edge down: gravity toward +x', async ({ app, page }) => {
    await app.motion(-9.81, 0, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: G, y: 0 });
    // A half tilt is half the pull, and the sign follows: left edge down → −x.
    await app.motion(4.905, 0, 8.5);
    await app.expectGravity({ x: -G / 2, y: 0 });
  });

  test('screen rotated 90°: device axes turn into screen axes', async ({ app, page }) => {
    await app.setScreenAngle(90);
    await app.motion(9.81, 0, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -G });
    await app.motion(0, 9.81, 0);
    await app.expectGravity({ x: G, y: 0 });
    await app.setScreenAngle(270);
    await app.expectGravity({ x: -G, y: 0 });
  });

  test('screen angle set before load (landscape-primary on a phone) is honoured', async ({ page, open }) => {
    await page.addInitScript(() => {
      Object.defineProperty(screen.orientation, 'angle', { get: () => 90, configurable: true });
    });
    const app = await open();
    await app.motion(9.81, 0, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -G });
  });

  test('lying flat: almost no gravity in the screen plane', async ({ app }) => {
    await app.motion(0.05, -0.03, 9.81);
    await app.expectGravity({ x: 0, y: 0 }, 0.1);
    const g = await app.gravity();
    expect(Math.hypot(g.x, g.y)).toBeLessThan(0.1);
  });

  test('null and non-finite samples are ignored', async ({ app, page }) => {
    // Before any finite sample: nothing changes hands.
    await app.motion(null, null, null);
    await app.motion(Number.NaN, 9.81, 0);
    await app.waitFrames(3);
    await expect(page.locator('#gravity-source')).toHaveText('fixed');
    await app.expectGravity({ x: 0, y: -G }, 1e-9);

    await app.motion(-9.81, 0, 0);
    await app.expectGravity({ x: G, y: 0 });
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    for (const [x, y] of [
      [null, null],
      [Number.NaN, 0],
      [0, Number.POSITIVE_INFINITY],
      [Number.NEGATIVE_INFINITY, Number.NaN],
    ] as const) {
      await app.motion(x, y, 0);
    }
    await app.waitFrames(4);
    const g = await app.gravity();
    expect(Math.hypot(g.x - G, g.y)).toBeLessThan(0.05);
    expect(Number.isFinite(g.x) && Number.isFinite(g.y)).toBe(true);
    expect((await app.state()).energy).not.toBeNaN();
  });

  test('"Invert tilt axes" flips gravity', async ({ app, page }) => {
    await app.motion(0, 9.81, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -G });
    await page.locator('#invert-axes').check();
    await app.expectGravity({ x: 0, y: G });
    await app.motion(-9.81, 0, 0);
    await app.expectGravity({ x: -G, y: 0 });
    await page.locator('#invert-axes').uncheck();
    await app.expectGravity({ x: G, y: 0 });
  });

  test('the low-pass filter has a 0.1 s time constant, stepped per frame', async ({ app, page }) => {
    await app.motion(0, 9.81, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -G });
    // Flip the phone between two frames and read gravity one frame later, with that frame's dt.
    // rAF callbacks run in the order they were requested, so ours run right after the app's.
    const step = await app.page.evaluate(async () => {
      const frame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));
      await frame();
      const t0 = await frame();
      const before = window.twolinks.gravity().y;
      window.dispatchEvent(new DeviceMotionEvent('devicemotion', { accelerationIncludingGravity: { x: 0, y: -9.81, z: 0 }, interval: 16 }));
      const t1 = await frame();
      return { before, after: window.twolinks.gravity().y, dtSecs: (t1 - t0) / 1000 };
    });
    const alpha = 1 - Math.exp(-step.dtSecs / 0.1);
    expect(step.dtSecs).toBeGreaterThan(0);
    // Not a jump to the new sample (unless that frame took far longer than τ)…
    expect(step.after).toBeCloseTo(step.before + alpha * (G - step.before), 9);
    // …and it gets there.
    await app.expectGravity({ x: 0, y: G });
  });

  test('planet scale: on the Moon a full tilt is 1.62 m/s²', async ({ app, page }) => {
    await page.locator('#preset').selectOption('moon');
    await app.expectGravity({ x: 0, y: -1.62 }, 1e-9);
    await app.motion(-9.81, 0, 0);
    await app.expectGravity({ x: 1.62, y: 0 }, 0.01);
    await app.motion(0, 9.81, 0);
    await app.expectGravity({ x: 0, y: -1.62 }, 0.01);
  });

  test('dragging the background takes over from tilt; "Use tilt" gives it back', async ({ app, page }) => {
    await app.motion(-9.81, 0, 0);
    await app.expectGravity({ x: G, y: 0 });
    await expect(page.locator('#btn-use-tilt')).toBeHidden();
    const target = await app.backgroundPoint({ x: -1, y: 1 });
    await page.mouse.click(target.x, target.y);
    await expect(page.locator('#gravity-source')).toHaveText('pointer');
    await app.expectGravity({ x: -G / Math.SQRT2, y: -G / Math.SQRT2 });
    await page.locator('#btn-use-tilt').click();
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: G, y: 0 });
  });
});
