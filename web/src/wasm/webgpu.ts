// The WebGPU build of the bindings (wgpu's WebGPU backend only): a chunk of its own, fetched
// only where the browser gave a WebGPU adapter. Imported by loader.ts alone.
export * from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
export { default as init } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';

/** This chunk's URL (the service worker keeps it for offline use, with the build's `.wasm`). */
export const chunkUrl = import.meta.url;
