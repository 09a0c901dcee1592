// The settings a link or localStorage carries, as one table: each entry is a key of the hash and
// of storage, how it is written, and how an untrusted value is read (its type and range). Adding
// a setting is a field of `Settings`, its default in `settingsFromPreset`, and one entry here.
// Model constants and damping are checked by the simulation itself (its errors name the field);
// the rest against the ranges below. A refused entry is dropped and reported by key.
// (A schema library such as valibot would add bytes and still need the simulation's own checks
// and the strict decimal reading below: the table is shorter.)
import { MODE_NAMES, type ModeName } from '../modes/mode';
import { errorMessage } from '../errors';
import { presetById, seedPreset, type Preset } from '../presets';
import { constants, type LinkParams, type ParamKey, type StartState } from '../wasm/constants';
import { Pendulum, type Damping } from '../wasm/pendulum';
import { MAP_GRAVITY_MODES, type MapGravityMode, type MapWindowView } from '../wasm/map-grid';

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
  /** What the canvas shows. */
  readonly mode: ModeName;
  /** How long a run the icon draws, s. */
  readonly iconRunSecs: number;
  /** The chaos map's cells a side; null: the largest this device keeps at a quarter of real time (up to 1024 on the GPU, 256 on the CPU). */
  readonly mapSize: number | null;
  /** Whether the chaos map's gravity follows the tilt or is held for the run. */
  readonly mapGravity: MapGravityMode;
  /** The chaos map's window of start angles from down (centre and width, rad); null: all of them. */
  readonly mapWindow: MapWindowView | null;
  /** The butterfly's copies and how far from the pendulum they start, rad. */
  readonly butterflyCopies: number;
  readonly butterflyEpsilonRad: number;
}

type Mutable<T> = { -readonly [K in keyof T]: T[K] };
type Draft = Mutable<Omit<Settings, 'links'>> & { links: LinkParams };

/** The flat form written to the hash and to storage. */
export type SettingsRecord = Record<string, number | string>;

export const TIME_RATE_MIN = 0.1;
export const TIME_RATE_MAX = 2;
export const G_MAG_MAX_MPS2 = 50;
export const OMEGA_MAX_RADPS = 1000;
/** Angles only need to be finite; this keeps them out of float64's coarse range. */
export const THETA_MAX_RAD = 1e6;
/** The modes a link may open: all of them. */
export const SHAREABLE_MODES: readonly ModeName[] = MODE_NAMES;
/** Keys older links used, and the key each became. */
const RENAMED_KEYS: ReadonlyMap<string, string> = new Map([['view', 'mode']]);
/** A plain whole number: no sign, point or exponent. */
const WHOLE = /^\d{1,9}$/;
/** No number needs more characters than this. */
const VALUE_MAX_CHARS = 40;
/** A plain decimal: no hex, no "Infinity", no spaces. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** One setting: its key, how it is written, and how an untrusted value is read into a draft. */
interface Entry {
  readonly key: string;
  /** Undefined: not written (the setting is at its default). */
  write(settings: Settings): number | string | undefined;
  /**
   * Takes `raw` into `draft` (built on the preset's values, `base`); returns why not, or null.
   * Each value is checked alone, against the preset's.
   */
  read(raw: unknown, draft: Draft, base: Settings): string | null;
}

type NumberField = { [K in keyof Draft]: Draft[K] extends number ? K : never }[keyof Draft];

/** A finite number from a JSON number or a strict decimal string; otherwise why not. */
function readNumber(raw: unknown): number | string {
  if (typeof raw === 'number') return Number.isFinite(raw) ? raw : 'not a finite number';
  if (typeof raw !== 'string') return 'not a number';
  if (raw.length > VALUE_MAX_CHARS || !DECIMAL.test(raw)) return 'not a number';
  const value = Number(raw);
  return Number.isFinite(value) ? value : 'not a finite number';
}

