// The trajectory's rows (web/src/trajectory.ts): one row per drawn frame in the CLI's columns,
// read from a real simulation (the wasm build, in Node); a frame that did not move time adds no
// row; past the cap the oldest rows go; CSV and JSON hold the numbers exactly. The downloads as
// a user gets them: tests/e2e/share.spec.ts.
import { describe, expect, test } from 'vitest';
import './wasm';
import { Trajectory, formatNumber } from '../../web/src/trajectory';
import { constants } from '../../web/src/wasm/constants';
import { Pendulum, type PendulumSnapshot } from '../../web/src/wasm/pendulum';

const FRAME_SECS = 1 / 60;

function seedPendulum(): Pendulum {
  const c = constants();
  return new Pendulum({ ...c.seedLinks }, c.seedState);
}

/** The seed's snapshot at rest with its time set to `tSecs` (rows by the thousand, fast). */
function snapshotAt(template: PendulumSnapshot, tSecs: number): PendulumSnapshot {
  return { ...template, tSecs, thetaARad: -tSecs };
}

/** Records `rows` rows one frame apart from t = 0; returns their times. */
function recordRows(trajectory: Trajectory, rows: number): number[] {
  const pendulum = seedPendulum();
  const template = pendulum.snapshot();
  pendulum.free();
  const times = Array.from({ length: rows }, (_, i) => i * FRAME_SECS);
  for (const t of times) trajectory.record(snapshotAt(template, t));
  return times;
}

describe('Trajectory', () => {
  test('one row per frame in Rust’s columns, read from the snapshot', () => {
    const trajectory = new Trajectory();
    const pendulum = seedPendulum();
    try {
      trajectory.record(pendulum.snapshot());
      pendulum.advance(FRAME_SECS);
      const s = pendulum.snapshot();
      trajectory.record(s);
      const columns = constants().trajectoryColumns;
      expect(columns).toEqual(['t', 'theta_a', 'theta_b', 'omega_a', 'omega_b', 'energy', 'xa_end', 'ya_end', 'xb_end', 'yb_end']);
      expect(trajectory.length).toBe(2);
      expect(trajectory.rows()[1]).toEqual([
        s.tSecs,
        s.thetaARad,
        s.thetaBRad,
        s.omegaARadps,
        s.omegaBRadps,
        s.energy.totalJ,
        s.points.aEnd.x,
        s.points.aEnd.y,
        s.points.bEnd.x,
        s.points.bEnd.y,
      ]);
      const first = trajectory.rows()[0] ?? [];
      expect(first[0]).toBe(0);
      expect(first[1]).toBe(constants().seedState.thetaARad);
    } finally {
      pendulum.free();
    }
  });

  test('a frame that did not move time (paused) adds no row', () => {
    const trajectory = new Trajectory();
    const pendulum = seedPendulum();
    try {
      trajectory.record(pendulum.snapshot());
      trajectory.record(pendulum.snapshot());
      pendulum.advance(0);
      trajectory.record(pendulum.snapshot());
      expect(trajectory.length).toBe(1);
    } finally {
      pendulum.free();
    }
  });

  test('grows past its first buffer and keeps every row oldest first', () => {
    const trajectory = new Trajectory();
    const times = recordRows(trajectory, 10_000);
    expect(trajectory.length).toBe(times.length);
    expect(trajectory.dropped).toBe(0);
    expect(trajectory.rows().map((row) => row[0])).toEqual(times);
    expect(trajectory.rows().map((row) => row[1])).toEqual(times.map((t) => -t));
  });

  test('a cap below the first buffer holds: the newest rows only', () => {
    const trajectory = new Trajectory(100);
    const times = recordRows(trajectory, 250);
    expect(trajectory.length).toBe(100);
    expect(trajectory.dropped).toBe(150);
    expect(trajectory.rows().map((row) => row[0])).toEqual(times.slice(-100));
  });

  test('past the cap the oldest rows are dropped and counted', () => {
    // A cap above the first buffer's 4096 rows: it grows to the cap, then wraps.
    const trajectory = new Trajectory(5000);
    const times = recordRows(trajectory, 12_345);
    expect(trajectory.length).toBe(5000);
    expect(trajectory.dropped).toBe(12_345 - 5000);
    expect(trajectory.rows().map((row) => row[0])).toEqual(times.slice(-5000));
    trajectory.clear();
    expect(trajectory.length).toBe(0);
    expect(trajectory.dropped).toBe(0);
    expect(trajectory.rows()).toEqual([]);
  });

  test('CSV: the header, then every number back exactly', () => {
    const trajectory = new Trajectory();
    const pendulum = seedPendulum();
    try {
      for (let i = 0; i < 80; i += 1) {
        trajectory.record(pendulum.snapshot());
        pendulum.advance(FRAME_SECS);
      }
    } finally {
      pendulum.free();
    }
    const lines = trajectory.toCsv().split('\n');
    expect(lines[0]).toBe(constants().trajectoryColumns.join(','));
    expect(lines.at(-1)).toBe('');
    expect(lines.slice(1, -1).map((line) => line.split(',').map(Number))).toEqual(trajectory.rows());
  });

  test('JSON: the CLI’s shape; the duration is the rows’ span', () => {
    const trajectory = new Trajectory(5000);
    const times = recordRows(trajectory, 6000);
    const doc = JSON.parse(trajectory.toJson({ l_a: 0.2 }, [1, 2, 3, 4])) as {
      params: unknown;
      state: unknown;
      duration: number;
      samples: Record<string, number>[];
    };
    expect(doc.params).toEqual({ l_a: 0.2 });
    expect(doc.state).toEqual([1, 2, 3, 4]);
    expect(doc.duration).toBe((times.at(-1) ?? NaN) - (times[times.length - 5000] ?? NaN));
    const columns = constants().trajectoryColumns;
    expect(doc.samples.map((sample) => columns.map((key) => sample[key]))).toEqual(trajectory.rows());
    expect(JSON.parse(new Trajectory().toJson({}, [])) as unknown).toMatchObject({ duration: 0, samples: [] });
  });
});

test('formatNumber: the shortest round-trip decimal, −0 kept', () => {
  expect(formatNumber(0.1)).toBe('0.1');
  expect(formatNumber(-0)).toBe('-0');
  expect(formatNumber(1e-300)).toBe('1e-300');
  for (const value of [Math.PI, -1 / 3, 2 ** -1074, Number.MAX_VALUE]) expect(Number(formatNumber(value))).toBe(value);
  expect(Object.is(Number(formatNumber(-0)), -0)).toBe(true);
});
