// Vite for the TwoLinks front end: root web/, static site to dist/ at the repository root.
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

const webDir = fileURLToPath(new URL('.', import.meta.url));
const repoRoot = fileURLToPath(new URL('..', import.meta.url));

type WasmBuild = 'webgpu' | 'webgl2' | 'physics-simd' | 'physics-scalar';

/**
 * The wasm build (crates/wasm/pkg/<build>/ or crates/physics/pkg/<build>/, scripts/build-wasm.sh)
 * a file comes from, if any.
 */
function wasmBuildOf(originalFileNames: readonly string[]): WasmBuild | null {
  for (const name of originalFileNames) {
    const match = /crates\/(?:wasm|physics)\/pkg\/(webgpu|webgl2|physics-simd|physics-scalar)\//.exec(name.replaceAll('\\', '/'));
    if (match !== null) return match[1] as WasmBuild;
  }
  return null;
}

/** Each wasm build's files carry its name (assets/webgpu-HASH.wasm, assets/physics-simd-HASH.wasm…). */
function assetFileNames(asset: { originalFileNames: readonly string[] }): string {
  const build = wasmBuildOf(asset.originalFileNames);
  return build === null ? 'assets/[name]-[hash][extname]' : `assets/${build}-[hash][extname]`;
}

/**
 * `npm run dev`: a change to a crate's Rust or WGSL reruns scripts/build-wasm.sh, which rebuilds
 * only the builds whose inputs changed; the page then reloads. One rebuild at a time, and one
 * more if something changed meanwhile.
 */
function rebuildWasmOnRustChange(): Plugin {
  return {
    name: 'twolinks-rebuild-wasm',
    apply: 'serve',
    configureServer(server) {
      const source = /[\\/]crates[\\/][^\\/]+[\\/]src[\\/].*\.(rs|wgsl)$/;
      let running = false;
      let again = false;
      const rebuild = (): void => {
        if (running) {
          again = true;
          return;
        }
        running = true;
        server.config.logger.info('twolinks: Rust changed, rebuilding the wasm (scripts/build-wasm.sh)');
        const build = spawn('bash', ['scripts/build-wasm.sh'], { cwd: repoRoot, stdio: 'inherit' });
        build.on('exit', (code) => {
          running = false;
          if (code === 0) server.ws.send({ type: 'full-reload' });
          else server.config.logger.error(`twolinks: scripts/build-wasm.sh failed (exit ${code}); the page keeps the last build`);
          if (again) {
            again = false;
            rebuild();
          }
        });
      };
      server.watcher.add(fileURLToPath(new URL('../crates', import.meta.url)));
      const onFile = (file: string): void => {
        if (source.test(file)) rebuild();
      };
      server.watcher.on('change', onFile);
      server.watcher.on('add', onFile);
    },
  };
}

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
      // One entry per page: the app and the benchmark (scripts/bench-web.ts).
      input: {
        index: fileURLToPath(new URL('index.html', import.meta.url)),
        bench: fileURLToPath(new URL('bench.html', import.meta.url)),
      },
      output: {
        // Each wasm build's files carry its name (assets/webgpu-HASH.js and .wasm, the same for
        // webgl2): the service worker keeps the build a browser uses by these names.
        assetFileNames,
      },
    },
  },
  // The many-pendulum worker (src/worker/pendulums.worker.ts) is a module worker: it loads one of
  // the two physics builds as a chunk of its own (src/wasm/physics.ts), named like the others.
  // Its chunks are named worker-*, so the precache below tells them from the benchmark page's
  // copies of the same modules (assets/physics-*.js, not precached).
  worker: {
    format: 'es',
    rolldownOptions: { output: { assetFileNames, chunkFileNames: 'assets/worker-[name]-[hash].js' } },
  },
  plugins: [
    rebuildWasmOnRustChange(),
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
      // The PNG icons are the manifest's, fetched by a browser that installs the app; they are not
      // precached (a visit does not need them).
      includeManifestIcons: false,
      workbox: {
        // The app shell: the page, its JS and CSS (the plots' chunk included, so they work
        // offline), the favicon and the manifest. Not the benchmark page nor its chunks, and not
        // the two wasm builds: the page puts the one it loaded into the `twolinks-build` runtime
        // cache below (src/offline.ts), so a browser never fetches the build it does not use.
        // The many-pendulum worker's SIMD physics build (its chunk and .wasm, ~70 KB gzipped) is
        // precached: the map and the butterfly work offline, even if never opened online, in
        // every browser with wasm SIMD. The scalar build (for the few without) is kept when a
        // worker first loads it (runtime cache below): precaching both would put the WebGPU
        // path's first 10 s over its budget (web/src/bench/budgets.ts, docs/BENCHMARKS.md).
        globPatterns: ['**/*.{html,js,css,svg}', 'assets/physics-simd-*.wasm'],
        globIgnores: [
          'bench.html',
          'assets/bench-*.js',
          'assets/bench-*.css',
          'assets/webgpu-*',
          'assets/webgl2-*',
          // The benchmark page's own copies of the physics chunks, and the scalar build.
          'assets/physics-*.js',
          'assets/worker-physics-scalar-*',
          // The clips' encoder and muxer (~31 KB gzipped): kept once Record is first pressed
          // (runtime cache below), so a visit that never records never fetches it.
          'assets/recorder-*.js',
        ],
        runtimeCaching: [
          {
            // Content-hashed (one URL, one content): served from the cache once there.
            urlPattern: /\/assets\/(webgpu|webgl2)-[^/]*\.(js|wasm)$/,
            handler: 'CacheFirst',
            // src/offline.ts BUILD_CACHE. ignoreVary: a host's `Vary: Origin` would otherwise
            // miss the module chunk (its request carries an Origin, the page's cache.add did not).
            options: { cacheName: 'twolinks-build', matchOptions: { ignoreVary: true } },
          },
          {
            // The scalar physics build, kept once a worker has loaded it (content-hashed too).
            urlPattern: /\/assets\/(worker-)?physics-scalar-[^/]*\.(js|wasm)$/,
            handler: 'CacheFirst',
            options: { cacheName: 'twolinks-physics', matchOptions: { ignoreVary: true } },
          },
          {
            // The clips' encoder and muxer, kept once fetched (content-hashed too).
            urlPattern: /\/assets\/recorder-[^/]*\.js$/,
            handler: 'CacheFirst',
            options: { cacheName: 'twolinks-recorder', matchOptions: { ignoreVary: true } },
          },
        ],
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