/** A whole number from a JSON integer or a string of digits; otherwise why not. */
function readWhole(raw: unknown): number | string {
  if (typeof raw === 'number') return Number.isInteger(raw) ? raw : 'not a whole number';
  if (typeof raw !== 'string' || !WHOLE.test(raw)) return 'not a whole number';
  return Number(raw);
}

/** Why `size` is not a map size the page draws (Rust's limits), or null: for links and the size field alike. */
export function mapSizeProblem(size: number): string | null {
  const { sizeMin, sizeMax } = constants().map;
  return Number.isInteger(size) && size >= sizeMin && size <= sizeMax
    ? null
    : `must be a whole number from ${sizeMin} to ${sizeMax} (got ${size})`;
}

/** A number checked by `check` (null: accepted) and stored in `field`. */
function numeric(key: string, field: NumberField, check: (value: number, base: Settings) => string | null): Entry {
  return {
    key,
    write: (s) => s[field],
    read(raw, draft, base) {
      const value = readNumber(raw);
      if (typeof value === 'string') return value;
      const problem = check(value, base);
      if (problem === null) draft[field] = value;
      return problem;
    },
  };
}

/** The map's window centres may pan this far from the rest pose, rad. */
export const MAP_CENTRE_MAX_RAD = 2 * Math.PI;

/** `centreA,centreB,width` (rad): three strict decimals, the centres within ±2π, 0 < width ≤ 2π. */
function readMapWindow(raw: unknown): MapWindowView | string {
  if (typeof raw !== 'string') return 'must be centreA,centreB,width in rad';
  const parts = raw.split(',');
  if (parts.length !== 3) return `must be three numbers centreA,centreB,width in rad (got ${parts.length})`;
  const values: number[] = [];
  for (const [k, part] of parts.entries()) {
    const value = readNumber(part);
    if (typeof value === 'string') return `${['centreA', 'centreB', 'width'][k]}: ${value}`;
    values.push(value);
  }
  const [centreA = 0, centreB = 0, widthRad = 0] = values;
  for (const [name, centre] of [
    ['centreA', centreA],
    ['centreB', centreB],
  ] as const) {
    if (Math.abs(centre) > MAP_CENTRE_MAX_RAD) return `${name} must be within ±${MAP_CENTRE_MAX_RAD} rad (got ${centre})`;
  }
  if (!(widthRad > 0 && widthRad <= 2 * Math.PI)) return `width must be > 0 and at most 2π rad (got ${widthRad})`;
  return { centreA, centreB, widthRad };
}

const within =
  (min: number, max: number, unit: string) =>
  (value: number): string | null =>
    value >= min && value <= max ? null : `must be within ${min}–${max}${unit} (got ${value})`;

/** Tries `use` on a throwaway pendulum with the preset's links; its error message, if any. */
function probe(use: (pendulum: Pendulum) => void, links: Readonly<LinkParams>): string | null {
  return tryPendulum(links, { thetaARad: 0, thetaBRad: 0, omegaARadps: 0, omegaBRadps: 0 }, use);
}

function tryPendulum(links: Readonly<LinkParams>, start: StartState, use: (pendulum: Pendulum) => void): string | null {
  let pendulum: Pendulum | undefined;
  try {
    pendulum = new Pendulum({ ...links }, start);
    use(pendulum);
    return null;
  } catch (error) {
    return errorMessage(error);
  } finally {
    pendulum?.free();
  }
}

const dampingEntry = (key: 'c_a' | 'c_b', field: 'dampingA' | 'dampingB'): Entry =>
  numeric(key, field, (value, base) => {
    const damping: Damping = { cA: key === 'c_a' ? value : 0, cB: key === 'c_b' ? value : 0 };
    return probe((p) => p.setDamping(damping), base.links);
  });

const linkEntry = (key: ParamKey): Entry => ({
  key,
  write: (s) => s.links[key],
  read(raw, draft, base) {
    const value = readNumber(raw);
    if (typeof value === 'string') return value;
    const problem = probe((p) => p.setParams({ [key]: value }), base.links);
    if (problem === null) draft.links[key] = value;
    return problem;
  },
});

