// The cross-engine checks, the same on every engine (webkit.test.ts, firefox.test.ts): load,
// physics, tilt (or what the page says without a motion sensor), mouse steering and grabbing, a
// shared link, and a screenshot of the rainbow trace. Each test opens the app afresh and fails
// on any error the probe recorded in the page.
import assert from 'node:assert/strict';
import { describe } from 'node:test';
import { readLegendInk, settledLegendInk } from '../e2e/legend-ink.js';
import { probe } from '../e2e/clip-probe.js';
import { HUE_SECTORS } from '../e2e/png.js';
import { App, SEED, angleBetweenDeg, distance, poll, type Engine } from './harness.js';
import type { Vec2 } from './page.js';
import { saveArtifact, sessionTests } from './session.js';

/** Sets the time-rate slider as a user's drag does (an input event). */
async function setRate(app: App, rate: number): Promise<void> {
  await app.browser.execute((value: number) => {
    const input = document.getElementById('time-rate');
    if (!(input instanceof HTMLInputElement)) throw new Error('#time-rate is not an input');
    input.value = String(value);
    input.dispatchEvent(new Event('input', { bubbles: true }));
  }, rate);
}

/** Picks a preset in the select as a user does (a change event). */
async function choosePreset(app: App, id: string): Promise<void> {
  await app.browser.execute((presetId: string) => {
    const select = document.getElementById('preset');
    if (!(select instanceof HTMLSelectElement)) throw new Error('#preset is not a select');
    select.value = presetId;
    select.dispatchEvent(new Event('change', { bubbles: true }));
  }, id);
}

/** Gravity from the pivot toward `pointer` (CSS px, y down) with magnitude `g`, physics axes. */
function toward(pivot: Vec2, pointer: Vec2, g: number): Vec2 {
  const dx = pointer.x - pivot.x;
  const dy = -(pointer.y - pivot.y);
  const length = Math.hypot(dx, dy);
  return { x: (g * dx) / length, y: (g * dy) / length };
}

/** Starts (or retargets) a synthetic accelerometer in the page: one devicemotion event every 16 ms. */
async function sensor(app: App, sample: { x: number; y: number; z: number } | null): Promise<void> {
  await app.browser.execute((next: { x: number; y: number; z: number } | null) => {
    if (next === null) {
      window.clearInterval(window.__enginesMotionTimer);
      window.__enginesMotionTimer = undefined;
      return;
    }
    window.__enginesMotion = next;
    const send = (): void => {
      const s = window.__enginesMotion;
      if (s === undefined) return;
      window.dispatchEvent(
        new DeviceMotionEvent('devicemotion', { accelerationIncludingGravity: { x: s.x, y: s.y, z: s.z }, interval: 16 }),
      );
    };
    send();
    window.__enginesMotionTimer ??= window.setInterval(send, 16);
  }, sample);
}

