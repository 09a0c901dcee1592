// The curve over the canvas: the chaotic fraction against energy on the page's chart, its
// standard error as a band, the minimum, the flip energies and the maximum as dashed marks, a
// title and a caption saying what was computed. It draws only when the curve or its size changed.
import { LineChart, type ChartMark } from '../../ui/chart';
import type { ChaosByEnergyNow } from './test-api';

const CURVE_COLOUR = '#7aa2ff';
const BAND_COLOUR = 'rgba(122,162,255,0.28)';
const FLIP_COLOUR = '#ffb86b';
const BOUND_COLOUR = '#9aa3c7';

/** Tick text: no "-0", at most three decimals. */
function tick(value: number): string {
  const text = String(Number(value.toFixed(3)));
  return text === '-0' ? '0' : text;
}

export class EnergyPlot {
  private readonly box: HTMLDivElement;
  private readonly title: HTMLParagraphElement;
  private readonly caption: HTMLParagraphElement;
  private readonly chart: LineChart;
  /** The run's energies, J: the x axis spans them before every energy has a point. */
  private rangeJ: [number, number] | null = null;
  private drawn: { curve: ChaosByEnergyNow | null; widthPx: number; heightPx: number; note: string } | null = null;

  constructor(stage: HTMLElement) {
    this.box = document.createElement('div');
    this.box.id = 'energy-view';
    this.box.hidden = true;
    // Its own room: placed over the canvas by place(), never taking a press.
    Object.assign(this.box.style, {
      position: 'absolute',
      pointerEvents: 'none',
      padding: '8px 10px',
      borderRadius: '8px',
      background: 'var(--panel-solid)',
      border: '1px solid var(--line)',
    });
    this.title = document.createElement('p');
    this.caption = document.createElement('p');
    for (const text of [this.title, this.caption]) Object.assign(text.style, { margin: '0 0 4px', fontSize: '13px' });
    this.title.style.fontWeight = '600';
    this.caption.style.color = 'var(--muted)';
    this.caption.style.fontSize = '12px';
    this.box.append(this.title);
    this.chart = new LineChart(
      this.box,
      {
        xLabel: 'energy E (J)',
        yLabel: 'chaotic fraction (0–1)',
        series: [
          { label: 'share of starts with λ_T > λ_c', colour: CURVE_COLOUR, widthPx: 2 },
          { label: '± 1 standard error', colour: BAND_COLOUR, widthPx: 6 },
        ],
        xRange: (min, max) => this.rangeJ ?? (min === null || max === null || min === max ? [min ?? 0, (max ?? 0) + 1] : [min, max]),
        yRange: () => [0, 1],
        formatTick: tick,
      },
      320,
      200,
    );
    this.box.append(this.caption);
    stage.append(this.box);
  }

  show(shown: boolean): void {
    this.box.hidden = !shown;
  }

  /** Places it over the canvas's free part (below the read-out; above the phone's panel) and draws `curve`. */
  draw(canvas: HTMLCanvasElement, curve: ChaosByEnergyNow | null, rangeJ: [number, number] | null, note: string): void {
    this.rangeJ = rangeJ;
    const stage = canvas.getBoundingClientRect();
    const phone = stage.width < 700;
    const panel = document.getElementById('controls')?.getBoundingClientRect();
    // On a phone the panel lies over the canvas's lower part; on a desktop it is beside it.
    const bottomCss = phone && panel !== undefined && panel.top > stage.top ? Math.max(0, stage.bottom - panel.top) : 0;
    const topCss = phone ? 150 : 90;
    const widthPx = Math.round(Math.min(stage.width - 24, 900));
    const heightPx = Math.round(Math.max(180, Math.min(520, stage.height - topCss - bottomCss - 110)));
    Object.assign(this.box.style, { left: `${Math.round((stage.width - widthPx) / 2) - 10}px`, top: `${topCss}px` });
    this.chart.setSize(widthPx, heightPx);
    const last = this.drawn;
    if (last?.curve === curve && last.widthPx === widthPx && last.heightPx === heightPx && last.note === note) return;
    this.drawn = { curve, widthPx, heightPx, note };
    this.title.textContent = 'Chaotic fraction of the energy surface, against energy';
    this.caption.textContent = note;
    const points = curve?.points ?? [];
    const xs = Float64Array.from(points, (p) => p.energyJ);
    const fractions = Float64Array.from(points, (p) => p.chaoticFraction);
    const marks: ChartMark[] =
      curve === null
        ? []
        : [
            { x: curve.marks.minimumJ, label: 'minimum', colour: BOUND_COLOUR },
            { x: curve.marks.outerFlipJ, label: 'B can flip', colour: FLIP_COLOUR },
            { x: curve.marks.innerFlipJ, label: 'A can flip', colour: FLIP_COLOUR },
            { x: curve.marks.maximumJ, label: 'maximum', colour: BOUND_COLOUR },
          ];
    this.chart.draw([{ xs, ys: fractions }], {
      bands: [
        {
          xs,
          lows: Float64Array.from(points, (p) => Math.max(0, p.chaoticFraction - p.standardError)),
          highs: Float64Array.from(points, (p) => Math.min(1, p.chaoticFraction + p.standardError)),
          colour: BAND_COLOUR,
        },
      ],
      marks,
    });
  }
}
