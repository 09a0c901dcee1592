// The WebGL2 build of the bindings (wgpu's WebGL2 backend, with wgpu-core and naga): a chunk of its own, fetched
// where there is no WebGPU adapter, or with ?renderer=webgl2. Imported by loader.ts alone.
export * from '../../../crates/wasm/pkg/webgl2/twolinks_wasm.js';
export { default as init } from '../../../crates/wasm/pkg/webgl2/twolinks_wasm.js';

/** This chunk's URL (the service worker keeps it for offline use, with the build's `.wasm`). */
export const chunkUrl = import.meta.url;
