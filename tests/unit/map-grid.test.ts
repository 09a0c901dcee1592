// The chaos map's grid as the page reads it (web/src/wasm/map-grid.ts): windows and views, the
// direction of down, where a cell starts and how deep each float width lets the map zoom. The
// starts come from Rust (crates/core ensemble/grid.rs) through the wasm build, in Node; what is
// pure TypeScript (the window ↔ view conversions) is checked alone.
import { describe, expect, test } from 'vitest';
import './wasm';
import { FULL_WINDOW, cellStart, downRad, viewOfWindow, windowOfView, windowResolves, type MapWindow } from '../../web/src/wasm/map-grid';

const HALF_PI = Math.PI / 2;

describe('windows and views', () => {
  test('the full window: every start, centred on rest', () => {
    expect(FULL_WINDOW).toEqual({ phiAMinRad: -Math.PI, phiAMaxRad: Math.PI, phiBMinRad: -Math.PI, phiBMaxRad: Math.PI });
    expect(viewOfWindow(FULL_WINDOW)).toEqual({ centreA: 0, centreB: 0, widthRad: 2 * Math.PI });
    expect(Object.isFrozen(FULL_WINDOW)).toBe(true);
  });

  test('a view and its window convert both ways', () => {
    const view = { centreA: 0.75, centreB: -1.25, widthRad: 0.5 };
    const window = windowOfView(view);
    expect(window).toEqual({ phiAMinRad: 0.5, phiAMaxRad: 1, phiBMinRad: -1.5, phiBMaxRad: -1 });
    expect(viewOfWindow(window)).toEqual(view);
  });
});

describe('down and the cells’ starts (Rust’s grid)', () => {
  test('down is atan2(g_y, g_x); no gravity measures from the screen’s down', () => {
    expect(downRad({ x: 0, y: -9.8 })).toBeCloseTo(-HALF_PI, 15);
    expect(downRad({ x: 9.8, y: 0 })).toBe(0);
    expect(downRad({ x: -1, y: -1 })).toBeCloseTo((-3 * Math.PI) / 4, 15);
    expect(downRad({ x: 0, y: 0 })).toBeCloseTo(-HALF_PI, 15);
  });

  test('cell (i, j) starts at down + the centre of its cell, column i across θa, row j up θb', () => {
    const down = -HALF_PI;
    const size = 16;
    const step = (2 * Math.PI) / size;
    for (const [i, j] of [
      [0, 0],
      [15, 0],
      [3, 11],
      [15, 15],
    ] as const) {
      const start = cellStart(size, FULL_WINDOW, down, i, j);
      expect(start.thetaA0).toBeCloseTo(down - Math.PI + (i + 0.5) * step, 14);
      expect(start.thetaB0).toBeCloseTo(down - Math.PI + (j + 0.5) * step, 14);
    }
    // An odd size has a middle cell: the rest pose, hanging down.
    const middle = cellStart(17, FULL_WINDOW, down, 8, 8);
    expect(middle.thetaA0).toBeCloseTo(down, 14);
    expect(middle.thetaB0).toBeCloseTo(down, 14);
  });

  test('a cell outside the grid, a size out of range or a window with no width is refused', () => {
    expect(() => cellStart(16, FULL_WINDOW, 0, 16, 0)).toThrow();
    expect(() => cellStart(4, FULL_WINDOW, 0, 0, 0)).toThrow(/16/);
    const flat: MapWindow = { ...FULL_WINDOW, phiBMaxRad: -Math.PI };
    expect(() => cellStart(16, flat, 0, 0, 0)).toThrow(/θb/);
    expect(() => cellStart(16, FULL_WINDOW, Number.NaN, 0, 0)).toThrow();
  });

  test('f32 stops telling cells apart before f64 does', () => {
    const down = -HALF_PI;
    const around = (widthRad: number): MapWindow => windowOfView({ centreA: 1, centreB: 1, widthRad });
    expect(windowResolves(256, FULL_WINDOW, down, 32)).toBe(true);
    expect(windowResolves(256, FULL_WINDOW, down, 64)).toBe(true);
    expect(windowResolves(256, around(1e-6), down, 32)).toBe(false);
    expect(windowResolves(256, around(1e-6), down, 64)).toBe(true);
    expect(windowResolves(256, around(1e-14), down, 64)).toBe(false);
    // A grid Rust refuses resolves nothing.
    expect(windowResolves(4, FULL_WINDOW, down, 64)).toBe(false);
  });
});
