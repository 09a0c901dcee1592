// Loads the many-pendulum physics (crates/physics, no wgpu) for the CPU path's worker
// (web/src/worker/) and the benchmark page. Two builds with the same API: `physics-simd`
// (wasm simd128, the core's f64x2 lanes) and `physics-scalar`; each is a chunk of its own,
// fetched only when chosen. The only importer of crates/physics/pkg (scripts/test.sh checks).
import type * as Bindings from '../../../crates/physics/pkg/physics-simd/twolinks_physics.js';
import { errorMessage } from '../errors';

export type {
  ButterflyRun,
  ChaosByEnergyRun,
  MapRun,
  ParamsObject,
  SectionRun,
} from '../../../crates/physics/pkg/physics-simd/twolinks_physics.js';

/** Which physics build. */
export type PhysicsBuild = 'physics-simd' | 'physics-scalar';

/** The generated API, the same in both builds. */
export type PhysicsModule = Pick<
  typeof Bindings,
  'MapRun' | 'ButterflyRun' | 'ChaosByEnergyRun' | 'SectionRun' | 'ensembleSteps' | 'rk4Steps' | 'panicMessage'
>;

/** What each build's chunk (physics-simd.ts, physics-scalar.ts) gives. */
interface BuildModule extends PhysicsModule {
  init(options: { module_or_path: Promise<Response> }): Promise<unknown>;
}

/** Each build's `.wasm`: known here, so its fetch starts together with its chunk's. */
const WASM_URLS: Record<PhysicsBuild, URL> = {
  'physics-simd': new URL('../../../crates/physics/pkg/physics-simd/twolinks_physics_bg.wasm', import.meta.url),
  'physics-scalar': new URL('../../../crates/physics/pkg/physics-scalar/twolinks_physics_bg.wasm', import.meta.url),
};

const loading = new Map<PhysicsBuild, Promise<PhysicsModule>>();

/** Loads `build` (once; later calls get the same module); rejects with a readable error. */
export function loadPhysics(build: PhysicsBuild): Promise<PhysicsModule> {
  let module = loading.get(build);
  if (module === undefined) {
    module = load(build);
    loading.set(build, module);
  }
  return module;
}

async function load(build: PhysicsBuild): Promise<PhysicsModule> {
  const wasm = fetch(WASM_URLS[build]);
  wasm.catch(() => undefined); // a failure is reported by init below, once
  try {
    const module: BuildModule = build === 'physics-simd' ? await import('./physics-simd') : await import('./physics-scalar');
    await module.init({ module_or_path: wasm });
    return module;
  } catch (error) {
    throw new Error(`Could not load the many-pendulum physics (WebAssembly, ${build} build): ${errorMessage(error)}.`, {
      cause: error,
    });
  }
}
