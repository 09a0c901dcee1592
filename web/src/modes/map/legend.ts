// The chaos map's legend, drawn beside the map's pixels and never over them: a frame round the
// square (so "never" black is told from the background), degree ticks on both axes (θa across,
// θb up, both from down), and the colouring's key in the strip Rust lays out (renderer
// mapPlacement): the flip-time colour bar on its log scale with tick labels in seconds and
// marks at 1, 10, 100 τ, and the "not yet" and "never" swatches; or the angle colouring's key.
// Its colours, words and scales are Rust's (constants().map, mapLegendScale: twolinks-colour's
// legend), so it says what `twolinks map`'s figure says.
import { degreeLabel, degreeTicks } from '../../ui/ticks';
import { CanvasOverlay, type OverlayView } from '../../ui/canvas-overlay';
import { constants, mapLegendScale, type MapLegendScaleObject } from '../../wasm/constants';
import type { MapWindow } from '../../wasm/map-grid';
import type { MapColouring, MapSquare } from '../../wasm/renderer';

/** The colours a legend is drawn in: its text, ticks and frames, and its fainter marks. */
export interface LegendPalette {
  readonly ink: string;
  readonly faint: string;
}
/** Over the canvas: the figure's ink and frame (Rust's figure constants), as in a saved picture. */
function screenPalette(): LegendPalette {
  const { inkSrgb, frameSrgb } = constants().map.figure;
  return { ink: rgb(inkSrgb, 0), faint: rgb(frameSrgb, 0) };
}
/** The legend's text, CSS px: the layout's margins (Rust's mapLayoutFor) are made for it. */
export const LEGEND_FONT_PX = 11;
const BAR_CSS = 14;
const TICK_CSS = 4;
/**
 * A standing bar's left edge from its strip's, CSS px: room for the τ marks labelled on its
 * left ("100τ"), which must not reach over the map's pixels.
 */
const BAR_INSET_CSS = 40;

/** What a legend shows. */
export interface LegendContent {
  readonly square: MapSquare;
  readonly window: MapWindow;
  readonly colouring: MapColouring;
  /** The pendulum's time unit τ, s (NaN: none, zero gravity). */
  readonly tauSecs: number;
  /** A Lyapunov map's scale: λ_T at the top of its colours, s⁻¹, and its time T so far, s. */
  readonly lyapunov?: { readonly topPerSec: number; readonly tSecs: number };
}

/** The legend over the canvas: redrawn only when one of these changes. */
export interface LegendView extends LegendContent, OverlayView {}

/** Draws the legend of `content` on `g` (CSS px): the frame, both axes, the colouring's key. */
export function drawLegend(g: CanvasRenderingContext2D, content: LegendContent, palette = screenPalette()): void {
  g.font = `${LEGEND_FONT_PX}px system-ui, sans-serif`;
  g.fillStyle = palette.ink;
  g.strokeStyle = palette.ink;
  g.lineWidth = 1;
  drawFrameAndAxes(g, content.square, content.window, palette);
  if (content.square.strip.widthCss <= 0) return;
  if (content.colouring === 'flip') drawColourBar(g, content.square, content.tauSecs, palette);
  else if (content.colouring === 'lyapunov') {
    // Its top is the running map's: no bar until the map's run has started.
    if (content.lyapunov !== undefined && content.lyapunov.topPerSec > 0)
      drawLyapunovBar(g, content.square, content.lyapunov, content.tauSecs, palette);
  } else drawAngleKey(g, content.square, palette);
}

export class MapLegend {
  // Part of the picture: clips and snapshots draw it over the canvas (capture/frame.ts).
  private readonly overlay: CanvasOverlay;

  constructor(canvas: HTMLCanvasElement) {
    this.overlay = new CanvasOverlay(canvas, 'map-legend');
  }

  hide(): void {
    this.overlay.hide();
  }

  show(view: LegendView): void {
    this.overlay.show(view, drawLegend);
  }
}

function drawFrameAndAxes(g: CanvasRenderingContext2D, square: MapSquare, w: MapWindow, palette: LegendPalette): void {
  const { leftCss: x, topCss: y, sideCss: side } = square;
  g.strokeStyle = palette.faint;
  g.strokeRect(x - 0.5, y - 0.5, side + 1, side + 1);
  if (square.strip.widthCss <= 0) return;
  g.strokeStyle = palette.ink;
  // θa across, under the square.
  g.textAlign = 'center';
  g.textBaseline = 'top';
  const labels = new LabelRow();
  for (const degrees of degreeTicks(w.phiAMinRad, w.phiAMaxRad)) {
    const u = (degrees * DEG - w.phiAMinRad) / (w.phiAMaxRad - w.phiAMinRad);
    const px = Math.round(x + u * side) + 0.5;
    line(g, px, y + side + 1, px, y + side + 1 + TICK_CSS);
    labels.fill(g, degreeLabel(degrees), px, y + side + TICK_CSS + 2, g.canvas.width / g.getTransform().a);
  }
  g.fillText(constants().map.legend.thetaATitle, x + side / 2, y + side + TICK_CSS + LEGEND_FONT_PX + 6);
  // θb up, left of the square.
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  for (const degrees of degreeTicks(w.phiBMinRad, w.phiBMaxRad)) {
    const v = (degrees * DEG - w.phiBMinRad) / (w.phiBMaxRad - w.phiBMinRad);
    const py = Math.round(y + (1 - v) * side) + 0.5;
    line(g, x - 1 - TICK_CSS, py, x - 1, py);
    g.fillText(degreeLabel(degrees), x - TICK_CSS - 3, py);
  }
  g.save();
  g.translate(x - 36, y + side / 2);
  g.rotate(-Math.PI / 2);
  g.textAlign = 'center';
  g.textBaseline = 'alphabetic';
  g.fillText(constants().map.legend.thetaBTitle, 0, 0);
  g.restore();
}

