// Offline and installable: registers the service worker that vite-plugin-pwa generates
// (dist/sw.js). Its precache holds the app shell, not the wasm builds: a browser needs one of
// the two, so once the worker is active the page puts the build it loaded (its chunk and its
// `.wasm`) into the worker's runtime cache (BUILD_CACHE, served cache-first; names are
// content-hashed), and drops that build's older files. `registerType: 'autoUpdate'`: a new
// build's worker takes over at once and this page reloads onto it, so the page's JS and wasm
// always come from one build. Once all is kept, <html data-offline="ready">. Registration problems (no service worker support, http on a LAN
// address, private modes) leave the app working online: they go to `onError`, which says so.
/// <reference types="vite-plugin-pwa/vanillajs" />
import { registerSW } from 'virtual:pwa-register';

/** Must match the runtime cache's name in vite.config.ts. */
export const BUILD_CACHE = 'twolinks-build';

/** `assets/webgpu-HASH.js` → `webgpu`: which build a file belongs to (vite.config.ts names them). */
function buildOf(url: string): string | null {
  return /\/(webgpu|webgl2)-[^/]*$/.exec(new URL(url).pathname)?.[1] ?? null;
}

/** Keeps `urls` (one build's files) for offline use, and only the newest files of that build. */
async function keepBuild(urls: readonly string[]): Promise<void> {
  const cache = await caches.open(BUILD_CACHE);
  const builds = new Set(urls.map(buildOf));
  for (const request of await cache.keys()) {
    if (builds.has(buildOf(request.url)) && !urls.includes(request.url)) await cache.delete(request);
  }
  const missing = [];
  for (const url of urls) if ((await cache.match(url, { ignoreVary: true })) === undefined) missing.push(url);
  // Through the worker (it controls the page by now), which stores them too; usually from the
  // HTTP cache, since the page has just loaded them.
  await cache.addAll(missing);
}

export function registerOffline(buildUrls: readonly string[], onError: (error: unknown) => void): void {
  if (!('serviceWorker' in navigator)) {
    onError(new Error('this browser has no service worker support'));
    return;
  }
  registerSW({
    // Registered after the page's load event, so the first visit's own fetches go first.
    immediate: false,
    onRegisteredSW() {
      navigator.serviceWorker.ready
        .then(() => keepBuild(buildUrls))
        .then(() => {
          // Everything this page needs is now offline: said on <html> for tests and styles.
          document.documentElement.dataset['offline'] = 'ready';
        })
        .catch(onError);
    },
    onRegisterError: onError,
  });
}
