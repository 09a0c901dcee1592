// The axes' ticks (web/src/ui/ticks.ts): the plots' niceTicks: round numbers inside the axis, evenly
// spaced, at most two more than the steps asked for, at least two, never "-0" (the charts as drawn:
// tests/e2e/plots.spec.ts); and the chaos map's degree ticks and labels, from the table
// tests/fixtures/ticks.json that `twolinks map`'s tests (crates/colour ticks.rs) read too.
import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { degreeLabel, degreeTicks, niceTicks } from '../../web/src/ui/ticks';

describe('niceTicks', () => {
  test('round steps for the spans the plots show', () => {
    expect(niceTicks(0, 10, 5)).toEqual([0, 2, 4, 6, 8, 10]);
    expect(niceTicks(-40, 35, 4)).toEqual([-40, -20, 0, 20]);
    expect(niceTicks(0.25, 3.8, 4)).toEqual([1, 2, 3]);
    expect(niceTicks(-0.3, 0.3, 3)).toEqual([-0.2, 0, 0.2]);
    expect(niceTicks(-49, 56, 4)).toEqual([-25, 0, 25, 50]);
    expect(niceTicks(-0.3, 0.3, 6)).toEqual([-0.3, -0.2, -0.1, 0, 0.1, 0.2, 0.3]);
  });

  test('no tick prints as "-0"', () => {
    for (const tick of niceTicks(-0.4, 3, 3)) expect(Object.is(tick, -0)).toBe(false);
  });

  test('nothing for an empty or broken axis', () => {
    expect(niceTicks(1, 1, 4)).toEqual([]);
    expect(niceTicks(2, 1, 4)).toEqual([]);
    expect(niceTicks(Number.NaN, 1, 4)).toEqual([]);
    expect(niceTicks(0, 1, 0)).toEqual([]);
  });

  test('any axis: inside it, evenly spaced by 1, 2, 2.5 or 5 times a power of ten, at most count + 2 and at least 2 from 4 asked', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: 1e-6, max: 1e6, noNaN: true }),
        fc.integer({ min: 4, max: 12 }),
        (lo, span, count) => {
          const hi = lo + span;
          // Spans the doubles around lo can still tell apart in steps.
          fc.pre(hi > lo && span > 1e-6 * Math.abs(lo));
          const ticks = niceTicks(lo, hi, count);
          expect(ticks.length).toBeGreaterThanOrEqual(2);
          expect(ticks.length).toBeLessThanOrEqual(count + 2);
          const step = (ticks[1] ?? NaN) - (ticks[0] ?? NaN);
          const powerOfTen = (x: number): boolean => Math.abs(Math.log10(x) - Math.round(Math.log10(x))) < 1e-6;
          expect([1, 2, 2.5, 5].some((m) => powerOfTen(step / m))).toBe(true);
          for (const [k, tick] of ticks.entries()) {
            const rounding = 1e-9 * (span + Math.abs(lo));
            expect(tick).toBeGreaterThanOrEqual(lo - rounding);
            expect(tick).toBeLessThanOrEqual(hi + rounding);
            expect(Math.abs(tick - ((ticks[0] ?? NaN) + k * step))).toBeLessThan(1e-6 * step + 1e-9 * Math.abs(tick));
          }
        },
      ),
    );
  });
});

interface DegreeCase {
  readonly minDeg: number;
  readonly maxDeg: number;
  readonly ticksDeg: number[];
  readonly labels: string[];
}

describe('degreeTicks and degreeLabel: the table twolinks map is tested against', () => {
  const table = JSON.parse(readFileSync(new URL('../fixtures/ticks.json', import.meta.url), 'utf8')) as { degreeTicks: DegreeCase[] };

  test.each(table.degreeTicks)('$minDeg° to $maxDeg°', ({ minDeg, maxDeg, ticksDeg, labels }) => {
    const ticks = degreeTicks((minDeg * Math.PI) / 180, (maxDeg * Math.PI) / 180);
    expect(ticks).toEqual(ticksDeg);
    expect(ticks.map(degreeLabel)).toEqual(labels);
  });

  test('labels of finer steps keep their digits and drop trailing zeros', () => {
    expect(degreeLabel(-0.25)).toBe('−0.25');
    expect(degreeLabel(12.5)).toBe('12.5');
    expect(degreeLabel(1e-12)).toBe('0');
  });
});
