// The chaos map in a person's hand: a held phone's wobble (a degree or two of roll, a per cent
// of |g|) acts on every pixel's pendulum and the map keeps growing; a steady tilt gives the
// map `twolinks map --gravity` makes of it; a deliberate turn reshapes the running map; "hold"
// keeps the map's gravity while the phone moves. Both backends: the GPU map and the worker's.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect, poll, SEED, test, ON_BOTH_BACKENDS } from './fixtures';
import { cliFlips, mapNow, mapPixel, waitMapTime, type MapNow } from './map-helpers';

const SIZE = 32;

/**
 * Starts a hand-held stream of `devicemotion` in the page at 60 Hz: upright, rolled by
 * ±1.5° (two incommensurate sways and jitter) and |g| off by up to 1 %, as a phone in the hand.
 * Returns a function that stops it.
 */
async function startHandHeldStream(page: Page): Promise<() => Promise<void>> {
  await page.evaluate(() => {
    const started = performance.now();
    let seed = 12345;
    const jitter = (): number => {
      seed = (seed * 1103515245 + 12345) % 2 ** 31;
      return seed / 2 ** 31 - 0.5;
    };
    const timer = window.setInterval(() => {
      const t = (performance.now() - started) / 1000;
      const rollDeg = 1.0 * Math.sin(2 * Math.PI * 0.9 * t) + 0.4 * Math.sin(2 * Math.PI * 2.3 * t) + 0.2 * jitter();
      const g = 9.81 * (1 + 0.008 * Math.sin(2 * Math.PI * 0.6 * t) + 0.004 * jitter());
      const roll = (rollDeg * Math.PI) / 180;
      window.dispatchEvent(
        new DeviceMotionEvent('devicemotion', {
          accelerationIncludingGravity: { x: g * Math.sin(roll), y: g * Math.cos(roll), z: 0 },
          interval: 16,
        }),
      );
    }, 1000 / 60);
    (window as Window & { stopHandHeld?: () => void }).stopHandHeld = () => {
      window.clearInterval(timer);
    };
  });
  return async () => {
    await page.evaluate(() => (window as Window & { stopHandHeld?: () => void }).stopHandHeld?.());
  };
}

