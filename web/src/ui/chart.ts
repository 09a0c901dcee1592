// A line chart on a canvas, for the live plots: lines through points in the order given (a
// time series, or a phase portrait that turns back on itself), axes with round-number ticks
// and a label each, a light grid, a legend of the series under it, and where asked shaded bands
// and labelled vertical marks (an error band, landmarks on the x axis). It draws only when told
// (`draw`), at the device's pixel ratio. About 2 KB gzipped, where a charting library was about
// 25: the plots come in the service worker's precache of a first visit.

import { niceTicks } from './ticks';

/** One line: its name in the legend, its colour and width (CSS px). */
export interface ChartSeries {
  readonly label: string;
  readonly colour: string;
  readonly widthPx: number;
}

export interface ChartOptions {
  readonly xLabel: string;
  readonly yLabel: string;
  readonly series: readonly ChartSeries[];
  /** The x axis's span for data from `min` to `max` (null when there is none). */
  readonly xRange: (min: number | null, max: number | null) => [number, number];
  /** The y axis's span for data from `min` to `max` (null when there is none). */
  readonly yRange: (min: number | null, max: number | null) => [number, number];
  /** A tick's text. */
  readonly formatTick: (value: number) => string;
}

/** A shaded band from `lows[i]` to `highs[i]` at `xs[i]` (an error band under a series). */
export interface ChartBand {
  readonly xs: Float64Array;
  readonly lows: Float64Array;
  readonly highs: Float64Array;
  readonly colour: string;
}

/** A labelled vertical line at `x` (a landmark on the x axis). */
export interface ChartMark {
  readonly x: number;
  readonly label: string;
  readonly colour: string;
}

/** What `draw` may add under and over the lines. */
export interface ChartExtras {
  readonly bands?: readonly ChartBand[];
  readonly marks?: readonly ChartMark[];
}

/** One series' points: `xs[i]`, `ys[i]`. */
export interface ChartLine {
  readonly xs: Float64Array;
  readonly ys: Float64Array;
}

const AXIS_COLOUR = '#c9cbe0';
const GRID_COLOUR = 'rgba(255,255,255,0.08)';
const TICK_COLOUR = 'rgba(255,255,255,0.15)';
const FONT_PX = 11;
const LABEL_FONT_PX = 12;
/** Room for the y ticks and the turned y label (left) and the x ticks and x label (bottom), CSS px. */
const LEFT_PX = 50;
const BOTTOM_PX = 34;
const TOP_PX = 8;
const RIGHT_PX = 10;
const TICK_PX = 4;
/** A mark's label row, CSS px: the labels sit over the plot, in as many rows as they need to not overlap. */
const MARK_ROW_PX = 14;
const MARK_ROWS_MAX = 3;
/** About one tick every this many CSS px. */
const X_TICK_SPACING_PX = 70;
const Y_TICK_SPACING_PX = 36;
/** Asked of niceTicks however small the chart: it then gives at least two. */
const MIN_TICKS = 4;

/** The smallest and largest of the lines' `key` values (NaN skipped), or nulls when there is none. */
function extent(lines: readonly ChartLine[], key: 'xs' | 'ys'): [number | null, number | null] {
  let min = Infinity;
  let max = -Infinity;
  for (const line of lines) {
    for (const v of line[key]) {
      if (v < min) min = v;
      if (v > max) max = v;
    }
  }
  return min <= max ? [min, max] : [null, null];
}

export class LineChart {
  readonly root: HTMLDivElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly context: CanvasRenderingContext2D | null;
  private widthPx = 0;
  private heightPx = 0;

  constructor(
    parent: HTMLElement,
    private readonly options: ChartOptions,
    widthPx: number,
    heightPx: number,
  ) {
    this.root = document.createElement('div');
    this.root.className = 'chart';
    this.canvas = document.createElement('canvas');
    this.context = this.canvas.getContext('2d');
    const legend = document.createElement('div');
    legend.className = 'chart-legend';
    for (const series of options.series) {
      const key = document.createElement('span');
      key.className = 'chart-key';
      const swatch = document.createElement('i');
      swatch.style.background = series.colour;
      key.append(swatch, series.label);
      legend.append(key);
    }
    this.root.append(this.canvas, legend);
    parent.append(this.root);
    this.setSize(widthPx, heightPx);
  }

  setSize(widthPx: number, heightPx: number): void {
    if (widthPx === this.widthPx && heightPx === this.heightPx) return;
    this.widthPx = widthPx;
    this.heightPx = heightPx;
    const ratio = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(widthPx * ratio);
    this.canvas.height = Math.round(heightPx * ratio);
    this.canvas.style.width = `${widthPx}px`;
    this.canvas.style.height = `${heightPx}px`;
  }

  destroy(): void {
    this.root.remove();
  }

  /** Draws `lines` (one per series, in the options' order) on fresh axes, with `extras` under and over them. */
  draw(lines: readonly ChartLine[], extras: ChartExtras = {}): void {
    const g = this.context;
    if (g === null) return;
    const { options } = this;
    const ratio = this.canvas.width / Math.max(1, this.widthPx);
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, this.widthPx, this.heightPx);
    const [x0, x1] = options.xRange(...extent(lines, 'xs'));
    const [y0, y1] = options.yRange(...extent(lines, 'ys'));
    const marks = extras.marks ?? [];
    const left = LEFT_PX;
    const top = TOP_PX + (marks.length > 0 ? MARK_ROWS_MAX * MARK_ROW_PX : 0);
    const plotW = Math.max(1, this.widthPx - LEFT_PX - RIGHT_PX);
    const plotH = Math.max(1, this.heightPx - top - BOTTOM_PX);
    const px = (x: number): number => left + ((x - x0) / (x1 - x0)) * plotW;
    const py = (y: number): number => top + plotH - ((y - y0) / (y1 - y0)) * plotH;

