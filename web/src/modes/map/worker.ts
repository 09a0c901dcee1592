// The chaos map's handler in the many-pendulum worker (worker-api.ts): one CPU map run, stepped
// within each request's time budget, its picture and flip times transferred, not copied.
import type { MapRun } from '../../wasm/physics';
import type { MapColouring } from '../../wasm/renderer';
import { finite, stepWithin, type ModeWorker } from '../../worker/handler';
import type { MapWorkerApi } from './worker-api';

interface MapState {
  run: number;
  sim: MapRun;
  dtSecs: number;
  tMaxSecs: number;
  colouring: MapColouring;
}
let map: MapState | null = null;

export const worker: ModeWorker<MapWorkerApi> = {
  supersede() {
    map?.sim.free();
    map = null;
  },
  handle: {
    start(start, loan) {
      const { MapRun } = loan.physics();
      const { window: w } = start;
      // Validated before the old run goes, so a refused start leaves it running.
      const tMaxSecs = finite('tMaxSecs', start.tMaxSecs, Number.MIN_VALUE);
      const sim = new MapRun(
        start.params,
        start.size,
        w.phiAMinRad,
        w.phiAMaxRad,
        w.phiBMinRad,
        w.phiBMaxRad,
        start.dtSecs,
        start.gravity,
        start.quantity,
      );
      const run = loan.newRun();
      map = { run, sim, dtSecs: start.dtSecs, tMaxSecs, colouring: start.colouring };
      return { result: { run, lyapunovTopPerSec: sim.lyapunovTopPerSec } };
    },
    setColouring(colouring) {
      if (map !== null) map.colouring = colouring;
      return { result: null };
    },
    step({ maxSimSecs, budgetMs, gravity }, loan) {
      if (map === null) throw new Error('there is no map run to step (start it first)');
      finite('maxSimSecs', maxSimSecs, 0);
      finite('budgetMs', budgetMs, 0);
      const { sim } = map;
      // Gravity now, for every cell's steps to come (a held map refuses a change by name).
      if (gravity !== null) sim.setGravity(gravity.x, gravity.y);
      const wanted = Math.max(1, Math.round(maxSimSecs / map.dtSecs));
      const live = sim.liveCount;
      const steps = stepWithin(wanted, budgetMs, loan.startMs, (n) => {
        sim.advance(n);
        return n;
      });
      const size = sim.size;
      const rgba = new Uint8Array(size * size * 4);
      sim.colour(rgba, map.colouring, map.tMaxSecs);
      const flipSecs = new Float32Array(size * size);
      sim.flipTimes(flipSecs);
      let lyapunovPerSec: Float32Array | null = null;
      if (sim.quantity === 'lyapunov') {
        lyapunovPerSec = new Float32Array(size * size);
        sim.lyapunovExponents(lyapunovPerSec);
      }
      return {
        result: {
          run: map.run,
          tSecs: sim.tSecs,
          size,
          rgba,
          flipSecs,
          flippedCount: sim.flippedCount,
          skippedCount: sim.skippedCount,
          lyapunovPerSec,
          lyapunovTopPerSec: sim.lyapunovTopPerSec,
          pendulumSteps: steps * live,
          workMs: performance.now() - loan.startMs,
          steps,
        },
        transfer: lyapunovPerSec === null ? [rgba.buffer, flipSecs.buffer] : [rgba.buffer, flipSecs.buffer, lyapunovPerSec.buffer],
      };
    },
  },
};
