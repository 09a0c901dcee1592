// The TwoLinks end-to-end fixtures: a page that fails its test on any console error or uncaught
// exception, the app opened and asserted on the project's backend, and helpers that read
// `window.twolinks` (web/src/test-api.ts) and feed synthetic sensor input.
import { test as base, expect, type ConsoleMessage, type Page } from '@playwright/test';
import type { Energies, PendulumState, ScreenPoints } from '../../web/src/test-api';
import type { Vec2 } from '../../web/src/gravity';
import { colourStats, decodePng, type ColourStats, type Rect } from './png';
import { RUST } from './rust-constants';

export { RUST };

export type Backend = 'webgpu' | 'webgl2';

export interface TwoLinksOptions {
  /** The backend this project must get (a silent WebGPU → WebGL2 fallback fails the webgpu project). */
  expectedBackend: Backend;
}

/**
 * Console errors that are not the app's fault. Keep it short and specific: every entry hides a
 * message a user's console would show. (Warnings are not collected at all: SwiftShader's
 * "GPU stall due to ReadPixels" and wgpu's "No available adapters." on the WebGL2 project
 * are warnings.)
 */
const HARMLESS_ERRORS: readonly RegExp[] = [];

/** The seed scenario, from Rust's constants: its angles, |g| and energy at rest. */
export const SEED = Object.freeze({
  thetaRad: RUST.seedState.theta_a,
  thetaBRad: RUST.seedState.theta_b,
  gMag: Math.hypot(RUST.seedParams.g_x, RUST.seedParams.g_y),
  /** E = g (m_a x_a + m_b x_p) sin θa + g m_b x_b sin θb, at rest (J, pivot as zero). */
  energyJ: seedEnergyJ(),
});

function seedEnergyJ(): number {
  const p = RUST.seedParams;
  const g = Math.hypot(p.g_x, p.g_y);
  const s = RUST.seedState;
  return g * (p.m_a * p.x_a + p.m_b * p.x_p) * Math.sin(s.theta_a) + g * p.m_b * p.x_b * Math.sin(s.theta_b);
}

export interface OpenOptions {
  /** Path and query to open; '/' by default. */
  readonly path?: string;
  /** The backend to assert; the project's by default. */
  readonly backend?: Backend;
}

export class TwoLinks {
  constructor(readonly page: Page) {}

  state(): Promise<PendulumState> {
    return this.page.evaluate(() => window.twolinks.state());
  }

  gravity(): Promise<Vec2> {
    return this.page.evaluate(() => window.twolinks.gravity());
  }

  energy(): Promise<Energies> {
    return this.page.evaluate(() => window.twolinks.energy());
  }

  points(): Promise<ScreenPoints> {
    return this.page.evaluate(() => window.twolinks.points());
  }

  frames(): Promise<number> {
    return this.page.evaluate(() => window.twolinks.frames);
  }

  /** Resolves once `count` more frames have been drawn. */
  async waitFrames(count = 2): Promise<void> {
    const target = (await this.frames()) + count;
    await this.page.waitForFunction((n) => window.twolinks.frames >= n, target);
  }

  /** Resolves once simulated time has advanced by at least `seconds`. */
  async waitSimTime(seconds: number): Promise<PendulumState> {
    const target = (await this.state()).t + seconds;
    await this.page.waitForFunction((t) => window.twolinks.state().t >= t, target, { timeout: 30_000 });
    return this.state();
  }

  /** The gravity source read-out: 'tilt', 'pointer' or 'fixed'. */
  source(): Promise<string | null> {
    return this.page.locator('#gravity-source').textContent();
  }

  /** Polls gravity until it is within `tolerance` m/s² of `expected` (the tilt filter settles over frames). */
  async expectGravity(expected: Vec2, tolerance = 0.05, message?: string): Promise<void> {
    await poll(
      async () => {
        const g = await this.gravity();
        return Math.hypot(g.x - expected.x, g.y - expected.y);
      },
      { message: message ?? `gravity → (${expected.x.toFixed(3)}, ${expected.y.toFixed(3)})` },
    ).toBeLessThan(tolerance);
  }

