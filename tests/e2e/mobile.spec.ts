// §3: a phone screen, portrait and landscape: the canvas fills the screen, the folded control
// panel opens with a tap and its controls are reachable with ≥ 44 px targets, and a rotation
// keeps the pendulum centred.
import type { Page } from '@playwright/test';
import { expect, test, type TwoLinks, poll } from './fixtures';

test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 1 });

async function expectFillsScreen(page: Page, width: number, height: number): Promise<void> {
  await poll(() =>
    page.evaluate(() => {
      const view = document.getElementById('view') as HTMLCanvasElement;
      const r = view.getBoundingClientRect();
      return [r.x, r.y, r.width, r.height, view.width, view.height];
    }),
  ).toEqual([0, 0, width, height, width, height]);
}

async function expectCentred(app: TwoLinks, width: number, height: number): Promise<void> {
  await poll(async () => {
    const { pivot } = await app.points();
    return Math.hypot(pivot.x - width / 2, pivot.y - height / 2);
  }).toBeLessThan(1.5);
}

/** Every visible control in the panel, with its size. */
function controlSizes(page: Page): Promise<{ name: string; width: number; height: number }[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('#panel summary, #panel button, #panel input, #panel select')]
      .filter((element) => element.getClientRects().length > 0 && getComputedStyle(element).visibility !== 'hidden')
      .map((element) => {
        const r = element.getBoundingClientRect();
        return { name: element.id || element.tagName.toLowerCase(), width: r.width, height: r.height };
      }),
  );
}

async function checkPanel(page: Page, app: TwoLinks): Promise<void> {
  const panel = page.locator('#panel');
  const summary = page.locator('#panel > summary');
  // Folded at first so the pendulum shows; one tap opens it.
  await expect(panel).not.toHaveAttribute('open', '');
  await expect(summary).toBeInViewport();
  await summary.tap();
  await expect(panel).toHaveAttribute('open', '');

  const sizes = await controlSizes(page);
  expect(sizes.length).toBeGreaterThan(15);
  const small = sizes.filter((s) => s.width < 44 || s.height < 44);
  expect(small, 'touch targets under 44 CSS px').toEqual([]);

  // Reachable: tap Pause (it is on screen), then scroll to the last constant and edit it.
  const play = page.locator('#btn-play');
  await expect(play).toBeInViewport();
  await play.tap();
  await expect(play).toHaveText('Play');
  const last = page.locator('#param-c_b');
  await last.scrollIntoViewIfNeeded();
  await expect(last).toBeInViewport();
  await last.fill('-1');
  await expect(page.locator('#param-c_b-error')).toBeVisible();
  await last.fill('0');
  await expect(page.locator('#param-c_b-error')).toBeHidden();
  await play.tap();
  await expect(play).toHaveText('Pause');
  await app.waitSimTime(0.1);

  // Folding it again gives the whole screen back.
  await summary.scrollIntoViewIfNeeded();
  await summary.tap();
  await expect(panel).not.toHaveAttribute('open', '');
}

test('portrait phone: full-screen canvas, centred pendulum, reachable 44 px controls', async ({ app, page }) => {
  await expectFillsScreen(page, 390, 844);
  await expectCentred(app, 390, 844);
  await checkPanel(page, app);
});

test('landscape phone: the same, with the panel still reachable', async ({ page, open }) => {
  await page.setViewportSize({ width: 844, height: 390 });
  const app = await open();
  await expectFillsScreen(page, 844, 390);
  await expectCentred(app, 844, 390);
  await checkPanel(page, app);
});

test('rotating the phone keeps the pendulum centred and the canvas full screen', async ({ app, page }) => {
  await expectCentred(app, 390, 844);

  await page.setViewportSize({ width: 844, height: 390 });
  await app.setScreenAngle(90);
  await page.evaluate(() => window.dispatchEvent(new Event('orientationchange')));
  await expectFillsScreen(page, 844, 390);
  await expectCentred(app, 844, 390);
  // The whole pendulum still fits on screen (scale follows the shorter side).
  const landscape = await app.points();
  for (const p of [landscape.aEnd, landscape.bEnd]) {
    expect(p.x).toBeGreaterThanOrEqual(0);
    expect(p.x).toBeLessThanOrEqual(844);
    expect(p.y).toBeGreaterThanOrEqual(0);
    expect(p.y).toBeLessThanOrEqual(390);
  }

  await page.setViewportSize({ width: 390, height: 844 });
  await app.setScreenAngle(0);
  await page.evaluate(() => window.dispatchEvent(new Event('orientationchange')));
  await expectFillsScreen(page, 390, 844);
  await expectCentred(app, 390, 844);
  await app.waitSimTime(0.2);
});

test('a tap on the background steers gravity toward it (touch)', async ({ app, page }) => {
  const target = await app.backgroundPoint({ x: 1, y: -1 }); // upper right of the pivot
  await page.touchscreen.tap(target.x, target.y);
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await app.expectGravity({ x: 9.8 / Math.SQRT2, y: 9.8 / Math.SQRT2 }, 1e-6);
});
