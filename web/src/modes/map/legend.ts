// The chaos map's legend, drawn beside the map's pixels and never over them: a frame round the
// square (so "never" black is told from the background), degree ticks on both axes (θa across,
// θb up, both from down), and the colouring's key in the strip Rust lays out (renderer
// mapPlacement): the flip-time colour bar on its log scale with tick labels in seconds and
// marks at 1, 10, 100 τ, and the "not yet" and "never" swatches; or the angle colouring's key.
// Its colours are Rust's (constants().map), so it is the same legend `twolinks map` draws.
import { constants } from '../../wasm/constants';
import type { MapWindow } from '../../wasm/map-grid';
import type { MapColouring, MapSquare } from '../../wasm/renderer';

const INK = '#cfd6e4';
const FAINT = 'rgba(207, 214, 228, 0.45)';
const FONT_PX = 11;
const BAR_CSS = 14;
const TICK_CSS = 4;
/** How many degree ticks an axis aims for. */
const AXIS_TICKS = 5;

/** What a legend shows. */
export interface LegendContent {
  readonly square: MapSquare;
  readonly window: MapWindow;
  readonly colouring: MapColouring;
  /** The pendulum's time unit τ, s (NaN: none, zero gravity). */
  readonly tauSecs: number;
}

/** The legend over the canvas: redrawn only when one of these changes. */
export interface LegendView extends LegendContent {
  readonly cssWidth: number;
  readonly cssHeight: number;
  readonly dpr: number;
}

/** Draws the legend of `content` on `g` (CSS px): the frame, both axes, the colouring's key. */
export function drawLegend(g: CanvasRenderingContext2D, content: LegendContent): void {
  g.font = `${FONT_PX}px system-ui, sans-serif`;
  g.fillStyle = INK;
  g.strokeStyle = INK;
  g.lineWidth = 1;
  drawFrameAndAxes(g, content.square, content.window);
  if (content.square.strip.widthCss <= 0) return;
  if (content.colouring === 'flip') drawColourBar(g, content.square, content.tauSecs);
  else drawAngleKey(g, content.square);
}

export class MapLegend {
  private readonly overlay: HTMLCanvasElement;
  private drawnKey = '';

  constructor(canvas: HTMLCanvasElement) {
    this.overlay = document.createElement('canvas');
    this.overlay.id = 'map-legend';
    // Part of the picture: clips and snapshots draw it over the canvas (capture/frame.ts).
    this.overlay.className = 'canvas-overlay';
    this.overlay.setAttribute('aria-hidden', 'true');
    this.overlay.hidden = true;
    canvas.after(this.overlay);
  }

  hide(): void {
    this.overlay.hidden = true;
    this.drawnKey = '';
  }

  show(view: LegendView): void {
    this.overlay.hidden = false;
    const key = JSON.stringify(view);
    if (key === this.drawnKey) return;
    this.drawnKey = key;
    const { overlay } = this;
    overlay.width = Math.round(view.cssWidth * view.dpr);
    overlay.height = Math.round(view.cssHeight * view.dpr);
    const g = overlay.getContext('2d');
    if (g === null) return;
    g.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    g.clearRect(0, 0, view.cssWidth, view.cssHeight);
    drawLegend(g, view);
  }
}

function drawFrameAndAxes(g: CanvasRenderingContext2D, square: MapSquare, w: MapWindow): void {
  const { leftCss: x, topCss: y, sideCss: side } = square;
  g.strokeStyle = FAINT;
  g.strokeRect(x - 0.5, y - 0.5, side + 1, side + 1);
  if (square.strip.widthCss <= 0) return;
  g.strokeStyle = INK;
  // θa across, under the square.
  g.textAlign = 'center';
  g.textBaseline = 'top';
  const labels = new LabelRow();
  for (const degrees of niceTicks(w.phiAMinRad, w.phiAMaxRad)) {
    const u = (degrees * DEG - w.phiAMinRad) / (w.phiAMaxRad - w.phiAMinRad);
    const px = Math.round(x + u * side) + 0.5;
    line(g, px, y + side + 1, px, y + side + 1 + TICK_CSS);
    labels.fill(g, formatDegrees(degrees), px, y + side + TICK_CSS + 2, g.canvas.width / g.getTransform().a);
  }
  g.fillText('θa from down (°)', x + side / 2, y + side + TICK_CSS + FONT_PX + 6);
  // θb up, left of the square.
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (const degrees of niceTicks(w.phiBMinRad, w.phiBMaxRad)) {
    const v = (degrees * DEG - w.phiBMinRad) / (w.phiBMaxRad - w.phiBMinRad);
    const py = Math.round(y + (1 - v) * side) + 0.5;
    line(g, x - 1 - TICK_CSS, py, x - 1, py);
    g.fillText(formatDegrees(degrees), x - TICK_CSS - 3, py);
  }
  g.save();
  g.translate(x - 36, y + side / 2);
  g.rotate(-Math.PI / 2);
  g.textAlign = 'center';
  g.textBaseline = 'alphabetic';
  g.fillText('θb from down (°)', 0, 0);
  g.restore();
}

