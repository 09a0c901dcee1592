// Python's copy of the widget's settings table (python/twolinks/mode_settings.json): each link
// key of the modes the widget shows, its default and its rule, so that a bad value set from
// Python raises there, naming the key, before it reaches a view. The page's entries stay the
// authority: the view reads every value through them again (modes.ts), and
// tests/unit/widget-settings.test.ts holds this table, and the JSON, to what they accept.
import { constants } from '../wasm/constants';
import { MAP_GRAVITY_MODES, MAP_QUANTITIES } from '../wasm/map-grid';
import { MAP_CENTRE_MAX_RAD, modeSettings } from '../modes/registry';
import { widgetSettingEntries } from './modes';

/** What a key takes, as Python checks it. */
export type SettingRule =
  | { readonly kind: 'whole'; readonly min: number; readonly max: number }
  | { readonly kind: 'number'; readonly above: number; readonly max: number; readonly unit: string }
  | { readonly kind: 'choice'; readonly choices: readonly string[] }
  | { readonly kind: 'window'; readonly centre_max_rad: number; readonly width_max_rad: number };

export interface SettingRow {
  /** The value the page starts with, as a link writes it; null: the page picks (a map's size, the full window). */
  readonly default: number | string | null;
  readonly rule: SettingRule;
  /** What it is, for Python's messages and docs. */
  readonly means: string;
}

/** The rule and meaning of each key (the page's entries say how it is read; this, what it takes). */
function rowsOf(): Record<string, Omit<SettingRow, 'default'>> {
  const { butterfly, map } = constants();
  return {
    'butterfly.copies': {
      rule: { kind: 'whole', min: 1, max: butterfly.copiesMaxGpu },
      means: `copies beside the pendulum (more than ${butterfly.copiesMaxCpu} need WebGPU)`,
    },
    'butterfly.epsilon': {
      rule: { kind: 'number', above: 0, max: butterfly.epsilonMaxRad, unit: 'rad' },
      means: 'how far from the pendulum the copies start, rad',
    },
    'map.size': {
      rule: { kind: 'whole', min: map.sizeMin, max: map.sizeMax },
      means: "the map's cells a side (None: the largest this device keeps up)",
    },
    'map.gravity': {
      rule: { kind: 'choice', choices: MAP_GRAVITY_MODES },
      means: "whether the map's gravity follows the widget's, or is held for the run",
    },
    'map.quantity': {
      rule: { kind: 'choice', choices: MAP_QUANTITIES },
      means: "what the map's pixels measure: the first flip's time, or λ_T",
    },
    'map.window': {
      rule: { kind: 'window', centre_max_rad: MAP_CENTRE_MAX_RAD, width_max_rad: 2 * Math.PI },
      means: 'the window of start angles from down: "centreA,centreB,width" in rad (None: all of them)',
    },
  };
}

/** The table, in the order links write the keys. */
export function widgetSettingsTable(): Record<string, SettingRow> {
  const rows = rowsOf();
  const defaults = modeSettings();
  return Object.fromEntries(
    widgetSettingEntries().map((entry) => {
      const row = rows[entry.key];
      if (row === undefined)
        throw new Error(`the widget's settings table has no row for ${entry.key}: add it to web/src/widget/settings-table.ts`);
      return [entry.key, { default: entry.write(defaults) ?? null, ...row }];
    }),
  );
}