let table: { readonly from: object; readonly entries: readonly Entry[] } | null = null;

/** Every setting, in the order links write them. */
function entries(): readonly Entry[] {
  const c = constants();
  if (table?.from === c) return table.entries;
  const list: Entry[] = [
    ...c.paramKeys.map(linkEntry),
    numeric('theta_a', 'thetaARad', within(-THETA_MAX_RAD, THETA_MAX_RAD, ' rad')),
    numeric('theta_b', 'thetaBRad', within(-THETA_MAX_RAD, THETA_MAX_RAD, ' rad')),
    numeric('omega_a', 'omegaARadps', within(-OMEGA_MAX_RADPS, OMEGA_MAX_RADPS, ' rad/s')),
    numeric('omega_b', 'omegaBRadps', within(-OMEGA_MAX_RADPS, OMEGA_MAX_RADPS, ' rad/s')),
    numeric('g', 'gMagMps2', within(0, G_MAG_MAX_MPS2, ' m/s²')),
    dampingEntry('c_a', 'dampingA'),
    dampingEntry('c_b', 'dampingB'),
    // Read first, by `parseSettings`: the other keys are taken over its values.
    { key: 'preset', write: (s) => s.presetId, read: () => null },
    numeric('rate', 'timeRate', within(TIME_RATE_MIN, TIME_RATE_MAX, '×')),
    {
      key: 'invert',
      write: (s) => (s.invertAxes ? 1 : 0),
      read(raw, draft) {
        if (raw === true || raw === 1 || raw === '1') draft.invertAxes = true;
        else if (raw === false || raw === 0 || raw === '0') draft.invertAxes = false;
        else return 'must be 0 or 1';
        return null;
      },
    },
    {
      key: 'mode',
      write: (s) => s.mode,
      read(raw, draft) {
        const mode = SHAREABLE_MODES.find((name) => name === raw);
        if (mode === undefined) return `must be ${SHAREABLE_MODES.join(', ')}`;
        draft.mode = mode;
        return null;
      },
    },
    {
      key: 'map_size',
      write: (s) => s.mapSize ?? undefined,
      read(raw, draft) {
        const size = readWhole(raw);
        if (typeof size === 'string') return size;
        const problem = mapSizeProblem(size);
        if (problem === null) draft.mapSize = size;
        return problem;
      },
    },
    {
      key: 'map_gravity',
      write: (s) => s.mapGravity,
      read(raw, draft) {
        const mode = MAP_GRAVITY_MODES.find((name) => name === raw);
        if (mode === undefined) return `must be ${MAP_GRAVITY_MODES.join(' or ')}`;
        draft.mapGravity = mode;
        return null;
      },
    },
    {
      key: 'map_window',
      write: (s) => (s.mapWindow === null ? undefined : `${s.mapWindow.centreA},${s.mapWindow.centreB},${s.mapWindow.widthRad}`),
      read(raw, draft) {
        const view = readMapWindow(raw);
        if (typeof view === 'string') return view;
        draft.mapWindow = view;
        return null;
      },
    },
    {
      key: 'copies',
      write: (s) => s.butterflyCopies,
      read(raw, draft) {
        const copies = readWhole(raw);
        if (typeof copies === 'string') return copies;
        const max = c.butterfly.copiesMaxGpu;
        if (copies < 1 || copies > max) return `must be a whole number from 1 to ${max} (got ${copies})`;
        draft.butterflyCopies = copies;
        return null;
      },
    },
    numeric('epsilon', 'butterflyEpsilonRad', (value) =>
      value > 0 && value <= c.butterfly.epsilonMaxRad
        ? null
        : `must be > 0 and at most ${c.butterfly.epsilonMaxRad} rad (got ${value})`,
    ),
    numeric('icon_run', 'iconRunSecs', (value) =>
      value > 0 && value <= c.iconRunMaxSecs ? null : `must be > 0 and at most ${c.iconRunMaxSecs} s (got ${value})`,
    ),
  ];
  table = { from: c, entries: list };
  return list;
}

