// Start-up: one wasm build per backend (the other is never fetched, not even by the service
// worker), the WebGPU build falling back to the WebGL2 build once when it cannot draw, the
// optional parts each failing alone (clips and snapshots among them), and `ready` always
// settling with the reason in words.
import type { BrowserContext, Page } from '@playwright/test';
import { expect, poll, test, type Backend, type TwoLinks, ON_BOTH_BACKENDS } from './fixtures';

const OTHER: Record<Backend, Backend> = { webgpu: 'webgl2', webgl2: 'webgpu' };

/** Paths under /assets/ of every request the context makes (the service worker's included). */
function recordAssets(context: BrowserContext): string[] {
  const paths: string[] = [];
  context.on('request', (request) => {
    const path = new URL(request.url()).pathname;
    if (path.includes('/assets/')) paths.push(path);
  });
  return paths;
}

/** The distinct files of `build` among `paths`. */
const buildFiles = (paths: readonly string[], build: Backend): string[] => [
  ...new Set(paths.filter((p) => new RegExp(`/assets/${build}-[^/]*\\.(js|wasm)$`).test(p))),
];

/** The pendulum is running: frames are drawn and simulated time goes on. */
async function expectRunning(app: TwoLinks): Promise<void> {
  await app.waitFrames(3);
  await app.waitSimTime(0.2);
  await expect(app.page.locator('#fatal')).toBeHidden();
}

async function injectFaults(page: Page, faults: readonly string[]): Promise<void> {
  await page.addInitScript((names) => {
    (window as Window & { twolinksFaults?: readonly string[] }).twolinksFaults = names;
  }, faults);
}

/** What `ready` settled to, as text. */
function readyOutcome(page: Page): Promise<string> {
  return page.evaluate(() =>
    window.twolinks.ready.then(
      () => 'ready',
      (error: unknown) => `rejected: ${error instanceof Error ? error.message : String(error)}`,
    ),
  );
}

test(
  'the page fetches the wasm build of its backend only, and the service worker keeps that one',
  ON_BOTH_BACKENDS,
  async ({ context, open, page, expectedBackend }) => {
    const assets = recordAssets(context);
    const app = await open();
    await expectRunning(app);
    await expect(page.locator('html')).toHaveAttribute('data-offline', 'ready');
    expect(
      buildFiles(assets, expectedBackend).filter((p) => p.endsWith('.wasm')),
      "this build's wasm",
    ).toHaveLength(1);
    expect(buildFiles(assets, OTHER[expectedBackend]), `the ${OTHER[expectedBackend]} build's files`).toEqual([]);
    const cached = await page.evaluate(async () => {
      const cache = await caches.open('twolinks-build');
      return (await cache.keys()).map((r) => new URL(r.url).pathname);
    });
    expect(buildFiles(cached, expectedBackend), 'the worker keeps this build (chunk and wasm)').toHaveLength(2);
    expect(buildFiles(cached, OTHER[expectedBackend]), 'and nothing of the other').toEqual([]);
  },
);

test('?renderer=webgl2 loads the WebGL2 build alone, with no WebGPU adapter asked for', async ({ context, open, page }) => {
  await page.addInitScript(() => {
    const gpu = (navigator as Navigator & { gpu?: { requestAdapter: () => Promise<unknown> } }).gpu;
    if (gpu === undefined) return;
    const requestAdapter = gpu.requestAdapter.bind(gpu);
    (window as Window & { adapterRequests?: number }).adapterRequests = 0;
    gpu.requestAdapter = () => {
      const w = window as Window & { adapterRequests?: number };
      w.adapterRequests = (w.adapterRequests ?? 0) + 1;
      return requestAdapter();
    };
  });
  const assets = recordAssets(context);
  const app = await open({ path: '/?renderer=webgl2', backend: 'webgl2' });
  await expectRunning(app);
  expect(buildFiles(assets, 'webgpu'), 'the WebGPU build is never fetched').toEqual([]);
  expect(await page.evaluate(() => (window as Window & { adapterRequests?: number }).adapterRequests ?? 0)).toBe(0);
});

