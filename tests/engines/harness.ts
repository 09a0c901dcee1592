// The engine suite's harness: one W3C WebDriver session per engine (WebdriverIO standalone,
// classic WebDriver: WebKitWebDriver has no BiDi), the app opened fresh for each test, readers
// for `window.twolinks`, polling with a deadline (never fixed sleeps), pointer actions and
// canvas screenshots.
import assert from 'node:assert/strict';
import { remote } from 'webdriverio';
import { colourStats, decodePng, type ColourStats, type Rect } from '../e2e/png.js';
import type { PendulumState, ScreenPoints, Vec2 } from './page.js';

export type Browser = Awaited<ReturnType<typeof remote>>;

export type EngineName = 'webkit' | 'firefox';

export interface Engine {
  readonly name: EngineName;
  /** WebDriver endpoint, e.g. http://127.0.0.1:4444 */
  readonly driverUrl: string;
  readonly capabilities: WebdriverIO.Capabilities;
}

/** The seed scenario (web/src/presets.ts): 44°/44° at rest, |g| 9.8, undamped. */
export const SEED = Object.freeze({
  thetaRad: (44 * Math.PI) / 180,
  gMag: 9.8,
  /** E = g (m_a x_a + m_b x_p) sin θa + g m_b x_b sin θb, at rest (J, pivot as zero). */
  energyJ: 9.8 * (0.1 * 0.1 + 0.1 * 0.2 + 0.1 * 0.075) * Math.sin((44 * Math.PI) / 180),
});

/** The W3C web element identifier: a found element's id is under this key. */
const ELEMENT = 'element-6066-11e4-a52e-4f735466cecf';

const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

function env(name: string): string {
  const value = process.env[name];
  if (value === undefined || value === '') {
    throw new Error(`${name} is not set: run the suite with tests/engines/run.sh (npm run test:engines)`);
  }
  return value;
}

export function baseUrl(): string {
  return env('ENGINES_BASE_URL').replace(/\/$/, '');
}

/** WebKitGTK's MiniBrowser through WebKitWebDriver; `driverVar` names the driver's URL. */
export function webkit(driverVar = 'ENGINES_WEBKIT_URL'): Engine {
  return {
    name: 'webkit',
    driverUrl: env(driverVar),
    capabilities: {
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: process.env['ENGINES_MINIBROWSER'] ?? MINIBROWSER, args: ['--automation'] },
      'wdio:enforceWebDriverClassic': true,
    } as WebdriverIO.Capabilities,
  };
}

/** Firefox ESR through geckodriver, on the X display (headless Firefox has no WebGL2 here). */
export function firefox(): Engine {
  return {
    name: 'firefox',
    driverUrl: env('ENGINES_FIREFOX_URL'),
    capabilities: {
      browserName: 'firefox',
      'moz:firefoxOptions': { binary: process.env['ENGINES_FIREFOX'] ?? '/usr/bin/firefox-esr', args: [] },
      'wdio:enforceWebDriverClassic': true,
    },
  };
}

/** The window size asked for; the viewport is what is left inside the browser's own chrome. */
const WINDOW = { width: 1000, height: 720 } as const;

export async function startSession(engine: Engine): Promise<Browser> {
  const url = new URL(engine.driverUrl);
  const browser = await remote({
    protocol: 'http',
    hostname: url.hostname,
    port: Number(url.port),
    path: '/',
    capabilities: engine.capabilities,
    logLevel: 'silent',
    connectionRetryCount: 1,
    connectionRetryTimeout: 180_000,
  });
  await browser.setTimeout({ pageLoad: 120_000, script: 60_000 });
  await browser.setWindowSize(WINDOW.width, WINDOW.height);
  return browser;
}

export interface PollOptions {
  readonly timeoutMs?: number;
  readonly intervalMs?: number;
  readonly message?: string;
}

/**
 * Reads `read()` until `ok` holds and returns that value; on the deadline it fails with the last
 * value read (or the last error thrown). No fixed sleeps: the slow engine just takes more polls.
 */
export async function poll<T>(read: () => Promise<T>, ok: (value: T) => boolean, options: PollOptions = {}): Promise<T> {
  const deadline = Date.now() + (options.timeoutMs ?? 30_000);
  let last: { value: T } | { error: unknown };
  for (;;) {
    try {
      const value = await read();
      if (ok(value)) return value;
      last = { value };
    } catch (error) {
      last = { error };
    }
    if (Date.now() > deadline) break;
    await new Promise((resolve) => setTimeout(resolve, options.intervalMs ?? 100));
  }
  const seen = 'value' in last ? JSON.stringify(last.value) : `error ${String(last.error)}`;
  assert.fail(`${options.message ?? 'condition'} did not hold within ${options.timeoutMs ?? 30_000} ms; last: ${seen}`);
}

