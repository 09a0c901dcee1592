// The curve over the canvas: the chaotic fraction against energy on the page's chart, its
// standard error as a band, the minimum, the flip energies and the maximum as dashed marks, a
// title and a caption saying what was computed. It draws only when the curve or its size changed.
import { LineChart, type ChartMark } from '../../ui/chart';
import type { ChaosByEnergyNow } from './test-api';

const CURVE_COLOUR = '#7aa2ff';
const BAND_COLOUR = 'rgba(122,162,255,0.28)';
const FLIP_COLOUR = '#ffb86b';
const BOUND_COLOUR = '#9aa3c7';
const CHART_HEIGHT_START_PX = 200;
/** Space kept from the read-out, the panel and the canvas's sides, CSS px. */
const GAP_PX = 8;
/** The box's padding and border across, CSS px. */
const BOX_EXTRA_PX = 22;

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
  private drawn: { curve: ChaosByEnergyNow | null; key: string } | null = null;
  /** The chart's height now, CSS px. */
  private chartHeightPx = CHART_HEIGHT_START_PX;
  /** The placement and texts last laid out. */
  private placed = '';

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
      CHART_HEIGHT_START_PX,
    );
    this.box.append(this.caption);
    stage.append(this.box);
  }

  show(shown: boolean): void {
    this.box.hidden = !shown;
  }

  /** Places it over the canvas's free part (below the read-out; above the phone's folded panel) and draws `curve`. */
  draw(canvas: HTMLCanvasElement, curve: ChaosByEnergyNow | null, rangeJ: [number, number] | null, title: string, note: string): void {
    this.rangeJ = rangeJ;
    const stage = canvas.getBoundingClientRect();
    const hud = document.getElementById('hud')?.getBoundingClientRect();
    const panel = document.getElementById('controls')?.getBoundingClientRect();
    const topCss = Math.round((hud === undefined ? 0 : Math.max(0, hud.bottom - stage.top)) + GAP_PX);
    // On a phone the panel lies over the canvas's lower part; on a desktop it is beside it.
    const over = panel !== undefined && panel.top > stage.top + topCss && panel.left < stage.right - 1;
    const bottomCss = stage.bottom - (over ? panel.top : stage.bottom) + GAP_PX;
    const widthPx = Math.round(Math.min(stage.width - 2 * GAP_PX - BOX_EXTRA_PX, 900));
    const key = `${stage.width}×${stage.height}:${topCss}:${bottomCss}:${title}:${note}`;
    if (key !== this.placed) {
      this.placed = key;
      this.title.textContent = title;
      this.caption.textContent = note;
      // The chart takes what the title, caption and legend leave of the free height.
      const aroundPx = this.box.offsetHeight - this.chartHeightPx;
      const heightPx = Math.round(Math.max(160, Math.min(560, stage.height - topCss - bottomCss - aroundPx)));
      Object.assign(this.box.style, { left: `${Math.round((stage.width - widthPx - BOX_EXTRA_PX) / 2)}px`, top: `${topCss}px` });
      this.chart.setSize(widthPx, heightPx);
      this.chartHeightPx = heightPx;
    }
    const last = this.drawn;
    if (last?.curve === curve && last.key === key) return;
    this.drawn = { curve, key };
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
