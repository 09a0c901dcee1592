// How a map refines: it starts coarse (a picture within a second on any device) and doubles its
// side while the device keeps pace, up to the size asked for, or, with none asked for, up to
// the largest this device keeps at a quarter of real time. Pure: the mode asks, then acts.
import type { MapQuantity } from '../../wasm/map-grid';

/** The first level of a refining map, cells a side. */
export const FIRST_LEVEL = 64;
/** A level is ready to give way to the next once its map has run this long (its structure shows), s. */
export const LEVEL_READY_SECS = 1;
/**
 * ...or, for a Lyapunov map, this long: λ_T over one second is mostly the start's own shear (the
 * regular end ln(T)/T is not yet below the chaotic values), so its picture reads from about two.
 */
export const LYAPUNOV_LEVEL_READY_SECS = 2;
/** ...and its pace has been measured over this much wall time, ms. */
export const LEVEL_MEASURE_MS = 1500;
/**
 * A level whose map runs at this many map seconds per wall second (or faster) is refined: the
 * next one, twice the side, is four times the work, so it keeps at least a quarter of real time.
 */
export const PROMOTE_PACE = 1;

/** The first level of a map asked to be `requested` cells a side (0: the device's own size). */
export function firstLevel(requested: number): number {
  return requested > 0 ? Math.min(requested, FIRST_LEVEL) : FIRST_LEVEL;
}

/** What a running level reports for the decision. */
export interface LevelNow {
  /** Cells a side of the running level. */
  readonly size: number;
  /** The size asked for; 0: the device's own. */
  readonly requested: number;
  /** The largest size the page picks by itself on this engine. */
  readonly ceiling: number;
  /** What its pixels measure. */
  readonly quantity: MapQuantity;
  /** The level's map time, s. */
  readonly tSecs: number;
  /** How long the level has run, wall ms. */
  readonly ageMs: number;
  /** Its pace, map seconds per wall second (0: not measured yet). */
  readonly pace: number;
}

/** Wait (not ready or not measured), settle on this level (the device's size), or refine to `size`. */
export type LevelDecision = { readonly kind: 'wait' } | { readonly kind: 'settle' } | { readonly kind: 'refine'; readonly size: number };

export function decideLevel(level: LevelNow): LevelDecision {
  const readySecs = level.quantity === 'lyapunov' ? LYAPUNOV_LEVEL_READY_SECS : LEVEL_READY_SECS;
  if (level.tSecs < readySecs || level.ageMs < LEVEL_MEASURE_MS || level.pace <= 0) return { kind: 'wait' };
  const ceiling = level.requested > 0 ? level.requested : level.ceiling;
  const next = Math.min(2 * level.size, ceiling);
  if (next <= level.size || (level.requested === 0 && level.pace < PROMOTE_PACE)) return { kind: 'settle' };
  return { kind: 'refine', size: next };
}

/** The pace of map time against wall time, measured over half-second spans. */
export class PaceMeter {
  private lastT = 0;
  private lastMs: number | null = null;
  /** Map seconds per wall second over the last span (0 before one). */
  pace = 0;

  /** Starts over (a new level). */
  reset(): void {
    this.lastMs = null;
    this.pace = 0;
  }

  add(tSecs: number, nowMs: number): void {
    if (this.lastMs === null || tSecs < this.lastT) {
      this.lastMs = nowMs;
      this.lastT = tSecs;
      return;
    }
    const elapsedMs = nowMs - this.lastMs;
    if (elapsedMs >= 500) {
      this.pace = ((tSecs - this.lastT) * 1000) / elapsedMs;
      this.lastMs = nowMs;
      this.lastT = tSecs;
    }
  }
}
