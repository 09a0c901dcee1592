// Loading: the page loads with no console errors, on the project's backend, and keeps drawing.
import { expect, isFiniteState, test, SEED, ON_BOTH_BACKENDS } from './fixtures';

test(
  'loads on the expected backend with no console errors and keeps drawing frames',
  ON_BOTH_BACKENDS,
  async ({ app, page, expectedBackend }) => {
    await expect(page).toHaveTitle(/TwoLinks/);
    await expect(page.locator('#canvas')).toBeVisible();
    await expect(page.locator('#fatal')).toBeHidden();
    expect(await page.evaluate(() => window.twolinks.backend)).toBe(expectedBackend);

    const before = await app.frames();
    expect(before).toBeGreaterThanOrEqual(1);
    await app.waitFrames(5);
    expect(await app.frames()).toBeGreaterThanOrEqual(before + 5);

    // The seed's scenario: gravity straight down at 9.8 m/s², steered by nobody yet.
    const g = await app.gravity();
    expect(g.x).toBeCloseTo(0, 9);
    expect(g.y).toBeCloseTo(-SEED.gMag, 9);
    await expect(page.locator('#gravity-source')).toHaveText('fixed');
    expect(isFiniteState(await app.state())).toBe(true);
    // The read-outs are live.
    await expect(page.locator('#status-time')).toHaveText(/^\d+\.\d\d s$/);
    await expect(page.locator('#status-fps')).toHaveText(/^\d+$/);
  },
);

test('?renderer=webgl2 forces the WebGL2 backend on every project', async ({ open }) => {
  const app = await open({ path: '/?renderer=webgl2', backend: 'webgl2' });
  const before = await app.frames();
  await app.waitFrames(3);
  expect(await app.frames()).toBeGreaterThan(before);
  await app.waitSimTime(0.1);
});

test('the page makes no request to any other host', ON_BOTH_BACKENDS, async ({ page, open, baseURL }) => {
  const host = new URL(baseURL ?? 'http://127.0.0.1:4173').host;
  const foreign: string[] = [];
  page.on('request', (request) => {
    const url = new URL(request.url());
    if (url.protocol !== 'data:' && url.protocol !== 'blob:' && url.host !== host) foreign.push(request.url());
  });
  const app = await open();
  await app.waitFrames(2);
  expect(foreign).toEqual([]);
});
