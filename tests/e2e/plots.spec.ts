// Live plots. The panel is there (open on the desktop layout), has two time charts
// whose time window moves on and a phase view whose pair can be chosen; the energy drift
// E − E₀ − W read-out is near zero under constant gravity and stays so while tilt keeps turning
// gravity, while the pendulum is held and while it is damped (the core books each as work W,
// and the note says what W holds); editing a constant starts the ledger over, with a note.
import { SEED, expect, poll, test } from './fixtures';

test('the plots panel shows two live time charts and an honest energy drift', async ({ app, page }) => {
  const plots = page.locator('#plots');
  await expect(plots).toBeVisible();
  await expect(plots).toHaveAttribute('open', '');
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await expect(page.locator('#plots .chart canvas')).toHaveCount(3);
  await expect(page.locator('#plot-angles .chart-legend')).toContainText('θa');
  await expect(page.locator('#plot-angles .chart-legend')).toContainText('θb');
  await expect(page.locator('#plot-rates .chart-legend')).toContainText('ωa');
  await expect(page.locator('#plot-rates .chart-legend')).toContainText('ωb');

  const tMax = async (): Promise<number> => Number((await plots.getAttribute('data-t-max')) ?? NaN);
  await poll(tMax).toBeGreaterThan(0);
  const first = await tMax();
  const samples = Number(await plots.getAttribute('data-samples'));
  await app.waitSimTime(2);
  await poll(tMax).toBeGreaterThan(first + 1);
  expect(Number(await plots.getAttribute('data-samples'))).toBeGreaterThan(samples);
  // The chart's data ends near the simulation's present.
  const s = await app.state();
  expect(s.t - (await tMax())).toBeLessThan(1);

  // Energy: total matches the simulation; kinetic + potential = total; drift ≈ 0. The three
  // read-outs are read in one go: they are rewritten together, ten times a second.
  const readout = await page.evaluate(() =>
    ['total', 'kinetic', 'potential'].map((name) => Number.parseFloat(document.getElementById(`energy-${name}`)?.textContent ?? '')),
  );
  const [total = NaN, kinetic = NaN, potential = NaN] = readout;
  expect(total).toBeCloseTo(s.energy, 2);
  expect(kinetic).toBeGreaterThan(0);
  expect(kinetic + potential).toBeCloseTo(total, 4);
  const drift = await page.locator('#energy-drift').textContent();
  expect(drift).toMatch(/^[+-]\d+\.\d{4} %$/);
  expect(Math.abs(Number.parseFloat(drift ?? ''))).toBeLessThan(0.01);
  // No work done yet: no note.
  await expect(page.locator('#energy-note')).toBeHidden();
});

const NOTE = '#energy-note';

async function drift(page: import('@playwright/test').Page): Promise<number> {
  return Number.parseFloat((await page.locator('#energy-drift').textContent()) ?? '');
}

test("turning gravity is booked as work: the note says what W holds and the drift stays the integrator's", async ({ app, page }) => {
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await app.waitSimTime(1);
  await expect(page.locator(NOTE)).toBeHidden();
  await app.blur();
  await page.keyboard.press('ArrowRight');
  await expect(page.locator(NOTE)).toHaveAttribute('data-reason', 'work');
  await poll(async () => (await app.energy()).workGravityJ).not.toBe(0);
  await app.waitSimTime(1);
  expect(Math.abs(await drift(page))).toBeLessThan(0.01);
});

test('damping takes energy and the ledger books it: the energy falls, the drift does not', async ({ app, page }) => {
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await page.locator('#param-c_a').fill('0.002');
  const start = await app.energy();
  await app.waitSimTime(2);
  const later = await app.energy();
  expect(later.workDampingJ, 'damping did negative work').toBeLessThan(0);
  expect(start.initialJ - later.totalJ, 'the energy fell').toBeGreaterThan(0.001 * Math.abs(start.initialJ));
  expect(Math.abs(later.driftJ) / Math.abs(later.initialJ), "the drift stays the integrator's").toBeLessThan(1e-4);
  await poll(async () => Math.abs(await drift(page))).toBeLessThan(0.01);
  await expect(page.locator(NOTE), 'then it says what W holds').toHaveAttribute('data-reason', 'work', { timeout: 10_000 });
});