/** The flip-time colour bar: log time from tMinSecs to tMaxSecs, bottom to top (or left to right). */
function drawColourBar(g: CanvasRenderingContext2D, square: MapSquare, tauSecs: number, palette: LegendPalette): void {
  const c = constants().map;
  const scale = mapLegendScale('flip', c.tMaxSecs, c.tMaxSecs, tauSecs);
  const bar = drawBar(g, square, scale, palette, 56);
  // The two colours that are not times.
  const swatches: [string, number[]][] = [
    [c.legend.notYet, c.notYetSrgb],
    [c.legend.never, c.neverSrgb],
  ];
  const s = square.strip;
  const right = square.stripRight;
  g.textAlign = 'left';
  g.textBaseline = 'middle';
  swatches.forEach(([label, colour], k) => {
    const sx = right ? s.leftCss + 4 : bar.x + bar.w + 24;
    const sy = right ? bar.y + bar.h + LEGEND_FONT_PX + 14 + k * (LEGEND_FONT_PX + 8) : s.topCss + 4 + k * (LEGEND_FONT_PX + 8);
    g.fillStyle = rgb(colour, 0);
    g.fillRect(sx, sy, 12, 12);
    g.strokeStyle = palette.faint;
    g.strokeRect(sx - 0.5, sy - 0.5, 13, 13);
    g.fillStyle = palette.ink;
    fitText(g, label, sx + 17, sy + 6, s.leftCss + s.widthCss - sx - 17);
  });
}

/**
 * The Lyapunov colouring's key: λ_T on viridis from 0 to its top (0.75 per τ), linear, ticked in
 * s⁻¹ and per τ, and the regular end marked: ln(T)/T, what a quasi-periodic orbit's tangent,
 * growing like T, gives over T.
 */
function drawLyapunovBar(
  g: CanvasRenderingContext2D,
  square: MapSquare,
  lyapunov: { readonly topPerSec: number; readonly tSecs: number },
  tauSecs: number,
  palette: LegendPalette,
): void {
  const scale = mapLegendScale('lyapunov', lyapunov.topPerSec, lyapunov.tSecs, tauSecs);
  const bar = drawBar(g, square, scale, palette, 40);
  const s = square.strip;
  const right = square.stripRight;
  const notes = [scale.regular?.label, scale.topPerTau].filter((note): note is string => note !== undefined && note !== null);
  g.fillStyle = palette.ink;
  g.textAlign = 'left';
  g.textBaseline = 'top';
  let y = right ? bar.y + bar.h + LEGEND_FONT_PX + 6 : s.topCss + LEGEND_FONT_PX + 8;
  const x = right ? s.leftCss + 4 : bar.x + bar.w + 24;
  for (const note of notes) y += fitText(g, note, x, y, s.leftCss + s.widthCss - x) * (LEGEND_FONT_PX + 3) + 3;
}

/**
 * A colour bar of Rust's scale (`twolinks map`'s: mapLegendScale), along the strip: its
 * gradient, its heading, its ticks on one side, its τ marks on the other, and the regular end
 * across it; `roomBelow` CSS px are left under it for the key. Returns where the bar is.
 */
