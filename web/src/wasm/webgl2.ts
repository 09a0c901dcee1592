// The WebGL2 build of the bindings (wgpu's WebGL2 backend, with wgpu-core and naga): a chunk of its own, fetched
// where there is no WebGPU adapter, or with ?renderer=webgl2. Imported by ../loader.ts alone.
export * from '../../../crates/wasm/pkg/webgl2/twolinks_wasm.js';
export { default as init } from '../../../crates/wasm/pkg/webgl2/twolinks_wasm.js';

/** This build's files: its `.wasm` and this chunk (what the service worker keeps for offline). */
export const wasmUrl = new URL('../../../crates/wasm/pkg/webgl2/twolinks_wasm_bg.wasm', import.meta.url);
export const chunkUrl = import.meta.url;