test('a WebGPU build that cannot draw falls back to the WebGL2 build once, on a fresh canvas', async ({
  context,
  open,
  page,
  expectedBackend,
}) => {
  test.skip(expectedBackend !== 'webgpu', 'only a browser with a WebGPU adapter loads the WebGPU build');
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning') warnings.push(m.text());
  });
  await injectFaults(page, ['webgpu-renderer']);
  const assets = recordAssets(context);
  const app = await open({ backend: 'webgl2' });
  await expectRunning(app);
  expect(
    buildFiles(assets, 'webgpu').filter((p) => p.endsWith('.wasm')),
    'the WebGPU build was tried',
  ).toHaveLength(1);
  expect(
    buildFiles(assets, 'webgl2').filter((p) => p.endsWith('.wasm')),
    'the WebGL2 build was loaded once',
  ).toHaveLength(1);
  expect(
    warnings.some((w) => w.includes('WebGPU could not draw, trying WebGL2')),
    'the fallback is logged',
  ).toBe(true);
  expect(await page.locator('canvas#canvas').count(), 'one canvas').toBe(1);
  // The pointer follows the new canvas: dragging the background steers gravity.
  const target = await app.backgroundPoint({ x: 1, y: 1 }); // below right of the pivot
  await page.mouse.move(target.x, target.y);
  await page.mouse.down();
  await page.mouse.move(target.x + 2, target.y + 2);
  await page.mouse.up();
  await poll(() => app.source()).toBe('pointer');
  await poll(async () => (await app.gravity()).x).toBeGreaterThan(3);
});

/** Each optional part, what it shows, and how a user sees it is gone. */
const PARTS = [
  { part: 'plots', gone: async (page: Page) => expect(page.locator('#plots')).toHaveCount(0) },
  { part: 'icon', gone: async (page: Page) => expect(page.locator('#btn-icon')).toBeDisabled() },
  { part: 'butterfly', gone: async (page: Page) => expect(page.locator('#btn-mode-butterfly')).toBeDisabled() },
  { part: 'map', gone: async (page: Page) => expect(page.locator('#btn-mode-map')).toBeDisabled() },
  { part: 'exports', gone: async (page: Page) => expect(page.locator('#btn-csv')).toBeDisabled() },
  { part: 'share', gone: async (page: Page) => expect(page.locator('#param-l_a')).toHaveValue('0.2') },
  { part: 'storage', gone: async (page: Page) => expect(page.locator('#param-l_a')).toHaveValue('0.2') },
  { part: 'offline', gone: async (page: Page) => expect(page.locator('html')).not.toHaveAttribute('data-offline', 'ready') },
  { part: 'wake-lock', gone: () => Promise.resolve() },
  {
    part: 'capture',
    gone: async (page: Page) => {
      await expect(page.locator('#btn-record')).toBeDisabled();
      await expect(page.locator('#btn-snapshot')).toBeDisabled();
    },
  },
] as const;

for (const { part, gone } of PARTS) {
  test(`when ${part} fails to start, the pendulum runs and the page says ${part} is unavailable`, async ({ open, page }) => {
    const warnings: string[] = [];
    page.on('console', (m) => {
      if (m.type() === 'warning' && m.text().startsWith('TwoLinks:')) warnings.push(m.text());
    });
    await injectFaults(page, [part]);
    // A link or saved settings that would change l_a, to see that share / storage are skipped.
    if (part === 'storage') {
      await page.addInitScript(() => {
        localStorage.setItem('twolinks.settings.v1', JSON.stringify({ l_a: 0.3 }));
      });
    }
    const app = await open({ path: part === 'share' ? '/#l_a=0.3' : '/' });
    await expectRunning(app);
    const note = page.locator(`#unavailable li[data-part="${part}"]`);
    await expect(note).toBeVisible();
    await expect(note).toContainText('unavailable: a fault injected for testing');
    await expect(page.locator('#unavailable li'), 'only that part').toHaveCount(1);
    await gone(page);
    expect(
      warnings.filter((w) => w.includes('unavailable')),
      'logged once',
    ).toHaveLength(1);
    // Everything else still works: the constants panel and the controls respond.
    await app.pause();
    await expect(page.locator('#status-time')).toContainText('(paused)');
  });
}

