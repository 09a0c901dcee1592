// The canvas's top-left corner: the status read-out, and the button that says how to read the
// view shown. Each view's two or three sentences open behind it and follow the mode; Escape
// closes them. The chaos map and its legend keep clear of the corner, on a desktop and a phone.
import { expect, test, ON_BOTH_BACKENDS } from './fixtures';
import { waitMapTime } from './map-helpers';

test('the info button says how to read the view shown, and follows the mode', async ({ open, page }) => {
  const app = await open();
  const button = page.getByRole('button', { name: 'How to read the live pendulum' });
  const text = page.locator('#mode-info');
  await expect(text).toBeHidden();
  await button.click();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
  await expect(text).toBeVisible();
  await expect(text).toContainText('rainbow trace');
  // Another mode: the same button now reads that mode's sentences.
  await app.blur();
  await page.keyboard.press('m');
  await expect(page.getByRole('button', { name: 'How to read the chaos map' })).toBeVisible();
  await expect(text).toContainText('Each pixel is a start at rest');
  await expect(text).toContainText('ln(T)/T');
  await page.keyboard.press('Escape');
  await expect(text).toBeHidden();
  await expect(page.locator('#mode-info-button')).toHaveAttribute('aria-expanded', 'false');
  // A press on the button steers nothing: gravity is as it was.
  const before = await app.gravity();
  await page.locator('#mode-info-button').click();
  await app.waitFrames(2);
  expect(await app.gravity()).toEqual(before);
  expect(await app.source()).toBe('fixed');
});

for (const viewport of [
  { name: 'desktop', width: 1280, height: 800, isMobile: false },
  { name: 'phone', width: 390, height: 844, isMobile: true },
]) {
  test.describe(`on a ${viewport.name}`, ON_BOTH_BACKENDS, () => {
    test.use({ viewport: { width: viewport.width, height: viewport.height }, isMobile: viewport.isMobile, hasTouch: viewport.isMobile });

    test('the chaos map and its legend stand clear of the read-out', async ({ open, page }) => {
      await open({ path: '/#mode=map&map.size=32' });
      const now = await waitMapTime(page, 0.5);
      // The read-out's corner as it stands with the map's own line in it.
      const corner = await page.locator('#read-out').boundingBox();
      const canvas = await page.locator('#canvas').boundingBox();
      expect(corner).not.toBeNull();
      expect(canvas).not.toBeNull();
      if (corner === null || canvas === null) return;
      const right = corner.x + corner.width - canvas.x;
      const bottom = corner.y + corner.height - canvas.y;
      const { leftCss, topCss, sideCss } = (await waitMapTime(page, now.t + 0.1)).square;
      // The θb axis's labels stand left of the square: the frame starts under the corner or right of it.
      const clear = topCss >= bottom || leftCss - 40 >= right;
      expect(clear, `map square ${JSON.stringify({ leftCss, topCss, sideCss })} against the read-out's corner ${right} × ${bottom}`).toBe(
        true,
      );
      expect(sideCss, 'the map still fills most of the room').toBeGreaterThan(0.6 * Math.min(canvas.width, canvas.height - bottom));
      await page.screenshot({ path: test.info().outputPath(`map-clear-of-read-out-${viewport.name}.png`) });
    });
  });
}
