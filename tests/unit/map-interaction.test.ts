// The chaos map's pure parts of interaction (web/src/modes/map/): its gestures from pointer
// samples, the window's arithmetic under a pan or a zoom, the refinement of its levels, and its
// read-out. The page drives them the same way (tests/e2e/many.spec.ts, map-inset.spec.ts).
import { describe, expect, test } from 'vitest';
import type { PointerSample } from '../../web/src/input/pointer';
import { CLICK_SLOP_CSS, LONG_PRESS_MS, MapGestures } from '../../web/src/modes/map/gestures';
import {
  decideLevel,
  firstLevel,
  FIRST_LEVEL,
  LEVEL_MEASURE_MS,
  LEVEL_READY_SECS,
  LYAPUNOV_LEVEL_READY_SECS,
  PaceMeter,
} from '../../web/src/modes/map/levels';
import { mapReadout } from '../../web/src/modes/map/readout';
import type { MapReport } from '../../web/src/modes/map/test-api';
import { anglesAt, cellAt, pannedWindow, sameWindow, zoomedWindow } from '../../web/src/modes/map/window-math';
import type { MapWindow } from '../../web/src/wasm/map-grid';

const FULL: MapWindow = { phiAMinRad: -Math.PI, phiAMaxRad: Math.PI, phiBMinRad: -Math.PI, phiBMaxRad: Math.PI };
const SQUARE = { leftCss: 100, topCss: 50, sideCss: 400 };

function sample(type: PointerSample['type'], xCss: number, yCss: number, pointerId = 1): PointerSample {
  return { type, xCss, yCss, pointerId, timeMs: 0 };
}

describe('gestures', () => {
  test('a press that hardly moves is a click where it was released', () => {
    const gestures = new MapGestures();
    const slop = CLICK_SLOP_CSS - 1;
    const actions = gestures.take([sample('down', 10, 10), sample('move', 10 + slop, 10), sample('up', 10 + slop, 10)], 0);
    expect(actions).toEqual([{ kind: 'press' }, { kind: 'click', xCss: 10 + slop, yCss: 10 }]);
  });

  test('a drag past the slop pans by each move and is no click', () => {
    const gestures = new MapGestures();
    const actions = gestures.take([sample('down', 10, 10), sample('move', 30, 10), sample('move', 40, 15), sample('up', 40, 15)], 0);
    expect(actions).toEqual([{ kind: 'press' }, { kind: 'pan', dxCss: 20, dyCss: 0 }, { kind: 'pan', dxCss: 10, dyCss: 5 }]);
  });

  test('two fingers apart zoom in about their midpoint, and neither release clicks', () => {
    const gestures = new MapGestures();
    gestures.take([sample('down', 100, 100, 1), sample('down', 200, 100, 2)], 0);
    gestures.take([sample('move', 210, 100, 2)], 0); // the first distance
    const actions = gestures.take([sample('move', 300, 100, 2)], 0);
    const zoom = actions.find((action) => action.kind === 'zoom');
    expect(zoom).toMatchObject({ kind: 'zoom', xCss: 200, yCss: 100 });
    expect(zoom?.kind === 'zoom' ? zoom.factor : NaN).toBeCloseTo(110 / 200, 12);
    expect(gestures.take([sample('up', 300, 100, 2), sample('up', 100, 100, 1)], 0)).toEqual([]);
  });

  test('a finger held still is a long press once, and its release is no click', () => {
    const gestures = new MapGestures();
    gestures.take([sample('down', 50, 60)], 1000);
    expect(gestures.longPress(1000 + LONG_PRESS_MS - 1)).toBeNull();
    expect(gestures.longPress(1000 + LONG_PRESS_MS)).toEqual({ xCss: 50, yCss: 60 });
    expect(gestures.take([sample('up', 50, 60)], 2000)).toEqual([{ kind: 'longPressEnded' }]);
    expect(gestures.pressing).toBe(false);
  });
});

describe("the window's arithmetic", () => {
  test('the cell and the angles under a point: the square top-left is the largest θb', () => {
    expect(cellAt(SQUARE, 64, 100, 50 + 400 - 0.001)).toEqual({ i: 0, j: 0 });
    expect(cellAt(SQUARE, 64, 100 + 399.999, 50.001)).toEqual({ i: 63, j: 63 });
    expect(cellAt(SQUARE, 64, 99, 60)).toBeNull();
    const centre = anglesAt(SQUARE, FULL, 300, 250);
    expect(centre.a).toBeCloseTo(0, 12);
    expect(centre.b).toBeCloseTo(0, 12);
  });

  test('a pan keeps the start under the finger under it', () => {
    const before = anglesAt(SQUARE, FULL, 200, 150);
    const panned = pannedWindow(FULL, 40, -30, SQUARE.sideCss);
    const after = anglesAt(SQUARE, panned, 240, 120);
    expect(after.a).toBeCloseTo(before.a, 12);
    expect(after.b).toBeCloseTo(before.b, 12);
  });

  test('a zoom keeps the point it is about, and never widens past every start', () => {
    const at = anglesAt(SQUARE, FULL, 180, 330);
    const zoomed = zoomedWindow(FULL, at, 0.25);
    expect(zoomed.phiAMaxRad - zoomed.phiAMinRad).toBeCloseTo(Math.PI / 2, 12);
    const still = anglesAt(SQUARE, zoomed, 180, 330);
    expect(still.a).toBeCloseTo(at.a, 12);
    expect(still.b).toBeCloseTo(at.b, 12);
    expect(sameWindow(zoomedWindow(FULL, { a: 0, b: 0 }, 4), FULL)).toBe(true);
  });
});

