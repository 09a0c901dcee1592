// Chaos by energy's handler in the many-pendulum worker (worker-api.ts): one run, computed a
// batch of starts at a time within each request's budget; the curve is read back against any
// threshold from the λ_T it keeps.
import type { ChaosByEnergyRun } from '../../wasm/physics';
import { finite, stepWithin, type ModeWorker } from '../../worker/handler';
import type { ChaosByEnergyCurve, EnergyWorkerApi } from './worker-api';

let current: { run: number; sim: ChaosByEnergyRun } | null = null;

function curve(thresholdPerSec: number | null, startMs: number): ChaosByEnergyCurve | null {
  if (current === null) return null;
  const { run, sim } = current;
  // The run refuses a threshold that is not a number ≥ 0, in its own words.
  const rows = sim.curve(thresholdPerSec ?? undefined);
  return { run, rows, startsDone: sim.startsDone, workMs: performance.now() - startMs };
}

export const worker: ModeWorker<EnergyWorkerApi> = {
  supersede() {
    current?.sim.free();
    current = null;
  },
  handle: {
    start(start, loan) {
      const { ChaosByEnergyRun } = loan.physics();
      const sim = new ChaosByEnergyRun(
        start.params,
        start.fromJ ?? undefined,
        start.toJ ?? undefined,
        start.energies,
        start.samples,
        start.batch,
        start.durationSecs,
      );
      const run = loan.newRun();
      current = { run, sim };
      const energiesJ = sim.energiesJ;
      return {
        result: {
          run,
          energiesJ,
          marks: { minimumJ: sim.minimumJ, outerFlipJ: sim.outerFlipJ, innerFlipJ: sim.innerFlipJ, maximumJ: sim.maximumJ },
          defaultThresholdPerSec: sim.defaultThresholdPerSec,
          swingTimeSecs: sim.swingTimeSecs,
          startsTotal: sim.startsTotal,
        },
        transfer: [energiesJ.buffer],
      };
    },
    step({ budgetMs, thresholdPerSec }, loan) {
      finite('budgetMs', budgetMs, 0);
      if (current === null) return { result: null };
      const { sim } = current;
      // One batch is one job; a finished run computes none.
      stepWithin(Number.MAX_SAFE_INTEGER, budgetMs, loan.startMs, (jobs) => sim.step(jobs));
      const result = curve(thresholdPerSec, loan.startMs);
      return { result, ...(result === null ? {} : { transfer: [result.rows.buffer] }) };
    },
    curve({ thresholdPerSec }, loan) {
      const result = curve(thresholdPerSec, loan.startMs);
      return { result, ...(result === null ? {} : { transfer: [result.rows.buffer] }) };
    },
  },
};
