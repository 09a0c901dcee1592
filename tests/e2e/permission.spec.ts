// The motion permission on iOS 13+: DeviceMotionEvent.requestPermission() is asked only from a click on "Enable tilt";
// granted → tilt steers; denied (or failing) → a short message, motion ignored, the mouse steers.
// The button shows only where a motion sensor is plausible: a touch screen or a coarse pointer
// (these tests run with touch), or an orientation event with real values; not on a desktop
// with a mouse, though Chromium has requestPermission too.
import type { Page } from '@playwright/test';
import { expect, test, SEED } from './fixtures';

test.use({ hasTouch: true });

type Answer = 'granted' | 'denied' | 'throw' | 'absent';

/** Replaces DeviceMotionEvent.requestPermission before the app loads; records each call. */
async function stubPermission(page: Page, answer: Answer): Promise<void> {
  await page.addInitScript((reply: Answer) => {
    const calls: { userActivation: boolean }[] = [];
    Object.defineProperty(window, '__permissionCalls', { value: calls });
    const ctor = DeviceMotionEvent as unknown as { requestPermission?: () => Promise<string> };
    if (reply === 'absent') {
      delete ctor.requestPermission;
      return;
    }
    ctor.requestPermission = () => {
      calls.push({ userActivation: navigator.userActivation.isActive });
      if (reply === 'throw') return Promise.reject(new DOMException('Must be handling a user gesture', 'NotAllowedError'));
      return Promise.resolve(reply);
    };
  }, answer);
}

function permissionCalls(page: Page): Promise<{ userActivation: boolean }[]> {
  return page.evaluate(() => (window as unknown as { __permissionCalls: { userActivation: boolean }[] }).__permissionCalls);
}

test('granted: "Enable tilt" asks once, from the click, then tilt steers gravity', async ({ page, open }) => {
  await stubPermission(page, 'granted');
  const app = await open();
  const enable = page.locator('#btn-enable-tilt');
  await expect(enable).toBeVisible();
  expect(await permissionCalls(page)).toEqual([]); // never asked without a gesture

  await enable.click();
  await expect(page.locator('#message')).toHaveAttribute('data-reason', 'tilt-enabled');
  await expect(enable).toBeHidden();
  expect(await permissionCalls(page)).toEqual([{ userActivation: true }]);

  await app.motion(-9.81, 0, 0);
  await expect(page.locator('#gravity-source')).toHaveText('tilt');
  await app.expectGravity({ x: SEED.gMag, y: 0 });
});

test('granted but no sensor: says so after a while', async ({ page, open }) => {
  await stubPermission(page, 'granted');
  await open();
  await page.locator('#btn-enable-tilt').click();
  await expect(page.locator('#message')).toHaveAttribute('data-reason', 'tilt-enabled');
  await expect(page.locator('#message')).toHaveAttribute('data-reason', 'no-sensor');
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
});

for (const answer of ['denied', 'throw'] as const) {
  test(`${answer === 'denied' ? 'denied' : 'a failing request'}: a message, motion ignored, the mouse steers`, async ({ page, open }) => {
    await stubPermission(page, answer);
    const app = await open();
    const enable = page.locator('#btn-enable-tilt');
    await enable.click();
    await expect(page.locator('#message')).toBeVisible();
    await expect(page.locator('#message')).toHaveAttribute('data-reason', 'tilt-refused');
    await expect(enable).toBeHidden();
    expect(await permissionCalls(page)).toHaveLength(1);

    // Motion events are ignored from now on: gravity stays down, the source stays fixed.
    await app.motion(-9.81, 0, 0);
    await app.motion(0, -9.81, 0);
    await app.waitFrames(4);
    await expect(page.locator('#gravity-source')).toHaveText('fixed');
    await app.expectGravity({ x: 0, y: -SEED.gMag }, 1e-9);
    await expect(page.locator('#btn-use-tilt')).toBeHidden();

    // The fallback works: a press on the background steers gravity toward it.
    const target = await app.backgroundPoint({ x: 1, y: 1 });
    await page.mouse.click(target.x, target.y);
    await expect(page.locator('#gravity-source')).toHaveText('pointer');
    await app.expectGravity({ x: SEED.gMag / Math.SQRT2, y: -SEED.gMag / Math.SQRT2 }, 0.01);
    await app.motion(0, 9.81, 0);
    await app.waitFrames(3);
    await expect(page.locator('#gravity-source')).toHaveText('pointer');
  });
}

test('no requestPermission (Android, desktop): no button, motion steers at once', async ({ page, open }) => {
  await stubPermission(page, 'absent');
  const app = await open();
  expect(await page.evaluate(() => 'requestPermission' in DeviceMotionEvent)).toBe(false);
  await expect(page.locator('#btn-enable-tilt')).toBeHidden();
  await app.motion(0, 9.81, 0);
  await expect(page.locator('#gravity-source')).toHaveText('tilt');
  await app.expectGravity({ x: 0, y: -SEED.gMag });
});

test.describe('a desktop with a mouse (no touch screen, fine pointer)', () => {
  test.use({ hasTouch: false });

  test('requestPermission exists, no sensor is plausible: no "Enable tilt"', async ({ page, open }) => {
    await stubPermission(page, 'granted');
    const app = await open();
    expect(await page.evaluate(() => matchMedia('(any-pointer: coarse)').matches || navigator.maxTouchPoints > 0)).toBe(false);
    await app.waitFrames(5);
    await expect(page.locator('#btn-enable-tilt')).toBeHidden();
  });

  test('Chromium as it is (no stub): no "Enable tilt" either', async ({ app, page }) => {
    await app.waitFrames(5);
    await expect(page.locator('#btn-enable-tilt')).toBeHidden();
  });

  test('an orientation event with real values makes a sensor plausible: "Enable tilt" shows', async ({ page, open }) => {
    await stubPermission(page, 'granted');
    const app = await open();
    await expect(page.locator('#btn-enable-tilt')).toBeHidden();
    // Nulls (what desktop Chromium sends without a sensor) do not count…
    await page.evaluate(() =>
      window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: null, beta: null, gamma: null })),
    );
    await app.waitFrames(3);
    await expect(page.locator('#btn-enable-tilt')).toBeHidden();
    // …real values do.
    await page.evaluate(() =>
      window.dispatchEvent(new DeviceOrientationEvent('deviceorientation', { alpha: 0, beta: 80, gamma: 0, absolute: false })),
    );
    const enable = page.locator('#btn-enable-tilt');
    await expect(enable).toBeVisible();
    await enable.click();
    await expect(page.locator('#message')).toHaveAttribute('data-reason', 'tilt-enabled');
    await expect(enable).toBeHidden();
    expect(await permissionCalls(page)).toEqual([{ userActivation: true }]);
  });
});
