// The chaos map reads at a glance: its legend (degree ticks on both axes, the colour bar with
// tick labels in seconds, "not yet" and "never") sits beside the map's pixels, on a desktop and
// on a phone; the log colour scale spreads ten seconds of flips over the whole bar; "PNG" and
// "CSV" save the map as shown, the CSV in `twolinks map`'s columns.
import { readFileSync } from 'node:fs';
import { expect, RUST, test, ON_BOTH_BACKENDS, type TwoLinks } from './fixtures';
import { readLegendInk, settledLegendInk, type LegendInk } from './legend-ink';
import { decodePng } from './png';
import { waitMapTime } from './map-helpers';

const SIZE = 32;

/** The legend as it settles (see `settledLegendInk`). */
function legendInk(app: TwoLinks): Promise<LegendInk> {
  return settledLegendInk(
    () => app.page.evaluate(readLegendInk),
    () => app.waitFrames(2),
  );
}

/** Where on the colour bar (0..1) a flip time sits: Rust's log scale, from tMinSecs to tMaxSecs. */
function barFraction(t: number): number {
  const { tMinSecs, tMaxSecs } = RUST.map;
  return Math.min(1, Math.max(0, Math.log(t / tMinSecs) / Math.log(tMaxSecs / tMinSecs)));
}

for (const viewport of [
  { name: 'desktop', width: 900, height: 520, isMobile: false },
  { name: 'phone', width: 390, height: 844, isMobile: true },
]) {
  test.describe(`the chaos map's legend on a ${viewport.name}`, ON_BOTH_BACKENDS, () => {
    test.use({ viewport: { width: viewport.width, height: viewport.height }, isMobile: viewport.isMobile, hasTouch: viewport.isMobile });

    test('axes and a colour bar beside the map, none over it; the map is not one colour', async ({ open, page }) => {
      const app = await open({ path: `/#mode=map&map_size=${SIZE}` });
      await waitMapTime(page, 1);
      const ink = await legendInk(app);
      expect(ink.leftAxis, 'θb ticks and labels left of the map').toBeGreaterThan(40);
      expect(ink.bottomAxis, 'θa ticks and labels under the map').toBeGreaterThan(40);
      expect(ink.strip, 'the colour bar, its labels and swatches').toBeGreaterThan(400);
      expect(ink.insideMap, "nothing over the map's pixels").toBe(0);
      const stats = await app.canvasStats();
      expect(stats.distinctColours, 'the map in many colours').toBeGreaterThan(20);
      await page.screenshot({ path: test.info().outputPath(`map-${viewport.name}.png`) });
      // The second colouring has its own key (on a phone, the panel opens first).
      if (viewport.isMobile) await page.locator('#panel > summary').click();
      await page.locator('#map-colouring').selectOption('angles');
      await expect.poll(async () => (await legendInk(app)).strip).toBeGreaterThan(400);
      await page.screenshot({ path: test.info().outputPath(`map-angles-${viewport.name}.png`) });
    });
  });
}

test.describe('the chaos map, kept', () => {
  test(
    'after 10 s at the seed gravity the flips spread over the colour bar: no tenth holds 40 % of them',
    ON_BOTH_BACKENDS,
    async ({ open, page }) => {
      test.setTimeout(120_000);
      await open({ path: `/#mode=map&map_size=${SIZE}` });
      await waitMapTime(page, 10);
      const saved = page.waitForEvent('download');
      await page.locator('#btn-map-csv').click();
      const download = await saved;
      expect(download.suggestedFilename()).toMatch(/^twolinks-map-32-t\d+\.\d\ds\.csv$/);
      const path = await download.path();
      const [header, ...rows] = readFileSync(path, 'utf8').trim().split('\n');
      expect(header).toBe('i,j,theta_a0,theta_b0,flip_time');
      expect(rows.length).toBe(SIZE * SIZE);
      const flips = rows
        .map((row) => row.split(',')[4] ?? '')
        .filter((t) => t !== '')
        .map(Number);
      expect(flips.length, 'flipped pixels').toBeGreaterThan(SIZE * SIZE * 0.3);
      const tenths = Array.from({ length: 10 }, (_, k) => flips.filter((t) => Math.min(9, Math.floor(barFraction(t) * 10)) === k).length);
      const shares = tenths.map((n) => n / flips.length);
      expect(Math.max(...shares), `shares of the flips per tenth of the bar: ${shares.map((s) => s.toFixed(2)).join(' ')}`).toBeLessThan(
        0.4,
      );
      // Row (i, j) starts as `twolinks map`'s grid says: from the seed's down, −π/2.
      const [i, j, a, b] = (rows[3 * SIZE + 5] ?? '').split(',').map(Number);
      expect([i, j]).toEqual([5, 3]);
      const down = Math.atan2(RUST.seedParams.g_y, RUST.seedParams.g_x);
      expect(a).toBeCloseTo(down - Math.PI + (5.5 * 2 * Math.PI) / SIZE, 12);
      expect(b).toBeCloseTo(down - Math.PI + (3.5 * 2 * Math.PI) / SIZE, 12);
    },
  );

  test('"PNG" saves the map as shown with its legend around it', ON_BOTH_BACKENDS, async ({ open, page }) => {
    await open({ path: `/#mode=map&map_size=${SIZE}` });
    await waitMapTime(page, 1);
    const saved = page.waitForEvent('download');
    await page.locator('#btn-map-png').click();
    const download = await saved;
    expect(download.suggestedFilename()).toMatch(/^twolinks-map-32-t\d+\.\d\ds\.png$/);
    const image = decodePng(readFileSync(await download.path()));
    // Each of the 32 cells a block of 16 px (512 px), with room for the axes and the bar.
    expect(image.width).toBeGreaterThan(512);
    expect(image.height).toBeGreaterThan(512);
    const light = (x0: number, y0: number, w: number, h: number): number => {
      let n = 0;
      for (let y = y0; y < y0 + h; y++) {
        for (let x = x0; x < x0 + w; x++) {
          const k = 4 * (y * image.width + x);
          if ((image.rgba[k] ?? 0) > 150 && (image.rgba[k + 1] ?? 0) > 150 && (image.rgba[k + 2] ?? 0) > 150) n += 1;
        }
      }
      return n;
    };
    expect(light(0, 0, 40, image.height), 'θb labels at the left').toBeGreaterThan(30);
    expect(light(0, image.height - 40, image.width, 40), 'θa labels at the bottom').toBeGreaterThan(30);
    await expect(page.locator('#message')).toHaveAttribute('data-reason', 'map-saved');
  });
});
