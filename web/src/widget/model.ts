// What the notebook widget and its Python side (python/twolinks/widget.py) share: the synced
// traits, read and checked here, and the custom messages both ways. Python validates every value
// before it syncs (the core's Params for the constants); what arrives here is checked again, and
// a value that is not what it should be is said in the widget instead of being guessed at.
import type { Vec2 } from '../gravity';
import type { LinkParams } from '../wasm/constants';

/** The part of anywidget's model the widget uses (anywidget's `AnyModel`). */
export interface WidgetModel {
  get(name: string): unknown;
  set(name: string, value: unknown): void;
  save_changes(): void;
  on(event: string, callback: (...args: never[]) => void): void;
  off(event: string, callback: (...args: never[]) => void): void;
  send(content: Record<string, unknown>, callbacks?: unknown, buffers?: readonly (ArrayBuffer | DataView)[]): void;
}

/** A message from Python: a PNG of what the canvas shows, the map's values, or back to the start. */
export type PythonMessage =
  { readonly kind: 'snapshot'; readonly id: number } | { readonly kind: 'map_values'; readonly id: number } | { readonly kind: 'reset' };

/** The map's values as they go to Python: their numbers here, the arrays in the buffers. */
export interface MapValuesHeader {
  readonly size: number;
  readonly t_secs: number;
  readonly quantity: string;
  readonly theta_a0_rad: readonly number[];
  readonly theta_b0_rad: readonly number[];
  readonly down_rad: number;
  /** Whether a second buffer holds λ_T (a Lyapunov map). */
  readonly lyapunov: boolean;
}

/**
 * A message to Python: the snapshot asked for (its PNG in the one buffer), the map's values
 * (flip times as float32 in the first buffer, λ_T in a second), or why there is none; or the
 * traits the view set (its state, gravity, mode and settings, mode state, notice, backend).
 */
export type WidgetMessage =
  | { readonly kind: 'report'; readonly traits: Readonly<Record<string, unknown>> }
  | { readonly kind: 'snapshot'; readonly id: number; readonly error: null }
  | { readonly kind: 'snapshot'; readonly id: number; readonly error: string }
  | { readonly kind: 'map_values'; readonly id: number; readonly error: null; readonly map: MapValuesHeader }
  | { readonly kind: 'map_values'; readonly id: number; readonly error: string };

/** `content` as a message from Python, or null for one this widget does not know. */
export function pythonMessage(content: unknown): PythonMessage | null {
  if (typeof content !== 'object' || content === null) return null;
  const { kind, id } = content as { kind?: unknown; id?: unknown };
  if ((kind === 'snapshot' || kind === 'map_values') && typeof id === 'number' && Number.isInteger(id)) return { kind, id };
  if (kind === 'reset') return { kind };
  return null;
}

/** The trait `gravity`: (g_x, g_y), m/s², y up. */
export function gravityOf(value: unknown): Vec2 {
  if (!Array.isArray(value) || value.length !== 2) throw new Error(`gravity must be (g_x, g_y) (got ${JSON.stringify(value)})`);
  const [x, y] = value as unknown[];
  if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y)) {
    throw new Error(`gravity must be two finite numbers, m/s² (got ${JSON.stringify(value)})`);
  }
  return { x, y };
}

/** The trait `params`: the link constants by the seed's symbols, SI units (Python checked them). */
export function linkParamsOf(value: unknown, keys: readonly (keyof LinkParams)[]): LinkParams {
  if (typeof value !== 'object' || value === null) throw new Error("params must be a dict of the seed's constants");
  const record = value as Record<string, unknown>;
  const out = {} as Record<keyof LinkParams, number>;
  for (const key of keys) {
    const number = record[key];
    if (typeof number !== 'number') throw new Error(`params: ${key} must be a number (got ${JSON.stringify(number)})`);
    out[key] = number;
  }
  return out;
}

/** The trait `running`. */
export function runningOf(value: unknown): boolean {
  if (typeof value !== 'boolean') throw new Error(`running must be True or False (got ${JSON.stringify(value)})`);
  return value;
}

/** The trait `time_rate`: simulated seconds per wall-clock second. */
export function timeRateOf(value: unknown): number {
  if (typeof value !== 'number' || !(value > 0) || !Number.isFinite(value)) {
    throw new Error(`time_rate must be a finite number > 0 (got ${JSON.stringify(value)})`);
  }
  return value;
}
