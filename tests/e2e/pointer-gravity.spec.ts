// Pointer steering: dragging on the background points gravity from the pivot toward the pointer, |g| unchanged;
// it stays after release; "Gravity down" restores (0, −|g|).
import { expect, test, SEED } from './fixtures';

const G = SEED.gMag;

test('a drag on the background steers gravity toward the pointer and it stays', async ({ app, page }) => {
  const start = await app.backgroundPoint({ x: 1, y: 1 }); // below right of the pivot
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await app.expectGravity({ x: G / Math.SQRT2, y: -G / Math.SQRT2 }, 1e-6);

  // Follow the pointer while it moves: to the lower left, then the upper left of the pivot.
  const lowerLeft = await app.backgroundPoint({ x: -1, y: 1 });
  await page.mouse.move(lowerLeft.x, lowerLeft.y, { steps: 4 });
  await app.expectGravity({ x: -G / Math.SQRT2, y: -G / Math.SQRT2 }, 1e-6);
  const p = await app.points();
  const upLeft = { x: p.pivot.x - 120, y: p.pivot.y - 280 };
  await page.mouse.move(upLeft.x, upLeft.y, { steps: 4 });
  const dx = upLeft.x - p.pivot.x;
  const dy = -(upLeft.y - p.pivot.y);
  const toward = { x: (G * dx) / Math.hypot(dx, dy), y: (G * dy) / Math.hypot(dx, dy) };
  await app.expectGravity(toward, 1e-6);
  await page.mouse.up();

  // It stays after release, magnitude unchanged, and the pendulum swings under it.
  await app.waitFrames(5);
  const g = await app.gravity();
  expect(Math.hypot(g.x - toward.x, g.y - toward.y)).toBeLessThan(1e-6);
  expect(Math.hypot(g.x, g.y)).toBeCloseTo(G, 9);
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await expect(page.locator('#status-gravity')).toHaveText(`(${toward.x.toFixed(2)}, ${toward.y.toFixed(2)}) m/s²`);

  await page.locator('#btn-down').click();
  await app.expectGravity({ x: 0, y: -G }, 1e-9);
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
});

test('the pull keeps |g| after a parameter change of |g|', async ({ app, page }) => {
  await page.locator('#param-g').fill('3');
  const target = await app.backgroundPoint({ x: -1, y: 1 });
  await page.mouse.click(target.x, target.y);
  await app.expectGravity({ x: -3 / Math.SQRT2, y: -3 / Math.SQRT2 }, 1e-6);
  await page.locator('#btn-down').click();
  await app.expectGravity({ x: 0, y: -3 }, 1e-9);
});
