// A phone screen, portrait and landscape: the canvas and the control panel share the screen
// without overlapping (portrait: the panel is a bar below the canvas; landscape: a column beside
// it), so the pendulum's whole reach is never under the panel, folded or open; the folded panel
// opens with a tap and its controls are reachable with ≥ 44 px targets; a rotation keeps the
// pendulum centred on the canvas.
import type { Page } from '@playwright/test';
import { expect, test, type TwoLinks, poll } from './fixtures';

test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 1 });

interface Box {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

function boxes(page: Page): Promise<{ canvas: Box; panel: Box; backing: [number, number] }> {
  return page.evaluate(() => {
    const view = document.getElementById('canvas') as HTMLCanvasElement;
    const box = (r: DOMRect) => ({ x: r.x, y: r.y, width: r.width, height: r.height });
    return {
      canvas: box(view.getBoundingClientRect()),
      panel: box((document.getElementById('panel') as HTMLElement).getBoundingClientRect()),
      backing: [view.width, view.height] as [number, number],
    };
  });
}

function overlap(a: Box, b: Box): number {
  const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  return Math.max(0, w) * Math.max(0, h);
}

/**
 * The canvas and the panel tile the screen: no overlap, nothing left over; the panel below the
 * canvas in portrait, beside it in landscape; the canvas's pixels match its CSS size (dpr 1).
 */
async function expectCanvasBesidePanel(page: Page, width: number, height: number): Promise<void> {
  await poll(async () => {
    const { canvas, panel, backing } = await boxes(page);
    const portrait = height > width;
    const problems: string[] = [];
    if (canvas.x !== 0 || canvas.y !== 0) problems.push(`canvas at ${canvas.x},${canvas.y}`);
    if (overlap(canvas, panel) > 0) problems.push('canvas under the panel');
    if (Math.abs(canvas.width * canvas.height + panel.width * panel.height - width * height) > width + height) {
      problems.push('canvas + panel do not fill the screen');
    }
    if (portrait && (canvas.width !== width || Math.abs(panel.y - canvas.height) > 1)) problems.push('portrait: not a bar below');
    if (!portrait && (canvas.height !== height || Math.abs(panel.x - canvas.width) > 1)) problems.push('landscape: not a column beside');
    if (backing[0] !== Math.round(canvas.width) || backing[1] !== Math.round(canvas.height)) problems.push(`backing ${backing.join('×')}`);
    return problems;
  }).toEqual([]);
}

/** The pivot at the canvas's centre (the renderer fits the scene to the canvas). */
async function expectCentred(app: TwoLinks, page: Page): Promise<void> {
  await poll(async () => {
    const { pivot } = await app.points();
    const { canvas } = await boxes(page);
    return Math.hypot(pivot.x - (canvas.x + canvas.width / 2), pivot.y - (canvas.y + canvas.height / 2));
  }).toBeLessThan(1.5);
}

/**
 * Every point of `points()` and the whole reach (the square pivot ± reach around the circle the
 * outer end can sweep) lie inside the canvas and outside the panel's box.
 */
async function expectSceneUncovered(app: TwoLinks, page: Page, label: string): Promise<void> {
  await expectCentred(app, page);
  const { pivot, aEnd, bEnd } = await app.points();
  const { canvas, panel } = await boxes(page);
  // For the seed, a′ is the second pivot p, so the two link lengths add up to the reach.
  const reach = Math.hypot(aEnd.x - pivot.x, aEnd.y - pivot.y) + Math.hypot(bEnd.x - aEnd.x, bEnd.y - aEnd.y);
  expect(reach, `${label}: a visible pendulum`).toBeGreaterThan(50);
  const reachBox = { x: pivot.x - reach, y: pivot.y - reach, width: 2 * reach, height: 2 * reach };
  const inside = (p: { x: number; y: number }): boolean =>
    p.x >= canvas.x && p.x <= canvas.x + canvas.width && p.y >= canvas.y && p.y <= canvas.y + canvas.height;
  const underPanel = (p: { x: number; y: number }): boolean =>
    p.x >= panel.x && p.x <= panel.x + panel.width && p.y >= panel.y && p.y <= panel.y + panel.height;
  const reachTopLeft = { x: reachBox.x, y: reachBox.y };
  const reachBottomRight = { x: reachBox.x + reachBox.width, y: reachBox.y + reachBox.height };
  for (const [name, p] of Object.entries({ pivot, aEnd, bEnd, reachTopLeft, reachBottomRight })) {
    expect(inside(p), `${label}: ${name} ${JSON.stringify(p)} inside the canvas ${JSON.stringify(canvas)}`).toBe(true);
    expect(underPanel(p), `${label}: ${name} ${JSON.stringify(p)} outside the panel ${JSON.stringify(panel)}`).toBe(false);
  }
  expect(overlap(reachBox, panel), `${label}: the reach clear of the panel`).toBe(0);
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

test('portrait phone: canvas above the panel bar, centred pendulum, reachable 44 px controls', async ({ app, page }) => {
  await expectCanvasBesidePanel(page, 390, 844);
  await expectCentred(app, page);
  await checkPanel(page, app);
});

test('landscape phone: canvas beside the panel column, with the panel still reachable', async ({ page, open }) => {
  await page.setViewportSize({ width: 844, height: 390 });
  const app = await open();
  await expectCanvasBesidePanel(page, 844, 390);
  await expectCentred(app, page);
  await checkPanel(page, app);
});

for (const [width, height] of [
  [844, 390],
  [390, 844],
] as const) {
  test(`${width}×${height}: the pendulum and its whole reach are never under the Controls panel`, async ({ page, open }) => {
    await page.setViewportSize({ width, height });
    const app = await open();
    await expect(page.locator('#panel')).not.toHaveAttribute('open', '');
    await expectCanvasBesidePanel(page, width, height);
    await expectSceneUncovered(app, page, 'folded');
    // Swinging: every frame's points stay clear too (sampled over half a second).
    for (let i = 0; i < 5; i++) {
      await app.waitFrames(2);
      const { canvas, panel } = await boxes(page);
      const { pivot, aEnd, bEnd } = await app.points();
      for (const p of [pivot, aEnd, bEnd]) {
        expect(p.x >= canvas.x && p.x <= canvas.x + canvas.width && p.y >= canvas.y && p.y <= canvas.y + canvas.height).toBe(true);
        expect(p.x >= panel.x && p.x <= panel.x + panel.width && p.y >= panel.y && p.y <= panel.y + panel.height).toBe(false);
      }
    }
    // Open, the panel takes more room and the scene is fitted to what is left.
    await page.locator('#panel > summary').tap();
    await expect(page.locator('#panel')).toHaveAttribute('open', '');
    await expectCanvasBesidePanel(page, width, height);
    await expectSceneUncovered(app, page, 'open');
  });
}

test('rotating the phone keeps the pendulum centred on the canvas, clear of the panel', async ({ app, page }) => {
  await expectCentred(app, page);

  await page.setViewportSize({ width: 844, height: 390 });
  await app.setScreenAngle(90);
  await page.evaluate(() => window.dispatchEvent(new Event('orientationchange')));
  await expectCanvasBesidePanel(page, 844, 390);
  await expectSceneUncovered(app, page, 'landscape');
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
  await expectCanvasBesidePanel(page, 390, 844);
  await expectSceneUncovered(app, page, 'portrait again');
  await app.waitSimTime(0.2);
});

test('a tap on the background steers gravity toward it (touch)', async ({ app, page }) => {
  const target = await app.backgroundPoint({ x: 1, y: -1 }); // upper right of the pivot
  await page.touchscreen.tap(target.x, target.y);
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await app.expectGravity({ x: 9.8 / Math.SQRT2, y: 9.8 / Math.SQRT2 }, 1e-6);
});
