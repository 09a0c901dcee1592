// The physics build without SIMD (`physics-scalar` in scripts/build-wasm.sh), for browsers
// without wasm simd128: a chunk of its own. Imported by physics.ts alone.
export * from '../../../crates/physics/pkg/physics-scalar/twolinks_physics.js';
export { default as init } from '../../../crates/physics/pkg/physics-scalar/twolinks_physics.js';