test('under tilt, gravity changes every frame and the drift still measures the integrator alone', async ({ app, page }) => {
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  // Sweep the phone's tilt for 3 s of simulated time: gravity turns every frame (low-pass).
  const start = (await app.state()).t;
  let k = 0;
  // The largest energy change on the way (the end alone can land near the start by chance).
  let moved = 0;
  for (;;) {
    const state = await app.state();
    moved = Math.max(moved, Math.abs(state.energy - SEED.energyJ) / SEED.energyJ);
    if (state.t >= start + 3) break;
    const angle = 0.6 * Math.sin(k++ / 4);
    await app.motion(9.81 * Math.sin(angle), 9.81 * Math.cos(angle), 0);
    await app.waitFrames(1);
  }
  await expect(page.locator('#gravity-source')).toHaveText('tilt');
  await expect(page.locator(NOTE)).toHaveAttribute('data-reason', 'work');
  // Energy itself moved a lot (the pendulum was driven), but not the drift.
  expect(moved, 'the tilt did work').toBeGreaterThan(0.01);
  await poll(async () => Math.abs(await drift(page))).toBeLessThan(0.01);
});

test('holding the pendulum is work too: no restart, the drift stays small; editing a constant starts over', async ({ app, page }) => {
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await app.waitSimTime(0.5);
  // Press on the outer end while paused (so the press lands on it), let time run while holding,
  // then drag it about: the hand does the work.
  await app.pause();
  const p = await app.points();
  await page.mouse.move(p.bEnd.x, p.bEnd.y);
  await page.mouse.down();
  await app.waitFrames(2);
  await app.blur();
  await page.keyboard.press(' ');
  await expect(page.locator('#btn-play')).toHaveText('Pause');
  const before = await app.energy();
  await page.mouse.move(p.bEnd.x + 30, p.bEnd.y - 20, { steps: 5 });
  await app.waitSimTime(0.5);
  await page.mouse.up();
  await app.waitSimTime(0.5);
  const after = await app.energy();
  expect(after.initialJ, 'the ledger did not restart').toBe(before.initialJ);
  expect(after.workHandJ, 'the hand did work').not.toBe(0);
  expect(Math.abs(after.driftJ) / Math.abs(after.initialJ)).toBeLessThan(1e-3);
  await expect(page.locator(NOTE)).toHaveAttribute('data-reason', 'work');

  await page.locator('#param-m_b').fill('0.12');
  await expect(page.locator(NOTE)).toHaveAttribute('data-reason', 'params');
  await app.waitSimTime(1);
  expect(Math.abs(await drift(page))).toBeLessThan(0.01);
});

test('the phase view: θb against θa by default, and ω against θ for either link', async ({ app, page }) => {
  const phase = page.locator('#plot-phase');
  await expect(phase.locator('.chart')).toHaveCount(1);
  await expect(phase).toHaveAttribute('data-pair', 'theta');
  await expect(phase.locator('.chart-legend')).toContainText('θb against θa');
  await poll(async () => Number(await phase.getAttribute('data-points'))).toBeGreaterThan(10);
  const select = page.locator('#phase-pair');
  await expect(phase).toHaveAttribute('aria-label', 'Phase view: θb (rad) against θa (rad)');
  for (const [value, label, xAxis, yAxis] of [
    ['a', 'ωa against θa', 'θa (rad)', 'ωa (rad/s)'],
    ['b', 'ωb against θb', 'θb (rad)', 'ωb (rad/s)'],
  ] as const) {
    const before = await phase.locator('canvas').screenshot();
    await select.selectOption(value);
    await expect(phase).toHaveAttribute('data-pair', value);
    await expect(phase.locator('.chart-legend')).toContainText(label);
    await expect(phase).toHaveAttribute('aria-label', `Phase view: ${yAxis} against ${xAxis}`);
    await poll(async () => (await phase.locator('canvas').screenshot()).equals(before)).toBe(false);
  }
  // Every pair's samples span the same 10 s window as the time plots.
  await app.waitSimTime(0.5);
  // Both are written by the same redraw: read them in one go.
  const counts = await page.evaluate(() => [
    document.getElementById('plot-phase')?.dataset['points'],
    document.getElementById('plots')?.dataset['samples'],
  ]);
  expect(Number(counts[0])).toBeGreaterThan(10);
  expect(counts[0]).toBe(counts[1]);
});

test('the plots fold away and stop updating when closed', async ({ app, page }) => {
  const plots = page.locator('#plots');
  await expect(page.locator('#plots .chart')).toHaveCount(3);
  await page.locator('#plots > summary').click();
  await expect(plots).not.toHaveAttribute('open', '');
  const frozen = await plots.getAttribute('data-t-max');
  await app.waitSimTime(1);
  expect(await plots.getAttribute('data-t-max')).toBe(frozen);
  await page.locator('#plots > summary').click();
  await poll(async () => Number(await plots.getAttribute('data-t-max'))).toBeGreaterThan(Number(frozen));
});
