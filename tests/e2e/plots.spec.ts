// Issue 4 §1: live plots. The panel is there (open on the desktop layout), has two uPlot charts
// whose time window moves on, the energy drift read-out is near zero under constant gravity,
// and turning gravity restarts the baseline with a note.
import { expect, poll, test } from './fixtures';

test('the plots panel shows two live uPlot charts and an honest energy drift', async ({ app, page }) => {
  const plots = page.locator('#plots');
  await expect(plots).toBeVisible();
  await expect(plots).toHaveAttribute('open', '');
  await expect(page.locator('#plots .uplot')).toHaveCount(2);
  await expect(page.locator('#plots .uplot canvas')).toHaveCount(2);
  await expect(page.locator('#plot-angles .u-legend')).toContainText('θa');
  await expect(page.locator('#plot-angles .u-legend')).toContainText('θb');
  await expect(page.locator('#plot-rates .u-legend')).toContainText('ωa');
  await expect(page.locator('#plot-rates .u-legend')).toContainText('ωb');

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
    ['total', 'kinetic', 'potential'].map((name) =>
      Number.parseFloat(document.getElementById(`energy-${name}`)?.textContent ?? ''),
    ),
  );
  const [total = NaN, kinetic = NaN, potential = NaN] = readout;
  expect(total).toBeCloseTo(s.energy, 2);
  expect(kinetic).toBeGreaterThan(0);
  expect(kinetic + potential).toBeCloseTo(total, 4);
  const drift = await page.locator('#energy-drift').textContent();
  expect(drift).toMatch(/^[+-]\d+\.\d{4} %$/);
  expect(Math.abs(Number.parseFloat(drift ?? ''))).toBeLessThan(0.01);
  await expect(page.locator('#energy-baseline-note')).toBeHidden();
});

test('turning gravity restarts the energy baseline and says so', async ({ app, page }) => {
  await expect(page.locator('#plots .uplot')).toHaveCount(2);
  await app.waitSimTime(1);
  await expect(page.locator('#energy-baseline-note')).toBeHidden();
  await app.blur();
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('#energy-baseline-note')).toBeVisible();
  await expect(page.locator('#energy-baseline-note')).toHaveText('baseline restarted: gravity changed');
  await app.waitSimTime(1);
  const drift = Number.parseFloat((await page.locator('#energy-drift').textContent()) ?? '');
  expect(Math.abs(drift)).toBeLessThan(0.01);
});

test('the plots fold away and stop updating when closed', async ({ app, page }) => {
  const plots = page.locator('#plots');
  await expect(page.locator('#plots .uplot')).toHaveCount(2);
  await page.locator('#plots > summary').click();
  await expect(plots).not.toHaveAttribute('open', '');
  const frozen = await plots.getAttribute('data-t-max');
  await app.waitSimTime(1);
  expect(await plots.getAttribute('data-t-max')).toBe(frozen);
  await page.locator('#plots > summary').click();
  await poll(async () => Number(await plots.getAttribute('data-t-max'))).toBeGreaterThan(Number(frozen));
});
