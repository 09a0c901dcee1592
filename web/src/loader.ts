// The one place that loads the wasm bindings. There are two builds with the same API
// (scripts/build-wasm.sh): the WebGPU build (~100 KB gzipped) for browsers that give a WebGPU
// adapter, and the WebGL2 build (wgpu-core and naga, ~700 KB more) for the rest. Each is a
// chunk of its own, fetched only when chosen. The bindings' classes are re-exported as live
// bindings: they are set by `loadWasm` and may be used only after it resolved.
import type * as Bindings from '../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import { errorMessage } from './model';

/** Which build runs: it is also the renderer's backend. */
export type Build = 'webgpu' | 'webgl2';

export type Simulation = Bindings.Simulation;
export type Renderer = Bindings.Renderer;
// Live bindings, assigned once a build is loaded (see `loadWasm`).
export let Simulation: typeof Bindings.Simulation;
export let Renderer: typeof Bindings.Renderer;
export let panicMessage: typeof Bindings.panicMessage = () => undefined;
export let rk4Steps: typeof Bindings.rk4Steps;

/** The build in use and its files (the service worker keeps these for offline use). */
export interface LoadedBuild {
  readonly build: Build;
  readonly urls: readonly string[];
}

/** What each build's chunk (wasm/webgpu.ts, wasm/webgl2.ts) gives: the same API. */
interface BuildModule {
  init(options: { module_or_path: Promise<Response> }): Promise<unknown>;
  readonly Simulation: typeof Bindings.Simulation;
  readonly Renderer: typeof Bindings.Renderer;
  readonly panicMessage: typeof Bindings.panicMessage;
  readonly rk4Steps: typeof Bindings.rk4Steps;
  readonly chunkUrl: string;
}

/** Each build's `.wasm`: known here, so its fetch starts together with its chunk's. */
const WASM_URLS: Record<Build, URL> = {
  webgpu: new URL('../../crates/wasm/pkg/webgpu/twolinks_wasm_bg.wasm', import.meta.url),
  webgl2: new URL('../../crates/wasm/pkg/webgl2/twolinks_wasm_bg.wasm', import.meta.url),
};

let loaded: LoadedBuild | null = null;

/** The build that was loaded last, or null before any. */
export function loadedBuild(): LoadedBuild | null {
  return loaded;
}

interface GpuLike {
  requestAdapter(): Promise<unknown>;
}

/** What the page's URL asks for: `?renderer=webgl2` forces the WebGL2 build. */
export function requestedRenderer(): 'auto' | 'webgl2' {
  return new URLSearchParams(location.search).get('renderer') === 'webgl2' ? 'webgl2' : 'auto';
}

/**
 * The build for this browser: WebGL2 when asked for (`?renderer=webgl2`), else WebGPU if the
 * browser gives an adapter (a `navigator.gpu` without one, as in Chromium on many Linux
 * machines, gets WebGL2).
 */
export async function chooseBuild(request: 'auto' | 'webgl2'): Promise<Build> {
  if (request === 'webgl2') return 'webgl2';
  const gpu = (navigator as Navigator & { gpu?: GpuLike }).gpu;
  if (gpu === undefined) return 'webgl2';
  try {
    return (await gpu.requestAdapter()) === null ? 'webgl2' : 'webgpu';
  } catch {
    return 'webgl2';
  }
}

/**
 * Loads `build` and makes its classes the ones exported here; rejects with an error a person
 * can read. Objects made by one build cannot be used with another: load before creating any.
 */
export async function loadWasm(build: Build): Promise<void> {
  if (loaded?.build === build) return;
  let module: BuildModule;
  const wasmUrl = WASM_URLS[build];
  // The wasm and the chunk that instantiates it download side by side.
  const wasm = fetch(wasmUrl);
  wasm.catch(() => undefined); // a failure is reported by init below, once
  try {
    module = build === 'webgpu' ? await import('./wasm/webgpu') : await import('./wasm/webgl2');
    await module.init({ module_or_path: wasm });
  } catch (error) {
    throw new Error(
      `Could not load the simulation (WebAssembly, ${build} build): ${errorMessage(error)}. ` +
        'Reload the page; if it persists, this browser may not support WebAssembly.',
    );
  }
  Simulation = module.Simulation;
  Renderer = module.Renderer;
  panicMessage = module.panicMessage;
  rk4Steps = module.rk4Steps;
  loaded = { build, urls: [module.chunkUrl, wasmUrl.href] };
}