/** The flip-time colour bar: log time from tMinSecs to tMaxSecs, bottom to top (or left to right). */
function drawColourBar(g: CanvasRenderingContext2D, square: MapSquare, tauSecs: number): void {
  const c = constants().map;
  const s = square.strip;
  const right = square.stripRight;
  // The bar: along the strip's length, leaving room for the title and the swatches.
  const bar = right
    ? { x: s.leftCss + 16, y: s.topCss + FONT_PX + 8, w: BAR_CSS, h: Math.max(40, s.heightCss - 2 * FONT_PX - 56) }
    : { x: s.leftCss, y: s.topCss + 6, w: Math.max(40, s.widthCss - 150), h: BAR_CSS - 2 };
  const along = (t: number): number => {
    const f = Math.log(t / c.tMinSecs) / Math.log(c.tMaxSecs / c.tMinSecs);
    return right ? bar.y + (1 - f) * bar.h : bar.x + f * bar.w;
  };
  const gradient = right ? g.createLinearGradient(0, bar.y + bar.h, 0, bar.y) : g.createLinearGradient(bar.x, 0, bar.x + bar.w, 0);
  const samples = c.colourBarSamples;
  for (let k = 0; k < samples; k++) gradient.addColorStop(k / (samples - 1), rgb(c.colourBar, k));
  g.fillStyle = gradient;
  g.fillRect(bar.x, bar.y, bar.w, bar.h);
  g.fillStyle = INK;
  g.strokeStyle = INK;
  if (right) {
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    g.fillText('first flip', s.leftCss + 4, bar.y - 3);
  }
  // Seconds on one side, τ on the other. Across, only the last label carries the unit, and a
  // label that would run into the one before it is left out (its tick stays).
  g.textAlign = right ? 'left' : 'center';
  g.textBaseline = right ? 'middle' : 'top';
  const labels = new LabelRow();
  c.ticksSecs.forEach((t, k) => {
    const p = Math.round(along(t)) + 0.5;
    if (right) {
      line(g, bar.x + bar.w, p, bar.x + bar.w + TICK_CSS, p);
      g.fillText(formatSecs(t), bar.x + bar.w + TICK_CSS + 3, p);
    } else {
      line(g, p, bar.y + bar.h, p, bar.y + bar.h + TICK_CSS);
      const text = k === c.ticksSecs.length - 1 ? formatSecs(t) : formatNumber(t);
      labels.fill(g, text, p, bar.y + bar.h + TICK_CSS + 1, bar.x + bar.w + 20);
    }
  });
  if (Number.isFinite(tauSecs)) {
    g.fillStyle = FAINT;
    g.strokeStyle = FAINT;
    g.textAlign = right ? 'right' : 'center';
    g.textBaseline = right ? 'middle' : 'bottom';
    for (const [multiple, label] of [
      [1, 'τ'],
      [10, '10τ'],
      [100, '100τ'],
      [1000, '1000τ'],
    ] as const) {
      const t = multiple * tauSecs;
      if (t < c.tMinSecs || t > c.tMaxSecs) continue;
      const p = Math.round(along(t)) + 0.5;
      if (right) {
        line(g, bar.x - TICK_CSS, p, bar.x, p);
        g.fillText(label, bar.x - TICK_CSS - 1, p);
      } else {
        line(g, p, bar.y - TICK_CSS + 2, p, bar.y);
      }
    }
    g.fillStyle = INK;
    g.strokeStyle = INK;
  }
  // The two colours that are not times.
  const swatches: [string, number[]][] = [
    ['not yet', c.notYetSrgb],
    ['never (proved)', c.neverSrgb],
  ];
  g.textAlign = 'left';
  g.textBaseline = 'middle';
  swatches.forEach(([label, colour], k) => {
    const sx = right ? s.leftCss + 4 : bar.x + bar.w + 24;
    const sy = right ? bar.y + bar.h + FONT_PX + 14 + k * (FONT_PX + 8) : s.topCss + 4 + k * (FONT_PX + 8);
    g.fillStyle = rgb(colour, 0);
    g.fillRect(sx, sy, 12, 12);
    g.strokeStyle = FAINT;
    g.strokeRect(sx - 0.5, sy - 0.5, 13, 13);
    g.fillStyle = INK;
    g.fillText(label, sx + 17, sy + 6);
  });
}

