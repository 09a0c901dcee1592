// Live plots (issue 4 §1): the seed's two-panel figure — angles θa, θb (rad) and rates ωa, ωb
// (rad/s) against time over the last WINDOW_SECS — and an energy read-out (total, kinetic,
// potential, drift from the start in percent). uPlot draws; this module keeps the samples.
//
// Cost: `sample` runs every frame (a few array writes); the charts and read-out are redrawn at
// most every UPDATE_MS and only while the panel is open. Samples live in preallocated
// Float64Arrays of twice the capacity, slid back with copyWithin when the end is reached, so the
// window is always one contiguous subarray handed to `setData` without copying.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import type { Simulation } from '../loader';
import { readLinkParams, type LinkParams } from '../model';

/** Seconds of simulated time shown. */
export const WINDOW_SECS = 10;
/** Redraw at most this often (≈ 10 Hz). */
const UPDATE_MS = 100;
/** Samples kept: 10 s at up to ~400 frames/s. */
const CAPACITY = 4096;
/** How long the "baseline restarted" note stays up. */
const NOTE_MS = 4000;
/** Narrow screens get the panel folded. */
const DESKTOP_QUERY = '(min-width: 900px) and (min-height: 501px)';
const CHART_HEIGHT = 140;

/** Kinetic energy (J) of the two links: T = ½(M33 ωa² + 2 M34 ωa ωb + M44 ωb²). */
export function kineticEnergy(p: LinkParams, thetaA: number, thetaB: number, omegaA: number, omegaB: number): number {
  const m33 = p.I_a + p.m_a * p.x_a * p.x_a + p.m_b * p.x_p * p.x_p;
  const m44 = p.I_b + p.m_b * p.x_b * p.x_b;
  const m34 = p.m_b * p.x_p * p.x_b * Math.cos(thetaA - thetaB);
  return 0.5 * (m33 * omegaA * omegaA + 2 * m34 * omegaA * omegaB + m44 * omegaB * omegaB);
}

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

export class Plots {
  readonly details: HTMLDetailsElement;
  private readonly anglesBox: HTMLDivElement;
  private readonly ratesBox: HTMLDivElement;
  private readonly out: Record<'total' | 'kinetic' | 'potential' | 'drift', HTMLElement>;
  private readonly note: HTMLElement;
  private angles: uPlot | null = null;
  private rates: uPlot | null = null;
  private chartWidth = 0;

  private readonly t = new Column();
  private readonly thA = new Column();
  private readonly thB = new Column();
  private readonly omA = new Column();
  private readonly omB = new Column();
  private begin = 0;
  private end = 0;

  private lastUpdateMs = -Infinity;
  private lastGravity: [number, number] | null = null;
  private baselineJ: number | null = null;
  private noteUntilMs = -Infinity;
  private params: LinkParams | null = null;
  private paramsSim: Simulation | null = null;

