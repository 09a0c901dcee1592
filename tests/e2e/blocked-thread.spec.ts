// A main thread blocked for seconds (as after a hidden tab: one frame with a huge dt)
// leaves the state finite, and the simulation carries on.
import { expect, isFiniteState, poll, test } from './fixtures';

test('a 3 s busy main thread: state finite, energy kept, time goes on', async ({ app, page }) => {
  await app.waitSimTime(0.2);
  const before = await app.state();
  const framesBefore = await app.frames();
  await page.evaluate(() => {
    const start = performance.now();
    while (performance.now() - start < 3000) {
      // busy: no frame can run
    }
  });
  await app.waitFrames(3);
  const after = await app.state();
  expect(isFiniteState(after)).toBe(true);
  expect(after.t).toBeGreaterThan(before.t);
  expect(await app.frames()).toBeGreaterThan(framesBefore);
  // Whatever the catch-up policy, the integrator must not have blown up.
  expect(Math.abs(after.energy - before.energy) / before.energy).toBeLessThan(1e-4);
  const points = await app.points();
  for (const p of [points.pivot, points.aEnd, points.bEnd]) {
    expect(Number.isFinite(p.x) && Number.isFinite(p.y)).toBe(true);
  }

  // And it keeps running normally afterwards.
  const later = await app.waitSimTime(0.5);
  expect(isFiniteState(later)).toBe(true);
  await expect(page.locator('#fatal')).toBeHidden();
});

test('a busy main thread while the pendulum is held does not fling it to infinity', async ({ app, page }) => {
  await app.pause();
  await page.locator('#btn-reset').click();
  await poll(async () => (await app.state()).t).toBe(0);
  const p = await app.points();
  await page.mouse.move(p.bEnd.x, p.bEnd.y);
  await page.mouse.down();
  await app.waitFrames(1);
  await expect(page.locator('#gravity-source'), 'held, not steering gravity').toHaveText('fixed');
  await app.blur();
  await page.keyboard.press(' '); // resume while holding (a click would release the grab)
  await expect(page.locator('#btn-play')).toHaveText('Pause');
  await app.waitSimTime(0.2);
  await page.evaluate(() => {
    const start = performance.now();
    while (performance.now() - start < 1500) {
      // busy
    }
  });
  await app.waitFrames(3);
  expect(isFiniteState(await app.state())).toBe(true);
  const held = await app.points();
  expect(Math.hypot(held.bEnd.x - p.bEnd.x, held.bEnd.y - p.bEnd.y), 'still in the hand').toBeLessThan(6);
  await page.mouse.up();
  const after = await app.waitSimTime(0.3);
  expect(isFiniteState(after)).toBe(true);
  await expect(page.locator('#fatal')).toBeHidden();
});
