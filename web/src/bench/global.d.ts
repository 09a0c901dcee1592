import type { BenchResults } from './results';

declare global {
  interface Window {
    /** Set by bench.html when it finishes (web/src/bench/main.ts). */
    benchResults?: BenchResults;
    /** Resolves with the results when the bench ends, also when it failed (`ok: false`). */
    benchDone?: Promise<BenchResults>;
  }
}

export {};
