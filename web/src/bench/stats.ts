// Summaries of timed samples, for every part of the benchmark page.
import type { MsStats } from './results';

export function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  if (sorted.length === 0) return NaN;
  return sorted.length % 2 === 1 ? (sorted[mid] ?? NaN) : ((sorted[mid - 1] ?? NaN) + (sorted[mid] ?? NaN)) / 2;
}

export function stats(valuesMs: readonly number[]): MsStats {
  const sorted = [...valuesMs].sort((a, b) => a - b);
  const p95Index = Math.min(sorted.length - 1, Math.ceil(0.95 * sorted.length) - 1);
  return {
    meanMs: sorted.reduce((sum, v) => sum + v, 0) / sorted.length,
    medianMs: median(sorted),
    p95Ms: sorted[p95Index] ?? NaN,
    maxMs: sorted[sorted.length - 1] ?? NaN,
  };
}
