// Offline and installable: registers the service worker that vite-plugin-pwa generates
// (dist/sw.js, Workbox precache of the whole app, the wasm included). `registerType:
// 'autoUpdate'`: a new build's worker precaches every file of that build, takes over at once,
// and this page reloads onto it, so the page's JS and wasm always come from one build.
// Registration problems (no service worker support, http on a LAN address, private modes)
// leave the app working online: they are said with console.info, not as errors.
/// <reference types="vite-plugin-pwa/vanillajs" />
import { registerSW } from 'virtual:pwa-register';

export function registerOffline(): void {
  if (!('serviceWorker' in navigator)) {
    console.info('TwoLinks: no service worker in this browser; the app will not work offline.');
    return;
  }
  try {
    registerSW({
      // Registered after the page's load event, so the first visit's own fetches go first.
      immediate: false,
      onRegisterError(error: unknown) {
        console.info('TwoLinks: the service worker could not be registered; the app will not work offline.', error);
      },
    });
  } catch (error) {
    console.info('TwoLinks: the service worker could not be registered.', error);
  }
}
