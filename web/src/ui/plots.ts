// Live plots: the seed's two-panel figure — angles θa, θb (rad) and rates ωa, ωb
// (rad/s) against time over the last WINDOW_SECS — a phase view (θb against θa, or ω against θ
// for one link, selectable) over the same window, and an energy read-out (total, kinetic,
// potential, the work W done on the pendulum, and the drift). LineChart (./chart.ts) draws;
// this module keeps the samples.
//
// The drift says whether the integrator is honest, so only the integrator moves it: the core
// keeps the ledger (`Energies`), E₀ and the work W of gravity changes, the hand and damping since
// it started, and the drift is (E − E₀ − W) / |E₀|. It stays meaningful while the pendulum is
// held, steered or damped; the note says what W holds. Editing a constant, setting or posing
// the state starts the ledger over (those are not work), and the note says so for a moment.
//
// Cost: `update` runs every frame (a few array writes); the charts and read-out are redrawn at
// most every UPDATE_MS and only while the panel is open. Samples live in preallocated
// Float64Arrays of twice the capacity, slid back with copyWithin when the end is reached, so the
// window is always one contiguous subarray handed to the charts without copying.
//
// Layout: the charts take the section's width (measured, and re-measured when it changes) and a
// height that grows with it; on the desktop layout the open plots widen the panel (style.css,
// `#app.plots-open`). The time axis spans the data so far, up to WINDOW_SECS (`timeRange`), so it
// is not mostly empty at the start. Numbers on the axes are formatted with `safeLocale()`.
import { LineChart, type ChartOptions } from './chart';
import { safeLocale } from '../locale';
import { isDesktopLayout } from './layout';
import type { Pendulum, PendulumSnapshot } from '../wasm/pendulum';

/** Seconds of simulated time shown. */
export const WINDOW_SECS = 10;
/** Redraw at most this often (≈ 10 Hz). */
const UPDATE_MS = 100;
/** Samples kept: 10 s at up to ~400 frames/s. */
const CAPACITY = 4096;
/** How long a restart note stays up. */
const NOTE_MS = 4000;
/** The time axis spans at least this much (a run that has just started, or a single sample). */
export const MIN_TIME_SPAN_SECS = 0.5;

/** Chart heights follow the width: 140–220 px for the time charts, 180–320 px for the phase view. */
function chartHeight(width: number): number {
  return Math.round(Math.min(220, Math.max(140, 0.4 * width)));
}
function phaseHeight(width: number): number {
  return Math.round(Math.min(320, Math.max(180, 0.55 * width)));
}

/**
 * The time axis for data from `min` to `max` s: the data so far, up to the last WINDOW_SECS, and
 * at least MIN_TIME_SPAN_SECS wide.
 */
export function timeRange(min: number | null, max: number | null): [number, number] {
  const hi = typeof max === 'number' && Number.isFinite(max) ? max : 0;
  const first = typeof min === 'number' && Number.isFinite(min) ? min : hi;
  const lo = Math.max(first, hi - WINDOW_SECS);
  return [lo, Math.max(hi, lo + MIN_TIME_SPAN_SECS)];
}

/** Axis numbers in a locale Intl accepts (navigator.language may be 'C'). */
let numberFormat: Intl.NumberFormat | null = null;
function formatTick(value: number): string {
  numberFormat ??= new Intl.NumberFormat(safeLocale(), { maximumFractionDigits: 3 });
  return numberFormat.format(value);
}

/** What the note says, by its `data-reason`. */
export const ENERGY_NOTES = {
  params: 'the ledger started over: the constants changed',
  jump: 'the ledger started over: the state was set or posed',
} as const;
type RestartReason = keyof typeof ENERGY_NOTES;

/** "W holds …": each kind of work done since the ledger started, J. */
function workNote(e: PendulumSnapshot['energy']): string {
  const j = (value: number): string => `${value >= 0 ? '+' : ''}${value.toFixed(5)} J`;
  return `W holds the work of gravity changes ${j(e.workGravityJ)}, the hand ${j(e.workHandJ)}, damping ${j(e.workDampingJ)}`;
}

