// The parameter panel: every model constant has an input with inline validation; a refused value shows a message
// naming the field, and the simulation keeps running with its last valid parameters.
import { expect, isFiniteState, test, SEED } from './fixtures';

test('an invalid mass or length: a message naming the field, the simulation runs on unchanged', async ({ app, page }) => {
  const before = await app.state();
  const massB = page.locator('#param-m_b');
  await expect(massB).toHaveValue('0.1');

  await massB.fill('0');
  const massError = page.locator('#param-m_b-error');
  await expect(massError).toBeVisible();
  await expect(massError).toContainText('m_b');
  await expect(massB).toHaveAttribute('aria-invalid', 'true');

  const lengthA = page.locator('#param-l_a');
  await lengthA.fill('-0.1');
  const lengthError = page.locator('#param-l_a-error');
  await expect(lengthError).toBeVisible();
  await expect(lengthError).toContainText('l_a');
  await expect(lengthA).toHaveAttribute('aria-invalid', 'true');
  // Each message sits with its own field.
  await expect(massError).not.toContainText('l_a');

  // Still running, finite, and on the old constants: the energy of the seed's links is kept
  // (m_b = 0 or l_a < 0 would change it or break the step).
  const after = await app.waitSimTime(1);
  expect(after.t).toBeGreaterThan(before.t + 1);
  expect(isFiniteState(after)).toBe(true);
  expect(Math.abs(after.energy - before.energy) / before.energy).toBeLessThan(1e-4);
  await expect(page.locator('#fatal')).toBeHidden();

  // A valid value clears its message and takes effect at once (the energy moves with m_b).
  // Looked at from the seed's start, paused: how far m_b moves E depends on the pose (link B's
  // kinetic and potential parts cancel in some, where doubling m_b changes E by almost
  // nothing; a running pendulum is in such a pose about 0.4 % of the time).
  await app.resetPausedToSeed();
  await massB.fill('0.2');
  await expect(massError).toBeHidden();
  await expect(massB).not.toHaveAttribute('aria-invalid', 'true');
  await app.waitFrames(2);
  const heavier = await app.state();
  // At rest at 44°/44°: E = g (m_a x_a + m_b (x_p + x_b)) sin 44°, now with m_b = 0.2.
  const heavierJ = SEED.gMag * (0.1 * 0.1 + 0.2 * (0.2 + 0.075)) * Math.sin(SEED.thetaRad);
  expect(Math.abs(heavier.energy - heavierJ) / heavierJ, 'E with m_b = 0.2').toBeLessThan(1e-9);
  expect(Math.abs(heavier.energy - before.energy) / before.energy).toBeGreaterThan(0.05);
  await expect(lengthError).toBeVisible(); // the other refusal still stands
});

test('|g| and non-numbers are checked by the page itself', async ({ app, page }) => {
  const g = page.locator('#param-g');
  await g.fill('-2');
  await expect(page.locator('#param-g-error')).toContainText('|g| must be >= 0');
  await app.expectGravity({ x: 0, y: -9.8 }, 1e-9);

  await page.locator('#param-x_p').fill('');
  await expect(page.locator('#param-x_p-error')).toContainText('x_p must be a number');

  await g.fill('3');
  await expect(page.locator('#param-g-error')).toBeHidden();
  await app.expectGravity({ x: 0, y: -3 }, 1e-9);
  expect(isFiniteState(await app.waitSimTime(0.3))).toBe(true);

  // A preset starts over with its own values and clears every message.
  await page.locator('#preset').selectOption('seed');
  await expect(page.locator('#param-x_p-error')).toBeHidden();
  await expect(page.locator('#param-x_p')).toHaveValue('0.2');
  await expect(g).toHaveValue('9.8');
  await app.expectGravity({ x: 0, y: -9.8 }, 1e-9);
});
