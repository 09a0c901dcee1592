// Rendering: a screenshot of the canvas is not blank: a dark starry sky, the links, and the outer
// end's trace in rainbow hues (matplotlib's 'rainbow': purple, blue, cyan, green, yellow, red).
import { expect, test, poll, ON_BOTH_BACKENDS } from './fixtures';
import { HUE_SECTORS } from './png';

test('the canvas shows a dark starry sky, the links, and a rainbow trace that clears', ON_BOTH_BACKENDS, async ({ app, page }) => {
  await page.locator('#time-rate').fill('2');
  await app.waitSimTime(3);
  await app.pause(); // a still picture
  const drawn = await app.canvasStats();
  // The same picture without the trace: what differs is the trace alone (links, arrow and
  // stars are the same, the pendulum being paused).
  await page.locator('#btn-clear').click();
  await app.waitFrames(2);
  const cleared = await app.canvasStats();
  test.info().annotations.push({ type: 'colour stats', description: JSON.stringify({ drawn, cleared }) });

  expect(drawn.distinctColours, 'not blank or flat').toBeGreaterThan(200);
  expect(drawn.darkFraction, 'a dark sky majority').toBeGreaterThan(0.6);
  expect(drawn.darkFraction, 'not all dark').toBeLessThan(0.995);
  // Stars: bright grey dots away from the pendulum and the gravity arrow below its pivot (the
  // pale link A is bright grey too).
  const p = await app.points();
  const arrowTip = { x: p.pivot.x, y: p.pivot.y + 0.8 * Math.hypot(p.aEnd.x - p.pivot.x, p.aEnd.y - p.pivot.y) };
  const xs = [p.pivot.x, p.aEnd.x, p.bEnd.x, arrowTip.x];
  const ys = [p.pivot.y, p.aEnd.y, p.bEnd.y, arrowTip.y];
  const links = { x: Math.min(...xs) - 20, y: Math.min(...ys) - 20 };
  const sky = await app.canvasStats([{ ...links, width: Math.max(...xs) + 20 - links.x, height: Math.max(...ys) + 20 - links.y }]);
  test.info().annotations.push({ type: 'sky', description: JSON.stringify(sky) });
  expect(sky.brightGrey, 'stars').toBeGreaterThan(40);
  expect(sky.saturated, 'nothing coloured in the empty sky').toBeLessThan(20);
  expect(cleared.sectors.yellow, 'link B, orange').toBeGreaterThan(200);

  const trace = Object.fromEntries(HUE_SECTORS.map((sector) => [sector, drawn.sectors[sector] - cleared.sectors[sector]]));
  const present = HUE_SECTORS.filter((sector) => (trace[sector] ?? 0) >= 100);
  expect(present.length, `the trace's hue sectors (≥ 100 px): ${JSON.stringify(trace)}`).toBeGreaterThanOrEqual(5);
  expect(drawn.saturated - cleared.saturated, 'a trace of real width').toBeGreaterThan(0.02 * drawn.pixels);
  // Cleared: no red (the newest end) or green (the middle) left.
  expect(cleared.sectors.red + cleared.sectors.green).toBeLessThan(60);
});

test('the picture changes as the pendulum swings and follows a resize', ON_BOTH_BACKENDS, async ({ app, page }) => {
  const canvas = page.locator('#canvas');
  const first = await canvas.screenshot();
  await app.waitSimTime(0.5);
  const second = await canvas.screenshot();
  expect(first.equals(second), 'frames differ').toBe(false);

  // The drawing buffer follows the element's size × devicePixelRatio (1 here), whatever size
  // the layout gives the canvas.
  const size = () =>
    page.evaluate(() => {
      const view = document.getElementById('canvas') as HTMLCanvasElement;
      const rect = view.getBoundingClientRect();
      return { buffer: [view.width, view.height], element: [Math.round(rect.width), Math.round(rect.height)] };
    });
  const before = await size();
  await page.setViewportSize({ width: 1100, height: 700 });
  await poll(
    async () => {
      const now = await size();
      const followed = now.buffer[0] === now.element[0] && now.buffer[1] === now.element[1];
      return followed && now.element[1] !== before.element[1];
    },
    { message: 'the drawing buffer matches the resized canvas' },
  ).toBe(true);
  const stats = await app.canvasStats();
  expect(stats.darkFraction).toBeGreaterThan(0.6);
  expect(stats.saturated).toBeGreaterThan(200);
});
