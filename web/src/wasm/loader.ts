// Loads the wasm bindings. There are two builds with the same API (scripts/build-wasm.sh): the
// WebGPU build (~100 KB gzipped) for browsers that give a WebGPU adapter, and the WebGL2 build
// (wgpu-core and naga, ~700 KB more) for the rest. Each is a chunk of its own, fetched only when
// chosen. Only the wrappers beside this file (pendulum.ts, renderer.ts, constants.ts, map-grid.ts) use the
// generated classes, through `bindings()`; the rest of the page imports the wrappers.
import type * as Bindings from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import { errorMessage } from '../errors';

/** Which build runs: it is also the renderer's backend. */
export type Build = 'webgpu' | 'webgl2';

/** The generated API, the same in both builds. */
export type RawBindings = Pick<
  typeof Bindings,
  | 'Pendulum'
  | 'Renderer'
  | 'panicMessage'
  | 'constants'
  | 'mapCellStart'
  | 'mapWindowResolves'
  | 'mapDownRad'
  | 'mapStepSecs'
  | 'mapLayout'
  | 'mapPictureSize'
  | 'mapLegendScale'
>;

/** The build in use and its files (the service worker keeps these for offline use). */
export interface LoadedBuild {
  readonly build: Build;
  readonly urls: readonly string[];
}

/** What each build's chunk (webgpu.ts, webgl2.ts) gives. */
interface BuildModule extends RawBindings {
  init(options: { module_or_path: Promise<Response> }): Promise<unknown>;
  readonly chunkUrl: string;
}

/** Each build's `.wasm`: known here, so its fetch starts together with its chunk's. */
const WASM_URLS: Record<Build, URL> = {
  webgpu: new URL('../../../crates/wasm/pkg/webgpu/twolinks_wasm_bg.wasm', import.meta.url),
  webgl2: new URL('../../../crates/wasm/pkg/webgl2/twolinks_wasm_bg.wasm', import.meta.url),
};

let loaded: (LoadedBuild & { readonly bindings: RawBindings }) | null = null;
const onLoad: ((bindings: RawBindings) => void)[] = [];

/** The build that was loaded last, or null before any. */
export function loadedBuild(): LoadedBuild | null {
  return loaded;
}

/** The generated API of the loaded build (for the wrappers only); throws before `loadWasm`. */
export function bindings(): RawBindings {
  if (loaded === null) throw new Error('the simulation is not loaded yet (loadWasm first)');
  return loaded.bindings;
}

/** Runs `read` on each build as it loads (constants.ts reads Rust's constants then). */
export function whenLoaded(read: (bindings: RawBindings) => void): void {
  onLoad.push(read);
  if (loaded !== null) read(loaded.bindings);
}

/** The message of the panic that stopped the module, if one did (it is unusable then). */
export function panicMessage(): string | undefined {
  return loaded?.bindings.panicMessage();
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
 * Loads `build`; rejects with an error a person can read. Objects made by one build cannot be
 * used with another: load before creating any.
 */
export async function loadWasm(build: Build): Promise<void> {
  if (loaded?.build === build) return;
  let module: BuildModule;
  const wasmUrl = WASM_URLS[build];
  // The wasm and the chunk that instantiates it download side by side.
  const wasm = fetch(wasmUrl);
  wasm.catch(() => undefined); // a failure is reported by init below, once
  try {
    module = build === 'webgpu' ? await import('./webgpu') : await import('./webgl2');
    await module.init({ module_or_path: wasm });
  } catch (error) {
    throw new Error(
      `Could not load the simulation (WebAssembly, ${build} build): ${errorMessage(error)}. ` +
        'Reload the page; if it persists, this browser may not support WebAssembly.',
      { cause: error },
    );
  }
  loaded = { build, urls: [module.chunkUrl, wasmUrl.href], bindings: module };
  for (const read of onLoad) read(module);
}
