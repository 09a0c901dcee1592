// Chaos by energy's settings, as links and storage carry them (under `energy.`): the threshold
// λ_c, the energy range, the starts per energy and T. An unset threshold or end is the core's
// default (2·ln(T/τ)/T; the potential's minimum; its maximum plus the well's depth). Each value
// is checked alone here; the run checks them together (an empty range) and names the field.
import { readNumber, readWhole, type Entry } from '../../settings/entry';
import type { ModeSettingsSpec } from '../mode';

export interface EnergySettings {
  /** λ_c, s⁻¹: a start is chaotic when its λ_T is above it; null: the default 2·ln(T/τ)/T. */
  energyThresholdPerSec: number | null;
  /** The lowest energy, J; null: the potential's minimum. */
  energyFromJ: number | null;
  /** The highest energy, J; null: the potential's maximum plus the well's depth. */
  energyToJ: number | null;
  /** Starts drawn on each energy surface, once the curve is refined. */
  energySamples: number;
  /** T, s: how long each start is integrated for its λ_T. */
  energyDurationSecs: number;
}

/** Energies on the curve. */
export const ENERGY_COUNT = 24;
/** Starts per energy per pass: the first pass is the coarse curve. */
export const ENERGY_BATCH = 8;
export const ENERGY_SAMPLES_DEFAULT = 200;
export const ENERGY_DURATION_DEFAULT_SECS = 10;

type NullableField = 'energyThresholdPerSec' | 'energyFromJ' | 'energyToJ';

/** A number or unset (the default), checked by `check`. */
function optionalNumber(key: string, field: NullableField, check: (value: number) => string | null): Entry<EnergySettings> {
  return {
    key,
    write: (s) => s[field] ?? undefined,
    read(raw, draft) {
      const value = readNumber(raw);
      if (typeof value === 'string') return value;
      const problem = check(value);
      if (problem === null) draft[field] = value;
      return problem;
    },
  };
}

export const energySettings: ModeSettingsSpec<EnergySettings> = {
  entries: () => [
    optionalNumber('threshold', 'energyThresholdPerSec', (value) => (value >= 0 ? null : `must be a number ≥ 0 s⁻¹ (got ${value})`)),
    optionalNumber('from', 'energyFromJ', () => null),
    optionalNumber('to', 'energyToJ', () => null),
    {
      key: 'samples',
      write: (s) => s.energySamples,
      read(raw, draft) {
        const count = readWhole(raw);
        if (typeof count === 'string') return count;
        if (count < 1) return `must be a whole number ≥ 1 (got ${count})`;
        draft.energySamples = count;
        return null;
      },
    },
    {
      key: 'duration',
      write: (s) => s.energyDurationSecs,
      read(raw, draft) {
        const secs = readNumber(raw);
        if (typeof secs === 'string') return secs;
        if (!(secs > 0)) return `must be > 0 s (got ${secs})`;
        draft.energyDurationSecs = secs;
        return null;
      },
    },
  ],
  of: (base) => ({
    energyThresholdPerSec: base?.energyThresholdPerSec ?? null,
    energyFromJ: base?.energyFromJ ?? null,
    energyToJ: base?.energyToJ ?? null,
    energySamples: base?.energySamples ?? ENERGY_SAMPLES_DEFAULT,
    energyDurationSecs: base?.energyDurationSecs ?? ENERGY_DURATION_DEFAULT_SECS,
  }),
};
