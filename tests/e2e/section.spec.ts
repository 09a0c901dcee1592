// The Poincaré section view: opened from its panel and from a chaos-map pixel, at an energy from
// the field or the live pendulum; its points arrive, each at the energy; a click adds an orbit
// that opens live with its rates; a bad energy is refused by the field's name and the last good
// section stays.
import type { Page } from '@playwright/test';
import { decodePng } from './png';
import { expect, poll, test, ON_BOTH_BACKENDS, RUST } from './fixtures';
import { mapNow, mapPixel, waitMapTime } from './map-helpers';

/** Small sections, so a test sees them fill on software rendering. */
const SMALL = 'section.orbits=12&section.crossings=25';
/** The relative energy error every point must be within, of the potential well's depth. */
const ENERGY_RELATIVE = 1e-6;
/** The plot's ground (the CLI figure's, SECTION_GROUND_SRGB). */
const GROUND = [246, 246, 248] as const;

type SectionNow = NonNullable<ReturnType<Window['twolinks']['section']>>;

function sectionNow(page: Page): Promise<SectionNow | null> {
  return page.evaluate(() => window.twolinks.section());
}

/** The section once it holds at least `points` points in all. */
async function waitPoints(page: Page, points: number): Promise<SectionNow> {
  await poll(
    async () => {
      const now = await sectionNow(page);
      return now === null ? 0 : now.orbits.reduce((sum, orbit) => sum + orbit.points.length, 0);
    },
    { timeout: 60_000, message: `the section reaches ${points} points` },
  ).toBeGreaterThanOrEqual(points);
  const now = await sectionNow(page);
  if (now === null) throw new Error('the section stopped showing');
  return now;
}

/** Every point's located state is at the section's energy, to ENERGY_RELATIVE of the well's depth. */
function expectAtEnergy(section: SectionNow): void {
  const worst = Math.max(
    ...section.orbits.flatMap((orbit) => orbit.energiesJ.map((e) => Math.abs(e - section.energyJ) / section.energyScaleJ)),
  );
  expect(worst, 'the largest relative energy error of a point').toBeLessThan(ENERGY_RELATIVE);
  for (const orbit of section.orbits) {
    expect(orbit.energiesJ.length).toBe(orbit.points.length);
    for (const [thetaB = NaN, pB = NaN] of orbit.points) {
      expect(Math.abs(thetaB)).toBeLessThanOrEqual(Math.PI);
      expect(Number.isFinite(pB)).toBe(true);
    }
  }
}

/** The share of the plot's pixels that are points (neither its ground nor the boundary's grey). */
async function pointShare(page: Page, section: SectionNow): Promise<number> {
  const box = await page.locator('#canvas').boundingBox();
  if (box === null) throw new Error('no canvas');
  const { leftCss, topCss, sideCss } = section.square;
  const png = await page.screenshot({ clip: { x: box.x + leftCss + 2, y: box.y + topCss + 2, width: sideCss - 4, height: sideCss - 4 } });
  const image = decodePng(png);
  let points = 0;
  for (let k = 0; k < image.width * image.height; k++) {
    const [r = 0, g = 0, b = 0] = image.rgba.slice(4 * k, 4 * k + 3);
    const grey = Math.abs(r - g) < 12 && Math.abs(g - b) < 16;
    if (!grey && Math.abs(r - GROUND[0]) + Math.abs(g - GROUND[1]) + Math.abs(b - GROUND[2]) > 40) points++;
  }
  return points / (image.width * image.height);
}

/** The page point of a section point (θb rad from down, p_b J·s). */
async function plotPoint(page: Page, section: SectionNow, thetaBRad: number, pB: number): Promise<{ x: number; y: number }> {
  const box = await page.locator('#canvas').boundingBox();
  if (box === null) throw new Error('no canvas');
  const [t0 = 0, t1 = 0, p0 = 0, p1 = 0] = section.window;
  const { leftCss, topCss, sideCss } = section.square;
  return { x: box.x + leftCss + ((thetaBRad - t0) / (t1 - t0)) * sideCss, y: box.y + topCss + ((p1 - pB) / (p1 - p0)) * sideCss };
}

