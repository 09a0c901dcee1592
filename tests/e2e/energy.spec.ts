// Chaos by energy: the view opens from its panel and by its key, its curve arrives from the
// worker and reads as docs/chaos-by-energy.md reports (no chaos just above the minimum, mostly
// chaotic between the flip energies), a new threshold re-reads the same starts, bad input is
// refused by name with the last good curve kept, and the link carries its settings.
import type { Page } from '@playwright/test';
import { expect, test, ON_BOTH_BACKENDS } from './fixtures';
import type { ChaosByEnergyNow } from '../../web/src/modes/energy/test-api';

/** A short run: 32 starts per energy over 5 s (λ_c = 2·ln(T/τ)/T = 1.46 s⁻¹ for the seed). */
const SHORT = 'energy.samples=32&energy.duration=5';

function curve(page: Page): Promise<ChaosByEnergyNow | null> {
  return page.evaluate(() => window.twolinks.chaosByEnergy());
}

async function finished(page: Page): Promise<ChaosByEnergyNow> {
  await expect
    .poll(
      async () => {
        const now = await curve(page);
        return now !== null && now.startsDone === now.startsTotal;
      },
      { timeout: 120_000 },
    )
    .toBe(true);
  const now = await curve(page);
  if (now === null) throw new Error('the curve went away');
  return now;
}

const fractions = (now: ChaosByEnergyNow): number[] => now.points.map((p) => p.chaoticFraction);

