// Physics in the page: the seed scenario starts as specified, the pendulum moves, and energy holds under
// constant gravity (the real-time integrator keeps |ΔE|/E near 1e-9; 1e-4 still catches a
// broken step, a wrong sub-step or a frame dt applied twice).
import { expect, isFiniteState, test, SEED } from './fixtures';

test('starts at the seed scenario: 44°/44° at rest, E as the seed constants give', async ({ app }) => {
  const s = await app.resetPausedToSeed();
  expect(Math.abs(s.energy - SEED.energyJ) / SEED.energyJ).toBeLessThan(1e-9);
});

test('the pendulum moves and energy holds under constant gravity', async ({ app, page }) => {
  // 2× time rate: more simulated seconds for the same wall time.
  await page.locator('#time-rate').fill('2');
  await expect(page.locator('#time-rate-out')).toHaveText('2.0×');

  const start = await app.state();
  expect(Math.abs(start.energy - SEED.energyJ) / SEED.energyJ).toBeLessThan(1e-6);
  const seen = [start];
  const until = start.t + 4;
  while ((seen.at(-1)?.t ?? until) < until) {
    await app.waitFrames(3);
    seen.push(await app.state());
  }
  const end = seen.at(-1) ?? start;
  expect(end.t - start.t).toBeGreaterThanOrEqual(4);
  for (const s of seen) expect(isFiniteState(s)).toBe(true);

  // It swings: both angles and rates move a lot over a few seconds.
  const range = (pick: (s: (typeof seen)[number]) => number): number => Math.max(...seen.map(pick)) - Math.min(...seen.map(pick));
  expect(range((s) => s.thetaA)).toBeGreaterThan(0.5);
  expect(range((s) => s.thetaB)).toBeGreaterThan(0.5);
  expect(range((s) => s.omegaA)).toBeGreaterThan(1);

  const worst = Math.max(...seen.map((s) => Math.abs(s.energy - start.energy) / Math.abs(start.energy)));
  expect(worst, 'max |ΔE| / |E0| over the run').toBeLessThan(1e-4);
  // The energy read-out shows it too.
  await expect(page.locator('#status-energy')).toHaveText(/^0\.2552[89] J$/);
});
