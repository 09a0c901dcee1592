// The run so far, one row per drawn frame, in the CLI's columns and units (crates/cli/src/output.rs):
// t s, θa θb rad, ωa ωb rad/s, E J, a′ and b′ in m from O (y up). Only the newest
// TRAJECTORY_MAX_ROWS rows are kept; a reset, preset or new settings start a new recording.
import type { Simulation } from './loader';

export const TRAJECTORY_COLUMNS = [
  't',
  'theta_a',
  'theta_b',
  'omega_a',
  'omega_b',
  'energy',
  'xa_end',
  'ya_end',
  'xb_end',
  'yb_end',
] as const;
export type TrajectoryColumn = (typeof TRAJECTORY_COLUMNS)[number];

/** About 2 h at 30 fps; 16 MB of float64 at most. */
export const TRAJECTORY_MAX_ROWS = 200_000;
const WIDTH = TRAJECTORY_COLUMNS.length;
const INITIAL_ROWS = 4096;
/** Indices of a′ and b′ (x) in `Simulation.points()` ([O, a_start, a′, p, b_start, b′] as x,y pairs). */
const A_END_X = 4;
const B_END_X = 10;

export class Trajectory {
  /** Ring buffer of rows; `start` is the oldest, `count` rows are valid. */
  private data = new Float64Array(INITIAL_ROWS * WIDTH);
  private start = 0;
  private count = 0;
  /** Rows dropped from the front since the recording began. */
  dropped = 0;

  constructor(private readonly maxRows = TRAJECTORY_MAX_ROWS) {}

  get length(): number {
    return this.count;
  }

  clear(): void {
    this.start = 0;
    this.count = 0;
    this.dropped = 0;
  }

  /** Records the simulation's current state unless time has not moved since the last row. */
  record(sim: Simulation): void {
    const state = sim.state();
    const tSecs = state[0] ?? NaN;
    if (this.count > 0 && !(tSecs > this.lastT())) return;
    const points = sim.points();
    const row = this.nextSlot();
    const d = this.data;
    d[row] = tSecs;
    d[row + 1] = state[1] ?? NaN;
    d[row + 2] = state[2] ?? NaN;
    d[row + 3] = state[3] ?? NaN;
    d[row + 4] = state[4] ?? NaN;
    d[row + 5] = sim.energy();
    d[row + 6] = points[A_END_X] ?? NaN;
    d[row + 7] = points[A_END_X + 1] ?? NaN;
    d[row + 8] = points[B_END_X] ?? NaN;
    d[row + 9] = points[B_END_X + 1] ?? NaN;
  }

  /** Rows oldest first (copies). */
  rows(): number[][] {
    const out: number[][] = [];
    this.forEachRow((row) => out.push(Array.from(row)));
    return out;
  }

  toCsv(): string {
    const lines: string[] = [TRAJECTORY_COLUMNS.join(',')];
    this.forEachRow((row) => lines.push(Array.from(row, formatNumber).join(',')));
    return `${lines.join('\n')}\n`;
  }

  /** The CLI's JSON shape: params, initial state, duration, samples keyed by column. */
  toJson(params: object, initialState: readonly number[]): string {
    const samples: Record<TrajectoryColumn, number>[] = [];
    this.forEachRow((row) => {
      const sample = {} as Record<TrajectoryColumn, number>;
      TRAJECTORY_COLUMNS.forEach((key, index) => {
        sample[key] = row[index] ?? NaN;
      });
      samples.push(sample);
    });
    const durationSecs = this.count > 0 ? this.lastT() - (this.data[this.start * WIDTH] ?? 0) : 0;
    return `${JSON.stringify({ params, state: initialState, duration: durationSecs, samples })}\n`;
  }

  private lastT(): number {
    const last = (this.start + this.count - 1) % this.capacityRows();
    return this.data[last * WIDTH] ?? NaN;
  }

  private capacityRows(): number {
    return this.data.length / WIDTH;
  }

  /** Index of the slot for a new row: grows the buffer up to the cap, then overwrites the oldest. */
  private nextSlot(): number {
    if (this.count === this.capacityRows() && this.count < this.maxRows) {
      const grown = new Float64Array(Math.min(this.maxRows, this.count * 2) * WIDTH);
      let offset = 0;
      this.forEachRow((row) => {
        grown.set(row, offset);
        offset += WIDTH;
      });
      this.data = grown;
      this.start = 0;
    }
    const capacity = this.capacityRows();
    if (this.count < capacity) {
      const slot = (this.start + this.count) % capacity;
      this.count += 1;
      return slot * WIDTH;
    }
    const slot = this.start;
    this.start = (this.start + 1) % capacity;
    this.dropped += 1;
    return slot * WIDTH;
  }

  private forEachRow(visit: (row: Float64Array) => void): void {
    const capacity = this.capacityRows();
    for (let i = 0; i < this.count; i += 1) {
      const slot = (this.start + i) % capacity;
      visit(this.data.subarray(slot * WIDTH, slot * WIDTH + WIDTH));
    }
  }
}

/** The shortest decimal that parses back to the same float64 (String(x)), keeping −0's sign. */
export function formatNumber(value: number): string {
  return Object.is(value, -0) ? '-0' : String(value);
}
