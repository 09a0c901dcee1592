// A browser whose language is not a valid tag (WebKit under LANG=C.UTF-8 reports 'C'):
// Intl.NumberFormat(navigator.language) would throw "RangeError: invalid language tag: C". The
// page falls back to 'en' (web/src/locale.ts safeLocale): it starts, and the plots draw.
import { expect, poll, test } from './fixtures';

test('navigator.language "C": the page is ready and the plots draw', async ({ page, open }) => {
  await page.addInitScript(() => {
    Object.defineProperty(Navigator.prototype, 'language', { get: () => 'C', configurable: true });
    Object.defineProperty(Navigator.prototype, 'languages', { get: () => ['C'], configurable: true });
  });
  const app = await open(); // asserts window.twolinks.ready resolved
  expect(await page.evaluate(() => navigator.language)).toBe('C');
  expect(
    await page.evaluate(() => {
      try {
        new Intl.NumberFormat(navigator.language);
        return 'accepted';
      } catch (error) {
        return error instanceof RangeError ? 'RangeError' : String(error);
      }
    }),
  ).toBe('RangeError');
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await poll(async () => Number(await page.locator('#plots').getAttribute('data-samples'))).toBeGreaterThan(5);
  await app.waitSimTime(0.5);
  await poll(async () => Number(await page.locator('#plot-phase').getAttribute('data-points'))).toBeGreaterThan(5);
  // The axes drew numbers: the charts' canvases are not blank.
  const png = await page.locator('#plot-angles canvas').screenshot();
  expect(png.length).toBeGreaterThan(1000);
});
