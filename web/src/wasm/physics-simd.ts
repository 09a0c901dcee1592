// The physics build with wasm simd128 (crates/physics, `physics-simd` in scripts/build-wasm.sh):
// a chunk of its own, fetched only where the browser runs wasm SIMD. Imported by physics.ts alone.
export * from '../../../crates/physics/pkg/physics-simd/twolinks_physics.js';
export { default as init } from '../../../crates/physics/pkg/physics-simd/twolinks_physics.js';
