// The section's handler in the many-pendulum worker (worker-api.ts): one section run, its orbits
// stepped within each request's time budget, the new crossings and the picture transferred.
import type { SectionRun } from '../../wasm/physics';
import { finite, stepWithin, type ModeWorker } from '../../worker/handler';
import type { SectionWorkerApi } from './worker-api';

/** Steps per chunk of a request: a crossing comes about every 500–1000 steps of 1 ms. */
const STEPS_PER_CHUNK = 50;
/**
 * The most orbit-steps one request takes, whatever the clock says: where the worker's clock is
 * coarse (Firefox and WebKit round performance.now()), a chunk can measure 0 ms and the budget
 * alone would ask for endless steps.
 */
const MOST_ORBIT_STEPS = 400_000;

let section: { run: number; sim: SectionRun } | null = null;

export const worker: ModeWorker<SectionWorkerApi> = {
  supersede() {
    section?.sim.free();
    section = null;
  },
  handle: {
    start(start, loan) {
      const { SectionRun } = loan.physics();
      // Built before the old run goes, so a refused energy leaves the last good section running.
      const sim = new SectionRun(start.params, start.energyJ, start.orbits, start.crossings);
      const run = loan.newRun();
      section = { run, sim };
      const [t0 = 0, t1 = 0, p0 = 0, p1 = 0] = sim.window;
      return {
        result: {
          run,
          energyJ: sim.energyJ,
          window: [t0, t1, p0, p1],
          leastEnergyJ: sim.leastEnergyJ,
          energyScaleJ: sim.energyScaleJ,
          lyapunovTopPerSec: sim.lyapunovTopPerSec,
          tauSecs: sim.tauSecs,
          orbits: sim.orbits,
          crossings: sim.crossingsMax,
          seeds: Array.from(sim.starts),
        },
      };
    },
    step({ run, budgetMs, side }, loan) {
      if (section === null) throw new Error('there is no section run to step (start it first)');
      if (section.run !== run) throw new Error(`section run ${run} was superseded by run ${section.run}`);
      finite('budgetMs', budgetMs, 0);
      const { sim } = section;
      const found: Float64Array[] = [];
      const mostChunks = Math.max(1, Math.floor(MOST_ORBIT_STEPS / (STEPS_PER_CHUNK * sim.orbits)));
      const chunks = sim.isDone
        ? 0
        : stepWithin(mostChunks, budgetMs, loan.startMs, (n) => {
            for (let k = 0; k < n; k++) found.push(sim.advance(STEPS_PER_CHUNK));
            return sim.isDone ? 0 : n;
          });
      const crossings = new Float64Array(found.reduce((sum, part) => sum + part.length, 0));
      let at = 0;
      for (const part of found) {
        crossings.set(part, at);
        at += part.length;
      }
      const rgba = new Uint8Array(side * side * 4);
      sim.picture(rgba, side);
      const lyapunovPerSec = sim.lyapunovExponents();
      return {
        result: {
          run: section.run,
          crossings,
          lyapunovPerSec,
          rgba,
          side,
          done: sim.isDone,
          lyapunovTopPerSec: sim.lyapunovTopPerSec,
          steps: chunks * STEPS_PER_CHUNK,
          workMs: performance.now() - loan.startMs,
        },
        transfer: [crossings.buffer, rgba.buffer, lyapunovPerSec.buffer],
      };
    },
    add({ thetaBRad, pB }) {
      if (section === null) throw new Error('there is no section run to add an orbit to (start it first)');
      const { sim } = section;
      const [a = 0, b = 0, wa = 0, wb = 0] = sim.stateAt(thetaBRad, pB);
      const orbit = sim.addOrbit(thetaBRad, pB);
      return { result: { run: section.run, orbit, state: [a, b, wa, wb] } };
    },
  },
};
