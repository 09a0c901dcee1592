// The chaos map's legend as a person sees it: pixels of ink on its overlay left of the map's
// square, under it, over it, in the colour bar's strip. Shared by the Playwright specs and the
// WebDriver engine suite, so the function is self-contained: each harness sends its source to the
// page (`page.evaluate`, `browser.execute`), and it may name nothing outside itself.

/** One reading of the legend, with the square and the overlay's sizes it was read against. */
export interface LegendInk {
  /** Where the map's pixels are, CSS px (the page's `twolinks.map().square`). */
  readonly square: { readonly leftCss: number; readonly topCss: number; readonly sideCss: number };
  /**
   * The overlay's bitmap fits its CSS box at this device pixel ratio: false for the frame or two
   * after a resize, before the loop redraws the legend at the new size (it is stretched then).
   */
  readonly fitted: boolean;
  readonly leftAxis: number;
  readonly bottomAxis: number;
  readonly insideMap: number;
  /** The colour bar's strip: right of the square or under its axis, where there is more room. */
  readonly strip: number;
  readonly wholeLegend: number;
}

/** Reads the legend in the page; null while no map or no legend is shown. */
export function readLegendInk(): LegendInk | null {
  type Square = LegendInk['square'];
  const api = (window as unknown as { twolinks?: { map(): { square: Square } | null } }).twolinks;
  const square = api?.map()?.square;
  const legend = document.getElementById('map-legend');
  if (square === undefined || !(legend instanceof HTMLCanvasElement) || legend.hidden) return null;
  const g = legend.getContext('2d');
  if (g === null) return null;
  const box = legend.getBoundingClientRect();
  const scale = legend.width / box.width;
  const count = (x: number, y: number, w: number, h: number): number => {
    const [px, py] = [Math.max(0, Math.round(x * scale)), Math.max(0, Math.round(y * scale))];
    const data = g.getImageData(px, py, Math.max(1, Math.round(w * scale)), Math.max(1, Math.round(h * scale))).data;
    let n = 0;
    for (let k = 3; k < data.length; k += 4) if ((data[k] ?? 0) > 100) n += 1;
    return n;
  };
  const { leftCss: x, topCss: y, sideCss: side } = square;
  const right = box.width - (x + side);
  const below = box.height - (y + side + 36);
  const dpr = window.devicePixelRatio;
  return {
    square: { leftCss: x, topCss: y, sideCss: side },
    fitted: Math.abs(legend.width - box.width * dpr) <= 1 && Math.abs(legend.height - box.height * dpr) <= 1,
    leftAxis: count(x - 40, y, 38, side),
    bottomAxis: count(x, y + side + 2, side, 30),
    insideMap: count(x + 2, y + 2, side - 4, side - 4),
    strip: right > below ? count(x + side + 2, y, right - 2, side) : count(x, y + side + 36, side, below),
    wholeLegend: count(0, 0, box.width, box.height),
  };
}

/**
 * The first reading that shows the layout it was read against: two readings a couple of frames
 * apart agree on the square, and the overlay fits its box. (A slow engine applies a resize a
 * frame or more late; a reading from between would hold the old legend against the new square.)
 */
export async function settledLegendInk(
  read: () => Promise<LegendInk | null>,
  waitFrames: () => Promise<void>,
  timeoutMs = 30_000,
): Promise<LegendInk> {
  let previous = await read();
  for (const deadline = Date.now() + timeoutMs; Date.now() < deadline;) {
    await waitFrames();
    const now = await read();
    if (sameLayout(previous, now)) return now;
    previous = now;
  }
  throw new Error(`the legend did not settle within ${timeoutMs} ms; last reading: ${JSON.stringify(previous)}`);
}

function sameLayout(before: LegendInk | null, after: LegendInk | null): after is LegendInk {
  if (before === null || after === null || !before.fitted || !after.fitted) return false;
  const [a, b] = [before.square, after.square];
  return a.leftCss === b.leftCss && a.topCss === b.topCss && a.sideCss === b.sideCss;
}