describe('levels', () => {
  const ready = { quantity: 'flip', tSecs: LEVEL_READY_SECS, ageMs: LEVEL_MEASURE_MS, ceiling: 1024 } as const;
  test('a map starts coarse, or at the size asked for when that is smaller', () => {
    expect(firstLevel(0)).toBe(FIRST_LEVEL);
    expect(firstLevel(2048)).toBe(FIRST_LEVEL);
    expect(firstLevel(32)).toBe(32);
  });

  test('a level waits until its structure shows and its pace is measured', () => {
    expect(decideLevel({ ...ready, size: 64, requested: 0, pace: 3, tSecs: LEVEL_READY_SECS / 2 })).toEqual({ kind: 'wait' });
    expect(decideLevel({ ...ready, size: 64, requested: 0, pace: 3, ageMs: LEVEL_MEASURE_MS - 1 })).toEqual({ kind: 'wait' });
    expect(decideLevel({ ...ready, size: 64, requested: 0, pace: 0 })).toEqual({ kind: 'wait' });
  });

  test('a Lyapunov level waits longer, until its λ_T reads: then it refines as a flip map does', () => {
    const lyapunov = { ...ready, quantity: 'lyapunov', size: 64, requested: 0, pace: 3 } as const;
    expect(decideLevel({ ...lyapunov, tSecs: LEVEL_READY_SECS })).toEqual({ kind: 'wait' });
    expect(decideLevel({ ...lyapunov, tSecs: LYAPUNOV_LEVEL_READY_SECS })).toEqual({ kind: 'refine', size: 128 });
  });

  test("the device's size: doubled while it keeps real time, settled once it does not or at the ceiling", () => {
    expect(decideLevel({ ...ready, size: 64, requested: 0, pace: 1.2 })).toEqual({ kind: 'refine', size: 128 });
    expect(decideLevel({ ...ready, size: 256, requested: 0, pace: 0.6 })).toEqual({ kind: 'settle' });
    expect(decideLevel({ ...ready, size: 1024, requested: 0, pace: 5 })).toEqual({ kind: 'settle' });
  });

  test('a size asked for is reached whatever the pace, and no further', () => {
    expect(decideLevel({ ...ready, size: 64, requested: 200, pace: 0.01 })).toEqual({ kind: 'refine', size: 128 });
    expect(decideLevel({ ...ready, size: 128, requested: 200, pace: 0.01 })).toEqual({ kind: 'refine', size: 200 });
    expect(decideLevel({ ...ready, size: 200, requested: 200, pace: 9 })).toEqual({ kind: 'settle' });
  });

  test('the pace is map seconds per wall second over half-second spans, from zero at a new level', () => {
    const meter = new PaceMeter();
    meter.add(0, 0);
    meter.add(0.1, 400);
    expect(meter.pace).toBe(0);
    meter.add(0.25, 500);
    expect(meter.pace).toBeCloseTo(0.5, 12);
    meter.reset();
    expect(meter.pace).toBe(0);
  });
});

describe('the read-out', () => {
  const report: MapReport = {
    width: 256,
    height: 256,
    t: 1.234,
    flippedFraction: 0.4567,
    engine: 'cpu-simd',
    rate: 0.05,
    frame: 'down',
    gravityMode: 'follow',
    level: 128,
    window: { centreA: 0, centreB: 0, widthRad: 2 * Math.PI },
    square: SQUARE,
    quantity: 'flip',
  };
  const facts = { runningSize: 128, catchingUp: false, finalSize: 256, sizeAsked: true, zoom: 1, f64: false };
  test('size, engine, time, share flipped, pace and gravity', () => {
    expect(mapReadout(report, facts)).toBe(
      '128² of 256² on the CPU (SIMD) · t 1.23 s · 45.7 % flipped · 0.050× real time · gravity follows tilt',
    );
  });
  test('a zoom, f64, a level catching up and a size being found say so', () => {
    expect(mapReadout({ ...report, gravityMode: 'hold' }, { ...facts, zoom: 4, f64: true })).toContain('gravity held · zoom ×4.0 · f64');
    expect(mapReadout(report, { ...facts, catchingUp: true, runningSize: 256 })).toMatch(/^128², 256² on its way/);
    expect(mapReadout(report, { ...facts, finalSize: null, sizeAsked: false })).toMatch(/^128² \(finding this device's size\)/);
  });
  test('a Lyapunov map says so, and that under a moving gravity λ_T is of the driven pendulum', () => {
    const text = mapReadout({ ...report, quantity: 'lyapunov' }, facts);
    expect(text).toMatch(/^λ_T, 128² of 256²/);
    expect(text).toContain('gravity follows tilt (λ_T of each pendulum under it)');
  });
});
