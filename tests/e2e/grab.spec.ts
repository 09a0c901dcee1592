// Grabbing: a press within 24 CSS px of the outer end grabs the pendulum; the end follows the pointer
// live; on release the pendulum carries the pointer's velocity.
import type { CDPSession, Page } from '@playwright/test';
import { expect, poll, test, type TwoLinks } from './fixtures';

interface Point {
  readonly x: number;
  readonly y: number;
}

const distance = (a: Point, b: Point): number => Math.hypot(a.x - b.x, a.y - b.y);

/** The seed's link A (l_a = x_p = 0.2 m): its end a′ is also the joint p. */
const LINK_A_M = 0.2;

/** One frame of the sweep's clock, ms: 60 fps. */
const FRAME_MS = 1000 / 60;
/** The pointer's moves within each frame, ms before the frame: several a frame, as a hand gives. */
const MOVES_BEFORE_FRAME_MS = [12, 8, 4];

/** A mouse event at `timeMs` (page time, performance.now()'s timebase), stamped for CDP. */
function mouseAt(originMs: number, type: 'mouseMoved' | 'mouseReleased', at: Point, timeMs: number) {
  const moving = type === 'mouseMoved';
  return {
    type,
    x: at.x,
    y: at.y,
    button: 'left' as const,
    buttons: moving ? 1 : 0,
    clickCount: moving ? 0 : 1,
    timestamp: (originMs + timeMs) / 1000,
  };
}

/** Until the page has every input event sent so far: they reach it before its next animation frame. */
async function inputDelivered(page: Page): Promise<void> {
  await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => resolve())));
}

/**
 * Sweeps the held mouse button from `from` at `pxPerMs` along +x for `durationMs` of page time,
 * then flicks it off as a hand does: a last move, Space (pause) and the release, in the same
 * frame. The test holds the page's frames (`holdFrames`) and runs each itself at 60 fps of page
 * time, the pointer's moves stamped within it (through Chrome's input pipeline, CDP), so the
 * hand, the simulated time and the velocity the page estimates are the same on every run
 * however slowly this machine draws. Returns where the pointer let go.
 */
async function sweepAndFlick(page: Page, cdp: CDPSession, from: Point, pxPerMs: number, durationMs: number): Promise<Point> {
  const { startMs, originMs } = await page.evaluate(() => {
    window.twolinks.holdFrames();
    return { startMs: performance.now(), originMs: performance.timeOrigin };
  });
  const at = (ms: number): Point => ({ x: from.x + pxPerMs * (ms - startMs), y: from.y });
  try {
    let frameMs = startMs;
    while (frameMs - startMs < durationMs) {
      frameMs += FRAME_MS;
      for (const beforeMs of MOVES_BEFORE_FRAME_MS) {
        const timeMs = frameMs - beforeMs;
        await cdp.send('Input.dispatchMouseEvent', mouseAt(originMs, 'mouseMoved', at(timeMs), timeMs));
      }
      await inputDelivered(page);
      await page.evaluate((ms) => window.twolinks.stepFrame(ms), frameMs);
    }
    // The flick: the page's handlers see the pause before the frame that applies the release,
    // so the state is frozen as the hand left it, still moving.
    frameMs += FRAME_MS;
    const last = at(frameMs - 4);
    const key = { key: ' ', code: 'Space', windowsVirtualKeyCode: 32, nativeVirtualKeyCode: 32 };
    await cdp.send('Input.dispatchMouseEvent', mouseAt(originMs, 'mouseMoved', last, frameMs - 4));
    await cdp.send('Input.dispatchKeyEvent', { type: 'keyDown', ...key, text: ' ' });
    await cdp.send('Input.dispatchKeyEvent', { type: 'keyUp', ...key });
    await cdp.send('Input.dispatchMouseEvent', mouseAt(originMs, 'mouseReleased', last, frameMs - 2));
    await inputDelivered(page);
    await page.evaluate((ms) => window.twolinks.stepFrame(ms), frameMs);
    return last;
  } finally {
    await page.evaluate(() => window.twolinks.releaseFrames());
  }
}