  /**
   * Dispatches one synthetic `devicemotion` event with `accelerationIncludingGravity` (m/s²,
   * device axes). null and non-finite values are allowed: the event's constructor refuses
   * NaN/Infinity, so those are set on the event object instead (what a faulty sensor would give).
   */
  async motion(x: number | null, y: number | null, z: number | null = 0): Promise<void> {
    await this.page.evaluate(
      ([ax, ay, az]) => {
        const values = [ax, ay, az];
        const finiteOrNull = values.every((v) => v === null || Number.isFinite(v));
        if (finiteOrNull) {
          window.dispatchEvent(
            new DeviceMotionEvent('devicemotion', { accelerationIncludingGravity: { x: ax, y: ay, z: az }, interval: 16 }),
          );
          return;
        }
        const event = new DeviceMotionEvent('devicemotion', { interval: 16 });
        Object.defineProperty(event, 'accelerationIncludingGravity', { value: { x: ax, y: ay, z: az } });
        window.dispatchEvent(event);
      },
      [x, y, z] as const,
    );
  }

  /** Makes `screen.orientation.angle` (which the loop reads every frame) report `angleDeg`. */
  async setScreenAngle(angleDeg: number): Promise<void> {
    await this.page.evaluate((angle) => {
      Object.defineProperty(screen.orientation, 'angle', { get: () => angle, configurable: true });
    }, angleDeg);
  }

  /** Takes keyboard focus off any control, so shortcuts reach the window's handler. */
  async blur(): Promise<void> {
    await this.page.evaluate(() => {
      if (document.activeElement instanceof HTMLElement) document.activeElement.blur();
    });
  }

  /** Pauses with the Play/Pause button (if running) and waits until time stands still. */
  async pause(): Promise<void> {
    const play = this.page.locator('#btn-play');
    if ((await play.textContent()) === 'Pause') await play.click();
    await expect(play).toHaveText('Play');
    await this.waitFrames(1);
  }

  /** Pauses, clicks Reset, waits for t = 0 and checks the seed's start: 44°/44° at rest. */
  async resetPausedToSeed(): Promise<PendulumState> {
    await this.pause();
    await this.page.locator('#btn-reset').click();
    await poll(async () => (await this.state()).t).toBe(0);
    const s = await this.state();
    expect(s.thetaA).toBeCloseTo(SEED.thetaRad, 12);
    expect(s.thetaB).toBeCloseTo(SEED.thetaRad, 12);
    expect([s.omegaA, s.omegaB]).toEqual([0, 0]);
    return s;
  }

  async resume(): Promise<void> {
    const play = this.page.locator('#btn-play');
    if ((await play.textContent()) === 'Play') await play.click();
    await expect(play).toHaveText('Pause');
  }

  /**
   * Colour statistics of a screenshot of the canvas, without the read-out and notice overlays
   * and without the `exclude` rectangles (viewport CSS px).
   */
  async canvasStats(exclude: readonly Rect[] = []): Promise<ColourStats> {
    // The overlays' boxes are read just before and just after the screenshot and both are left
    // out: the loop keeps rewriting the read-outs (and a notice can show or fade) between the
    // round trips, so one read could miss the box the picture was taken with.
    const before = await this.overlayRects(exclude);
    const png = await this.page.locator('#canvas').screenshot();
    const after = await this.overlayRects([]);
    return colourStats(decodePng(png), before.concat(after));
  }

  /** `extra` and the visible read-out and notice overlays, in canvas CSS px. */
  private overlayRects(extra: readonly Rect[]): Promise<Rect[]> {
    return this.page.evaluate((extra) => {
      const view = document.getElementById('canvas')?.getBoundingClientRect();
      const toCanvas = (r: { x: number; y: number; width: number; height: number }) => ({
        x: r.x - (view?.x ?? 0),
        y: r.y - (view?.y ?? 0),
        width: r.width,
        height: r.height,
      });
      return extra.map(toCanvas).concat(
        ['read-out', 'message']
          .map((id) => document.getElementById(id))
          .filter((element): element is HTMLElement => element !== null && !element.hidden)
          .map((element) => toCanvas(element.getBoundingClientRect())),
      );
    }, extra);
  }

