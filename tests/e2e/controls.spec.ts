// The controls: play/pause, single step, reset, time rate, presets, and the keyboard (space pause,
// r reset, c clear, ←/→ turn gravity by 5°). The Clear trace button: render.spec.ts.
import type { Page } from '@playwright/test';
import type { ColourStats } from './png';
import { expect, test, SEED, poll } from './fixtures';

/** The real-time stepper's sub-step (crates/core realtime.rs): time moves in whole sub-steps. */
const SUBSTEP_SECS = 5e-4;
const DEG = Math.PI / 180;

/** Sum over `frames` frames of the simulated time and of what a time rate should give (capped per frame). */
async function measureRate(page: Page, frames: number, rate: number): Promise<{ simSecs: number; expectedSecs: number }> {
  return page.evaluate(
    async ([n, r]) => {
      const frame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));
      await frame();
      let last = await frame();
      const t0 = window.twolinks.state().t;
      let expectedSecs = 0;
      for (let i = 0; i < n; i++) {
        const now = await frame();
        expectedSecs += Math.min(0.1, (r * (now - last)) / 1000); // the stepper honours ≤ 0.1 s a frame
        last = now;
      }
      return { simSecs: window.twolinks.state().t - t0, expectedSecs };
    },
    [frames, rate] as const,
  );
}

/**
 * After clearing the trace: link B (orange) and the pale blue gravity arrow remain, no red (the
 * trace's newest end) or green (its middle). The render spec checks the trace itself.
 */
function expectCleared(after: ColourStats): void {
  expect(after.sectors.red + after.sectors.green, 'trace colours left').toBeLessThan(60);
}

test('pause stops time, step advances one 1/60 s frame, play resumes', async ({ app, page }) => {
  const play = page.locator('#btn-play');
  await expect(play).toHaveText('Pause');
  await play.click();
  await expect(play).toHaveText('Play');
  await app.waitFrames(1);
  const t0 = (await app.state()).t;
  await app.waitFrames(5);
  expect((await app.state()).t).toBe(t0);
  await expect(page.locator('#status-time')).toContainText('(paused)');

  await page.locator('#btn-step').click();
  await poll(async () => (await app.state()).t).toBeGreaterThan(t0);
  const t1 = (await app.state()).t;
  expect(Math.abs(t1 - t0 - 1 / 60)).toBeLessThanOrEqual(SUBSTEP_SECS + 1e-9);
  await app.waitFrames(3);
  expect((await app.state()).t, 'still paused after a step').toBe(t1);
  await expect(play).toHaveText('Play');
  for (let i = 0; i < 3; i++) {
    const before = (await app.state()).t;
    await page.locator('#btn-step').click();
    await poll(async () => (await app.state()).t).toBeGreaterThan(before);
  }
  // Four steps are 4/60 s, give or take the sub-step left over in the accumulator.
  expect(Math.abs((await app.state()).t - t0 - 4 / 60)).toBeLessThanOrEqual(SUBSTEP_SECS + 1e-9);

  await play.click();
  await expect(play).toHaveText('Pause');
  await app.waitSimTime(0.2);
});

test('reset returns to t = 0 and 44°/44° at rest', async ({ app, page }) => {
  await app.waitSimTime(0.5);
  expect((await app.state()).thetaA).not.toBeCloseTo(SEED.thetaRad, 3);
  await app.resetPausedToSeed();
  // Reset while running: it starts over and swings again. Time first runs on past 1 s, so the
  // drop is the reset's doing (straight after the paused reset, t < 0.5 held anyway).
  await app.resume();
  const running = await app.waitSimTime(1);
  await page.locator('#btn-reset').click();
  await poll(async () => (await app.state()).t).toBeLessThan(running.t);
  await app.waitSimTime(0.3);
});

test('keyboard: space pauses and resumes, r resets, c clears the trace', async ({ app, page }) => {
  await page.locator('#time-rate').fill('2');
  await app.waitSimTime(1.5);
  await app.blur();
  await page.keyboard.press(' ');
  await expect(page.locator('#btn-play')).toHaveText('Play');
  await app.waitFrames(1);
  const t0 = (await app.state()).t;
  await app.waitFrames(3);
  expect((await app.state()).t).toBe(t0);

  await page.keyboard.press('c');
  await app.waitFrames(2);
  expectCleared(await app.canvasStats());

  await page.keyboard.press('r');
  await poll(async () => (await app.state()).t).toBe(0);
  expect((await app.state()).thetaB).toBeCloseTo(SEED.thetaRad, 12);

  await page.keyboard.press(' ');
  await expect(page.locator('#btn-play')).toHaveText('Pause');
  // 2 s in: well past the sim time the two key presses below take, so a reset would show.
  const typedAt = (await app.waitSimTime(2)).t;

  // Typing in a field keeps its keys: "r" or space in an input is not a shortcut.
  await page.locator('#param-l_b').press('r');
  await page.locator('#param-l_b').press(' ');
  // Shortcuts act at the loop's next frame: let two pass, or a toggle would not show yet.
  await app.waitFrames(2);
  await expect(page.locator('#btn-play')).toHaveText('Pause');
  expect((await app.state()).t, 'not reset').toBeGreaterThan(typedAt);
});