async function setEnergy(page: Page, text: string): Promise<void> {
  const field = page.locator('#section-energy');
  await field.fill(text);
  await field.press('Tab');
}

test(
  'the section opens from its panel at the field’s energy, and its points arrive on the energy, drawn',
  ON_BOTH_BACKENDS,
  async ({ open, page }) => {
    await open({ path: `/#${SMALL}` });
    await page.locator('#btn-mode-section').click();
    await expect(page.locator('#section-controls')).toBeVisible();
    await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('section');
    await setEnergy(page, '-0.25');
    await poll(async () => (await sectionNow(page))?.energyJ).toBe(-0.25);
    const first = await waitPoints(page, 12);
    expect(first.orbits).toHaveLength(12);
    // Seeds inside the region the energy allows: |p_b| within the window.
    for (const orbit of first.orbits) expect(Math.abs(orbit.seed[1] ?? Infinity)).toBeLessThan(first.window[3] ?? 0);
    const later = await waitPoints(page, 12 * 25);
    expect(later.done).toBe(true);
    expectAtEnergy(later);
    expect(later.orbits.every((orbit) => orbit.points.length === 25 && orbit.lyapunovPerSec !== null)).toBe(true);
    // The points are drawn, coloured: the read-out states the energy.
    await poll(() => pointShare(page, later), { message: 'coloured points in the plot' }).toBeGreaterThan(0.002);
    await expect(page.locator('#section-readout')).toContainText('E = −0.2500 J');
    await expect(page.locator('#status-mode')).toContainText('E = −0.2500 J');
  },
);

test('the live pendulum’s energy is the section’s: when it opens, and from its button', async ({ open, page }) => {
  await open({ path: `/#${SMALL}` });
  await page.keyboard.press('s');
  const opened = await waitPoints(page, 1);
  const live = await page.evaluate(() => window.twolinks.energy().totalJ);
  expect(Math.abs(opened.energyJ - live) / opened.energyScaleJ).toBeLessThan(ENERGY_RELATIVE);
  await setEnergy(page, '-0.3');
  await poll(async () => (await sectionNow(page))?.energyJ).toBe(-0.3);
  await page.locator('#btn-section-live-energy').click();
  await poll(async () => (await sectionNow(page))?.energyJ).not.toBe(-0.3);
  const again = await waitPoints(page, 12);
  expect(Math.abs(again.energyJ - live) / again.energyScaleJ).toBeLessThan(ENERGY_RELATIVE);
  expectAtEnergy(again);
});

test('a chaos-map pixel offers a section at its start’s energy', async ({ open, page }) => {
  const size = 32;
  await open({ path: `/#mode=map&map.size=${size}&${SMALL}` });
  await waitMapTime(page, 0.3);
  const button = page.locator('#btn-map-section');
  await expect(button).toBeDisabled();
  const [i, j] = [20, 9];
  const pixel = await mapPixel(page, i, j);
  const map = await mapNow(page);
  const box = await page.locator('#canvas').boundingBox();
  if (map === null || box === null) throw new Error('no map');
  const { leftCss, topCss, sideCss } = map.square;
  await page.mouse.move(box.x + leftCss + ((i + 0.5) / size) * sideCss, box.y + topCss + (1 - (j + 0.5) / size) * sideCss);
  await expect(page.locator('#map-inset')).toBeVisible();
  await expect(button).toBeEnabled();
  // The start at rest: all of its energy is potential.
  const p = RUST.seedParams;
  const g = Math.hypot(p.g_x, p.g_y);
  const startJ = g * (p.m_a * p.x_a + p.m_b * p.x_p) * Math.sin(pixel.thetaA0) + g * p.m_b * p.x_b * Math.sin(pixel.thetaB0);
  await expect(button).toHaveText(`Section at ${startJ.toFixed(4).replace('-', '−')} J`);
  await button.click();
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('section');
  const section = await waitPoints(page, 12);
  expect(Math.abs(section.energyJ - startJ)).toBeLessThan(1e-12);
  expectAtEnergy(section);
});