/** The phase view's pairs: [id, label, x column, y column, x unit, y unit]. */
const PHASE_PAIRS = [
  { id: 'theta', label: 'θb against θa', x: 'θa', y: 'θb', xUnit: 'θa (rad)', yUnit: 'θb (rad)' },
  { id: 'a', label: 'ωa against θa', x: 'θa', y: 'ωa', xUnit: 'θa (rad)', yUnit: 'ωa (rad/s)' },
  { id: 'b', label: 'ωb against θb', x: 'θb', y: 'ωb', xUnit: 'θb (rad)', yUnit: 'ωb (rad/s)' },
] as const;
type PhasePair = (typeof PHASE_PAIRS)[number];
type ColumnName = 'θa' | 'θb' | 'ωa' | 'ωb';

/** "+0.0000 %" (drift in percent, sign always shown). */
export function formatDrift(percent: number): string {
  if (!Number.isFinite(percent)) return '—';
  const text = percent.toFixed(4);
  return `${percent >= 0 && !text.startsWith('-') ? '+' : ''}${text} %`;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

class Column {
  readonly data = new Float64Array(CAPACITY * 2);
}

/** The link constants, to tell an edit of them from a jump of the state (both restart the ledger). */
function linkKey(pendulum: Pendulum): string {
  return Object.values(pendulum.linkParams()).join(',');
}

export class Plots {
  readonly details: HTMLDetailsElement;
  private readonly anglesBox: HTMLDivElement;
  private readonly ratesBox: HTMLDivElement;
  private readonly phaseBox: HTMLDivElement;
  private readonly phaseSelect: HTMLSelectElement;
  private readonly out: Record<'total' | 'kinetic' | 'potential' | 'work' | 'drift', HTMLElement>;
  private readonly note: HTMLElement;
  private angles: LineChart | null = null;
  private rates: LineChart | null = null;
  private phase: LineChart | null = null;
  private phasePair: PhasePair = PHASE_PAIRS[0];
  private chartWidth = 0;

  private readonly t = new Column();
  private readonly columns: Record<ColumnName, Column> = { θa: new Column(), θb: new Column(), ωa: new Column(), ωb: new Column() };
  private begin = 0;
  private end = 0;

  private lastUpdateMs = -Infinity;
  /** E₀ of the ledger last seen, to notice a restart. */
  private ledgerStartJ: number | null = null;
  private restart: { readonly reason: RestartReason; readonly untilMs: number } | null = null;
  private paramsSim: Pendulum | null = null;
  private linkParams = '';

  constructor(parent: HTMLElement, before: Node | null = null) {
    this.details = el('details', { id: 'plots' });
    if (isDesktopLayout()) this.details.open = true;
    this.details.append(el('summary', {}, 'Plots'));
    const body = el('div', { class: 'plots-body' });
    this.anglesBox = el('div', { class: 'plot', id: 'plot-angles', role: 'img', 'aria-label': 'θa, θb (rad) against time' });
    this.ratesBox = el('div', { class: 'plot', id: 'plot-rates', role: 'img', 'aria-label': 'ωa, ωb (rad/s) against time' });
    const phaseRow = el('div', { class: 'setting' });
    this.phaseSelect = el('select', { id: 'phase-pair' });
    for (const pair of PHASE_PAIRS) this.phaseSelect.append(el('option', { value: pair.id }, pair.label));
    phaseRow.append(el('label', { for: 'phase-pair' }, 'Phase view'), this.phaseSelect);
    this.phaseBox = el('div', { class: 'plot phase', id: 'plot-phase', role: 'img', 'aria-label': 'Phase view' });
    const energy = el('dl', { class: 'energy', id: 'energy-readout' });
    const row = (label: string, id: string): HTMLElement => {
      const dd = el('dd', { id });
      const div = el('div');
      div.append(el('dt', {}, label), dd);
      energy.append(div);
      return dd;
    };
    this.out = {
      total: row('E total', 'energy-total'),
      kinetic: row('kinetic', 'energy-kinetic'),
      potential: row('potential', 'energy-potential'),
      work: row('work W', 'energy-work'),
      drift: row('drift E − E₀ − W', 'energy-drift'),
    };
    this.note = el('p', { id: 'energy-note', class: 'note' });
    this.note.hidden = true;
    body.append(this.anglesBox, this.ratesBox, phaseRow, this.phaseBox, energy, this.note);
    this.details.append(body);
    parent.insertBefore(this.details, before);
    this.details.addEventListener('toggle', () => {
      if (this.details.open) this.lastUpdateMs = -Infinity;
      this.markOpen();
    });
    this.phaseSelect.addEventListener('change', () => {
      this.phasePair = PHASE_PAIRS.find((pair) => pair.id === this.phaseSelect.value) ?? PHASE_PAIRS[0];
      this.phase?.destroy();
      this.phase = null;
      this.lastUpdateMs = -Infinity;
    });
    window.addEventListener('resize', () => {
      this.chartWidth = 0;
    });
    // The section's width also changes without a window resize (the panel widens while the
    // plots are open, a side panel folds): measure again then.
    if (typeof ResizeObserver === 'function') {
      let lastWidth = -1;
      new ResizeObserver(() => {
        const width = this.details.clientWidth;
        if (width === lastWidth) return;
        lastWidth = width;
        this.chartWidth = 0;
        this.lastUpdateMs = -Infinity;
      }).observe(this.details);
    }
    this.markOpen();
  }

  /** `#app.plots-open` while the plots are open: the desktop layout widens the panel then. */
  private markOpen(): void {
    this.details.closest('#app')?.classList.toggle('plots-open', this.details.open);
  }

  /** Forget the samples (a new run). */
  clear(): void {
    this.begin = 0;
    this.end = 0;
    this.ledgerStartJ = null;
    this.restart = null;
  }

  /** Called once per frame after drawing: records a sample, redraws at most every UPDATE_MS. */
  update(sim: Pendulum, snapshot: PendulumSnapshot, nowMs: number): void {
    const tSecs = snapshot.tSecs;
    if (sim !== this.paramsSim) {
      this.paramsSim = sim;
      this.linkParams = linkKey(sim);
      this.clear();
    }
    if (this.end > this.begin && tSecs < (this.t.data[this.end - 1] ?? NaN)) this.clear();
    const energy = snapshot.energy;
    // The constants are read only when the ledger restarted: only an edit of them or a jump does that.
    if (this.ledgerStartJ !== null && energy.initialJ !== this.ledgerStartJ) {
      const links = linkKey(sim);
      this.restart = { reason: links !== this.linkParams ? 'params' : 'jump', untilMs: nowMs + NOTE_MS };
      this.linkParams = links;
    }
    this.ledgerStartJ = energy.initialJ;

    if (this.end === 0 || tSecs > (this.t.data[this.end - 1] ?? NaN)) this.push(snapshot);

    if (!this.details.open || nowMs - this.lastUpdateMs < UPDATE_MS) return;
    this.lastUpdateMs = nowMs;
    this.draw();
    this.out.total.textContent = `${energy.totalJ.toFixed(5)} J`;
    this.out.kinetic.textContent = `${energy.kineticJ.toFixed(5)} J`;
    this.out.potential.textContent = `${energy.potentialJ.toFixed(5)} J`;
    const workJ = energy.workGravityJ + energy.workHandJ + energy.workDampingJ;
    this.out.work.textContent = `${workJ.toFixed(5)} J`;
    const scaleJ = Math.abs(energy.initialJ);
    this.out.drift.textContent = formatDrift(scaleJ > 1e-12 ? (energy.driftJ / scaleJ) * 100 : NaN);
    this.showNote(energy, nowMs);
  }

  /** A restart for a moment, else what W holds (hidden while W is still zero). */
  private showNote(energy: PendulumSnapshot['energy'], nowMs: number): void {
    const restart = this.restart !== null && nowMs < this.restart.untilMs ? this.restart.reason : null;
    const worked = energy.workGravityJ !== 0 || energy.workHandJ !== 0 || energy.workDampingJ !== 0;
    this.note.hidden = restart === null && !worked;
    if (this.note.hidden) return;
    this.note.textContent = restart === null ? workNote(energy) : ENERGY_NOTES[restart];
    this.note.dataset['reason'] = restart ?? 'work';
  }

  private push(snapshot: PendulumSnapshot): void {
    const all = [this.t, this.columns.θa, this.columns.θb, this.columns.ωa, this.columns.ωb];
    if (this.end === CAPACITY * 2) {
      // Slide the newest window back to the front.
      const keep = Math.min(this.end - this.begin, CAPACITY - 1);
      const from = this.end - keep;
      for (const c of all) c.data.copyWithin(0, from, this.end);
      this.begin = 0;
      this.end = keep;
    }
    const i = this.end++;
    const values = [snapshot.tSecs, snapshot.thetaARad, snapshot.thetaBRad, snapshot.omegaARadps, snapshot.omegaBRadps];
    all.forEach((column, k) => {
      column.data[i] = values[k] ?? NaN;
    });
    const oldest = snapshot.tSecs - WINDOW_SECS;
    while (this.begin < this.end - 1 && (this.t.data[this.begin] ?? NaN) < oldest) this.begin++;
    if (this.end - this.begin > CAPACITY) this.begin = this.end - CAPACITY;
  }

  private window(column: Column): Float64Array {
    return column.data.subarray(this.begin, this.end);
  }

  private draw(): void {
    const width = this.chartWidth > 0 ? this.chartWidth : Math.max(160, Math.floor(this.details.clientWidth) - 4);
    if (this.angles === null || this.rates === null) {
      this.angles = new LineChart(this.anglesBox, timeChart('rad', ['θa', 'θb']), width, chartHeight(width));
      this.rates = new LineChart(this.ratesBox, timeChart('rad/s', ['ωa', 'ωb']), width, chartHeight(width));
    } else if (width !== this.chartWidth) {
      this.angles.setSize(width, chartHeight(width));
      this.rates.setSize(width, chartHeight(width));
      this.phase?.setSize(width, phaseHeight(width));
    }
    this.phase ??= new LineChart(this.phaseBox, phaseChart(this.phasePair), width, phaseHeight(width));
    this.chartWidth = width;
    const t = this.window(this.t);
    const c = this.columns;
    this.angles.draw([
      { xs: t, ys: this.window(c.θa) },
      { xs: t, ys: this.window(c.θb) },
    ]);
    this.rates.draw([
      { xs: t, ys: this.window(c.ωa) },
      { xs: t, ys: this.window(c.ωb) },
    ]);
    this.phase.draw([{ xs: this.window(c[this.phasePair.x]), ys: this.window(c[this.phasePair.y]) }]);
    const tMax = t.length > 0 ? (t[t.length - 1] ?? 0) : 0;
    this.details.dataset['tMax'] = tMax.toFixed(3);
    const [axisMin, axisMax] = timeRange(t.length > 0 ? (t[0] ?? null) : null, t.length > 0 ? tMax : null);
    this.details.dataset['axisMin'] = axisMin.toFixed(3);
    this.details.dataset['axisMax'] = axisMax.toFixed(3);
    this.details.dataset['chartWidth'] = String(width);
    this.details.dataset['samples'] = String(t.length);
    this.phaseBox.dataset['pair'] = this.phasePair.id;
    this.phaseBox.setAttribute('aria-label', `Phase view: ${this.phasePair.yUnit} against ${this.phasePair.xUnit}`);
    this.phaseBox.dataset['points'] = String(t.length);
  }
}

/** A range padded by 5 % each side, so a still pendulum (min = max) still gets an axis. */
function padded(min: number | null, max: number | null): [number, number] {
  if (min === null || max === null) return [-1, 1];
  const span = Math.max(max - min, 1e-3);
  return [min - 0.05 * span, max + 0.05 * span];
}

function timeChart(unit: string, labels: readonly [string, string]): ChartOptions {
  return {
    xLabel: 't (s)',
    yLabel: unit,
    series: [
      { label: labels[0], colour: '#f6c945', widthPx: 1.5 },
      { label: labels[1], colour: '#5ec8f2', widthPx: 1.5 },
    ],
    xRange: timeRange,
    yRange: padded,
    formatTick,
  };
}

function phaseChart(pair: PhasePair): ChartOptions {
  return {
    xLabel: pair.xUnit,
    yLabel: pair.yUnit,
    series: [{ label: pair.label, colour: '#b58cff', widthPx: 1.25 }],
    xRange: padded,
    yRange: padded,
    formatTick,
  };
}
