// The section's axes and key, drawn round the plot (the square Rust lays out, renderer
// mapSquare) and never over it: θb from down in degrees across, p_b in J·s up, and in the strip
// the energy and the colour key: λ_T on viridis (the Lyapunov map's, constants().map's samples),
// linear from 0 to the largest λ_T so far rounded up (Rust's SectionRun), ticked in s⁻¹. Part of the picture: clips and snapshots draw it
// (class canvas-overlay, capture/frame.ts).
import { degreeLabel, degreeTicks, niceTicks } from '../../ui/ticks';
import { constants } from '../../wasm/constants';
import type { MapSquare } from '../../wasm/renderer';
import { CanvasOverlay, type OverlayView } from '../../ui/canvas-overlay';

const INK = '#cfd6e4';
const FAINT = 'rgba(207, 214, 228, 0.45)';
const FONT_PX = 11;
const BAR_CSS = 14;
const TICK_CSS = 4;
const DEG = Math.PI / 180;

/** What the key shows. */
export interface SectionKeyView extends OverlayView {
  readonly square: MapSquare;
  /** The running section's numbers; null: none accepted yet (the axes wait). */
  readonly section: {
    readonly energyJ: number;
    /** [θb min, θb max, p_b min, p_b max]: rad from down, J·s. */
    readonly window: readonly number[];
    readonly topPerSec: number;
    readonly tauSecs: number;
  } | null;
}

export class SectionKey {
  private readonly overlay: CanvasOverlay;

  constructor(canvas: HTMLCanvasElement) {
    this.overlay = new CanvasOverlay(canvas, 'section-key');
  }

  hide(): void {
    this.overlay.hide();
  }

  show(view: SectionKeyView): void {
    this.overlay.show(view, drawKey);
  }
}

/** The plot's frame, and once a section runs its axes and the strip's key. */
function drawKey(g: CanvasRenderingContext2D, view: SectionKeyView): void {
  g.font = `${FONT_PX}px system-ui, sans-serif`;
  g.fillStyle = INK;
  g.strokeStyle = FAINT;
  g.lineWidth = 1;
  const { square } = view;
  g.strokeRect(square.leftCss - 0.5, square.topCss - 0.5, square.sideCss + 1, square.sideCss + 1);
  if (view.section === null || square.strip.widthCss <= 0) return;
  drawAxes(g, square, view.section.window);
  drawStrip(g, square, view.section);
}

/** θb across under the plot, p_b up left of it, each with its name and unit. */
function drawAxes(g: CanvasRenderingContext2D, square: MapSquare, window: readonly number[]): void {
  const [t0 = -Math.PI, t1 = Math.PI, p0 = -1, p1 = 1] = window;
  const { leftCss: x, topCss: y, sideCss: side } = square;
  g.strokeStyle = INK;
  g.textAlign = 'center';
  g.textBaseline = 'top';
  for (const degrees of degreeTicks(t0, t1)) {
    const px = Math.round(x + ((degrees * DEG - t0) / (t1 - t0)) * side) + 0.5;
    line(g, px, y + side + 1, px, y + side + 1 + TICK_CSS);
    g.fillText(degreeLabel(degrees), px, y + side + TICK_CSS + 2);
  }
  g.fillText('θb, link B from down (°)', x + side / 2, y + side + TICK_CSS + FONT_PX + 6);
  g.textAlign = 'right';
  g.textBaseline = 'middle';
  // Small momenta are ticked in a power of ten of J·s (10⁻³ J·s for the seed's links), so the
  // labels stay short beside the plot.
  const power = p1 > 0 && p1 < 0.1 ? 3 * Math.floor(Math.log10(p1) / 3) : 0;
  const unit = power === 0 ? 'J·s' : `10${superscript(power)} J·s`;
  const ticks = niceTicks(p0, p1, 4);
  const step = ((ticks[1] ?? 1) - (ticks[0] ?? 0)) / 10 ** power;
  const decimals = Math.min(20, Math.max(0, -Math.floor(Math.log10(step))));
  for (const p of ticks) {
    const py = Math.round(y + ((p1 - p) / (p1 - p0)) * side) + 0.5;
    line(g, x - 1 - TICK_CSS, py, x - 1, py);
    g.fillText((p / 10 ** power).toFixed(decimals).replace('-', '−'), x - TICK_CSS - 3, py);
  }
  g.save();
  g.translate(x - 30, y + side / 2);
  g.rotate(-Math.PI / 2);
  g.textAlign = 'center';
  g.textBaseline = 'alphabetic';
  g.fillText(`p_b, link B’s momentum (${unit})`, 0, 0);
  g.restore();
}