    // The grid lines and the tick marks each go into one path, stroked once: a stroke per line
    // costs more than the lines.
    const grid = new Path2D();
    const tickMarks = new Path2D();
    const segment = (path: Path2D, ax: number, ay: number, bx: number, by: number): void => {
      path.moveTo(ax, ay);
      path.lineTo(bx, by);
    };
    g.lineWidth = 1;
    g.font = `${FONT_PX}px system-ui, sans-serif`;
    g.fillStyle = AXIS_COLOUR;
    // The x ticks, their grid lines and numbers.
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const x of niceTicks(x0, x1, Math.max(MIN_TICKS, Math.round(plotW / X_TICK_SPACING_PX)))) {
      const at = px(x);
      segment(grid, at, top, at, top + plotH);
      segment(tickMarks, at, top + plotH, at, top + plotH + TICK_PX);
      g.fillText(options.formatTick(x), at, top + plotH + TICK_PX + 1);
    }
    // The y ticks.
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const y of niceTicks(y0, y1, Math.max(MIN_TICKS, Math.round(plotH / Y_TICK_SPACING_PX)))) {
      const at = py(y);
      segment(grid, left, at, left + plotW, at);
      segment(tickMarks, left - TICK_PX, at, left, at);
      g.fillText(options.formatTick(y), left - TICK_PX - 2, at);
    }
    g.strokeStyle = GRID_COLOUR;
    g.stroke(grid);
    g.strokeStyle = TICK_COLOUR;
    g.stroke(tickMarks);
    // The axes' labels: x under its numbers, y turned, left of its numbers.
    g.font = `${LABEL_FONT_PX}px system-ui, sans-serif`;
    g.textAlign = 'center';
    g.textBaseline = 'bottom';
    g.fillText(options.xLabel, left + plotW / 2, this.heightPx - 1);
    g.save();
    g.translate(LABEL_FONT_PX, top + plotH / 2);
    g.rotate(-Math.PI / 2);
    g.textBaseline = 'middle';
    g.fillText(options.yLabel, 0, 0);
    g.restore();

    // The marks' labels over the plot: each in the first row where it overlaps no label before it.
    g.font = `${FONT_PX}px system-ui, sans-serif`;
    g.textBaseline = 'bottom';
    const rowEnds: number[] = [];
    for (const mark of marks) {
      const at = px(mark.x);
      if (at < left - 0.5 || at > left + plotW + 0.5) continue;
      const width = g.measureText(mark.label).width;
      const from = Math.min(Math.max(left - LEFT_PX / 2, at - width / 2), this.widthPx - width);
      let row = rowEnds.findIndex((end) => end + 4 <= from);
      if (row < 0) row = Math.min(rowEnds.length, MARK_ROWS_MAX - 1);
      rowEnds[row] = from + width;
      g.fillStyle = mark.colour;
      g.textAlign = 'left';
      g.fillText(mark.label, from, top - (MARK_ROWS_MAX - 1 - row) * MARK_ROW_PX - 2);
    }

    // The bands, marks and lines, clipped to the plot's box.
    g.save();
    g.beginPath();
    g.rect(left, top, plotW, plotH);
    g.clip();
    for (const band of extras.bands ?? []) {
      const count = Math.min(band.xs.length, band.lows.length, band.highs.length);
      if (count === 0) continue;
      g.fillStyle = band.colour;
      g.beginPath();
      for (let i = 0; i < count; i++) g.lineTo(px(band.xs[i] ?? NaN), py(band.highs[i] ?? NaN));
      for (let i = count - 1; i >= 0; i--) g.lineTo(px(band.xs[i] ?? NaN), py(band.lows[i] ?? NaN));
      g.closePath();
      g.fill();
    }
    g.setLineDash([4, 4]);
    g.lineWidth = 1;
    for (const mark of marks) {
      g.strokeStyle = mark.colour;
      g.beginPath();
      g.moveTo(px(mark.x), top);
      g.lineTo(px(mark.x), top + plotH);
      g.stroke();
    }
    g.setLineDash([]);
    g.lineJoin = 'round';
    lines.forEach((line, k) => {
      const series = options.series[k];
      if (series === undefined) return;
      g.strokeStyle = series.colour;
      g.lineWidth = series.widthPx;
      g.beginPath();
      let drawing = false;
      const count = Math.min(line.xs.length, line.ys.length);
      for (let i = 0; i < count; i++) {
        const x = line.xs[i] ?? NaN;
        const y = line.ys[i] ?? NaN;
        if (!(Number.isFinite(x) && Number.isFinite(y))) {
          drawing = false;
          continue;
        }
        if (drawing) g.lineTo(px(x), py(y));
        else g.moveTo(px(x), py(y));
        drawing = true;
      }
      g.stroke();
    });
    g.restore();
  }
}
