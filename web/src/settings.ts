// The settings a link or localStorage carries: model constants, initial state, |g|, damping,
// preset id, time rate, inverted tilt axes, what the canvas shows (live or the icon) and the
// icon's run length; and the one strict validator both go through.
// Model constants and damping are checked by the wasm `Simulation` itself (its errors name the
// field); the rest against the ranges below. A refused entry is dropped and reported by key.
import type { CanvasView } from './commands';
import { Simulation } from './loader';
import { PARAM_KEYS, errorMessage, type LinkParams, type ParamKey } from './model';
import { DEFAULT_PRESET, presetById, type Preset } from './presets';

export interface Settings {
  readonly presetId: string;
  readonly links: Readonly<LinkParams>;
  /** |g|, m/s². */
  readonly gMagMps2: number;
  readonly thetaARad: number;
  readonly thetaBRad: number;
  readonly omegaARadps: number;
  readonly omegaBRadps: number;
  /** Joint damping at O and p, N·m·s/rad. */
  readonly dampingA: number;
  readonly dampingB: number;
  /** Simulated seconds per wall-clock second. */
  readonly timeRate: number;
  readonly invertAxes: boolean;
  /** What the canvas shows: the live pendulum or the seed's icon figure of this run. */
  readonly view: CanvasView;
  /** How long a run the icon draws, s. */
  readonly iconRunSecs: number;
}

const STATE_KEYS = ['theta_a', 'theta_b', 'omega_a', 'omega_b'] as const;
export const SETTING_KEYS = [...PARAM_KEYS, ...STATE_KEYS, 'g', 'c_a', 'c_b', 'preset', 'rate', 'invert', 'view', 'icon_run'] as const;
export type SettingKey = (typeof SETTING_KEYS)[number];
/** The flat form written to the hash and to storage. */
export type SettingsRecord = Record<SettingKey, number | string>;

export const TIME_RATE_MIN = 0.1;
export const TIME_RATE_MAX = 2;
export const G_MAG_MAX_MPS2 = 50;
export const OMEGA_MAX_RADPS = 1000;
/** Angles only need to be finite; this keeps them out of float64's coarse range. */
export const THETA_MAX_RAD = 1e6;
/** The seed's run: `solve_ivp(ode, [0, 1.75], …)`. */
export const SEED_ICON_RUN_SECS = 1.75;
/** The renderer's own limit (twolinks-render `ICON_MAX_DURATION_SECS`), which it also enforces. */
export const ICON_RUN_MAX_SECS = 60;
/** No number needs more characters than this. */
const VALUE_MAX_CHARS = 40;
/** A plain decimal: no hex, no "Infinity", no spaces. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

export function settingsFromPreset(preset: Preset, base?: Settings): Settings {
  return {
    presetId: preset.id,
    links: preset.links,
    gMagMps2: preset.gMagMps2,
    thetaARad: preset.thetaARad,
    thetaBRad: preset.thetaBRad,
    omegaARadps: 0,
    omegaBRadps: 0,
    dampingA: base?.dampingA ?? 0,
    dampingB: base?.dampingB ?? 0,
    timeRate: base?.timeRate ?? 1,
    invertAxes: base?.invertAxes ?? false,
    view: base?.view ?? 'live',
    iconRunSecs: base?.iconRunSecs ?? SEED_ICON_RUN_SECS,
  };
}

export const SEED_SETTINGS: Settings = Object.freeze(settingsFromPreset(DEFAULT_PRESET));

export function toRecord(s: Settings): SettingsRecord {
  return {
    ...s.links,
    theta_a: s.thetaARad,
    theta_b: s.thetaBRad,
    omega_a: s.omegaARadps,
    omega_b: s.omegaBRadps,
    g: s.gMagMps2,
    c_a: s.dampingA,
    c_b: s.dampingB,
    preset: s.presetId,
    rate: s.timeRate,
    invert: s.invertAxes ? 1 : 0,
    view: s.view,
    icon_run: s.iconRunSecs,
  };
}

export interface ParsedSettings {
  readonly settings: Settings;
  /** One entry per refused key: "key: why". Empty when everything was taken. */
  readonly problems: string[];
}

const isSettingKey = (key: string): key is SettingKey => (SETTING_KEYS as readonly string[]).includes(key);
const isParamKey = (key: string): key is ParamKey => (PARAM_KEYS as readonly string[]).includes(key);

/** A finite number from a JSON number or a strict decimal string; otherwise why not. */
function readNumber(raw: unknown): number | string {
  if (typeof raw === 'number') return Number.isFinite(raw) ? raw : 'not a finite number';
  if (typeof raw !== 'string') return 'not a number';
  if (raw.length > VALUE_MAX_CHARS || !DECIMAL.test(raw)) return 'not a number';
  const value = Number(raw);
  return Number.isFinite(value) ? value : 'not a finite number';
}

function inRange(value: number, min: number, max: number, unit: string): string | null {
  return value >= min && value <= max ? null : `must be within ${min}–${max}${unit} (got ${value})`;
}

