// The icon picture, in the page: the icon view draws the seed notebook's last
// figure for this run (starfield, pale yellow inner path, the moon's shadow at the pivot, the
// outer path in rainbow colours growing with time), "PNG 512" and "PNG 1024" save it as real
// PNGs (the same picture `twolinks icon` renders natively for the app's own icons), the run's
// length can be chosen and a bad one is refused by name, and steering gravity reshapes it. The
// view comes in a chunk after the first frame: a switch to it waits for it, and without it the
// page runs on live.
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { RUST, expect, openApp, poll, test, type TwoLinks, ON_BOTH_BACKENDS } from './fixtures';
import { HUE_SECTORS, colourStats, decodePng, type Image, type Rect } from './png';

/** The seed's colours (crates/render/src/icon/mod.rs), 0–255. */
const INNER_PATH = [252, 229, 112] as const;
const MOON_SHADOW = [0.03 * 255, 0.07 * 255, 0.05 * 255] as const;

function pixel(image: Image, x: number, y: number): [number, number, number] {
  const i = (Math.round(y) * image.width + Math.round(x)) * 4;
  return [image.rgba[i] ?? NaN, image.rgba[i + 1] ?? NaN, image.rgba[i + 2] ?? NaN];
}

function near(colour: readonly number[], target: readonly number[], tolerance: number): boolean {
  return colour.every((c, i) => Math.abs(c - (target[i] ?? NaN)) <= tolerance);
}

/** Pixels within `tolerance` of `target`. */
function count(image: Image, target: readonly number[], tolerance: number): number {
  let n = 0;
  for (let i = 0; i < image.width * image.height; i++) {
    if (near([image.rgba[4 * i] ?? 0, image.rgba[4 * i + 1] ?? 0, image.rgba[4 * i + 2] ?? 0], target, tolerance)) n++;
  }
  return n;
}

/** What makes a picture the seed's icon: checked on the canvas and on the exported files. */
function expectSeedIcon(image: Image, pivot: { x: number; y: number }, side: number, overlays: Rect[] = []): void {
  const stats = colourStats(image, overlays);
  expect(stats.darkFraction, 'a dark sky and the dark disk: most of the picture').toBeGreaterThan(0.6);
  expect(stats.brightGrey, 'stars').toBeGreaterThan(20);
  // The moon's shadow: a disk of about 0.2 m around the pivot (a quarter of the square's side);
  // its lower half is clear of markers (y down, fractions of the side).
  for (const [dx, dy] of [
    [0, 0],
    [0, 0.12],
    [-0.1, 0.08],
    [0.1, 0.08],
  ] as const) {
    const at = pixel(image, pivot.x + dx * side, pivot.y + dy * side);
    expect(near(at, MOON_SHADOW, 6), `the moon's shadow at ${dx}, ${dy} of the side: ${at.join(',')}`).toBe(true);
  }
  // The inner end's path, pale yellow; markers shrink towards the top, so most are below.
  expect(count(image, INNER_PATH, 24), 'pale yellow inner path').toBeGreaterThan(0.0015 * side * side);
  // The outer path: the rainbow by time, most hue sectors present; markers grow with time, so
  // the late red covers more than the early purple and blue.
  const present = HUE_SECTORS.filter((sector) => stats.sectors[sector] >= 0.0004 * side * side);
  expect(present.length, `rainbow sectors: ${JSON.stringify(stats.sectors)}`).toBeGreaterThanOrEqual(5);
  expect(stats.sectors.red, 'late markers (red) larger than early ones (blue, magenta)').toBeGreaterThan(
    stats.sectors.blue + stats.sectors.magenta,
  );
}

