// Posing while paused: a grab that starts while time stands still turns the links so the held
// outer end follows the pointer (inverse kinematics, the pose nearest the one before), at rest,
// and t does not change; play swings on from that pose.
import { expect, poll, test } from './fixtures';

const distance = (a: { x: number; y: number }, b: { x: number; y: number }): number => Math.hypot(a.x - b.x, a.y - b.y);

test('paused, the outer end follows the pointer and time stays put; play swings on from the pose', async ({ app, page }) => {
  await app.pause();
  await page.locator('#btn-reset').click();
  // A few single steps: time is not zero, the links still nearly straight at 44°.
  for (let i = 0; i < 3; i += 1) await page.locator('#btn-step').click();
  await poll(async () => (await app.state()).t).toBeGreaterThan(0.04);
  const t = (await app.state()).t;
  const p = await app.points();
  // A third of the way toward the pivot and a little aside: within the links' reach.
  const target = { x: p.bEnd.x + (p.pivot.x - p.bEnd.x) / 3 + 12, y: p.bEnd.y + (p.pivot.y - p.bEnd.y) / 3 };
  await page.mouse.move(p.bEnd.x, p.bEnd.y);
  await page.mouse.down();
  await page.mouse.move(target.x, target.y, { steps: 8 });
  await poll(async () => distance((await app.points()).bEnd, target), { message: 'outer end → pointer' }).toBeLessThan(3);

  const posed = await app.state();
  expect(posed.t, 'time stays put').toBe(t);
  expect(posed.omegaA, 'at rest').toBe(0);
  expect(posed.omegaB, 'at rest').toBe(0);
  await app.waitFrames(10);
  expect((await app.state()).t, 'still').toBe(t);
  // Let go, still paused: it stays where it was posed.
  await page.mouse.up();
  await app.waitFrames(3);
  expect(distance((await app.points()).bEnd, target)).toBeLessThan(3);
  expect((await app.state()).t).toBe(t);

  await app.resume();
  const later = await app.waitSimTime(0.2);
  expect(later.t).toBeGreaterThan(t);
  expect(Math.hypot(later.omegaA, later.omegaB), 'it swings from the pose').toBeGreaterThan(0);
});