export function engineSuite(engine: Engine): void {
  describe(`${engine.name}: the app through W3C WebDriver`, () => {
    const test = sessionTests(engine);

    test('loads with no error: WebGL2, the first frame, frames keep coming', async (app, note) => {
      await app.open('/');
      assert.equal(await app.backend(), 'webgl2', 'no WebGPU adapter here: the page picks WebGL2');
      await poll(
        () => app.text('status-backend'),
        (t) => t === 'webgl2',
        { message: '#status-backend reads webgl2' },
      );
      assert.equal(await app.isHidden('fatal'), true, '#fatal hidden');
      const frames = await app.frames();
      assert.ok(frames >= 1, `a frame drawn (${frames})`);
      await app.waitFrames(3);
      // The read-outs are live: the time is a number of seconds, the frame rate a number.
      await poll(
        () => app.text('status-time'),
        (t) => t !== null && /^\d+\.\d\d s$/.test(t),
        { message: '#status-time' },
      );
      await poll(
        () => app.text('status-fps'),
        (t) => t !== null && /^\d+$/.test(t),
        { message: '#status-fps' },
      );
      const presets = await app.browser.execute(() => document.querySelectorAll('#preset option').length);
      assert.ok(presets >= 5, `the preset list is filled (${presets})`);
      await app.waitFrames(10);
      note(`${await app.browser.execute(() => navigator.userAgent)}; ${await app.text('status-fps')} fps`);
    });

    test('the pendulum moves and its energy holds (undamped seed)', async (app) => {
      await app.open('/');
      const start = await app.state();
      assert.ok(Math.abs(start.energy - SEED.energyJ) / SEED.energyJ < 1e-6, `starts with the seed's energy (${start.energy} J)`);
      const seen = [start];
      await poll(
        async () => {
          const s = await app.state();
          seen.push(s);
          return s;
        },
        (s) => s.t >= start.t + 2.5,
        { timeoutMs: 90_000, intervalMs: 150, message: 'simulated time advances 2.5 s' },
      );
      const last = seen[seen.length - 1] ?? start;
      assert.ok(last.t > start.t, 'time advances');
      const swingA = Math.max(...seen.map((s) => Math.abs(s.thetaA - start.thetaA)));
      const swingB = Math.max(...seen.map((s) => Math.abs(s.thetaB - start.thetaB)));
      assert.ok(swingA > 0.3 && swingB > 0.3, `both links swing (max |Δθa| ${swingA.toFixed(3)}, |Δθb| ${swingB.toFixed(3)} rad)`);
      assert.ok(
        seen.every((s) => [s.t, s.thetaA, s.thetaB, s.omegaA, s.omegaB, s.energy].every(Number.isFinite)),
        'finite state',
      );
      const worst = Math.max(...seen.map((s) => Math.abs(s.energy - start.energy) / Math.abs(start.energy)));
      assert.ok(worst < 1e-4, `max |E − E0| / |E0| = ${worst.toExponential(2)} over ${(last.t - start.t).toFixed(2)} s`);
      await poll(
        () => app.text('status-energy'),
        (t) => t !== null && /^0\.2552[89] J$/.test(t),
        { message: '#status-energy shows E0' },
      );
    });

    test('tilt: synthetic devicemotion steers gravity, or the mouse steers where there is no sensor API', async (app, note) => {
      await app.open('/');
      const hasMotion = await app.browser.execute(() => typeof DeviceMotionEvent !== 'undefined');
      assert.equal(await app.text('gravity-source'), 'fixed', 'before any input: fixed gravity');
      note(`DeviceMotionEvent ${hasMotion ? 'exists' : 'does not exist'}`);
      if (!hasMotion) {
        // WebKitGTK: no DeviceMotionEvent at all. Nothing may offer tilt; the mouse steers.
        assert.equal(await app.isHidden('btn-enable-tilt'), true, '"Enable tilt" hidden');
        assert.equal(await app.isHidden('btn-use-tilt'), true, '"Use tilt" hidden');
        // The read-out says there is no sensor and that dragging steers.
        assert.equal(await app.isHidden('hud-tilt'), false, 'the tilt row is shown');
        const reason = await app.browser.execute(() => document.getElementById('tilt-check')?.dataset['reason'] ?? '');
        assert.equal(reason, 'no-sensor', '#tilt-check data-reason');
        assert.match((await app.text('tilt-check')) ?? '', /no motion sensor here: drag to steer/, 'the read-out says the mouse steers');
        await app.waitFrames(5);
        assert.equal(await app.text('gravity-source'), 'fixed', 'still fixed: no tilt source appears');
        const g = await app.gravity();
        assert.ok(distance(g, { x: 0, y: -SEED.gMag }) < 1e-9, `gravity unchanged (${JSON.stringify(g)})`);
        note(`without a sensor API the page says: ${JSON.stringify(await app.text('tilt-check'))}`);
        return;
      }
      const G = SEED.gMag;
      try {
        // Upright phone: gravity straight down the screen; the first sample hands steering to tilt.
        await sensor(app, { x: 0, y: 9.81, z: 0 });
        await poll(
          () => app.text('gravity-source'),
          (t) => t === 'tilt',
          { message: '#gravity-source reads tilt' },
        );
        await app.waitGravity({ x: 0, y: -G }, 0.05, 'upright → (0, −9.8)');
        // Right edge down: toward +x; half a tilt the other way: half the pull toward −x.
        await sensor(app, { x: -9.81, y: 0, z: 0 });
        await app.waitGravity({ x: G, y: 0 }, 0.05, 'right edge down → (+9.8, 0)');
        await sensor(app, { x: 4.905, y: 0, z: 8.5 });
        await app.waitGravity({ x: -G / 2, y: 0 }, 0.05, 'left edge half down → (−4.9, 0)');
        // Lying flat: almost nothing in the screen plane.
        await sensor(app, { x: 0.05, y: -0.03, z: 9.81 });
        await app.waitGravity({ x: 0, y: 0 }, 0.1, 'flat → ≈ (0, 0)');

        // The low-pass filter: a flip is followed over several frames, not in one jump.
        await sensor(app, { x: 0, y: 9.81, z: 0 });
        await app.waitGravity({ x: 0, y: -G }, 0.05, 'upright again');
        await sensor(app, null);
        // One frame, the flip, then 30 frames: each frame's gravity and rAF time (the loop's clock).
        const path = await app.browser.execute(async () => {
          const api = window.twolinks;
          if (api === undefined) throw new Error('no twolinks');
          const frame = (): Promise<number> => new Promise((resolve) => requestAnimationFrame(resolve));
          const samples = [{ tMs: await frame(), y: api.gravity().y }];
          window.dispatchEvent(
            new DeviceMotionEvent('devicemotion', { accelerationIncludingGravity: { x: 0, y: -9.81, z: 0 }, interval: 16 }),
          );
          for (let i = 0; i < 30; i += 1) samples.push({ tMs: await frame(), y: api.gravity().y });
          return samples;
        });
        const shown = path.map((p) => `${p.y.toFixed(2)}@${p.tMs.toFixed(0)}`).join(' ');
        const onTheWay = path.slice(1).filter((p) => p.y > -G + 0.3 && p.y < G - 0.3);
        assert.ok(onTheWay.length >= 1, `not one jump: gravity passes through values between −g and +g (${shown})`);
        for (let i = 1; i < path.length; i += 1) {
          const before = path[i - 1];
          const now = path[i];
          if (before === undefined || now === undefined) continue;
          // y ← y + (1 − e^(−dt/τ)) (target − y), τ = 0.1 s, per frame (timestamps are rounded: 0.3 m/s² slack).
          const expected = before.y + (1 - Math.exp(-(now.tMs - before.tMs) / 1000 / 0.1)) * (G - before.y);
          assert.ok(
            Math.abs(now.y - expected) < 0.3,
            `frame ${i} follows the 0.1 s low-pass: ${now.y.toFixed(3)} vs ${expected.toFixed(3)} (${shown})`,
          );
        }
        await app.waitGravity({ x: 0, y: G }, 0.05, 'upside down → (0, +9.8)');

        // |g| scales a full tilt: on Mars upright is 3.71 m/s² down.
        await choosePreset(app, 'mars');
        await poll(
          () => app.value('param-g'),
          (v) => v === '3.71',
          { message: '#param-g reads 3.71' },
        );
        await sensor(app, { x: 0, y: 9.81, z: 0 });
        await app.waitGravity({ x: 0, y: -3.71 }, 0.05, 'Mars, upright → (0, −3.71)');
        assert.equal(await app.text('gravity-source'), 'tilt');
      } finally {
        await sensor(app, null).catch(() => undefined);
      }
    });

    test('a mouse drag on the background steers gravity toward the pointer, and it stays', async (app) => {
      await app.open('/');
      const G = SEED.gMag;
      const { pivot } = await app.points();
      const start = await app.backgroundPoint({ x: 1, y: 1 });
      await app.mouse([{ type: 'move', at: start }, { type: 'down' }]);
      await poll(
        () => app.text('gravity-source'),
        (t) => t === 'pointer',
        { message: '#gravity-source reads pointer' },
      );
      const first = await poll(
        () => app.gravity(),
        (g) => angleBetweenDeg(g, toward(pivot, start, G)) < 0.5,
        { message: `gravity toward the pointer at ${JSON.stringify(start)}` },
      );
      assert.ok(Math.abs(Math.hypot(first.x, first.y) - G) < 1e-6, '|g| unchanged');

      const lowerLeft = await app.backgroundPoint({ x: -1, y: 1.5 });
      await app.mouse([{ type: 'move', at: lowerLeft, durationMs: 300 }]);
      await poll(
        () => app.gravity(),
        (g) => angleBetweenDeg(g, toward(pivot, lowerLeft, G)) < 0.5,
        {
          message: `gravity follows the pointer to ${JSON.stringify(lowerLeft)}`,
        },
      );
      await app.mouse([{ type: 'up' }]);
      await app.waitFrames(5);
      const kept = await app.gravity();
      assert.ok(angleBetweenDeg(kept, toward(pivot, lowerLeft, G)) < 0.5, `it stays after release (${JSON.stringify(kept)})`);
      assert.ok(Math.abs(Math.hypot(kept.x, kept.y) - G) < 1e-6, '|g| unchanged after release');
      assert.equal(await app.text('gravity-source'), 'pointer');
      // The pendulum swings toward the new gravity: the outer end moves.
      const before = await app.points();
      await app.waitSimTime(0.5);
      assert.ok(distance((await app.points()).bEnd, before.bEnd) > 5, 'the pendulum keeps swinging');

      await app.click('btn-down');
      await app.waitGravity({ x: 0, y: -G }, 1e-9, '"Gravity down" restores (0, −9.8)');
      assert.equal(await app.text('gravity-source'), 'fixed');
    });

    test('grabbing the outer end: it follows the pointer, and swings free on release', async (app) => {
      await app.open('/');
      // From the seed's start, held still: both links at 44°, the outer end at full reach.
      await app.pause();
      await app.click('btn-reset');
      await poll(
        () => app.state(),
        (s) => s.t === 0,
        { message: 'reset to t = 0' },
      );
      await app.waitFrames(2);
      const p = await app.points();
      // Where to take it: the outer end turned 30° about the pivot (clockwise on screen) and
      // brought in a little, well inside the pendulum's reach.
      const r = { x: p.bEnd.x - p.pivot.x, y: p.bEnd.y - p.pivot.y };
      const turn = (30 * Math.PI) / 180;
      const target = {
        x: Math.round(p.pivot.x + 0.85 * (r.x * Math.cos(turn) - r.y * Math.sin(turn))),
        y: Math.round(p.pivot.y + 0.85 * (r.x * Math.sin(turn) + r.y * Math.cos(turn))),
      };
      assert.ok(distance(target, p.bEnd) > 60, `a move of ${distance(target, p.bEnd).toFixed(0)} px`);

      await app.mouse([{ type: 'move', at: p.bEnd }, { type: 'down' }]);
      await app.waitFrames(2);
      // Play again with the button held (the button's own click, from script: the mouse is busy).
      await app.browser.execute(() => document.getElementById('btn-play')?.click());
      await poll(
        () => app.text('btn-play'),
        (t) => t === 'Pause',
        { message: 'playing again' },
      );
      await app.mouse([{ type: 'move', at: target, durationMs: 400 }]);
      const held = await poll(
        () => app.points(),
        (q) => distance(q.bEnd, target) < 12,
        {
          timeoutMs: 60_000,
          message: `the outer end follows the pointer to ${JSON.stringify(target)} (pressed at ${JSON.stringify(p.bEnd)})`,
        },
      ).catch(async (error: unknown) => {
        const context = { source: await app.text('gravity-source'), gravity: await app.gravity(), state: await app.state() };
        throw new Error(`${String(error)}; then ${JSON.stringify(context)}`);
      });
      await app.waitSimTime(0.3);
      const still = await app.points();
      assert.ok(distance(still.bEnd, target) < 12, `held at the pointer (${distance(still.bEnd, target).toFixed(1)} px off)`);
      assert.ok(distance(held.pivot, p.pivot) < 0.5, 'the pivot stays put');
      // A grab is not a gravity drag.
      assert.equal(await app.text('gravity-source'), 'fixed', 'grabbing does not steer gravity');
      assert.ok(distance(await app.gravity(), { x: 0, y: -SEED.gMag }) < 1e-9, 'gravity unchanged by the grab');

      await app.mouse([{ type: 'up' }]);
      await poll(
        () => app.points(),
        (q) => distance(q.bEnd, target) > 20,
        {
          timeoutMs: 60_000,
          message: 'released, the pendulum swings away from where it was held',
        },
      );
      const s = await app.state();
      assert.ok([s.thetaA, s.thetaB, s.omegaA, s.omegaB, s.energy].every(Number.isFinite), 'finite state after the release');
    });

    test('a shared link round-trips: the hash sets the run, "Copy link" writes it back', async (app, note) => {
      const shared = { l_a: '0.25', m_b: '0.13', theta_a: '1', theta_b: '0.5', g: '3.71', preset: 'mars', rate: '0.5', invert: '1' };
      await app.open(`/#${new URLSearchParams(shared).toString()}`);
      const panel = async (): Promise<Record<string, string | null>> => ({
        l_a: await app.value('param-l_a'),
        m_b: await app.value('param-m_b'),
        g: await app.value('param-g'),
        preset: await app.value('preset'),
        rate: await app.value('time-rate'),
        invert: await app.value('invert-axes'),
      });
      const opened = await panel();
      assert.deepEqual(
        opened,
        { l_a: '0.25', m_b: '0.13', g: '3.71', preset: 'mars', rate: '0.5', invert: 'true' },
        'the panel shows the link',
      );
      assert.equal(await app.isHidden('message'), true, `nothing refused (#message: ${JSON.stringify(await app.text('message'))})`);
      assert.ok(distance(await app.gravity(), { x: 0, y: -3.71 }) < 1e-9, 'gravity starts down at |g| 3.71');
      await app.pause();
      await app.click('btn-reset');
      const s = await poll(
        () => app.state(),
        (st) => st.t === 0,
        { message: 'reset to t = 0' },
      );
      assert.equal(s.thetaA, 1, 'θa from the link');
      assert.equal(s.thetaB, 0.5, 'θb from the link');
      assert.deepEqual([s.omegaA, s.omegaB], [0, 0]);

      await app.click('btn-share');
      const notice = await poll(
        () => app.text('message'),
        (t) => t?.includes('Link') ?? false,
        { message: 'a notice about the link' },
      );
      note(`"Copy link" says: ${JSON.stringify(notice)}`);
      const hash = await app.browser.execute(() => location.hash);
      const written = new URLSearchParams(hash.slice(1));
      for (const [key, value] of Object.entries(shared)) {
        const got = written.get(key);
        const same = key === 'preset' ? got === value : got !== null && Number(got) === Number(value);
        assert.ok(same, `the hash carries ${key}=${value}, got ${String(got)} (${hash})`);
      }
      assert.ok(hash.length < 2000);

      // The written link, opened as a new page load, gives the same panel.
      await app.open(`/${hash}`);
      assert.deepEqual(await panel(), opened, 'the copied link reproduces the settings');
      assert.equal(await app.isHidden('message'), true, 'nothing refused from the written link');
    });

    test('the chaos map runs on the CPU in a worker: it fills, and its pixels flip', async (app, note) => {
      const size = 32;
      await app.open(`/#mode=map&map_size=${size}`);
      const map = () => app.browser.execute(() => window.twolinks?.map() ?? null);
      const ensemble = await poll(
        () => app.browser.execute(() => window.twolinks?.pendulums() ?? null),
        (e) => e !== null,
        { message: 'the map starts', timeoutMs: 60_000 },
      );
      assert.equal(ensemble?.count, size * size);
      assert.ok(ensemble.engine === 'cpu-simd' || ensemble.engine === 'cpu', `a CPU engine (${ensemble.engine})`);
      const first = await poll(map, (m) => m !== null && m.t >= 0.3, { message: 'map time reaches 0.3 s', timeoutMs: 90_000 });
      const later = await poll(
        map,
        (m) => m !== null && m.t >= (first?.t ?? 0) + 0.7 && m.flippedFraction > (first?.flippedFraction ?? 0),
        {
          message: 'the flipped fraction grows',
          timeoutMs: 90_000,
        },
      );
      assert.ok((later?.flippedFraction ?? 1) < 1, `not every start flips (${later?.flippedFraction})`);
      // Column 2, row 16 starts where twolinks map's grid says: angles from the seed's down, −π/2.
      const pixel = await app.browser.execute((n: number) => window.twolinks?.mapPixel(2, n / 2) ?? null, size);
      const seedDown = -Math.PI / 2;
      assert.ok(
        pixel !== null && Math.abs(pixel.thetaA0 - (seedDown - Math.PI + (2.5 * 2 * Math.PI) / size)) < 1e-12,
        `pixel start ${JSON.stringify(pixel)}`,
      );
      const { stats } = await app.canvasStats();
      assert.ok(stats.distinctColours > 20, `the map is drawn in viridis, not blank: ${JSON.stringify(stats)}`);
      note(`${ensemble.engine}; ${await app.text('map-readout')}; pixel (2, 16) flipped at ${pixel.flipTimeSecs} s`);
    });

    test('chaos by energy: its curve comes from the worker, none chaotic at the minimum, most between the flip energies', async (app, note) => {
      await app.open('/#mode=energy&energy.samples=16&energy.duration=3');
      const curve = () => app.browser.execute(() => window.twolinks?.chaosByEnergy() ?? null);
      const done = await poll(curve, (c) => c !== null && c.points.length === 24 && c.startsDone === c.startsTotal, {
        message: 'the curve is computed',
        timeoutMs: 120_000,
      });
      assert.ok(done !== null);
      assert.equal(done.points[0]?.chaoticFraction, 0, 'regular at the minimum');
      const between = done.points.filter((p) => p.energyJ > done.marks.outerFlipJ + 0.05 && p.energyJ < done.marks.innerFlipJ);
      const mean = between.reduce((sum, p) => sum + p.chaoticFraction, 0) / between.length;
      assert.ok(mean > 0.5, `mostly chaotic between the flip energies (${mean})`);
      assert.equal(await app.isHidden('energy-view'), false, 'the plot shows');
      note(`${done.engine}; ${await app.text('energy-readout')}; mean fraction between the flips ${mean.toFixed(2)}`);
    });

    test('the Poincaré section fills in the worker: its points arrive at the energy, drawn', async (app, note) => {
      await app.open('/#mode=section&section.energy=-0.25&section.orbits=8&section.crossings=15');
      const section = () => app.browser.execute(() => window.twolinks?.section() ?? null);
      const done = await poll(section, (s) => s?.done === true, { message: 'every orbit makes its crossings', timeoutMs: 120_000 });
      assert.ok(done !== null && done.energyJ === -0.25, `the section's energy (${done?.energyJ})`);
      assert.equal(done.orbits.length, 8);
      const energies = done.orbits.flatMap((orbit) => orbit.energiesJ);
      assert.equal(energies.length, 8 * 15);
      const worst = Math.max(...energies.map((e) => Math.abs(e - done.energyJ) / done.energyScaleJ));
      assert.ok(worst < 1e-6, `every point at the energy: worst relative error ${worst.toExponential(2)}`);
      assert.ok(
        done.orbits.every((orbit) => orbit.lyapunovPerSec !== null && Number.isFinite(orbit.lyapunovPerSec)),
        'each orbit has its λ_T',
      );
      const { stats } = await app.canvasStats();
      assert.ok(stats.distinctColours > 20, `the section is drawn, points on its ground: ${JSON.stringify(stats)}`);
      note(`${await app.text('section-readout')}`);
    });

    test("the chaos map grows on under a hand-held phone's wobble (where there is a motion sensor API)", async (app, note) => {
      const size = 32;
      await app.open(`/#mode=map&map_size=${size}`);
      const hasMotion = await app.browser.execute(() => typeof DeviceMotionEvent !== 'undefined');
      if (!hasMotion) {
        note('no DeviceMotionEvent here: no tilt, so no wobble to follow (the mouse steers)');
        return;
      }
      const map = () => app.browser.execute(() => window.twolinks?.map() ?? null);
      await poll(map, (m) => m !== null && m.t >= 0.2, { message: 'the map starts', timeoutMs: 90_000 });
      // Upright, rolled ±1.5°, |g| ±1 %: retargeted every 100 ms, sent every 16 ms.
      const seen: number[] = [];
      const startMs = Date.now();
      for (let k = 0; Date.now() - startMs < 8_000; k += 1) {
        const roll = (1.5 * Math.sin(k * 0.7) * Math.PI) / 180;
        const g = 9.81 * (1 + 0.01 * Math.sin(k * 0.37));
        await sensor(app, { x: g * Math.sin(roll), y: g * Math.cos(roll), z: 0 });
        const now = await map();
        if (now !== null) seen.push(now.t);
        await new Promise((resolve) => setTimeout(resolve, 100));
      }
      await sensor(app, null);
      assert.equal(await app.text('gravity-source'), 'tilt', 'the wobble steered gravity');
      for (let k = 1; k < seen.length; k += 1) {
        assert.ok((seen[k] ?? 0) >= (seen[k - 1] ?? 0), `map time went back at sample ${k}: ${seen[k - 1]} → ${seen[k]} (a restart)`);
      }
      const grown = (seen[seen.length - 1] ?? 0) - (seen[0] ?? 0);
      assert.ok(grown > 1.5, `map time grew ${grown.toFixed(2)} s over 8 s of wobble`);
      const last = await map();
      assert.equal(last?.gravityMode, 'follow');
      note(`map time grew ${grown.toFixed(2)} s over 8 s of wobble; ${await app.text('map-readout')}`);
    });

    test("the chaos map's legend: axes and a colour bar beside the map's pixels", async (app, note) => {
      await app.open('/#mode=map&map_size=32');
      const map = () => app.browser.execute(() => window.twolinks?.map() ?? null);
      await poll(map, (m) => m !== null && m.t >= 0.5, { message: 'the map runs', timeoutMs: 90_000 });
      const ink = await settledLegendInk(
        () => app.browser.execute(readLegendInk),
        () => app.waitFrames(2),
      );
      assert.ok(ink.leftAxis > 30, `θb ticks and labels left of the map (${ink.leftAxis} px of ink)`);
      assert.ok(ink.bottomAxis > 30, `θa ticks and labels under the map (${ink.bottomAxis} px of ink)`);
      assert.equal(ink.insideMap, 0, "nothing drawn over the map's pixels");
      assert.ok(ink.wholeLegend > ink.leftAxis + ink.bottomAxis + 200, `a colour bar too (${ink.wholeLegend} px in all)`);
      const { stats, png } = await app.canvasStats();
      saveArtifact(`${engine.name}-map-legend.png`, png);
      assert.ok(stats.distinctColours > 20, `the map is drawn, not one colour: ${JSON.stringify(stats)}`);
      note(`legend ink: ${JSON.stringify(ink)}`);
    });

    test('a 2 s clip through whichever API the engine has: a file ffprobe reads, or Record disabled with its reason', async (app, note) => {
      await app.open('/');
      await app.browser.execute(() => window.twolinks?.started);
      const recording = () => app.browser.execute(() => window.twolinks?.recording() ?? null);
      const before = await recording();
      assert.ok(before !== null, 'the test interface has recording()');
      const disabled = async (): Promise<void> => {
        assert.equal(await app.browser.execute(() => (document.getElementById('btn-record') as HTMLButtonElement).disabled), true);
        const why = await app.text('record-readout');
        assert.match(why ?? '', /^Recording is not available: .+\.$/);
        note(`Record is disabled here: ${why}`);
      };
      if (before.api === null) {
        await disabled();
        return;
      }
      // The file the page saves is kept in the page (its object URL's blob), not downloaded.
      await app.browser.execute(() => {
        const create = URL.createObjectURL.bind(URL);
        URL.createObjectURL = (blob: Blob | MediaSource) => {
          if (blob instanceof Blob) window.__enginesSaved = blob;
          return create(blob);
        };
        HTMLAnchorElement.prototype.click = () => undefined;
      });
      await app.click('btn-record');
      await poll(recording, (r) => r !== null && r.state === 'recording' && r.secs >= 2, { message: '2 s of clip', timeoutMs: 90_000 });
      await app.click('btn-record');
      const after = await poll(recording, (r) => r !== null && r.state === 'idle', { message: 'the clip is finished', timeoutMs: 60_000 });
      // A recorder that gave nothing: Record is off from then on, with the reason beside it.
      if (after?.api === null) {
        note(`the clip was refused: ${await app.text('message')}`);
        await disabled();
        return;
      }
      const base64 = await app.browser.execute(async () => {
        const blob = window.__enginesSaved;
        if (blob === undefined) return null;
        const bytes = new Uint8Array(await blob.arrayBuffer());
        let text = '';
        for (let k = 0; k < bytes.length; k += 0x8000) text += String.fromCharCode(...bytes.subarray(k, k + 0x8000));
        return { data: btoa(text), type: blob.type };
      });
      assert.ok(base64 !== null, `the page saved a file (${await app.text('message')})`);
      const path = saveArtifact(`${engine.name}-clip.${base64.type.includes('webm') ? 'webm' : 'mp4'}`, Buffer.from(base64.data, 'base64'));
      const clip = probe(path);
      assert.match(clip.formatName, /mp4|webm|matroska/);
      assert.ok(clip.frames > 10, `frames in the clip: ${clip.frames}`);
      if (after?.api === 'webcodecs')
        assert.ok(Math.abs(clip.frames - after.secs * 30) <= 1, `${clip.frames} frames for ${after.secs} s at 30 fps`);
      note(
        `${after?.api}: ${clip.codecName} in ${clip.formatName}, ${clip.width} × ${clip.height}, ${clip.frames} frames, ${clip.durationSecs} s`,
      );
    });

    test('a screenshot shows the starry sky, the links and a rainbow trace', async (app, note) => {
      await app.open('/');
      await setRate(app, 2);
      await app.waitSimTime(3, 120_000);
      await app.pause();
      const drawn = await app.canvasStats();
      saveArtifact(`${engine.name}-canvas.png`, drawn.png);
      await app.click('btn-clear');
      await app.waitFrames(3);
      const cleared = await app.canvasStats();
      const summary = JSON.stringify({ drawn: drawn.stats, cleared: cleared.stats });
      assert.ok(drawn.stats.distinctColours > 200, `not blank or flat: ${summary}`);
      assert.ok(drawn.stats.darkFraction > 0.6 && drawn.stats.darkFraction < 0.995, `a dark sky, not all dark: ${summary}`);
      assert.ok(cleared.stats.sectors.yellow > 200, `link B (orange) still drawn: ${summary}`);
      const trace = Object.fromEntries(HUE_SECTORS.map((sector) => [sector, drawn.stats.sectors[sector] - cleared.stats.sectors[sector]]));
      const present = HUE_SECTORS.filter((sector) => (trace[sector] ?? 0) >= 100);
      note(`trace pixels per hue sector: ${JSON.stringify(trace)}`);
      assert.ok(
        present.length >= 5,
        `the trace spans the rainbow (sectors with ≥ 100 px: ${present.join(', ')}; ${JSON.stringify(trace)})`,
      );
      assert.ok(cleared.stats.sectors.red + cleared.stats.sectors.green < 60, `"Clear trace" clears it: ${summary}`);
    });
  });
}
