// Offline and installable: the web app manifest (name, icons that are real, non-blank PNGs of
// their sizes) and the service worker serving the whole app, the wasm build this browser uses
// included, with the network off after one visit.
import type { Page } from '@playwright/test';
import { expect, openApp, test, type Backend, ON_BOTH_BACKENDS } from './fixtures';
import { colourStats, decodePng } from './png';

interface ManifestIcon {
  src: string;
  sizes: string;
  type?: string;
  purpose?: string;
}

/** Waits until a service worker is active and controls this page (reloading once if needed). */
async function waitForControl(page: Page): Promise<void> {
  const scriptUrl = await page.evaluate(async () => (await navigator.serviceWorker.ready).active?.scriptURL ?? '');
  expect(scriptUrl, 'the active service worker').toMatch(/\/sw\.js$/);
  // clientsClaim takes over the page that registered it; a reload is the fallback.
  const controlled = await page
    .waitForFunction(() => navigator.serviceWorker.controller !== null, undefined, { timeout: 10_000 })
    .then(
      () => true,
      () => false,
    );
  if (!controlled) await page.reload();
  expect(await page.evaluate(() => navigator.serviceWorker.controller?.scriptURL ?? null), 'controller').toMatch(/\/sw\.js$/);
  // The page has put its wasm build into the worker's cache.
  await expect(page.locator('html')).toHaveAttribute('data-offline', 'ready');
}

async function expectRunning(page: Page, backend: Backend): Promise<void> {
  const ready = await page.evaluate(() =>
    window.twolinks.ready.then(
      () => 'ready',
      (error: unknown) => `failed: ${error instanceof Error ? error.message : String(error)}`,
    ),
  );
  expect(ready, 'window.twolinks.ready').toBe('ready');
  expect(await page.evaluate(() => window.twolinks.backend), 'renderer backend').toBe(backend);
  await expect(page.locator('#status-backend')).toHaveText(backend);
  await expect(page.locator('#fatal')).toBeHidden();
  const frames = await page.evaluate(() => window.twolinks.frames);
  await page.waitForFunction((n) => window.twolinks.frames >= n + 5, frames);
  const t0 = await page.evaluate(() => window.twolinks.state().t);
  await page.waitForFunction((t) => window.twolinks.state().t > t + 0.1, t0);
}

test('the manifest is linked and names TwoLinks, with real 192 and 512 px icons', async ({ app, page }) => {
  void app;
  const href = await page.locator('link[rel="manifest"]').getAttribute('href');
  expect(href, 'link rel=manifest').toBeTruthy();
  const manifestUrl = new URL(href ?? '', page.url());
  const response = await page.request.get(manifestUrl.href);
  expect(response.ok(), `GET ${manifestUrl.pathname}`).toBe(true);
  const manifest = JSON.parse(await response.text()) as Record<string, unknown>;
  expect(manifest['name']).toBe('TwoLinks');
  expect(manifest['short_name']).toBe('TwoLinks');
  expect(manifest['display']).toBe('standalone');
  expect(manifest['start_url']).toBe('./');
  expect(manifest['scope']).toBe('./');
  expect(manifest['theme_color']).toBe('#05060b');
  expect(manifest['background_color']).toBe('#05060b');

  const icons = manifest['icons'] as ManifestIcon[];
  for (const size of [192, 512]) {
    const icon = icons.find((i) => i.sizes === `${size}x${size}` && (i.purpose ?? 'any').includes('any'));
    expect(icon, `a ${size}×${size} icon`).toBeDefined();
    expect(icon?.type).toBe('image/png');
    const iconResponse = await page.request.get(new URL(icon?.src ?? '', manifestUrl).href);
    expect(iconResponse.ok(), `GET ${icon?.src}`).toBe(true);
    const image = decodePng(await iconResponse.body());
    expect([image.width, image.height], `${icon?.src} size`).toEqual([size, size]);
    const stats = colourStats(image);
    expect(stats.distinctColours, `${icon?.src} is not blank`).toBeGreaterThan(50);
    expect(stats.saturated, `${icon?.src} has the coloured figure`).toBeGreaterThan(size);
    expect(stats.darkFraction, `${icon?.src} has the night background`).toBeGreaterThan(0.3);
  }
  expect(
    icons.some((i) => i.purpose === 'maskable'),
    'a maskable icon',
  ).toBe(true);
});

test(
  'after one visit the service worker serves the app offline',
  ON_BOTH_BACKENDS,
  async ({ app, page, context, expectedBackend, pageErrors }) => {
    void app;
    await waitForControl(page);

    await context.setOffline(true);
    const network: string[] = [];
    const fromWorker: string[] = [];
    page.on('response', (response) => {
      (response.fromServiceWorker() ? fromWorker : network).push(new URL(response.url()).pathname);
    });
    await page.reload();
    await expectRunning(page, expectedBackend);
    // Everything came from the worker's caches, this backend's wasm build included; nothing from
    // the network.
    expect(network, 'responses from the network while offline').toEqual([]);
    expect(
      fromWorker.some((p) => new RegExp(`/assets/${expectedBackend}-[^/]*\\.wasm$`).test(p)),
      `the ${expectedBackend} wasm from the worker (${fromWorker.join(', ')})`,
    ).toBe(true);
    expect(
      fromWorker.some((p) => p.endsWith('/') || p.endsWith('/index.html')),
      'the page from the worker',
    ).toBe(true);
    // The network really is off: a URL the worker does not hold fails.
    const uncached = await page.evaluate(() =>
      fetch(`./not-precached-${Date.now()}.txt`).then(
        (r) => `status ${r.status}`,
        () => 'failed',
      ),
    );
    expect(uncached, 'an uncached fetch while offline').toBe('failed');
    // Its "ERR_INTERNET_DISCONNECTED" console error is expected; any other error still fails.
    await expect.poll(() => pageErrors.some((e) => e.includes('not-precached-'))).toBe(true);
    const others = pageErrors.filter((e) => !e.includes('not-precached-'));
    pageErrors.length = 0;
    pageErrors.push(...others);

    // A fresh navigation with a query (e.g. ?renderer=webgl2) gets the precached page too.
    await openApp(page, expectedBackend, { path: '/?offline=1' });
    await context.setOffline(false);
  },
);
