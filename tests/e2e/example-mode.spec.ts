// A new mode is one folder and one line of the registry: the example mode of
// docs/ADDING-A-MODE.md (tests/e2e/example-mode/, added to a build of the page by its
// vite.config.ts) appears with its panel and key, draws, keeps its setting in the link, refuses
// a bad value by its key, and leaves the canvas to the live view again.
import { expect, test } from './fixtures';
import { EXAMPLE_PORT } from './example-mode/port';

test.use({ baseURL: `http://127.0.0.1:${EXAMPLE_PORT}` });

test('the example mode appears, draws, keeps its link and leaves', async ({ open, page }) => {
  const app = await open();
  await expect(page.locator('#btn-mode-example')).toBeVisible();
  await expect(page.locator('#key-help')).toContainText('X example');
  await expect(page.locator('#example-controls')).toBeHidden();
  const live = await app.canvasStats();

  await page.keyboard.press('x');
  await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('example');
  await expect(page.locator('#btn-mode-example')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#example-controls')).toBeVisible();
  // One colour where the live view drew sky, links and stars: the map's square, which keeps
  // clear of the read-out's corner (at 900 × 520 a third of the canvas or more).
  await expect.poll(async () => (await app.canvasStats()).darkFraction).toBeLessThan(0.75 * live.darkFraction);
  await expect(page.locator('#status-mode')).toContainText('θa');

  const brightness = page.locator('#example-brightness');
  await brightness.fill('0.5');
  await brightness.press('Enter');
  await page.locator('#btn-share').click();
  const hash = await page.evaluate(() => location.hash);
  expect(hash).toContain('mode=example');
  expect(hash).toContain('example.brightness=0.5');

  const fresh = await page.context().newPage();
  await fresh.goto(`/${hash}`);
  await expect.poll(() => fresh.evaluate(() => window.twolinks.mode), { timeout: 20_000 }).toBe('example');
  await expect(fresh.locator('#example-brightness')).toHaveValue('0.5');
  await fresh.goto('about:blank');
  await fresh.goto('/#mode=example&example.brightness=7');
  await expect(fresh.locator('#message')).toContainText('example.brightness: must be within 0.1–1 (got 7)');
  await fresh.close();

  await page.locator('#btn-mode-example').click();
  await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('live');
  await expect(page.locator('#example-controls')).toBeHidden();
  await expect(page.locator('#btn-mode-example')).toHaveAttribute('aria-pressed', 'false');
});