test('arrow keys turn gravity by 5°, |g| unchanged, source fixed', async ({ app, page }) => {
  const angle = async (): Promise<number> => {
    const g = await app.gravity();
    return Math.atan2(g.y, g.x) / DEG;
  };
  await app.blur();
  await page.keyboard.press('ArrowRight');
  await poll(angle).toBeCloseTo(-85, 9);
  await page.keyboard.press('ArrowRight');
  await poll(angle).toBeCloseTo(-80, 9);
  const g = await app.gravity();
  expect(g.x).toBeGreaterThan(0); // right swings gravity toward +x
  expect(Math.hypot(g.x, g.y)).toBeCloseTo(SEED.gMag, 9);
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowLeft');
  await poll(angle).toBeCloseTo(-95, 9);
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
  await page.locator('#btn-down').click();
  await app.expectGravity({ x: 0, y: -SEED.gMag }, 1e-9);
});

test('arrow keys take over from tilt', async ({ app, page }) => {
  await app.motion(-9.81, 0, 0);
  await app.expectGravity({ x: SEED.gMag, y: 0 });
  await app.blur();
  await page.keyboard.press('ArrowLeft');
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
  await poll(async () => {
    const g = await app.gravity();
    return Math.atan2(g.y, g.x) / DEG;
  }).toBeCloseTo(-5, 1);
});

test('presets: Moon, Mars, long links, near-chaotic start, back to the seed', async ({ app, page }) => {
  await app.pause();
  const preset = page.locator('#preset');
  await expect(preset).toHaveValue('seed');

  await preset.selectOption('moon');
  await app.expectGravity({ x: 0, y: -1.62 }, 1e-9);
  await expect(page.locator('#param-g')).toHaveValue('1.62');
  let s = await app.state();
  expect(s.t).toBe(0);
  expect(s.thetaA).toBeCloseTo(SEED.thetaRad, 12);

  await preset.selectOption('mars');
  await app.expectGravity({ x: 0, y: -3.71 }, 1e-9);

  await preset.selectOption('long');
  await expect(page.locator('#param-l_a')).toHaveValue('0.4');
  await expect(page.locator('#param-l_b')).toHaveValue('0.35');
  await app.expectGravity({ x: 0, y: -SEED.gMag }, 1e-9);

  await preset.selectOption('chaotic');
  await poll(async () => (await app.state()).thetaA).toBeCloseTo(100 * DEG, 12);
  s = await app.state();
  expect(s.thetaB).toBeCloseTo(80 * DEG, 12);
  expect(s.t).toBe(0);

  await preset.selectOption('seed');
  await expect(page.locator('#param-l_a')).toHaveValue('0.2');
  await poll(async () => (await app.state()).thetaA).toBeCloseTo(SEED.thetaRad, 12);
  expect(Math.abs((await app.state()).energy - SEED.energyJ) / SEED.energyJ).toBeLessThan(1e-9);

  // A preset keeps the direction gravity is steered in.
  await app.blur();
  await page.keyboard.press('ArrowRight');
  await preset.selectOption('moon');
  await poll(async () => {
    const g = await app.gravity();
    return [Math.hypot(g.x, g.y), Math.atan2(g.y, g.x) / DEG];
  }).toEqual([expect.closeTo(1.62, 9), expect.closeTo(-85, 9)]);
});

test('time rate scales simulated time (0.5× and 2×)', async ({ app, page }) => {
  const rate = page.locator('#time-rate');
  for (const [value, label] of [
    [0.5, '0.5×'],
    [2, '2.0×'],
  ] as const) {
    await rate.fill(String(value));
    await expect(page.locator('#time-rate-out')).toHaveText(label);
    await app.waitFrames(2);
    const { simSecs, expectedSecs } = await measureRate(page, 12, value);
    // Whole sub-steps: at most one sub-step either way.
    expect(Math.abs(simSecs - expectedSecs)).toBeLessThanOrEqual(SUBSTEP_SECS + 1e-9);
  }
});
