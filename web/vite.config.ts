// Vite for the TwoLinks front end: root web/, static site to dist/ at the repository root.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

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
  server: {
    // The wasm package lives in crates/wasm/pkg, outside the Vite root.
    fs: { allow: [repoRoot] },
  },
});
