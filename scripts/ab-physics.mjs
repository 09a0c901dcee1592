// A/B of the many-pendulum physics wasm between two checkouts, in Node, for work on its kernel:
// ensembleSteps (4096 pendulums of the map's grid, STEPS steps of 1 ms) of each build, trials
// interleaved A, B, A, B…, best of TRIALS (the best is the figure least moved by a busy machine).
//   node scripts/ab-physics.mjs /path/to/checkout-A /path/to/checkout-B
//   STEPS=1000 TRIALS=8 BUILDS=physics-simd,physics-scalar (the defaults)
// Each checkout needs its crates/physics/pkg/ (bash scripts/build-wasm.sh physics-simd physics-scalar).
import { readFileSync } from 'node:fs';

const [rootA, rootB] = process.argv.slice(2);
if (rootA === undefined || rootB === undefined) {
  console.error('usage: node scripts/ab-physics.mjs CHECKOUT_A CHECKOUT_B');
  process.exit(2);
}
const steps = Number(process.env.STEPS ?? 1000);
const trials = Number(process.env.TRIALS ?? 8);

async function load(root, build) {
  const dir = `${root}/crates/physics/pkg/${build}`;
  const module = await import(`${dir}/twolinks_physics.js?${encodeURIComponent(root)}`);
  module.initSync({ module: readFileSync(`${dir}/twolinks_physics_bg.wasm`) });
  return module;
}

for (const build of (process.env.BUILDS ?? 'physics-simd,physics-scalar').split(',')) {
  const modules = [await load(rootA, build), await load(rootB, build)];
  const best = [0, 0];
  for (let trial = 0; trial < trials; trial++) {
    modules.forEach((module, k) => {
      const startMs = performance.now();
      const pendulumSteps = module.ensembleSteps(4096, steps);
      best[k] = Math.max(best[k], pendulumSteps / ((performance.now() - startMs) / 1000));
    });
  }
  const [a, b] = best.map((rate) => (rate / 1e6).toFixed(2));
  console.log(`${build}: A ${a} M pendulum-steps/s, B ${b} M, B/A ${(best[1] / best[0]).toFixed(3)}`);
}