  constructor(parent: HTMLElement, before: Node | null = null) {
    this.details = el('details', { id: 'plots' });
    if (window.matchMedia(DESKTOP_QUERY).matches) this.details.open = true;
    this.details.append(el('summary', {}, 'Plots'));
    const body = el('div', { class: 'plots-body' });
    this.anglesBox = el('div', { class: 'plot', id: 'plot-angles', 'aria-label': 'θa, θb (rad) against time' });
    this.ratesBox = el('div', { class: 'plot', id: 'plot-rates', 'aria-label': 'ωa, ωb (rad/s) against time' });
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
      drift: row('drift', 'energy-drift'),
    };
    this.note = el('p', { id: 'energy-baseline-note', class: 'note' }, 'baseline restarted: gravity changed');
    this.note.hidden = true;
    body.append(this.anglesBox, this.ratesBox, energy, this.note);
    this.details.append(body);
    parent.insertBefore(this.details, before);
    this.details.addEventListener('toggle', () => {
      if (this.details.open) this.lastUpdateMs = -Infinity;
    });
    window.addEventListener('resize', () => {
      this.chartWidth = 0;
    });
  }

  /** Forget the samples and the energy baseline (a new run). */
  clear(): void {
    this.begin = 0;
    this.end = 0;
    this.baselineJ = null;
    this.lastGravity = null;
    this.noteUntilMs = -Infinity;
  }

  /** Called once per frame after drawing: records a sample, redraws at most every UPDATE_MS. */
  update(sim: Simulation, nowMs: number): void {
    const state = sim.state();
    const tSecs = state[0] ?? NaN;
    if (sim !== this.paramsSim) {
      this.paramsSim = sim;
      this.params = null;
      this.clear();
    }
    if (this.end > this.begin && tSecs < this.t.data[this.end - 1]!) this.clear();

    const g = sim.gravity();
    const gx = g[0] ?? 0;
    const gy = g[1] ?? 0;
    if (this.lastGravity !== null && (this.lastGravity[0] !== gx || this.lastGravity[1] !== gy)) {
      this.baselineJ = null;
      this.noteUntilMs = nowMs + NOTE_MS;
    }
    this.lastGravity = [gx, gy];
    const energyJ = sim.energy();
    if (this.baselineJ === null) this.baselineJ = energyJ;

    if (this.end === 0 || tSecs > this.t.data[this.end - 1]!) this.push(state);

    if (!this.details.open || nowMs - this.lastUpdateMs < UPDATE_MS) return;
    this.lastUpdateMs = nowMs;
    this.draw();
    this.params ??= readLinkParams(sim.params());
    const kineticJ = kineticEnergy(this.params, state[1] ?? NaN, state[2] ?? NaN, state[3] ?? NaN, state[4] ?? NaN);
    this.out.total.textContent = `${energyJ.toFixed(5)} J`;
    this.out.kinetic.textContent = `${kineticJ.toFixed(5)} J`;
    this.out.potential.textContent = `${(energyJ - kineticJ).toFixed(5)} J`;
    const base = this.baselineJ;
    const drift = Math.abs(base) > 1e-12 ? ((energyJ - base) / Math.abs(base)) * 100 : NaN;
    this.out.drift.textContent = formatDrift(drift);
    this.note.hidden = nowMs >= this.noteUntilMs;
  }

  private push(state: ArrayLike<number>): void {
    if (this.end === CAPACITY * 2) {
      // Slide the newest window back to the front.
      const keep = Math.min(this.end - this.begin, CAPACITY - 1);
      const from = this.end - keep;
      for (const c of [this.t, this.thA, this.thB, this.omA, this.omB]) c.data.copyWithin(0, from, this.end);
      this.begin = 0;
      this.end = keep;
    }
    const i = this.end++;
    const tSecs = state[0] ?? NaN;
    this.t.data[i] = tSecs;
    this.thA.data[i] = state[1] ?? NaN;
    this.thB.data[i] = state[2] ?? NaN;
    this.omA.data[i] = state[3] ?? NaN;
    this.omB.data[i] = state[4] ?? NaN;
    const oldest = tSecs - WINDOW_SECS;
    while (this.begin < this.end - 1 && this.t.data[this.begin]! < oldest) this.begin++;
    if (this.end - this.begin > CAPACITY) this.begin = this.end - CAPACITY;
  }

  private draw(): void {
    const width = this.chartWidth > 0 ? this.chartWidth : Math.max(160, Math.floor(this.details.clientWidth) - 4);
    if (this.angles === null || this.rates === null) {
      this.angles = new uPlot(chartOptions(width, 'rad', ['θa', 'θb']), [[], [], []], this.anglesBox);
      this.rates = new uPlot(chartOptions(width, 'rad/s', ['ωa', 'ωb']), [[], [], []], this.ratesBox);
    } else if (width !== this.chartWidth) {
      this.angles.setSize({ width, height: CHART_HEIGHT });
      this.rates.setSize({ width, height: CHART_HEIGHT });
    }
    this.chartWidth = width;
    const b = this.begin;
    const e = this.end;
    const t = this.t.data.subarray(b, e);
    // uPlot reads typed arrays as it does number[] (AlignedData allows TypedArray).
    this.angles.setData([t, this.thA.data.subarray(b, e), this.thB.data.subarray(b, e)]);
    this.rates.setData([t, this.omA.data.subarray(b, e), this.omB.data.subarray(b, e)]);
    const tMax = e > b ? (t[t.length - 1] ?? 0) : 0;
    this.details.dataset['tMax'] = tMax.toFixed(3);
    this.details.dataset['samples'] = String(e - b);
  }
}

function chartOptions(width: number, unit: string, labels: readonly [string, string]): uPlot.Options {
  const axis = (label: string): uPlot.Axis => ({
    label,
    stroke: '#c9cbe0',
    grid: { stroke: 'rgba(255,255,255,0.08)', width: 1 },
    ticks: { stroke: 'rgba(255,255,255,0.15)', width: 1 },
    size: 42,
    labelSize: 16,
  });
  return {
    width,
    height: CHART_HEIGHT,
    pxAlign: false,
    cursor: { show: false },
    legend: { live: false },
    scales: {
      x: {
        time: false,
        range: (_u, min, max) => {
          const lo = Math.max(min, max - WINDOW_SECS);
          return [lo, lo + WINDOW_SECS];
        },
      },
    },
    series: [
      { label: 't (s)' },
      { label: labels[0], stroke: '#f6c945', width: 1.5, points: { show: false } },
      { label: labels[1], stroke: '#5ec8f2', width: 1.5, points: { show: false } },
    ],
    axes: [axis('t (s)'), axis(unit)],
  };
}