test.describe('the chaos map in the hand', ON_BOTH_BACKENDS, () => {
  test("a hand-held phone's wobble never restarts the map: its time grows all the while", async ({ open, page }) => {
    test.setTimeout(90_000);
    const app = await open({ path: `/#mode=map&map_size=${SIZE}` });
    await waitMapTime(page, 0.2);
    const stop = await startHandHeldStream(page);
    await expect.poll(() => app.source()).toBe('tilt');
    const seen: MapNow[] = [];
    const gravityX: number[] = [];
    const wallStart = Date.now();
    // 8 s of wobble, and at least a dozen samples however slowly a loaded machine answers.
    while (Date.now() - wallStart < 8_000 || seen.length <= 10) {
      const now = await mapNow(page);
      if (now !== null) seen.push(now);
      gravityX.push((await app.gravity()).x);
      await page.waitForTimeout(400);
    }
    await stop();
    expect(seen.length).toBeGreaterThan(10);
    for (let k = 1; k < seen.length; k++) {
      expect(seen[k]?.t ?? -1, `sample ${k}: map time went back (a restart)`).toBeGreaterThanOrEqual(seen[k - 1]?.t ?? 0);
    }
    const first = seen[0];
    const last = seen[seen.length - 1];
    if (first === undefined || last === undefined) throw new Error('no samples');
    // A 32² map keeps up with real time on both paths; half of it is plenty of margin.
    expect(last.t - first.t, 'map seconds over 8 s of wobble').toBeGreaterThan(2.5);
    expect(last.gravityMode).toBe('follow');
    expect(last.frame).toBe('down');
    expect(Math.max(...gravityX) - Math.min(...gravityX), 'gravity wobbled (m/s²)').toBeGreaterThan(0.1);
    await expect(page.locator('#map-readout')).toContainText('gravity follows tilt');
  });

  test('a steady 30° tilt, then "Restart map": early flips are those of `twolinks map --gravity`', async ({ open, page }) => {
    test.setTimeout(90_000);
    const app = await open({ path: `/#mode=map&map_size=${SIZE}` });
    await waitMapTime(page, 0.1);
    const roll = Math.PI / 6;
    await app.motion(9.81 * Math.sin(roll), 9.81 * Math.cos(roll), 0);
    // The filter settles on the tilt's gravity, |g| as chosen.
    await poll(async () => {
      const g = await app.gravity();
      return Math.abs(Math.atan2(g.x, -g.y)) - roll;
    }).toBeLessThan(1e-9);
    const g = await app.gravity();
    expect(Math.hypot(g.x, g.y)).toBeCloseTo(SEED.gMag, 6);
    await page.locator('#btn-map-restart').click();
    await poll(async () => (await mapNow(page))?.t ?? Infinity).toBeLessThan(0.3);
    const durationSecs = 0.8;
    await waitMapTime(page, durationSecs + 0.05);
    const reference = cliFlips(SIZE, durationSecs, `${g.x},${g.y}`);
    const early = [...reference.entries()].filter((entry): entry is [string, number] => entry[1] !== null && entry[1] < 0.6);
    expect(early.length, 'pixels that flip before 0.6 s').toBeGreaterThan(20);
    const sample = early.filter((_, k) => k % Math.ceil(early.length / 30) === 0);
    for (const [key, cliSecs] of sample) {
      const [i = 0, j = 0] = key.split(',').map(Number);
      const pixel = await mapPixel(page, i, j);
      expect(pixel.flipTimeSecs, `pixel (${i}, ${j}): twolinks map --gravity says ${cliSecs} s`).not.toBeNull();
      expect(Math.abs((pixel.flipTimeSecs ?? Infinity) - cliSecs), `pixel (${i}, ${j})`).toBeLessThan(0.01);
    }
  });

  test('a deliberate quarter turn reshapes the running map, without starting it over', async ({ open, page }) => {
    test.setTimeout(90_000);
    const app = await open({ path: `/#mode=map&map_size=${SIZE}` });
    await waitMapTime(page, 1.7);
    // Right edge down: gravity turns a quarter, so every pendulum is now 90° from its down.
    await app.motion(-9.81, 0, 0);
    const turnedAt = (await mapNow(page))?.t ?? Number.NaN;
    const after = await waitMapTime(page, turnedAt + 1.1);
    expect(after.t, 'the same map went on').toBeGreaterThan(turnedAt);
    // The flips of the second after the turn, in the page's CSV, against `twolinks map` under
    // the seed's gravity throughout: the turn brings many more over.
    const saved = page.waitForEvent('download');
    await page.locator('#btn-map-csv').click();
    const rows = readFileSync(await (await saved).path(), 'utf8')
      .trim()
      .split('\n')
      .slice(1);
    const inSecondAfter = (t: number | null): boolean => t !== null && t >= turnedAt && t < turnedAt + 1;
    const turned = rows.map((row) => row.split(',')[4] ?? '').filter((t) => t !== '' && inSecondAfter(Number(t))).length;
    const unturned = [...cliFlips(SIZE, turnedAt + 1.1).values()].filter(inSecondAfter).length;
    expect(turned, `flips in the second after the turn (${unturned} without it)`).toBeGreaterThan(2 * unturned + 10);
  });

  test('"hold" keeps the map\'s gravity while the phone tilts, and is carried by the link', async ({ open, page }) => {
    test.setTimeout(90_000);
    const app = await open({ path: `/#mode=map&map_size=${SIZE}&map_gravity=hold` });
    await expect(page.locator('#map-gravity')).toHaveValue('hold');
    await waitMapTime(page, 0.2);
    await app.motion(-9.81, 0, 0);
    await app.expectGravity({ x: 9.8, y: 0 }, 0.05);
    const durationSecs = 0.8;
    await waitMapTime(page, durationSecs + 0.05);
    expect((await mapNow(page))?.gravityMode).toBe('hold');
    await expect(page.locator('#map-readout')).toContainText('gravity held');
    // Still the seed's gravity's map: the tilt did not reach it.
    const reference = cliFlips(SIZE, durationSecs);
    const early = [...reference.entries()].filter((entry): entry is [string, number] => entry[1] !== null && entry[1] < 0.6);
    const sample = early.filter((_, k) => k % Math.ceil(early.length / 20) === 0);
    for (const [key, cliSecs] of sample) {
      const [i = 0, j = 0] = key.split(',').map(Number);
      const pixel = await mapPixel(page, i, j);
      expect(Math.abs((pixel.flipTimeSecs ?? Infinity) - cliSecs), `pixel (${i}, ${j})`).toBeLessThan(0.01);
    }
    // Back to "follow": the map starts over (a held map skipped what the energy bound ruled out).
    await page.locator('#map-gravity').selectOption('follow');
    await poll(async () => (await mapNow(page))?.gravityMode ?? null).toBe('follow');
    expect((await mapNow(page))?.t ?? Infinity).toBeLessThan(durationSecs);
  });

  test('a bad map_gravity in the link is refused by name, and the map follows the tilt', async ({ open, page }) => {
    await open({ path: `/#mode=map&map_size=${SIZE}&map_gravity=sideways` });
    await expect(page.locator('#message')).toContainText('map_gravity: must be follow or hold');
    await waitMapTime(page, 0.1);
    expect((await mapNow(page))?.gravityMode).toBe('follow');
  });
});