test('a click on the section adds an orbit from that point, and it swings live with its rates', async ({ open, page }) => {
  await open({ path: `/#mode=section&section.energy=-0.25&${SMALL}` });
  const before = await waitPoints(page, 12);
  // A point inside the region: θb 20°, p_b a fifth of the way up.
  const thetaB = (20 * Math.PI) / 180;
  const pB = 0.2 * (before.window[3] ?? 0);
  const at = await plotPoint(page, before, thetaB, pB);
  await page.mouse.click(at.x, at.y);
  await expect(page.locator('#message')).toHaveAttribute('data-reason', 'section-orbit-added');
  await poll(async () => (await sectionNow(page))?.orbits.length).toBe(13);
  await poll(async () => (await sectionNow(page))?.orbits[12]?.points.length ?? 0, { timeout: 60_000 }).toBeGreaterThanOrEqual(3);
  const section = await sectionNow(page);
  if (section === null) throw new Error('the section stopped showing');
  const orbit = section.orbits[12];
  // Its seed is where the click was, to a pixel of the plot.
  const [t0 = 0, t1 = 0] = section.window;
  const pixelRad = (t1 - t0) / section.square.sideCss;
  expect(Math.abs((orbit?.seed[0] ?? NaN) - thetaB)).toBeLessThan(2 * pixelRad);
  expectAtEnergy(section);
  // Paused, so the live view holds the start it was given.
  await page.locator('#btn-play').click();
  await expect(page.locator('#btn-play')).toHaveText('Play');
  await page.locator('#message button', { hasText: 'Swing it live' }).click();
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('live');
  const state = await page.evaluate(() => window.twolinks.state());
  // On the section: link A straight down (gravity is down), swinging forward, at the energy.
  expect(state.t).toBe(0);
  const down = -Math.PI / 2;
  expect(Math.abs(Math.atan2(Math.sin(state.thetaA - down), Math.cos(state.thetaA - down)))).toBeLessThan(1e-12);
  expect(Math.abs(Math.atan2(Math.sin(state.thetaB - down - thetaB), Math.cos(state.thetaB - down - thetaB)))).toBeLessThan(2 * pixelRad);
  expect(state.omegaA).toBeGreaterThan(0);
  expect(Math.abs(state.energy - -0.25) / section.energyScaleJ).toBeLessThan(ENERGY_RELATIVE);
});

test('a bad energy is refused by the field’s name, and the last good section stays', async ({ open, page }) => {
  await open({ path: `/#mode=section&section.energy=-0.25&${SMALL}` });
  const good = await waitPoints(page, 24);
  const field = page.locator('#section-energy');
  const message = page.locator('#message');
  for (const [text, why] of [
    ['-1', 'must be above'],
    ['joules', 'not a number'],
  ] as const) {
    await setEnergy(page, text);
    await expect(message).toContainText('Energy (J)');
    await expect(message).toContainText(why);
    await expect(field).toHaveAttribute('aria-invalid', 'true');
    const after = await sectionNow(page);
    expect(after?.energyJ).toBe(-0.25);
    expect(after?.orbits.reduce((sum, orbit) => sum + orbit.points.length, 0)).toBeGreaterThanOrEqual(
      good.orbits.reduce((sum, orbit) => sum + orbit.points.length, 0),
    );
    // The field shows the energy in use again (a frame later, on a loaded machine) before the next try.
    await expect(field).toHaveValue('-0.25');
  }
});

test('leaving the section for the live view and coming back keeps its orbits and points', async ({ open, page }) => {
  await open({ path: `/#${SMALL}` });
  await page.locator('#btn-mode-section').click();
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('section');
  await setEnergy(page, '-0.25');
  const before = await waitPoints(page, 24);
  await page.locator('#btn-mode-section').click();
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('live');
  await page.locator('#btn-mode-section').click();
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe('section');
  const back = await sectionNow(page);
  expect(back?.energyJ).toBe(-0.25);
  // The same orbits, each with at least the points it had: carried on, not started again.
  expect(back?.orbits.map((orbit) => orbit.seed)).toEqual(before.orbits.map((orbit) => orbit.seed));
  back?.orbits.forEach((orbit, k) => expect(orbit.points.length).toBeGreaterThanOrEqual(before.orbits[k]?.points.length ?? Infinity));
  const done = await waitPoints(page, 12 * 25);
  expect(done.done).toBe(true);
  expectAtEnergy(done);
});