/** The keys a link or storage may carry. */
export function settingKeys(): readonly string[] {
  return entries().map((entry) => entry.key);
}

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
    mode: base?.mode ?? 'live',
    iconRunSecs: base?.iconRunSecs ?? constants().seedRunSecs,
    mapSize: base?.mapSize ?? null,
    mapGravity: base?.mapGravity ?? 'follow',
    mapWindow: base?.mapWindow ?? null,
    butterflyCopies: base?.butterflyCopies ?? constants().butterfly.copiesDefault,
    butterflyEpsilonRad: base?.butterflyEpsilonRad ?? constants().butterfly.epsilonDefaultRad,
  };
}

/** The seed notebook's scenario with the default view settings. */
export function seedSettings(): Settings {
  return settingsFromPreset(seedPreset());
}

export function toRecord(settings: Settings): SettingsRecord {
  const record: SettingsRecord = {};
  for (const entry of entries()) {
    const value = entry.write(settings);
    if (value !== undefined) record[entry.key] = value;
  }
  return record;
}

export interface ParsedSettings {
  readonly settings: Settings;
  /** One entry per refused key: "key: why". Empty when everything was taken. */
  readonly problems: string[];
}

/**
 * Validates untrusted entries (from a hash or storage). Missing or refused keys take the
 * preset's value (the preset named by `preset` if valid, else the seed). Never throws.
 */
export function parseSettings(given: ReadonlyArray<readonly [string, unknown]>): ParsedSettings {
  const problems: string[] = [];
  const byKey = new Map(entries().map((entry) => [entry.key, entry]));
  const taken = new Map<string, unknown>();
  for (const [givenKey, raw] of given) {
    const key = RENAMED_KEYS.get(givenKey) ?? givenKey;
    if (!byKey.has(key)) problems.push(`${shortKey(key)}: unknown key, ignored`);
    else if (taken.has(key)) problems.push(`${key}: given twice, the first kept`);
    else taken.set(key, raw);
  }

  let preset = seedPreset();
  const presetRaw = taken.get('preset');
  if (presetRaw !== undefined) {
    const found = typeof presetRaw === 'string' ? presetById(presetRaw) : undefined;
    if (found === undefined) problems.push('preset: not a known preset');
    else preset = found;
  }
  const base = settingsFromPreset(preset);
  const draft: Draft = { ...base, links: { ...base.links } };
  for (const [key, raw] of taken) {
    const problem = byKey.get(key)?.read(raw, draft, base) ?? null;
    if (problem !== null) problems.push(`${key}: ${problem}`);
  }

  // Each constant passed alone; together they must still make a valid pendulum and state.
  const whole = tryPendulum(draft.links, draft, (p) => p.setDamping({ cA: draft.dampingA, cB: draft.dampingB }));
  if (whole !== null) {
    problems.push(`model constants and state together: ${whole}; the preset's used`);
    const { timeRate, invertAxes, gMagMps2, mode, iconRunSecs, mapSize, mapGravity, mapWindow, butterflyCopies, butterflyEpsilonRad } =
      draft;
    return {
      settings: {
        ...base,
        timeRate,
        invertAxes,
        gMagMps2,
        mode,
        iconRunSecs,
        mapSize,
        mapGravity,
        mapWindow,
        butterflyCopies,
        butterflyEpsilonRad,
      },
      problems,
    };
  }
  return { settings: draft, problems };
}

/** A key from outside, made safe and short for a notice (shown as text only). */
function shortKey(key: string): string {
  const printable = key.replace(/[^\w.-]/g, '?');
  return printable.length > 24 ? `${printable.slice(0, 24)}…` : printable || '(empty)';
}
