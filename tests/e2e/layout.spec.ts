// Layout: "Invert tilt axes" is a switch drawn by the page's own CSS (the same on every engine,
// not the engine's checkbox), keyboard operable, a ≥ 44 px target; the plots are legible on a
// wide screen (the open plots widen the panel) and their time axis spans the data so far, up to
// 10 s, rather than a 10 s axis that is mostly empty at the start.
import { decodePng } from './png';
import { SEED, expect, poll, test } from './fixtures';

test.describe('the "Invert tilt axes" switch', () => {
  test('a styled checkbox with role="switch": 44 px target, its own track and knob', async ({ app, page }) => {
    const toggle = page.locator('#invert-axes');
    await expect(page.getByRole('switch', { name: 'Invert tilt axes' })).toHaveCount(1);
    await expect(toggle).toHaveAttribute('type', 'checkbox');
    const style = await toggle.evaluate((element) => {
      const s = getComputedStyle(element);
      const r = element.getBoundingClientRect();
      return { appearance: s.appearance, width: r.width, height: r.height, image: s.backgroundImage };
    });
    expect(style.appearance).toBe('none'); // drawn by the page, not the engine
    expect(style.width).toBeGreaterThanOrEqual(44);
    expect(style.height).toBeGreaterThanOrEqual(44);
    expect(style.image).toContain('radial-gradient');
    await app.waitFrames(1);

    // The knob (the lightest pixels) is on the left when off, on the right when on, and the
    // track changes colour.
    const knob = async (): Promise<{ knobX: number; track: number[] }> => {
      await page.waitForTimeout(250); // the 0.15 s slide
      const image = decodePng(await toggle.screenshot());
      let sum = 0;
      let count = 0;
      for (let y = 0; y < image.height; y++) {
        for (let x = 0; x < image.width; x++) {
          const i = 4 * (y * image.width + x);
          const r = image.rgba[i] ?? 0;
          const g = image.rgba[i + 1] ?? 0;
          const b = image.rgba[i + 2] ?? 0;
          if (r > 200 && g > 200 && b > 200) {
            sum += x;
            count += 1;
          }
        }
      }
      // The track's colour just inside its right end, on the middle row (away from the knob when off).
      const mid = Math.floor(image.height / 2);
      const edge = 4 * (mid * image.width + (image.width - 10));
      expect(count, 'a light knob is drawn').toBeGreaterThan(50);
      return { knobX: sum / count / image.width, track: [image.rgba[edge] ?? 0, image.rgba[edge + 1] ?? 0, image.rgba[edge + 2] ?? 0] };
    };
    const off = await knob();
    expect(off.knobX).toBeLessThan(0.5);
    await toggle.check();
    const on = await knob();
    expect(on.knobX).toBeGreaterThan(0.5);
    expect(on.track).not.toEqual(off.track);
    await toggle.uncheck();
  });

  test('keyboard: Space toggles it and flips tilt; the label toggles it too', async ({ app, page }) => {
    await app.motion(0, 9.81, 0);
    await expect(page.locator('#gravity-source')).toHaveText('tilt');
    await app.expectGravity({ x: 0, y: -SEED.gMag });
    const toggle = page.getByRole('switch', { name: 'Invert tilt axes' });
    await toggle.focus();
    await page.keyboard.press('Space');
    await expect(toggle).toBeChecked();
    await expect(toggle).toHaveJSProperty('checked', true);
    await app.expectGravity({ x: 0, y: SEED.gMag });
    await page.keyboard.press('Space');
    await expect(toggle).not.toBeChecked();
    await app.expectGravity({ x: 0, y: -SEED.gMag });
    await page.locator('label[for="invert-axes"]').click();
    await expect(toggle).toBeChecked();
    await app.expectGravity({ x: 0, y: SEED.gMag });
  });
});

test.describe('the plots', () => {
  test('the time axis spans the data so far, up to 10 s', async ({ app, page }) => {
    const plots = page.locator('#plots');
    await app.waitFrames(1);
    await expect(page.locator('#plots .chart')).toHaveCount(3);
    const axis = async (): Promise<{ min: number; max: number; tMax: number }> =>
      page.evaluate(() => {
        const d = document.getElementById('plots')?.dataset ?? {};
        return { min: Number(d['axisMin']), max: Number(d['axisMax']), tMax: Number(d['tMax']) };
      });
    await poll(async () => (await axis()).tMax).toBeGreaterThan(1);
    const early = await axis();
    // Early on: the axis ends at the newest sample (or half a second), not at 10 s.
    expect(early.min).toBeLessThan(0.5);
    expect(early.max).toBeLessThan(early.tMax + 0.6);
    expect(early.max - early.min).toBeLessThan(5);
    await expect(plots).toHaveAttribute('data-samples', /\d+/);
  });

  test('on a wide screen the open plots widen the panel; folding them gives the room back', async ({ app, page }) => {
    await expect(page.locator('#plots .chart')).toHaveCount(3);
    const width = async (): Promise<{ panel: number; chart: number; canvas: number }> =>
      page.evaluate(() => ({
        panel: document.getElementById('panel')?.getBoundingClientRect().width ?? NaN,
        chart: Number(document.getElementById('plots')?.dataset['chartWidth']),
        canvas: document.getElementById('canvas')?.getBoundingClientRect().width ?? NaN,
      }));
    const narrow = await width();
    await page.setViewportSize({ width: 1600, height: 900 });
    await poll(async () => (await width()).panel).toBeGreaterThan(narrow.panel + 100);
    await poll(async () => (await width()).chart).toBeGreaterThan(narrow.chart + 100);
    const wide = await width();
    expect(wide.canvas, 'the canvas keeps most of the screen').toBeGreaterThan(wide.panel);
    // The chart drew at its new size.
    const box = await page.locator('#plot-angles canvas').boundingBox();
    expect(box?.width ?? 0).toBeGreaterThan(narrow.chart + 50);
    await page.locator('#plots > summary').click();
    await poll(async () => (await width()).panel).toBeLessThan(wide.panel - 100);
    await app.waitFrames(2);
  });
});
