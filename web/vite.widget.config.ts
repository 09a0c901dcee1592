// Vite for the notebook widget (web/src/widget/): one ES module, python/twolinks/static/widget.js,
// which anywidget reads from the installed package and hands to the notebook as text. It has no
// URL of its own there (the notebook imports it from a blob), so nothing can be fetched beside
// it: both wasm builds are inlined as data: URLs, the build chunks are inlined too, and so is the
// many-pendulum worker (the butterfly's and the CPU map's), with its two physics builds. The
// Python build (scripts/build-widget.sh, from scripts/build-python.sh) makes it before maturin.
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

/** Each wasm-bindgen output the widget carries, and its own fallback: init's wasm URL when it is given none. */
const BINDINGS: readonly { readonly file: RegExp; readonly fallback: string }[] = [
  {
    file: /crates[\\/]wasm[\\/]pkg[\\/](webgpu|webgl2)[\\/]twolinks_wasm\.js$/,
    fallback: "new URL('twolinks_wasm_bg.wasm', import.meta.url)",
  },
  {
    file: /crates[\\/]physics[\\/]pkg[\\/]physics-(simd|scalar)[\\/]twolinks_physics\.js$/,
    fallback: "new URL('twolinks_physics_bg.wasm', import.meta.url)",
  },
];

/**
 * loader.ts and physics.ts always hand the bindings' init its wasm (fetched from its own URL,
 * inlined here); the bindings' fallback URL is never used, yet inlining would put each wasm in
 * the module a second time (6.4 MB instead of 3.3). It becomes an error instead; a build whose
 * bindings lack the fallback fails, so a new wasm-bindgen cannot double the module unseen.
 */
function noFallbackWasm(): Plugin {
  return {
    name: 'twolinks-widget-no-fallback-wasm',
    enforce: 'pre',
    transform(code, id) {
      const bindings = BINDINGS.find(({ file }) => file.test(id));
      if (bindings === undefined) return null;
      if (!code.includes(bindings.fallback)) throw new Error(`${id} has no "${bindings.fallback}": see web/vite.widget.config.ts`);
      return code.replace(bindings.fallback, "(() => { throw new Error('the widget hands init its wasm (loader.ts, physics.ts)'); })()");
    },
  };
}

/** How the page spawns the many-pendulum worker: a module beside client.ts, by its URL. */
const PAGE_WORKER = "new Worker(new URL('./pendulums.worker.ts', import.meta.url), ";

/**
 * The page's worker has a URL of its own; the widget's has none to be fetched from, so here the
 * worker is built into the module and started from a blob (Vite's inline worker). A client.ts
 * that spawns it otherwise fails the build, so the widget cannot lose its worker unseen.
 */
function inlineWorker(): Plugin {
  return {
    name: 'twolinks-widget-inline-worker',
    enforce: 'pre',
    transform(code, id) {
      if (!/web[\\/]src[\\/]worker[\\/]client\.ts$/.test(id)) return null;
      if (!code.includes(PAGE_WORKER)) throw new Error(`${id} has no "${PAGE_WORKER}": see web/vite.widget.config.ts`);
      return `import InlinePendulumsWorker from './pendulums.worker.ts?worker&inline';\n${code.replace(PAGE_WORKER, 'new InlinePendulumsWorker(')}`;
    },
  };
}

export default defineConfig({
  root: fileURLToPath(new URL('.', import.meta.url)),
  publicDir: false,
  plugins: [noFallbackWasm(), inlineWorker()],
  worker: { format: 'es', plugins: () => [noFallbackWasm()], rolldownOptions: { output: { codeSplitting: false } } },
  build: {
    outDir: fileURLToPath(new URL('../python/twolinks/static', import.meta.url)),
    emptyOutDir: true,
    target: 'es2022',
    assetsInlineLimit: () => true,
    // No source maps: the wheel carries the module alone.
    sourcemap: false,
    lib: {
      entry: fileURLToPath(new URL('src/widget/index.ts', import.meta.url)),
      formats: ['es'],
      fileName: () => 'widget.js',
    },
    rolldownOptions: { output: { codeSplitting: false } },
  },
});
