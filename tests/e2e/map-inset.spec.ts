// From a pixel to a pendulum: resting the mouse on a pixel (a long press on a phone) shows an
// inset beside the pointer that replays that pixel's pendulum from its start, with the map's
// flip of it marked; a click still opens the start live, a long press does not.
import type { Page } from '@playwright/test';
import { expect, poll, test, ON_BOTH_BACKENDS } from './fixtures';
import { mapNow, mapPixel, waitMapTime } from './map-helpers';

const SIZE = 32;

/** The page point over the centre of pixel (i, j). */
async function pixelPoint(page: Page, i: number, j: number): Promise<{ x: number; y: number }> {
  const box = await page.locator('#canvas').boundingBox();
  const map = await mapNow(page);
  if (box === null || map === null) throw new Error('no map');
  const { leftCss, topCss, sideCss } = map.square;
  return { x: box.x + leftCss + ((i + 0.5) / SIZE) * sideCss, y: box.y + topCss + (1 - (j + 0.5) / SIZE) * sideCss };
}

/** The inset's picture, as a data URL (it changes as the pendulum swings). */
function insetPicture(page: Page): Promise<string> {
  return page.evaluate(() => (document.querySelector('#map-inset canvas') as HTMLCanvasElement).toDataURL());
}

test.describe('the map inset on a desktop', () => {
  test(
    'resting the mouse on a pixel replays its pendulum beside the pointer, its flip marked',
    ON_BOTH_BACKENDS,
    async ({ open, page }) => {
      await open({ path: `/#mode=map&map_size=${SIZE}` });
      await waitMapTime(page, 1.5);
      // A pixel that flipped early: near a corner, where the start is near the top.
      const [i, j] = [2, 29];
      const pixel = await mapPixel(page, i, j);
      expect(pixel.flipTimeSecs, 'the corner pixel has flipped').not.toBeNull();
      const at = await pixelPoint(page, i, j);
      await page.mouse.move(at.x, at.y);
      const inset = page.locator('#map-inset');
      await expect(inset).toBeVisible();
      await expect(inset).toContainText(`flips at ${(pixel.flipTimeSecs ?? 0).toFixed(2)} s`);
      await expect(inset).toContainText('from down θa');
      // Beside the pointer, not under it.
      const box = await inset.boundingBox();
      if (box === null) throw new Error('no inset box');
      expect(at.x < box.x || at.x > box.x + box.width, 'the pointer is not under the inset').toBe(true);
      // It swings, and the flip is marked once the replay passes it.
      const first = await insetPicture(page);
      await poll(() => insetPicture(page)).not.toBe(first);
      await expect(inset).toHaveAttribute('data-flipped', 'true', { timeout: 15_000 });
      // Off the map, it goes.
      await page.mouse.move(2, 2);
      await expect(inset).toBeHidden();
    },
  );
});

test.describe('the map inset on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 1 });

  test('a long press shows the inset, and its release opens nothing', async ({ open, page }) => {
    await open({ path: `/#mode=map&map_size=${SIZE}` });
    await waitMapTime(page, 0.5);
    const at = await pixelPoint(page, 16, 16);
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: at.x, y: at.y, id: 1 }] });
    await page.waitForTimeout(900);
    await expect(page.locator('#map-inset')).toBeVisible();
    await expect(page.locator('#map-inset')).toContainText('from down θa');
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
    await expect(page.locator('#map-inset')).toBeHidden();
    expect(await page.evaluate(() => window.twolinks.mode), 'a long press is not a click').toBe('map');
  });
});