/** The energy and the λ_T colour bar, in the strip beside (or under) the plot. */
function drawStrip(
  g: CanvasRenderingContext2D,
  square: MapSquare,
  section: { readonly energyJ: number; readonly topPerSec: number; readonly tauSecs: number },
): void {
  const c = constants().map;
  const s = square.strip;
  const right = square.stripRight;
  const energy = `E = ${section.energyJ.toFixed(4).replace('-', '−')} J`;
  const surface = 'at θa = 0 (A straight down), ωa > 0';
  const bar = right
    ? { x: s.leftCss + 16, y: s.topCss + 4 * FONT_PX + 22, w: BAR_CSS, h: Math.max(40, s.heightCss - 5 * FONT_PX - 60) }
    : { x: s.leftCss, y: s.topCss + FONT_PX + 12, w: Math.max(40, s.widthCss - 150), h: BAR_CSS - 2 };
  g.fillStyle = INK;
  g.textAlign = 'left';
  g.textBaseline = 'top';
  g.font = `bold ${FONT_PX + 1}px system-ui, sans-serif`;
  g.fillText(energy, s.leftCss + (right ? 4 : 0), s.topCss + 2);
  const energyWidth = g.measureText(energy).width;
  g.font = `${FONT_PX}px system-ui, sans-serif`;
  if (right) {
    g.fillText('at θa = 0', s.leftCss + 4, s.topCss + FONT_PX + 6);
    g.fillText('(A straight down)', s.leftCss + 4, s.topCss + 2 * FONT_PX + 8);
    g.fillText('λ_T (s⁻¹)', s.leftCss + 4, bar.y - FONT_PX - 6);
  } else {
    g.fillText(surface, s.leftCss + energyWidth + 8, s.topCss + 3);
    g.fillText('λ_T (s⁻¹)', bar.x + bar.w + 24, bar.y - 3);
  }
  const top = section.topPerSec;
  const along = (lambda: number): number => {
    const f = Math.min(1, Math.max(0, lambda / top));
    return right ? bar.y + (1 - f) * bar.h : bar.x + f * bar.w;
  };
  const gradient = right ? g.createLinearGradient(0, bar.y + bar.h, 0, bar.y) : g.createLinearGradient(bar.x, 0, bar.x + bar.w, 0);
  const samples = c.colourBarSamples;
  for (let k = 0; k < samples; k++) {
    const [r = 0, gr = 0, b = 0] = c.colourBar.slice(3 * k, 3 * k + 3);
    gradient.addColorStop(k / (samples - 1), `rgb(${r}, ${gr}, ${b})`);
  }
  g.fillStyle = gradient;
  g.fillRect(bar.x, bar.y, bar.w, bar.h);
  g.fillStyle = INK;
  g.strokeStyle = INK;
  g.textAlign = right ? 'left' : 'center';
  g.textBaseline = right ? 'middle' : 'top';
  for (const lambda of niceTicks(0, top, 4)) {
    const p = Math.round(along(lambda)) + 0.5;
    const text = String(Number(lambda.toPrecision(3)));
    if (right) {
      line(g, bar.x + bar.w, p, bar.x + bar.w + TICK_CSS, p);
      g.fillText(text, bar.x + bar.w + TICK_CSS + 3, p);
    } else {
      line(g, p, bar.y + bar.h, p, bar.y + bar.h + TICK_CSS);
      g.fillText(text, p, bar.y + bar.h + TICK_CSS + 1);
    }
  }
  g.textAlign = 'left';
  g.textBaseline = 'top';
  const words = ['dark: regular', 'bright: chaotic'];
  words.forEach((word, k) => {
    const wx = right ? s.leftCss + 4 : bar.x + bar.w + 24;
    const wy = right ? bar.y + bar.h + 8 + k * (FONT_PX + 4) : bar.y + FONT_PX - 1 + k * (FONT_PX + 2);
    g.fillText(word, wx, wy);
  });
}

/** An exponent in superscript digits, with a true minus sign. */
function superscript(exponent: number): string {
  const digits = '⁰¹²³⁴⁵⁶⁷⁸⁹';
  const text = String(Math.abs(exponent)).replace(/\d/g, (d) => digits[Number(d)] ?? '');
  return exponent < 0 ? `⁻${text}` : text;
}

function line(g: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number): void {
  g.beginPath();
  g.moveTo(x0, y0);
  g.lineTo(x1, y1);
  g.stroke();
}