/** Tries `use` on a throwaway simulation; returns its error message, if any. */
function probe(use: (sim: Simulation) => void, links: Readonly<LinkParams>): string | null {
  let sim: Simulation | undefined;
  try {
    sim = new Simulation({ ...links }, 0, 0, 0, 0);
    use(sim);
    return null;
  } catch (error) {
    return errorMessage(error);
  } finally {
    sim?.free();
  }
}

/**
 * Validates untrusted entries (from a hash or storage). Missing or refused keys take the
 * preset's value (the preset named by `preset` if valid, else the seed). Never throws.
 */
export function parseSettings(entries: ReadonlyArray<readonly [string, unknown]>): ParsedSettings {
  const problems: string[] = [];
  const taken = new Map<SettingKey, unknown>();
  for (const [key, raw] of entries) {
    if (!isSettingKey(key)) {
      problems.push(`${shortKey(key)}: unknown key, ignored`);
    } else if (taken.has(key)) {
      problems.push(`${key}: given twice, the first kept`);
    } else {
      taken.set(key, raw);
    }
  }

  let preset = DEFAULT_PRESET;
  const presetRaw = taken.get('preset');
  if (presetRaw !== undefined) {
    const found = typeof presetRaw === 'string' ? presetById(presetRaw) : undefined;
    if (found === undefined) problems.push('preset: not a known preset');
    else preset = found;
  }
  const base = settingsFromPreset(preset);
  const links: LinkParams = { ...base.links };
  const out = { ...base, links };

  for (const [key, raw] of taken) {
    if (key === 'preset') continue;
    let problem: string | null;
    if (key === 'invert') {
      if (raw === true || raw === 1 || raw === '1') out.invertAxes = true;
      else if (raw === false || raw === 0 || raw === '0') out.invertAxes = false;
      else problems.push('invert: must be 0 or 1');
      continue;
    }
    if (key === 'view') {
      if (raw === 'live' || raw === 'icon') out.view = raw;
      else problems.push('view: must be live or icon');
      continue;
    }
    const value = readNumber(raw);
    if (typeof value === 'string') {
      problems.push(`${key}: ${value}`);
      continue;
    }
    if (isParamKey(key)) {
      problem = probe((sim) => sim.setParams({ [key]: value }), base.links);
      if (problem === null) links[key] = value;
    } else {
      switch (key) {
        case 'theta_a':
        case 'theta_b':
          problem = inRange(value, -THETA_MAX_RAD, THETA_MAX_RAD, ' rad');
          if (problem === null) out[key === 'theta_a' ? 'thetaARad' : 'thetaBRad'] = value;
          break;
        case 'omega_a':
        case 'omega_b':
          problem = inRange(value, -OMEGA_MAX_RADPS, OMEGA_MAX_RADPS, ' rad/s');
          if (problem === null) out[key === 'omega_a' ? 'omegaARadps' : 'omegaBRadps'] = value;
          break;
        case 'g':
          problem = inRange(value, 0, G_MAG_MAX_MPS2, ' m/s²');
          if (problem === null) out.gMagMps2 = value;
          break;
        case 'c_a':
        case 'c_b':
          problem = probe((sim) => sim.setDamping(key === 'c_a' ? value : 0, key === 'c_b' ? value : 0), base.links);
          if (problem === null) out[key === 'c_a' ? 'dampingA' : 'dampingB'] = value;
          break;
        case 'rate':
          problem = inRange(value, TIME_RATE_MIN, TIME_RATE_MAX, '×');
          if (problem === null) out.timeRate = value;
          break;
        case 'icon_run':
          problem = value > 0 && value <= ICON_RUN_MAX_SECS ? null : `must be > 0 and at most ${ICON_RUN_MAX_SECS} s (got ${value})`;
          if (problem === null) out.iconRunSecs = value;
          break;
      }
    }
    if (problem !== null) problems.push(`${key}: ${problem}`);
  }

  // Each constant passed alone; together they must still make a valid pendulum and state.
  const whole = checkWhole(links, out);
  if (whole !== null) {
    problems.push(`model constants and state together: ${whole}; the preset's used`);
    const { timeRate, invertAxes, gMagMps2, view, iconRunSecs } = out;
    return { settings: { ...base, timeRate, invertAxes, gMagMps2, view, iconRunSecs }, problems };
  }
  return { settings: out, problems };
}

function checkWhole(links: Readonly<LinkParams>, s: Settings): string | null {
  let sim: Simulation | undefined;
  try {
    sim = new Simulation({ ...links }, s.thetaARad, s.thetaBRad, s.omegaARadps, s.omegaBRadps);
    sim.setDamping(s.dampingA, s.dampingB);
    return null;
  } catch (error) {
    return errorMessage(error);
  } finally {
    sim?.free();
  }
}

/** A key from outside, made safe and short for a notice (shown as text only). */
function shortKey(key: string): string {
  const printable = key.replace(/[^\w.-]/g, '?');
  return printable.length > 24 ? `${printable.slice(0, 24)}…` : printable || '(empty)';
}