export const distance = (a: Vec2, b: Vec2): number => Math.hypot(a.x - b.x, a.y - b.y);

/** Angle between two vectors, degrees. */
export function angleBetweenDeg(a: Vec2, b: Vec2): number {
  const cos = (a.x * b.x + a.y * b.y) / (Math.hypot(a.x, a.y) * Math.hypot(b.x, b.y));
  return (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
}

/** The app in one engine's session. */
export class App {
  /** How long the first frame may take (WebKit renders in software here, about 7 fps). */
  readonly readyTimeoutMs = 120_000;

  /** Errors recorded by pages this test has already left (see `open`, `beginTest`). */
  private earlierErrors: string[] = [];

  constructor(
    readonly browser: Browser,
    readonly engine: EngineName,
    readonly base: string,
  ) {}

  /**
   * Opens `pathAndHash` as a fresh page load with no saved settings: the previous page's
   * localStorage is cleared (and its writes stubbed out, so a pending save cannot put them back),
   * then about:blank, then the app. Waits for `window.twolinks.ready` unless `wait` is false.
   */
  async open(pathAndHash = '/', wait = true): Promise<void> {
    const current = await this.browser.getUrl().catch(() => '');
    if (current.startsWith(this.base)) {
      // What the page being left recorded still counts for this test.
      this.earlierErrors.push(...(await this.errors().catch((error: unknown) => [`(errors unreadable: ${String(error)})`])));
      await this.browser.execute(() => {
        try {
          localStorage.clear();
          Storage.prototype.setItem = () => undefined;
        } catch {
          // storage unavailable: nothing saved either
        }
      });
    }
    await this.browser.url('about:blank');
    await this.browser.url(`${this.base}${pathAndHash}`);
    if (wait) {
      await this.expectReady();
      await this.settle();
    }
  }

  /**
   * Waits until the layout has settled: the canvas's box and the pivot on screen stay the same
   * over a few frames. (The panel can change width after the first frame, e.g. when the plots'
   * chunk arrives; the loop applies the canvas's new size on a later frame. WebKit, slow here,
   * shows this for seconds.) Positions read before that would be stale by the time they're used.
   */
  async settle(): Promise<void> {
    const layout = (): Promise<string> =>
      this.browser.execute(() => {
        const r = document.getElementById('canvas')?.getBoundingClientRect();
        const pivot = window.twolinks?.points().pivot;
        return JSON.stringify([r?.x, r?.y, r?.width, r?.height, pivot?.x, pivot?.y]);
      });
    let previous = await layout();
    await poll(
      async () => {
        await this.waitFrames(2);
        const now = await layout();
        const same = now === previous;
        previous = now;
        return same;
      },
      (same) => same,
      { timeoutMs: 60_000, intervalMs: 0, message: 'the layout settles (canvas box and pivot unchanged over 2 frames)' },
    );
  }

  /**
   * 'ready', 'failed: …', 'pending' (twolinks.ready has not settled yet) or 'no twolinks' (not
   * yet; 'failed: …' once the page has loaded with an error and still has none: it never will).
   */
  readyState(): Promise<string> {
    return this.browser.execute(() => {
      const api = window.twolinks;
      if (api === undefined) {
        const errors = window.__enginesErrors ?? [];
        if (document.readyState === 'complete' && errors.length > 0) return `failed: no window.twolinks after ${errors.join('; ')}`;
        return 'no twolinks';
      }
      if (window.__enginesReady === undefined) {
        window.__enginesReady = 'pending';
        api.ready.then(
          () => {
            window.__enginesReady = 'ready';
          },
          (error: unknown) => {
            window.__enginesReady = `failed: ${error instanceof Error ? error.message : String(error)}`;
          },
        );
      }
      return window.__enginesReady;
    });
  }

  /** `twolinks.ready` resolves, the renderer is WebGL2 (no WebGPU adapter in either engine here), #fatal stays hidden. */
  async expectReady(): Promise<void> {
    const state = await poll(
      () => this.readyState(),
      (s) => s === 'ready' || s.startsWith('failed'),
      { timeoutMs: this.readyTimeoutMs, intervalMs: 250, message: 'window.twolinks.ready settles' },
    );
    const fatal = await this.fatalText();
    assert.equal(
      state,
      'ready',
      `window.twolinks.ready (#fatal: ${JSON.stringify(fatal)}; errors: ${JSON.stringify(await this.errors())})`,
    );
    assert.equal(fatal, null, '#fatal stays hidden');
  }

  /** #fatal's text when it is shown, else null. */
  fatalText(): Promise<string | null> {
    return this.browser.execute(() => {
      const fatal = document.getElementById('fatal');
      return fatal === null || fatal.hidden ? null : fatal.textContent;
    });
  }

  /** What the probe recorded since this page started. */
  async errors(): Promise<string[]> {
    const errors = await this.browser.execute(() => (window.__enginesErrors === undefined ? null : [...window.__enginesErrors]));
    assert.notEqual(errors, null, 'the error probe is in the page (served by tests/engines/serve.ts)');
    return errors ?? [];
  }

  /** A new test: errors of the pages before it are its predecessor's. */
  beginTest(): void {
    this.earlierErrors = [];
  }

  /** No error in any page this test opened, the current one included. */
  async expectNoErrors(): Promise<void> {
    const all = [...this.earlierErrors, ...(await this.errors())];
    assert.deepEqual(all, [], 'uncaught errors, unhandled rejections, CSP violations, failed loads, console.error');
  }

  state(): Promise<PendulumState> {
    return this.browser.execute(() => {
      const api = window.twolinks;
      if (api === undefined) throw new Error('no window.twolinks');
      return api.state();
    });
  }

  gravity(): Promise<Vec2> {
    return this.browser.execute(() => {
      const api = window.twolinks;
      if (api === undefined) throw new Error('no window.twolinks');
      return api.gravity();
    });
  }

  points(): Promise<ScreenPoints> {
    return this.browser.execute(() => {
      const api = window.twolinks;
      if (api === undefined) throw new Error('no window.twolinks');
      return api.points();
    });
  }

  frames(): Promise<number> {
    return this.browser.execute(() => window.twolinks?.frames ?? -1);
  }

  backend(): Promise<string | null> {
    return this.browser.execute(() => window.twolinks?.backend ?? null);
  }

  /** textContent of the element with `id`, or null if there is none. */
  text(id: string): Promise<string | null> {
    return this.browser.execute((elementId: string) => document.getElementById(elementId)?.textContent ?? null, id);
  }

  /** Whether the element with `id` is hidden (the `hidden` attribute), null if absent. */
  isHidden(id: string): Promise<boolean | null> {
    return this.browser.execute((elementId: string) => {
      const element = document.getElementById(elementId);
      return element === null ? null : element.hidden;
    }, id);
  }

  /** value of the form control with `id`. */
  value(id: string): Promise<string | null> {
    return this.browser.execute((elementId: string) => {
      const element = document.getElementById(elementId);
      if (element instanceof HTMLInputElement) return element.type === 'checkbox' ? String(element.checked) : element.value;
      if (element instanceof HTMLSelectElement) return element.value;
      return null;
    }, id);
  }

  /** A real click (WebDriver Element Click: scrolled into view, hit-tested) on `#id`. */
  /**
   * Clicks `#id` as a user would. WebKitGTK's driver has refused a visible button as "not
   * interactable" once in a loaded run (the panel scrolled under it, or a layout pass under
   * way): the button is brought into view first, and the click tried once more after a moment.
   */
  async click(id: string): Promise<void> {
    await this.browser.execute((target: string) => document.getElementById(target)?.scrollIntoView({ block: 'center' }), id);
    const element = await this.browser.findElement('css selector', `#${id}`);
    try {
      await this.browser.elementClick(element[ELEMENT]);
    } catch (error) {
      if (!String(error).includes('not interactable')) throw error;
      await new Promise((resolve) => setTimeout(resolve, 500));
      await this.browser.elementClick(element[ELEMENT]);
    }
  }

  async waitGravity(expected: Vec2, tolerance: number, message: string, timeoutMs = 30_000): Promise<Vec2> {
    return poll(
      () => this.gravity(),
      (g) => distance(g, expected) < tolerance,
      { message, timeoutMs },
    );
  }

  /** Resolves once simulated time has advanced by `seconds`. */
  async waitSimTime(seconds: number, timeoutMs = 60_000): Promise<PendulumState> {
    const target = (await this.state()).t + seconds;
    return poll(
      () => this.state(),
      (s) => s.t >= target,
      { timeoutMs, intervalMs: 200, message: `simulated time reaches ${target.toFixed(2)} s` },
    );
  }

  async waitFrames(count: number): Promise<void> {
    const target = (await this.frames()) + count;
    await poll(
      () => this.frames(),
      (n) => n >= target,
      { message: `${count} more frames`, timeoutMs: 60_000 },
    );
  }

  /** Pauses with the Play/Pause button and waits until the time stands still. */
  async pause(): Promise<PendulumState> {
    if ((await this.text('btn-play')) === 'Pause') await this.click('btn-play');
    await poll(
      () => this.text('btn-play'),
      (t) => t === 'Play',
      { message: 'the button reads Play' },
    );
    await this.waitFrames(1);
    const s = await this.state();
    await this.waitFrames(2);
    assert.equal((await this.state()).t, s.t, 'paused: time stands still');
    return s;
  }

  /** A CSS-px point of the canvas out of the pendulum's reach, from the pivot along `direction`. */
  async backgroundPoint(direction: Vec2, margin = 50): Promise<Vec2> {
    const p = await this.points();
    const reach = distance(p.aEnd, p.pivot) + distance(p.bEnd, p.aEnd);
    const length = Math.hypot(direction.x, direction.y);
    const point = {
      x: Math.round(p.pivot.x + (direction.x / length) * (reach + margin)),
      y: Math.round(p.pivot.y + (direction.y / length) * (reach + margin)),
    };
    const box = await this.rect('canvas');
    const inside = point.x > box.x && point.x < box.x + box.width && point.y > box.y && point.y < box.y + box.height;
    assert.ok(inside, `background point ${JSON.stringify(point)} inside the canvas ${JSON.stringify(box)}`);
    return point;
  }

  rect(id: string): Promise<Rect> {
    return this.browser.execute((elementId: string) => {
      const r = document.getElementById(elementId)?.getBoundingClientRect();
      if (r === undefined) throw new Error(`no #${elementId}`);
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    }, id);
  }

  /**
   * Mouse input through WebDriver actions (the engine's own input path: trusted pointer events).
   * The button state carries over between calls until `releaseMouse`.
   */
  async mouse(
    steps: readonly ({ readonly type: 'move'; readonly at: Vec2; readonly durationMs?: number } | { readonly type: 'down' | 'up' })[],
  ): Promise<void> {
    const actions = steps.map((step) =>
      step.type === 'move'
        ? { type: 'pointerMove', x: Math.round(step.at.x), y: Math.round(step.at.y), origin: 'viewport', duration: step.durationMs ?? 0 }
        : { type: step.type === 'down' ? 'pointerDown' : 'pointerUp', button: 0 },
    );
    await this.browser.performActions([{ type: 'pointer', id: 'mouse', parameters: { pointerType: 'mouse' }, actions }]);
  }

  async releaseMouse(): Promise<void> {
    await this.browser.releaseActions();
  }

  /**
   * Colour statistics of a WebDriver element screenshot of the canvas, leaving out the read-out
   * and notice overlays (as they are just before and just after the shot) and `exclude`
   * (viewport CSS px).
   */
  async canvasStats(exclude: readonly Rect[] = []): Promise<{ stats: ColourStats; png: Buffer }> {
    const before = await this.overlayRects(exclude);
    const element = await this.browser.findElement('css selector', '#canvas');
    const base64 = await this.browser.takeElementScreenshot(element[ELEMENT]);
    const after = await this.overlayRects([]);
    const png = Buffer.from(base64, 'base64');
    const image = decodePng(png);
    const view = await this.rect('canvas');
    // Screenshots are in device pixels: scale the CSS-px rectangles to the image.
    const scale = image.width / view.width;
    const scaled = before.concat(after).map((r) => ({ x: r.x * scale, y: r.y * scale, width: r.width * scale, height: r.height * scale }));
    return { stats: colourStats(image, scaled), png };
  }

  /** `extra` and the visible overlays, in canvas CSS px. */
  private overlayRects(extra: readonly Rect[]): Promise<Rect[]> {
    return this.browser.execute(
      (extraRects: Rect[]) => {
        const view = document.getElementById('canvas')?.getBoundingClientRect();
        const toCanvas = (r: { x: number; y: number; width: number; height: number }) => ({
          x: r.x - (view?.x ?? 0),
          y: r.y - (view?.y ?? 0),
          width: r.width,
          height: r.height,
        });
        return extraRects.map(toCanvas).concat(
          ['read-out', 'message']
            .map((id) => document.getElementById(id))
            .filter((element): element is HTMLElement => element !== null && !element.hidden)
            .map((element) => toCanvas(element.getBoundingClientRect())),
        );
      },
      [...extra],
    );
  }
}