async function showIcon(page: Page): Promise<void> {
  await page.locator('#btn-icon').click();
  await expect(page.locator('#btn-icon')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#btn-icon')).toHaveText('Back to live');
  await expect(page.locator('#icon-markers')).toHaveText(/^\d+ steps$/);
}

async function markers(page: Page): Promise<number> {
  return Number.parseInt((await page.locator('#icon-markers').textContent()) ?? '', 10);
}

async function exportPng(page: Page, side: number): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([page.waitForEvent('download'), page.locator(`#btn-icon-${side}`).click()]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

async function canvasImage(app: TwoLinks): Promise<Image> {
  await app.waitFrames(2);
  return decodePng(await app.page.locator('#canvas').screenshot());
}

test('the icon view draws the seed figure for this run, and "Back to live" returns', ON_BOTH_BACKENDS, async ({ app, page }) => {
  await showIcon(page);
  // The seed's RK45 run at rtol 1e-9 over 1.75 s: hundreds of accepted steps, one marker each.
  expect(await markers(page)).toBeGreaterThan(200);
  const box = await page.locator('#canvas').boundingBox();
  expect(box).not.toBeNull();
  const width = box?.width ?? NaN;
  const height = box?.height ?? NaN;
  const p = await app.points();
  // The square is centred on the canvas, as large as fits.
  expect(p.pivot.x - (box?.x ?? NaN)).toBeCloseTo(width / 2, 0);
  expect(p.pivot.y - (box?.y ?? NaN)).toBeCloseTo(height / 2, 0);
  const image = await canvasImage(app);
  // The read-out's corner (its accent-blue text would count as rainbow blue).
  const hud = await page.locator('#read-out').boundingBox();
  const overlays = hud === null ? [] : [{ ...hud, x: hud.x - (box?.x ?? 0), y: hud.y - (box?.y ?? 0) }];
  expectSeedIcon(image, { x: width / 2, y: height / 2 }, Math.min(width, height), overlays);

  // Back to live: the links again (link B's orange), no moon's shadow at the pivot.
  await page.locator('#btn-icon').click();
  await expect(page.locator('#btn-icon')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.locator('#btn-icon')).toHaveText('Show icon');
  const live = await canvasImage(app);
  const centre = pixel(live, width / 2, height / 2);
  expect(near(centre, MOON_SHADOW, 6), `no shadow at the pivot in the live view: ${centre.join(',')}`).toBe(false);

  // The I key toggles the view too.
  await app.blur();
  await page.keyboard.press('i');
  await expect(page.locator('#btn-icon')).toHaveAttribute('aria-pressed', 'true');
  const again = await canvasImage(app);
  expect(near(pixel(again, width / 2, height / 2), MOON_SHADOW, 6), 'the icon again').toBe(true);
  await page.keyboard.press('I');
  await expect(page.locator('#btn-icon')).toHaveAttribute('aria-pressed', 'false');
});

test('PNG 512 and PNG 1024: real PNGs of the icon, the same picture as `twolinks icon`', ON_BOTH_BACKENDS, async ({ app, page }) => {
  await showIcon(page);
  for (const side of [512, 1024]) {
    const { name, bytes } = await exportPng(page, side);
    expect(name).toBe(`twolinks-icon-${side}.png`);
    expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const image = decodePng(bytes);
    expect([image.width, image.height]).toEqual([side, side]);
    expectSeedIcon(image, { x: side / 2, y: side / 2 }, side);
  }
  await expect(page.locator('#message')).toHaveAttribute('data-reason', 'icon-saved');
  await expect(page.locator('#message')).toContainText('twolinks-icon-1024.png');

  // The app's own 512 px icon is `twolinks icon --size 512` of the seed run (native, lavapipe):
  // the page's export of the same run is the same picture, up to rasteriser rounding.
  const { bytes } = await exportPng(page, 512);
  const exported = decodePng(bytes);
  const response = await page.request.get('/icons/icon-512.png');
  expect(response.ok()).toBe(true);
  const native = decodePng(await response.body());
  let differing = 0;
  for (let i = 0; i < 512 * 512; i++) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs((exported.rgba[4 * i + c] ?? 0) - (native.rgba[4 * i + c] ?? 0))));
    if (d > 24) differing++;
  }
  test.info().annotations.push({ type: 'pixels differing from twolinks icon by > 24/255', description: String(differing) });
  expect(differing, 'pixels that differ from the native icon').toBeLessThan(0.01 * 512 * 512);
  await app.waitFrames(1);
});