test('chaos by energy opens from its panel, starts again for a new |g|, and leaves', async ({ open, page }) => {
  test.setTimeout(120_000);
  await open();
  await expect(page.locator('#key-help')).toContainText('E chaos by energy');
  await expect(page.locator('#energy-controls')).toBeHidden();
  await page.locator('#btn-mode-energy').click();
  await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('energy');
  await expect(page.locator('#btn-mode-energy')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#energy-controls')).toBeVisible();
  await expect(page.locator('#energy-view')).toBeVisible();
  // The coarse curve: every energy with a first batch of starts.
  await expect.poll(async () => (await curve(page))?.points.length ?? 0, { timeout: 60_000 }).toBe(24);
  const first = await curve(page);
  // A new |g| is a new well: a new run, its marks scaled with g (V_min = −0.3675 J at 9.8 m/s²).
  await page.locator('#param-g').fill('4.9');
  await expect.poll(async () => (await curve(page))?.runs, { timeout: 30_000 }).toBe((first?.runs ?? 0) + 1);
  expect((await curve(page))?.marks.minimumJ).toBeCloseTo(-0.3675 / 2, 9);
  await expect.poll(async () => (await curve(page))?.points.length ?? 0, { timeout: 60_000 }).toBe(24);
  await page.locator('#btn-mode-energy').click();
  await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('live');
  await expect(page.locator('#energy-view')).toBeHidden();
  expect(await curve(page)).toBeNull();
});

test(
  'the curve arrives, reads as the core reports, re-reads for a new threshold and refuses bad input',
  ON_BOTH_BACKENDS,
  async ({ open, page }) => {
    // 768 starts over 5 s each in the worker, beside SwiftShader drawing on the same two cores.
    test.setTimeout(240_000);
    await open({ path: `/#${SHORT}` });
    await page.keyboard.press('e');
    await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('energy');
    const now = await finished(page);

    // The marks: the seed's, from the energy bound (docs/chaos-by-energy.md).
    expect(now.marks.minimumJ).toBeCloseTo(-0.3675, 6);
    expect(now.marks.outerFlipJ).toBeCloseTo(-0.2205, 6);
    expect(now.marks.innerFlipJ).toBeCloseTo(0.2205, 6);
    expect(now.marks.maximumJ).toBeCloseTo(0.3675, 6);
    expect(now.durationSecs).toBe(5);
    expect(now.thresholdPerSec).toBe(now.defaultThresholdPerSec);
    expect(now.points).toHaveLength(24);
    expect(now.points[0]?.energyJ).toBeCloseTo(now.marks.minimumJ, 12);
    expect(now.points.at(-1)?.energyJ ?? 0).toBeGreaterThan(now.marks.maximumJ);
    for (const p of now.points) expect(p.samples).toBe(32);

    // Regular just above the minimum: none of 64 starts up to 0.064 J above it at T = 5 s, and
    // none up to 0.0675 J at T = 50 s in the docs; at most 2 of 32 allowed here.
    const low = now.points.filter((p) => p.energyJ - now.marks.minimumJ < 0.065);
    expect(low.length).toBeGreaterThanOrEqual(2);
    for (const p of low) expect(p.chaoticFraction).toBeLessThanOrEqual(2 / 32);
    // Mostly chaotic between the flip energies: 0.78–0.92 of 64 starts at T = 5 s (the CLI),
    // 0.84–0.96 in the docs; with 32 starts a point's standard error is about 0.07.
    const between = now.points.filter((p) => p.energyJ > now.marks.outerFlipJ + 0.05 && p.energyJ < now.marks.innerFlipJ);
    expect(between.length).toBeGreaterThanOrEqual(4);
    const mean = between.reduce((sum, p) => sum + p.chaoticFraction, 0) / between.length;
    expect(mean).toBeGreaterThan(0.6);
    for (const p of between) expect(p.chaoticFraction).toBeGreaterThan(0.4);
    for (const p of now.points) expect(p.standardError).toBeCloseTo(Math.sqrt((p.chaoticFraction * (1 - p.chaoticFraction)) / 32), 12);

    // A higher threshold re-reads the kept λ_T: fewer chaotic, no new run, no new starts.
    const threshold = page.locator('#energy-threshold');
    await threshold.fill('3');
    await threshold.press('Enter');
    await expect.poll(async () => (await curve(page))?.thresholdPerSec).toBe(3);
    const higher = await finished(page);
    expect(higher.runs).toBe(now.runs);
    expect(higher.startsDone).toBe(now.startsDone);
    for (const [k, p] of higher.points.entries()) expect(p.chaoticFraction).toBeLessThanOrEqual(fractions(now)[k] ?? 0);
    expect(fractions(higher)).not.toEqual(fractions(now));
    for (const [k, p] of higher.points.entries()) expect(p.meanLyapunovPerSec).toBe(now.points[k]?.meanLyapunovPerSec);

    // A bad threshold is refused by name; the curve keeps λ_c = 3.
    for (const bad of ['-1', 'abc']) {
      await threshold.fill(bad);
      await threshold.press('Enter');
      await expect(page.locator('#message')).toContainText('threshold');
      await expect(page.locator('#message')).toContainText('refused');
      await expect(threshold).toHaveAttribute('aria-invalid', 'true');
      const kept = await curve(page);
      expect(kept?.thresholdPerSec).toBe(3);
      expect(kept && fractions(kept)).toEqual(fractions(higher));
    }

    // An empty energy range is refused by its field, and the last good curve stays.
    const to = page.locator('#energy-to');
    await to.fill('-0.5');
    await to.press('Enter');
    await expect(page.locator('#message')).toContainText('energy to (-0.5 J) must be above energy from');
    await expect(to).toHaveAttribute('aria-invalid', 'true');
    const after = await curve(page);
    expect(after?.runs).toBe(now.runs);
    expect(after && fractions(after)).toEqual(fractions(higher));

    // The link keeps the settings under the mode's name.
    await threshold.fill('3');
    await threshold.press('Enter');
    await page.locator('#btn-share').click();
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toContain('mode=energy');
    expect(hash).toContain('energy.threshold=3');
    expect(hash).toContain('energy.samples=32');
    expect(hash).toContain('energy.duration=5');
    expect(hash).not.toContain('energy.to');
  },
);

test('a bad threshold in a link is refused by its key', async ({ open, page }) => {
  await open({ path: '/#mode=energy&energy.threshold=-2&energy.samples=8&energy.duration=1' });
  await expect(page.locator('#message')).toContainText('energy.threshold: must be a number ≥ 0 s⁻¹ (got -2)');
  await expect.poll(() => page.evaluate(() => window.twolinks.mode)).toBe('energy');
  const now = await finished(page);
  expect(now.thresholdPerSec).toBe(now.defaultThresholdPerSec);
});