  /** A CSS-px point of the canvas well outside the pendulum's reach (to press on the background). */
  async backgroundPoint(direction: Vec2): Promise<Vec2> {
    const p = await this.points();
    const reach = Math.hypot(p.aEnd.x - p.pivot.x, p.aEnd.y - p.pivot.y) + Math.hypot(p.bEnd.x - p.aEnd.x, p.bEnd.y - p.aEnd.y);
    const length = Math.hypot(direction.x, direction.y);
    const distance = reach + 50;
    const point = { x: p.pivot.x + (direction.x / length) * distance, y: p.pivot.y + (direction.y / length) * distance };
    const box = await this.page.locator('#canvas').boundingBox();
    expect(box, 'the canvas has a box').not.toBeNull();
    const inside = box !== null && point.x > box.x && point.x < box.x + box.width && point.y > box.y && point.y < box.y + box.height;
    expect(inside, `background point ${JSON.stringify(point)} inside the canvas`).toBe(true);
    return point;
  }
}

/** Takes the canvas's WebGL2 context away (`lose`) or gives it back, through WEBGL_lose_context as a browser would. */
export async function loseContext(page: Page, action: 'lose' | 'restore'): Promise<void> {
  await page.evaluate((action) => {
    // The page's own context (getContext hands back the one the renderer made); its extension
    // is kept, since a lost context hands out none.
    const held = window as Window & { loseContextExtension?: WEBGL_lose_context | null };
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    held.loseContextExtension ??= canvas.getContext('webgl2')?.getExtension('WEBGL_lose_context') ?? null;
    const extension = held.loseContextExtension;
    if (extension == null) throw new Error('no WEBGL_lose_context on the page’s context');
    if (action === 'lose') extension.loseContext();
    else extension.restoreContext();
  }, action);
}

/** expect.poll, re-checking every 50–100 ms (the default backs off to 1 s: slow for a 20 fps app). */
export function poll<T>(
  check: () => T | Promise<T>,
  options: { message?: string; timeout?: number } = {},
): ReturnType<typeof expect.poll<T>> {
  return expect.poll(check, { intervals: [50, 100], ...options });
}

export function isFiniteState(s: PendulumState): boolean {
  return [s.t, s.thetaA, s.thetaB, s.omegaA, s.omegaB, s.energy].every(Number.isFinite);
}

/** Opens the app, waits for the first frame and asserts the backend. */
export async function openApp(page: Page, expectedBackend: Backend, options: OpenOptions = {}): Promise<TwoLinks> {
  await page.goto(options.path ?? '/');
  const ready = await page.evaluate(() =>
    window.twolinks.ready.then(
      () => 'ready',
      (error: unknown) => `failed: ${error instanceof Error ? error.message : String(error)}`,
    ),
  );
  expect(ready, 'window.twolinks.ready').toBe('ready');
  // The plots' chunk arrives after the first frame: start from a page that has it.
  await page.evaluate(() => window.twolinks.started);
  const backend = options.backend ?? expectedBackend;
  expect(await page.evaluate(() => window.twolinks.backend), 'renderer backend').toBe(backend);
  await expect(page.locator('#status-backend')).toHaveText(backend);
  await expect(page.locator('#fatal')).toBeHidden();
  return new TwoLinks(page);
}

interface Fixtures {
  /** Console errors and uncaught exceptions so far; the test fails at the end if any remain. */
  pageErrors: string[];
  /** The app, opened at '/' on the project's backend. */
  app: TwoLinks;
  /** Opens the app at another path or after init scripts (use instead of `app`). */
  open: (options?: OpenOptions) => Promise<TwoLinks>;
}

export const test = base.extend<TwoLinksOptions & Fixtures>({
  expectedBackend: ['webgl2', { option: true }],

  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('console', (message: ConsoleMessage) => {
      if (message.type() !== 'error') return;
      const text = message.text();
      if (HARMLESS_ERRORS.some((pattern) => pattern.test(text))) return;
      const where = message.location();
      errors.push(`console.error: ${text}${where.url ? ` (${where.url}:${where.lineNumber})` : ''}`);
    });
    page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
    page.on('crash', () => errors.push('the page crashed'));
    await use(errors);
    expect(errors, 'console errors and uncaught exceptions').toEqual([]);
  },

  open: async ({ page, pageErrors, expectedBackend }, use) => {
    void pageErrors; // listeners first, so errors during load are caught
    await use((options) => openApp(page, expectedBackend, options));
  },

  app: async ({ open }, use) => {
    await use(await open());
  },
});

export { expect };
export { ON_BOTH_BACKENDS } from './tags';
