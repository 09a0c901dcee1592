// The numbers Rust owns, read once from the loaded build (`constants()`), typed and named for
// the page. Nothing else restates them: the seed's scenario, the trajectory's columns, and the
// layouts pendulum.ts and renderer.ts read the per-frame arrays with.
import type { ConstantsObject, MapLegendScaleObject, ParamsObject } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { Vec2 } from '../gravity';
import { whenLoaded } from './loader';

export type { MapLegendScaleObject, ParamsObject };
/** A model constant of the links (gravity is steered separately). */
export type ParamKey = Exclude<keyof ParamsObject, 'g_x' | 'g_y'>;
/** The link constants, keyed by the seed's symbols, SI units. */
export type LinkParams = Record<ParamKey, number>;

/** Where a run starts: rad and rad/s. */
export interface StartState {
  readonly thetaARad: number;
  readonly thetaBRad: number;
  readonly omegaARadps: number;
  readonly omegaBRadps: number;
}

export interface Constants {
  /** The link constants' names, in Rust's order. */
  readonly paramKeys: readonly ParamKey[];
  readonly seedLinks: Readonly<LinkParams>;
  /** The seed's gravity, m/s² (y up). */
  readonly seedGravity: Vec2;
  readonly seedState: StartState;
  /** The seed's run, s: `solve_ivp(ode, [0, 1.75], …)`. */
  readonly seedRunSecs: number;
  /** The longest icon run the renderer composes, s. */
  readonly iconRunMaxSecs: number;
  /** The trajectory's columns as the CLI prints them. */
  readonly trajectoryColumns: readonly string[];
  readonly snapshotFields: readonly string[];
  readonly framingFields: readonly string[];
  /** The chaos map: sizes (cells a side), its step and the top of its colour map, s. */
  readonly map: Readonly<ConstantsObject['map']>;
  /** The butterfly: its copies (CPU limit and default), their spread ε (rad) and step (s). */
  readonly butterfly: Readonly<ConstantsObject['butterfly']>;
}

let read: Constants | null = null;

function fromRust(raw: ConstantsObject): Constants {
  const { g_x, g_y, ...links } = raw.seedParams;
  const s = raw.seedState;
  return Object.freeze({
    paramKeys: Object.freeze(Object.keys(links) as ParamKey[]),
    seedLinks: Object.freeze(links),
    seedGravity: Object.freeze({ x: g_x, y: g_y }),
    seedState: Object.freeze({ thetaARad: s.theta_a, thetaBRad: s.theta_b, omegaARadps: s.omega_a, omegaBRadps: s.omega_b }),
    seedRunSecs: raw.seedRunSecs,
    iconRunMaxSecs: raw.iconRunMaxSecs,
    trajectoryColumns: Object.freeze([...raw.trajectoryColumns]),
    snapshotFields: Object.freeze([...raw.snapshotFields]),
    framingFields: Object.freeze([...raw.framingFields]),
    map: Object.freeze({ ...raw.map }),
    butterfly: Object.freeze({ ...raw.butterfly }),
  });
}

let legendScale: ((quantity: string, top: number, tSecs: number, tauSecs: number) => MapLegendScaleObject) | null = null;

whenLoaded((bindings) => {
  read = fromRust(bindings.constants());
  legendScale = bindings.mapLegendScale;
});

/** The map legend's colour bar as `twolinks map` draws it: a "flip" bar topped at `top` s, or a
 * "lyapunov" bar topped at `top` s⁻¹ after `tSecs`; `tauSecs` NaN without gravity. */
export function mapLegendScale(quantity: 'flip' | 'lyapunov', top: number, tSecs: number, tauSecs: number): MapLegendScaleObject {
  if (legendScale === null) throw new Error('the legend is read from the simulation: loadWasm first');
  return legendScale(quantity, top, tSecs, tauSecs);
}

/** Rust's constants; throws before a build is loaded. */
export function constants(): Constants {
  if (read === null) throw new Error('the constants are read from the simulation: loadWasm first');
  return read;
}

/** The index of each of `names` in a Rust layout; throws naming the one Rust does not give. */
function layoutIndices<const K extends string>(layout: readonly string[], names: readonly K[]): Record<K, number> {
  const out = {} as Record<K, number>;
  for (const name of names) {
    const index = layout.indexOf(name);
    if (index < 0) throw new Error(`the simulation gives no "${name}" (a build from another version?)`);
    out[name] = index;
  }
  return out;
}

/**
 * Where each of `names` sits in the layout `layoutOf` picks from the loaded build's constants:
 * looked up once per build, then read from the cache (the per-frame arrays use it every frame).
 */
export function layoutReader<const K extends string>(
  layoutOf: (c: Constants) => readonly string[],
  names: readonly K[],
): () => Record<K, number> {
  let cached: { readonly layout: readonly string[]; readonly at: Record<K, number> } | null = null;
  return () => {
    const layout = layoutOf(constants());
    if (cached?.layout !== layout) cached = { layout, at: layoutIndices(layout, names) };
    return cached.at;
  };
}
