// The numbers Rust owns, for the tests: read from the same wasm the page loads (its WebGPU
// build's `constants()` runs in Node too), so a test never restates them.
import { readFileSync } from 'node:fs';
import { constants, initSync, type ConstantsObject } from '../../crates/wasm/pkg/webgpu/twolinks_wasm.js';

initSync({ module: readFileSync(new URL('../../crates/wasm/pkg/webgpu/twolinks_wasm_bg.wasm', import.meta.url)) });

export const RUST: Readonly<ConstantsObject> = Object.freeze(constants());