test('without a fault, the same saved setting is used (so the storage fault test can fail)', async ({ open, page }) => {
  await page.addInitScript(() => {
    localStorage.setItem('twolinks.settings.v1', JSON.stringify({ l_a: 0.3 }));
  });
  await open();
  await expect(page.locator('#param-l_a')).toHaveValue('0.3');
  await expect(page.locator('#unavailable')).toHaveCount(0);
});

test('without DeviceMotionEvent (WebKitGTK) the read-out says dragging steers', async ({ open, page }) => {
  await page.addInitScript(() => {
    delete (window as { DeviceMotionEvent?: unknown }).DeviceMotionEvent;
  });
  await open();
  await expect(page.locator('#tilt-check')).toHaveAttribute('data-reason', 'no-sensor');
  await expect(page.locator('#tilt-check')).toBeVisible();
  await expect(page.locator('#btn-enable-tilt')).toBeHidden();
});

test('on a desktop the canvas keeps its size once the plots arrive (room is made before the first frame)', async ({ open, page }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  const app = await open();
  const before = await app.points();
  await expect(page.locator('#plots')).toHaveAttribute('open', '');
  await app.waitFrames(5);
  const after = await app.points();
  expect(Math.abs(after.pivot.x - before.pivot.x), 'the pivot did not move').toBeLessThan(1);
});

test('ready rejects with the reason shown in #fatal when the wasm cannot be fetched', ON_BOTH_BACKENDS, async ({ page, pageErrors }) => {
  await page.route(/\/assets\/(webgpu|webgl2)-[^/]*\.wasm$/, (route) => route.fulfill({ status: 404, body: 'gone' }));
  await page.goto('/');
  const outcome = await readyOutcome(page);
  expect(outcome).toMatch(/^rejected: Could not load the simulation \(WebAssembly, (webgpu|webgl2) build\)/);
  await expect(page.locator('#fatal')).toBeVisible();
  await expect(page.locator('#fatal')).toContainText('Could not load the simulation');
  pageErrors.length = 0; // the 404 itself is a console error
});

test(
  'ready rejects within 20 s, saying where start-up stopped, when the wasm never arrives',
  ON_BOTH_BACKENDS,
  async ({ page, pageErrors }) => {
    let requested = (): void => undefined;
    const wasmRequested = new Promise<void>((resolve) => {
      requested = resolve;
    });
    await page.route(/\/assets\/(webgpu|webgl2)-[^/]*\.wasm$/, () => {
      // Never answered: the fetch hangs as on a dead connection.
      requested();
    });
    // The page's own clock, held still from the start and moved on by 20 s only once the page
    // waits on the fetch (on a slow device the adapter may take a while): the deadline is the
    // page's timer, so the test need not sit through it, and no real time leaks into it.
    const start = new Date('2026-01-01T00:00:00Z');
    await page.clock.install({ time: start });
    await page.clock.pauseAt(new Date(start.getTime() + 1));
    await page.goto('/');
    await wasmRequested;
    await page.clock.runFor(19_000);
    await expect(page.locator('#fatal'), 'not given up before 20 s').toBeHidden();
    await page.clock.runFor(1_000);
    const outcome = await readyOutcome(page);
    expect(outcome).toMatch(/^rejected: The pendulum did not start within 20 s \(still loading the (webgpu|webgl2) build\)/);
    await expect(page.locator('#fatal')).toContainText('did not start within 20 s');
    pageErrors.length = 0;
  },
);
