// The WebGPU build of the bindings (wgpu's WebGPU backend only): a chunk of its own, fetched
// only where the browser gave a WebGPU adapter. Imported by ../loader.ts alone.
export * from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
export { default as init } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';

/** This build's files: its `.wasm` and this chunk (what the service worker keeps for offline). */
export const wasmUrl = new URL('../../../crates/wasm/pkg/webgpu/twolinks_wasm_bg.wasm', import.meta.url);
export const chunkUrl = import.meta.url;