function drawBar(
  g: CanvasRenderingContext2D,
  square: MapSquare,
  scale: MapLegendScaleObject,
  palette: LegendPalette,
  roomBelow: number,
): { x: number; y: number; w: number; h: number } {
  const c = constants().map;
  const s = square.strip;
  const right = square.stripRight;
  const bar = right
    ? {
        x: s.leftCss + BAR_INSET_CSS,
        y: s.topCss + LEGEND_FONT_PX + 8,
        w: BAR_CSS,
        h: Math.max(40, s.heightCss - 2 * LEGEND_FONT_PX - roomBelow),
      }
    : { x: s.leftCss, y: s.topCss + 6, w: Math.max(40, s.widthCss - 150), h: BAR_CSS - 2 };
  const along = (fraction: number): number => (right ? bar.y + (1 - fraction) * bar.h : bar.x + fraction * bar.w);
  const gradient = right ? g.createLinearGradient(0, bar.y + bar.h, 0, bar.y) : g.createLinearGradient(bar.x, 0, bar.x + bar.w, 0);
  const samples = c.colourBarSamples;
  for (let k = 0; k < samples; k++) gradient.addColorStop(k / (samples - 1), rgb(c.colourBar, k));
  g.fillStyle = gradient;
  g.fillRect(bar.x, bar.y, bar.w, bar.h);
  g.fillStyle = palette.ink;
  g.strokeStyle = palette.ink;
  if (right) {
    g.textAlign = 'left';
    g.textBaseline = 'bottom';
    g.fillText(scale.title, s.leftCss + 4, bar.y - 3);
  }
  // The quantity's ticks on one side, τ on the other. Across, a label that would run into the
  // one before it is left out (its tick stays).
  g.textAlign = right ? 'left' : 'center';
  g.textBaseline = right ? 'middle' : 'top';
  const labels = new LabelRow();
  for (const { fraction, label } of scale.right) {
    const p = Math.round(along(fraction)) + 0.5;
    if (right) {
      line(g, bar.x + bar.w, p, bar.x + bar.w + TICK_CSS, p);
      g.fillText(label, bar.x + bar.w + TICK_CSS + 3, p);
    } else {
      line(g, p, bar.y + bar.h, p, bar.y + bar.h + TICK_CSS);
      labels.fill(g, label, p, bar.y + bar.h + TICK_CSS + 1, bar.x + bar.w + 20);
    }
  }
  g.fillStyle = palette.faint;
  g.strokeStyle = palette.faint;
  g.textAlign = right ? 'right' : 'center';
  g.textBaseline = right ? 'middle' : 'bottom';
  for (const { fraction, label } of scale.left) {
    const p = Math.round(along(fraction)) + 0.5;
    if (right) {
      line(g, bar.x - TICK_CSS, p, bar.x, p);
      g.fillText(label, bar.x - TICK_CSS - 1, p);
    } else {
      line(g, p, bar.y - TICK_CSS + 2, p, bar.y);
    }
  }
  // The regular end: at or below ln(T)/T an orbit is not told from a regular one over T.
  if (scale.regular !== null) {
    const p = Math.round(along(scale.regular.fraction)) + 0.5;
    if (right) line(g, bar.x, p, bar.x + bar.w, p);
    else line(g, p, bar.y, p, bar.y + bar.h);
  }
  g.fillStyle = palette.ink;
  g.strokeStyle = palette.ink;
  return bar;
}

/** Draws `text` from (x, y), broken at spaces into lines no wider than `maxWidth`; returns the lines drawn. */
function fitText(g: CanvasRenderingContext2D, text: string, x: number, y: number, maxWidth: number): number {
  const lines: string[] = [];
  for (const word of text.split(' ')) {
    const last = lines.length - 1;
    const joined = last >= 0 ? `${lines[last]} ${word}` : word;
    if (last >= 0 && g.measureText(joined).width > maxWidth) lines.push(word);
    else if (last >= 0) lines[last] = joined;
    else lines.push(word);
  }
  const step = LEGEND_FONT_PX + 2;
  const top = g.textBaseline === 'middle' ? y - ((lines.length - 1) * step) / 2 : y;
  lines.forEach((words, k) => g.fillText(words, x, top + k * step));
  return lines.length;
}

/** The angle colouring's key: red as link A swings up, green as link B does. */
function drawAngleKey(g: CanvasRenderingContext2D, square: MapSquare, palette: LegendPalette): void {
  const c = constants().map;
  const s = square.strip;
  const n = c.angleKeySize;
  const side = Math.min(square.stripRight ? s.widthCss - 24 : s.heightCss - 8, 72);
  const x = square.stripRight ? s.leftCss + 16 : s.leftCss;
  const y = square.stripRight ? s.topCss + LEGEND_FONT_PX + 8 : s.topCss + 4;
  const cell = side / n;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      g.fillStyle = rgb(c.angleKey, j * n + i);
      // Row j from the bottom, as the map's θb.
      g.fillRect(x + i * cell, y + (n - 1 - j) * cell, Math.ceil(cell), Math.ceil(cell));
    }
  }
  g.fillStyle = palette.ink;
  g.textAlign = 'left';
  g.textBaseline = 'bottom';
  if (square.stripRight) g.fillText('angles now', s.leftCss + 4, y - 3);
  g.textBaseline = 'top';
  const notes = ['φa →, φb ↑ (from down)', 'red: A up', 'green: B up'];
  notes.forEach((note, k) => {
    const tx = square.stripRight ? s.leftCss + 4 : x + side + 10;
    const ty = square.stripRight ? y + side + 6 + k * (LEGEND_FONT_PX + 3) : y + k * (LEGEND_FONT_PX + 3);
    g.fillText(note, tx, ty);
  });
}

const DEG = Math.PI / 180;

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