/**
 * The outer end's velocity, CSS px/s (y down), from the state and the screen points of one frame:
 * v(b′) = ω_a × (p − O) + ω_b × (b′ − p); a counter-clockwise ω (physics, y up) turns a CSS
 * offset (x, y) into the CSS velocity ω (y, −x).
 */
function outerEndVelocity(page: Page): Promise<Point> {
  return page.evaluate(() => {
    const s = window.twolinks.state();
    const p = window.twolinks.points();
    const a = { x: p.aEnd.x - p.pivot.x, y: p.aEnd.y - p.pivot.y };
    const b = { x: p.bEnd.x - p.aEnd.x, y: p.bEnd.y - p.aEnd.y };
    return { x: s.omegaA * a.y + s.omegaB * b.y, y: -s.omegaA * a.x - s.omegaB * b.x };
  });
}

/**
 * Polls until the links are seen moving (|ω_a| + |ω_b| > 0.1 rad/s). One read at a set time is
 * not enough: a swing has instants where both links turn at once (released at rest from the
 * second test's pose, the sum dips to 0.15 rad/s 0.5 s later; some flings go below 0.07).
 */
async function expectMoving(app: TwoLinks): Promise<void> {
  await poll(
    async () => {
      const s = await app.state();
      return Math.abs(s.omegaA) + Math.abs(s.omegaB);
    },
    { message: '|ω_a| + |ω_b|: the pendulum swings' },
  ).toBeGreaterThan(0.1);
}

/**
 * From 44°/44° at rest: grabs 10 px off the outer end (inside the 24 px radius) while paused,
 * lets time run, moves the pointer in small steps to `offsetM` (metres, x right, y down) from
 * the pivot, and checks the end follows it live and stays there. Returns the held point.
 */
async function grabAndHold(app: TwoLinks, page: Page, offsetM: Point): Promise<Point> {
  await app.pause();
  await page.locator('#btn-reset').click();
  await poll(async () => (await app.state()).t).toBe(0);
  const p0 = await app.points();
  const pxPerM = distance(p0.aEnd, p0.pivot) / LINK_A_M;
  await page.mouse.move(p0.bEnd.x + 6, p0.bEnd.y + 8);
  await page.mouse.down();
  await app.waitFrames(2);
  await expect(page.locator('#gravity-source'), 'a grab is not a gravity drag').toHaveText('fixed');
  await app.blur();
  await page.keyboard.press(' '); // resume while holding (a click elsewhere would end the grab)
  await expect(page.locator('#btn-play')).toHaveText('Pause');

  const target = { x: p0.pivot.x + offsetM.x * pxPerM, y: p0.pivot.y + offsetM.y * pxPerM };
  await page.mouse.move(target.x, target.y, { steps: 6 });
  await poll(async () => distance((await app.points()).bEnd, target), {
    message: 'outer end → pointer',
    timeout: 15_000,
  }).toBeLessThan(4);
  // It stays there while held, time running (gravity would swing it away otherwise).
  await app.waitSimTime(0.5);
  expect(distance((await app.points()).bEnd, target)).toBeLessThan(4);
  return target;
}

/**
 * Holds the end at `startM`, sweeps it along +x at `pxPerMs` for 0.3 s of page time (time
 * running), then pauses and releases at once; returns the outer end's velocity, px/s, as the
 * release left it.
 */
async function releaseVelocity(app: TwoLinks, page: Page, startM: Point, pxPerMs: number): Promise<Point> {
  const start = await grabAndHold(app, page, startM);
  const cdp = await page.context().newCDPSession(page);
  try {
    // Freeze the state mid-motion, let go, and read the velocity the release left it with.
    const end = await sweepAndFlick(page, cdp, start, pxPerMs, 300);
    if (pxPerMs > 0) expect(end.x - start.x).toBeGreaterThan(60);
  } finally {
    await cdp.detach();
  }
  await expect(page.locator('#btn-play')).toHaveText('Play');
  await app.waitFrames(2);
  return outerEndVelocity(page);
}

