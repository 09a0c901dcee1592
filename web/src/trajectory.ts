// The run so far, one row per drawn frame, in the CLI's columns and units (Rust's
// `TRAJECTORY_COLUMNS`, read through wasm/constants.ts): t s, θa θb rad, ωa ωb rad/s, E J, a′ and
// b′ in m from O (y up). Only the newest TRAJECTORY_MAX_ROWS rows are kept; a reset, preset or
// new settings start a new recording.
import { constants } from './wasm/constants';
import type { PendulumSnapshot } from './wasm/pendulum';

/** How each of Rust's columns reads from a snapshot. */
const COLUMN_VALUES: Readonly<Record<string, (s: PendulumSnapshot) => number>> = {
  t: (s) => s.tSecs,
  theta_a: (s) => s.thetaARad,
  theta_b: (s) => s.thetaBRad,
  omega_a: (s) => s.omegaARadps,
  omega_b: (s) => s.omegaBRadps,
  energy: (s) => s.energy.totalJ,
  xa_end: (s) => s.points.aEnd.x,
  ya_end: (s) => s.points.aEnd.y,
  xb_end: (s) => s.points.bEnd.x,
  yb_end: (s) => s.points.bEnd.y,
};

/** The columns and their readers; throws naming a column the page cannot fill. */
function columns(): { readonly names: readonly string[]; readonly values: ((s: PendulumSnapshot) => number)[] } {
  const names = constants().trajectoryColumns;
  const values = names.map((name) => {
    const value = COLUMN_VALUES[name];
    if (value === undefined) throw new Error(`the trajectory column "${name}" has no reader`);
    return value;
  });
  return { names, values };
}

/** About 2 h at 30 fps; 16 MB of float64 at most. */
export const TRAJECTORY_MAX_ROWS = 200_000;
const INITIAL_ROWS = 4096;

export class Trajectory {
  private readonly columns = columns();
  private readonly width = this.columns.names.length;
  /** Ring buffer of rows; `start` is the oldest, `count` rows are valid. */
  private data: Float64Array;
  private start = 0;
  private count = 0;
  /** Rows dropped from the front since the recording began. */
  dropped = 0;

  constructor(private readonly maxRows = TRAJECTORY_MAX_ROWS) {
    // In the constructor: a field's initialiser runs before `maxRows` is assigned.
    this.data = new Float64Array(Math.min(INITIAL_ROWS, maxRows) * this.width);
  }

  get length(): number {
    return this.count;
  }

  clear(): void {
    this.start = 0;
    this.count = 0;
    this.dropped = 0;
  }

  /** Records the pendulum as it is now unless time has not moved since the last row. */
  record(snapshot: PendulumSnapshot): void {
    if (this.count > 0 && !(snapshot.tSecs > this.lastT())) return;
    const row = this.nextSlot();
    this.columns.values.forEach((value, i) => {
      this.data[row + i] = value(snapshot);
    });
  }

  /** Rows oldest first (copies). */
  rows(): number[][] {
    const out: number[][] = [];
    this.forEachRow((row) => out.push(Array.from(row)));
    return out;
  }

  toCsv(): string {
    const lines: string[] = [this.columns.names.join(',')];
    this.forEachRow((row) => lines.push(Array.from(row, formatNumber).join(',')));
    return `${lines.join('\n')}\n`;
  }

  /** The CLI's JSON shape: params, initial state, duration, samples keyed by column. */
  toJson(params: object, initialState: readonly number[]): string {
    const samples: Record<string, number>[] = [];
    this.forEachRow((row) => {
      const sample: Record<string, number> = {};
      this.columns.names.forEach((key, index) => {
        sample[key] = row[index] ?? NaN;
      });
      samples.push(sample);
    });
    const durationSecs = this.count > 0 ? this.lastT() - (this.data[this.start * this.width] ?? 0) : 0;
    return `${JSON.stringify({ params, state: initialState, duration: durationSecs, samples })}\n`;
  }

  private lastT(): number {
    const last = (this.start + this.count - 1) % this.capacityRows();
    return this.data[last * this.width] ?? NaN;
  }

  private capacityRows(): number {
    return this.data.length / this.width;
  }

  /** Index of the slot for a new row: grows the buffer up to the cap, then overwrites the oldest. */
  private nextSlot(): number {
    if (this.count === this.capacityRows() && this.count < this.maxRows) {
      const grown = new Float64Array(Math.min(this.maxRows, this.count * 2) * this.width);
      let offset = 0;
      this.forEachRow((row) => {
        grown.set(row, offset);
        offset += this.width;
      });
      this.data = grown;
      this.start = 0;
    }
    const capacity = this.capacityRows();
    if (this.count < capacity) {
      const slot = (this.start + this.count) % capacity;
      this.count += 1;
      return slot * this.width;
    }
    const slot = this.start;
    this.start = (this.start + 1) % capacity;
    this.dropped += 1;
    return slot * this.width;
  }

  private forEachRow(visit: (row: Float64Array) => void): void {
    const capacity = this.capacityRows();
    for (let i = 0; i < this.count; i += 1) {
      const slot = (this.start + i) % capacity;
      visit(this.data.subarray(slot * this.width, slot * this.width + this.width));
    }
  }
}

/** The shortest decimal that parses back to the same float64 (String(x)), keeping −0's sign. */
export function formatNumber(value: number): string {
  return Object.is(value, -0) ? '-0' : String(value);
}
