// A lost WebGL2 context (a phone reclaiming the GPU of a background tab), taken and given back
// through WEBGL_lose_context as the browser would: drawing waits for the context, starts again
// on it, and nothing but what lived on the GPU is lost. (A lost WebGPU device: many.spec.ts.)
import type { Page } from '@playwright/test';
import { expect, loseContext, poll, test, ON_BOTH_BACKENDS } from './fixtures';

const frames = (page: Page): Promise<number> => page.evaluate(() => window.twolinks.frames);
const simTime = (page: Page): Promise<number> => page.evaluate(() => window.twolinks.state().t);

test.beforeEach(({ expectedBackend }) => {
  test.skip(expectedBackend !== 'webgl2', 'a WebGL2 context is lost only on the WebGL2 build');
});

test(
  'a lost WebGL2 context: drawing waits for it and starts again when it is given back; the pendulum never stops',
  ON_BOTH_BACKENDS,
  async ({ app, page }) => {
    await app.waitSimTime(0.5);
    await loseContext(page, 'lose');
    const message = page.locator('#message');
    await expect(message).toHaveAttribute('data-reason', 'gpu-lost');
    await expect(message).toContainText('The GPU stopped (the WebGL2 context was lost): waiting for the browser to give it back');
    // Nothing is drawn while the context is away, and the pendulum swings on.
    const lost = { frames: await frames(page), t: await simTime(page) };
    await poll(() => simTime(page)).toBeGreaterThan(lost.t + 0.3);
    expect(await frames(page), 'no frame drawn into a lost context').toBe(lost.frames);

    await loseContext(page, 'restore');
    await expect(message).toContainText('The GPU stopped (the WebGL2 context was lost) and was started again.');
    await poll(() => frames(page)).toBeGreaterThan(lost.frames + 5);
    expect(await page.evaluate(() => window.twolinks.backend)).toBe('webgl2');
    const live = await app.canvasStats();
    expect(live.distinctColours, 'the live picture, not a blank canvas').toBeGreaterThan(200);
    expect(live.saturated, 'the rainbow trace and link B').toBeGreaterThan(50);
    await expect(page.locator('#fatal')).toBeHidden();
  },
);

test(
  'the CPU chaos map survives a lost WebGL2 context: it goes on from where it was and is drawn again',
  ON_BOTH_BACKENDS,
  async ({ open, page }) => {
    const app = await open({ path: '/#mode=map&map_size=32' });
    await poll(async () => (await page.evaluate(() => window.twolinks.map()))?.t ?? -1, { timeout: 30_000 }).toBeGreaterThan(0.5);
    const drawn = await app.canvasStats();
    await loseContext(page, 'lose');
    await expect(page.locator('#message')).toContainText('waiting for the browser to give it back');
    const before = await page.evaluate(() => window.twolinks.map());
    if (before === null) throw new Error('the map stopped');
    await loseContext(page, 'restore');
    await expect(page.locator('#message')).toContainText('and was started again.');
    // The worker's map was never on the GPU: not restarted, its flips kept.
    const after = await page.evaluate(() => window.twolinks.map());
    expect(after?.t ?? -1, 'map time went on, not from 0').toBeGreaterThanOrEqual(before.t);
    expect(after?.flippedFraction ?? -1).toBeGreaterThanOrEqual(before.flippedFraction);
    await app.waitFrames(3);
    const again = await app.canvasStats();
    expect(again.darkFraction, 'the map drawn again, not a black canvas').toBeLessThan(0.9);
    expect(again.distinctColours).toBeGreaterThan(0.5 * drawn.distinctColours);
    await expect(page.locator('#fatal')).toBeHidden();
  },
);