/** The angle colouring's key: red as link A swings up, green as link B does. */
function drawAngleKey(g: CanvasRenderingContext2D, square: MapSquare): void {
  const c = constants().map;
  const s = square.strip;
  const n = c.angleKeySize;
  const side = Math.min(square.stripRight ? s.widthCss - 24 : s.heightCss - 8, 72);
  const x = square.stripRight ? s.leftCss + 16 : s.leftCss;
  const y = square.stripRight ? s.topCss + FONT_PX + 8 : s.topCss + 4;
  const cell = side / n;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      g.fillStyle = rgb(c.angleKey, j * n + i);
      // Row j from the bottom, as the map's θb.
      g.fillRect(x + i * cell, y + (n - 1 - j) * cell, Math.ceil(cell), Math.ceil(cell));
    }
  }
  g.fillStyle = INK;
  g.textAlign = 'left';
  g.textBaseline = 'bottom';
  if (square.stripRight) g.fillText('angles now', s.leftCss + 4, y - 3);
  g.textBaseline = 'top';
  const notes = ['φa →, φb ↑ (from down)', 'red: A up', 'green: B up'];
  notes.forEach((note, k) => {
    const tx = square.stripRight ? s.leftCss + 4 : x + side + 10;
    const ty = square.stripRight ? y + side + 6 + k * (FONT_PX + 3) : y + k * (FONT_PX + 3);
    g.fillText(note, tx, ty);
  });
}

const DEG = Math.PI / 180;

/** About AXIS_TICKS round degree values within [minRad, maxRad]. */
export function niceTicks(minRad: number, maxRad: number): number[] {
  const lo = minRad / DEG;
  const hi = maxRad / DEG;
  const raw = (hi - lo) / (AXIS_TICKS - 1);
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((candidate) => candidate >= raw) ?? 10 * power;
  // 90° steps for the whole circle, as a reader expects.
  const usedStep = raw > 60 && raw <= 90 ? 90 : step;
  const ticks: number[] = [];
  for (let t = Math.ceil(lo / usedStep - 1e-9) * usedStep; t <= hi + 1e-9 * usedStep; t += usedStep) ticks.push(t);
  return ticks;
}

function formatDegrees(degrees: number): string {
  const rounded = Math.abs(degrees) < 1e-9 ? 0 : degrees;
  const text = Number.isInteger(rounded) ? String(rounded) : rounded.toPrecision(4).replace(/\.?0+$/, '');
  return text.replace('-', '−');
}

function formatNumber(t: number): string {
  return t >= 1 ? String(Math.round(t)) : String(Number(t.toPrecision(2)));
}

function formatSecs(t: number): string {
  return `${formatNumber(t)} s`;
}

/** Centred labels along a row, each kept clear of the one before and of the row's right end. */
class LabelRow {
  private rightEdge = -Infinity;

  fill(g: CanvasRenderingContext2D, text: string, x: number, y: number, maxRight: number): void {
    const half = g.measureText(text).width / 2;
    const centre = Math.min(x, maxRight - half - 1);
    if (centre - half < this.rightEdge + 3) return;
    g.fillText(text, centre, y);
    this.rightEdge = centre + half;
  }
}

function rgb(flat: readonly number[], index: number): string {
  return `rgb(${flat[3 * index] ?? 0}, ${flat[3 * index + 1] ?? 0}, ${flat[3 * index + 2] ?? 0})`;
}

function line(g: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number): void {
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.stroke();
}
