// The chaos map coloured by the finite-time Lyapunov exponent λ_T: "Colour by" starts a map of
// that quantity (the tangent stepped beside every pixel's state, on the GPU in f32 or in the
// worker in f64), its pixels read λ_T through mapPixel, starts near rest part slowly and those
// in the chaotic band fast, the link carries the choice, and the CSV adds `lyapunov_per_s`
// as `twolinks map --quantity lyapunov` does. The agreement with the CLI's numbers is the
// physics crate's and the render crate's tests (f64 lanes to 1e-4, the GPU's f32 to 5 %).
import { readFileSync } from 'node:fs';
import { expect, ON_BOTH_BACKENDS, poll, test } from './fixtures';
import { mapNow, waitMapTime } from './map-helpers';

const SIZE = 32;

/** λ_T of pixel (i, j) now, s⁻¹ (null: none yet). */
function lambdaAt(page: import('@playwright/test').Page, i: number, j: number): Promise<number | null> {
  return page.evaluate(async ([i, j]) => (await window.twolinks.mapPixel(i, j)).lyapunovPerSec, [i, j] as const);
}

test(
  'colour by λ_T: a Lyapunov map, slow near rest and fast in the chaotic band, kept by the link and the CSV',
  ON_BOTH_BACKENDS,
  async ({ open, page }) => {
    test.setTimeout(120_000);
    await open({ path: `/#mode=map&map.size=${SIZE}` });
    await waitMapTime(page, 0.05);
    await page.locator('#map-colouring').selectOption('lyapunov');
    await poll(async () => (await mapNow(page))?.quantity).toBe('lyapunov');
    await expect(page.locator('#map-readout')).toContainText('λ_T, ');
    await waitMapTime(page, 2);
    // Column 16 is φa₀ ≈ 6° from down, row 16 likewise: near rest. Row and column 26 are ≈ 118°:
    // in the band where the seed's links tumble.
    const nearRest = await lambdaAt(page, 16, 16);
    const inBand = await lambdaAt(page, 26, 26);
    expect(nearRest).not.toBeNull();
    expect(inBand).not.toBeNull();
    test.info().annotations.push({ type: 'λ_T (s⁻¹)', description: JSON.stringify({ nearRest, inBand, t: (await mapNow(page))?.t }) });
    expect(nearRest ?? Infinity).toBeLessThan(1);
    expect(inBand ?? 0).toBeGreaterThan(1);
    expect(inBand ?? 0).toBeGreaterThan(2 * (nearRest ?? Infinity));

    await page.locator('#btn-share').click();
    expect(await page.evaluate(() => location.hash)).toContain('map.quantity=lyapunov');

    const download = page.waitForEvent('download');
    await page.locator('#btn-map-csv').click();
    const path = await (await download).path();
    const [header, ...rows] = readFileSync(path, 'utf8').trim().split('\n');
    expect(header).toBe('i,j,theta_a0,theta_b0,flip_time,lyapunov_per_s');
    expect(rows).toHaveLength(SIZE * SIZE);
    const lambdas = rows.map((row) => Number(row.split(',')[5]));
    expect(lambdas.every((lambda) => Number.isFinite(lambda))).toBe(true);

    // Back to the flip time: a flip map again.
    await page.locator('#map-colouring').selectOption('flip');
    await poll(async () => (await mapNow(page))?.quantity).toBe('flip');
    expect(await page.evaluate(async () => (await window.twolinks.mapPixel(16, 16)).lyapunovPerSec)).toBeNull();
  },
);

test('a link straight to the Lyapunov map opens it, and it runs with its colour bar', ON_BOTH_BACKENDS, async ({ open, page }) => {
  test.setTimeout(120_000);
  await open({ path: `/#mode=map&map.size=${SIZE}&map.quantity=lyapunov` });
  await waitMapTime(page, 1);
  expect(await page.evaluate(() => window.twolinks.mode)).toBe('map');
  expect((await mapNow(page))?.quantity).toBe('lyapunov');
  await expect(page.locator('#map-readout')).toContainText('λ_T, ');
  expect(await lambdaAt(page, 26, 26)).not.toBeNull();
});