test('the icon run length: longer draws more steps; a bad value is refused by name and nothing changes', async ({ app, page }) => {
  await showIcon(page);
  const seedSteps = await markers(page);
  const duration = page.locator('#icon-duration');
  await expect(duration).toHaveValue(String(RUST.seedRunSecs));
  await duration.fill('3.5');
  await duration.press('Enter');
  await poll(() => markers(page)).toBeGreaterThan(seedSteps);
  await expect(duration).not.toHaveAttribute('aria-invalid', 'true');
  const longer = await markers(page);

  for (const bad of ['-1', '0', String(RUST.iconRunMaxSecs + 1)]) {
    await duration.fill(bad);
    await duration.press('Enter');
    await expect(page.locator('#message')).toHaveAttribute('data-reason', 'icon-run-refused');
    await expect(page.locator('#message')).toContainText(`(got ${bad})`);
    await expect(duration).toHaveValue('3.5');
    await expect(duration).toHaveAttribute('aria-invalid', 'true');
    expect(await markers(page)).toBe(longer);
  }
  // The simulation ran on throughout.
  await app.waitSimTime(0.2);
});

test('steering gravity in the icon view reshapes the icon; a press on it never grabs', ON_BOTH_BACKENDS, async ({ app, page }) => {
  await app.pause();
  await showIcon(page);
  // Where the outer end is in the icon's framing: a press there would grab it if grabs were on.
  const live = await app.points();
  const before = await page.locator('#canvas').screenshot();
  await page.mouse.move(live.bEnd.x, live.bEnd.y);
  await page.mouse.down();
  await page.mouse.move(live.bEnd.x + 10, live.bEnd.y + 5, { steps: 4 });
  // It steered gravity (a grab would not), toward the pointer from the icon's pivot.
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  await page.mouse.up();
  const pivot = (await app.points()).pivot;
  const g = await app.gravity();
  const toPointer = Math.atan2(-(live.bEnd.y + 5 - pivot.y), live.bEnd.x + 10 - pivot.x);
  expect(Math.abs(Math.atan2(g.y, g.x) - toPointer), 'gravity points at the pointer').toBeLessThan(0.05);
  await poll(async () => (await page.locator('#canvas').screenshot()).equals(before)).toBe(false);
});

/** The icon's chunk (fetched after the first frame, or before it for a page opened on the icon). */
const ICON_CHUNK = /\/assets\/icon-[^/]*\.js$/;

test('the I key and "Show icon" pressed before the icon chunk arrives: the view shows once it has', async ({ page, pageErrors }) => {
  void pageErrors;
  let deliver = (): void => undefined;
  const delivered = new Promise<void>((resolve) => (deliver = resolve));
  await page.route(ICON_CHUNK, async (route) => {
    await delivered;
    await route.continue();
  });
  await page.goto('/');
  await page.evaluate(() => window.twolinks.ready);
  const mode = () => page.evaluate(() => window.twolinks.mode);
  await page.keyboard.press('i');
  await poll(mode).toBe('icon');
  // A switch back while it is on its way is kept too.
  await page.locator('#btn-icon').click();
  await poll(mode).toBe('live');
  await page.locator('#btn-icon').click();
  await poll(mode).toBe('icon');
  deliver();
  await expect(page.locator('#btn-icon')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('#icon-markers')).toHaveText(/^\d+ steps$/);
});

test('when the icon chunk cannot be fetched, the icon view is unavailable and the page runs live', async ({
  page,
  pageErrors,
  expectedBackend,
}) => {
  await page.route(ICON_CHUNK, (route) => route.abort());
  // Opened on the icon: its chunk is fetched before the first frame.
  const app = await openApp(page, expectedBackend, { path: '/#mode=icon' });
  await expect(page.locator('#unavailable li[data-part="icon"]')).toBeVisible();
  await expect(page.locator('#btn-icon')).toBeDisabled();
  expect(await page.evaluate(() => window.twolinks.mode)).toBe('live');
  await app.waitSimTime(0.2);
  pageErrors.length = 0; // the failed fetch itself is a console error
});
