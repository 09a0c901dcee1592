// The one module that touches the wasm package: fetch + instantiate it once, re-export its API.
import init, { Renderer, Simulation, panicMessage, rk4Steps } from '../../crates/wasm/pkg/twolinks_wasm.js';
import { errorMessage } from './model';

export { Renderer, Simulation, panicMessage, rk4Steps };

let loading: Promise<void> | null = null;

/** Loads the wasm module (once); rejects with an error a person can read. */
export function loadWasm(): Promise<void> {
  loading ??= init({
    module_or_path: new URL('../../crates/wasm/pkg/twolinks_wasm_bg.wasm', import.meta.url),
  }).then(
    () => undefined,
    (error: unknown) => {
      throw new Error(
        `Could not load the simulation (WebAssembly): ${errorMessage(error)}. ` +
          'Reload the page; if it persists, this browser may not support WebAssembly.',
      );
    },
  );
  return loading;
}