test('grabbing the outer end: it follows the pointer, and a fling carries its velocity', async ({ app, page }) => {
  // From below left of the pivot, a flick to the right at 0.4 px/ms (400 px/s).
  const v = await releaseVelocity(app, page, { x: -0.08, y: 0.19 }, 0.4);
  test.info().annotations.push({ type: 'release velocity (px/s)', description: JSON.stringify(v) });
  expect(v.x, 'the end moves on in the drag direction (+x)').toBeGreaterThan(200);
  expect(Math.abs(Math.atan2(v.y, v.x)), 'within 45° of the drag direction').toBeLessThan(Math.PI / 4);
  expect(Math.hypot(v.x, v.y), 'about the pointer speed, not a whip').toBeLessThan(800);

  // Free again: it flies on to +x, then swings; nobody steers gravity. Gravity whips it back
  // within a few hundredths of a second, so time runs at 0.1× (frames 10× finer in simulated
  // time) and the end is watched every frame, not at poll intervals.
  await page.locator('#time-rate').fill('0.1');
  await expect(page.locator('#time-rate-out')).toHaveText('0.1×');
  const before = (await app.points()).bEnd;
  const furthestX = page.evaluate(
    () =>
      new Promise<number>((resolve) => {
        // The largest x the outer end reaches in the first 0.1 s of simulated time after the resume.
        const pausedT = window.twolinks.state().t;
        let furthest = -Infinity;
        const frame = (): void => {
          const { t } = window.twolinks.state();
          if (t > pausedT) furthest = Math.max(furthest, window.twolinks.points().bEnd.x);
          if (t - pausedT >= 0.1) resolve(furthest);
          else requestAnimationFrame(frame);
        };
        requestAnimationFrame(frame);
      }),
  );
  await app.resume();
  expect((await furthestX) - before.x, 'the end flies on to +x (CSS px)').toBeGreaterThan(5);
  await page.locator('#time-rate').fill('1');
  await app.waitSimTime(0.5);
  await expectMoving(app);
  await expect(page.locator('#gravity-source')).toHaveText('fixed');
});

test('letting go of a still pointer: the end is released at rest', async ({ app, page }) => {
  const v = await releaseVelocity(app, page, { x: 0.12, y: 0.19 }, 0);
  expect(Math.hypot(v.x, v.y), 'no velocity to carry').toBeLessThan(40);
  // …and it falls under gravity from there.
  await app.resume();
  await app.waitSimTime(0.3);
  await expectMoving(app);
});

test('a press 40 px beyond the outer end steers gravity instead of grabbing', async ({ app, page }) => {
  await app.pause();
  await page.locator('#btn-reset').click(); // 44°/44°, at rest
  await poll(async () => (await app.state()).t).toBe(0);
  const p = await app.points();
  const along = { x: p.bEnd.x - p.aEnd.x, y: p.bEnd.y - p.aEnd.y };
  const length = Math.hypot(along.x, along.y);
  const outside = { x: p.bEnd.x + (along.x / length) * 40, y: p.bEnd.y + (along.y / length) * 40 };
  // Far from link A too (link A lies within |a′ − O| of the pivot).
  expect(distance(outside, p.pivot)).toBeGreaterThan(distance(p.aEnd, p.pivot) + 24);
  await page.mouse.click(outside.x, outside.y);
  await expect(page.locator('#gravity-source')).toHaveText('pointer');
  const g = await app.gravity();
  const dx = outside.x - p.pivot.x;
  const dy = p.pivot.y - outside.y;
  expect(Math.atan2(g.y, g.x)).toBeCloseTo(Math.atan2(dy, dx), 6);
});
