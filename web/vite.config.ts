// Vite for the TwoLinks front end: root web/, static site to dist/ at the repository root.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

const webDir = fileURLToPath(new URL('.', import.meta.url));
const repoRoot = fileURLToPath(new URL('..', import.meta.url));

export default defineConfig({
  root: webDir,
  // Relative asset paths: the site works from any folder of any static server.
  base: './',
  publicDir: 'public',
  build: {
    outDir: fileURLToPath(new URL('../dist', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
    // Never inline the wasm as a data: URL (a later CSP forbids it; it is large anyway).
    assetsInlineLimit: (filePath) => (filePath.endsWith('.wasm') ? false : undefined),
    rolldownOptions: {
      // One entry per page: the app and the benchmark (scripts/bench-web.mjs).
      input: {
        index: fileURLToPath(new URL('index.html', import.meta.url)),
        bench: fileURLToPath(new URL('bench.html', import.meta.url)),
      },
    },
  },
  plugins: [
    // Installable and offline (web/README.md "Offline and installable"). The icons are made by
    // `twolinks icon` in scripts/build-web.sh (web/public/icons/, not committed).
    VitePWA({
      strategies: 'generateSW',
      // A new build's worker installs its whole precache, activates at once (skipWaiting,
      // clientsClaim) and virtual:pwa-register reloads open pages onto it; see src/offline.ts.
      registerType: 'autoUpdate',
      // src/offline.ts registers it: no injected script at all (inline would break the CSP).
      injectRegister: false,
      manifestFilename: 'manifest.webmanifest',
      includeManifestIcons: true,
      manifest: {
        name: 'TwoLinks',
        short_name: 'TwoLinks',
        description: 'The TwoLinks double pendulum: tilt your phone to steer gravity.',
        lang: 'en',
        display: 'standalone',
        orientation: 'any',
        // style.css --bg.
        theme_color: '#05060b',
        background_color: '#05060b',
        start_url: './',
        scope: './',
        icons: [
          { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
          { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
          { src: 'icons/icon-maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
        ],
      },
      workbox: {
        // Everything the app needs, the wasm included (the manifest's icons are added by
        // includeManifestIcons); not the benchmark page nor its chunks.
        globPatterns: ['**/*.{html,js,css,wasm,svg}'],
        globIgnores: ['bench.html', 'assets/bench-*.js', 'assets/bench-*.css'],
        // The wasm is ~2.1 MB (Workbox's default limit is 2 MiB).
        maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
        // Navigations (any query, e.g. ?renderer=webgl2) get the precached index.html; the
        // benchmark page goes to the network.
        navigateFallback: 'index.html',
        navigateFallbackDenylist: [/bench\.html$/],
        cleanupOutdatedCaches: true,
        skipWaiting: true,
        clientsClaim: true,
      },
    }),
  ],
  server: {
    // The wasm package lives in crates/wasm/pkg, outside the Vite root.
    fs: { allow: [repoRoot] },
  },
});
