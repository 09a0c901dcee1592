// The section's settings, as links and storage carry them (under `section.`): its energy, its
// orbits and the crossings each makes. The worker's Rust checks the rest (the energy against
// the links' least, the largest counts) and names what it refuses.
import { readNumber, readWhole, type Entry } from '../../settings/entry';
import type { ModeSettingsSpec } from '../mode';

export interface SectionSettings {
  /** The section's energy, J; null: the live pendulum's when the view opens. */
  sectionEnergyJ: number | null;
  /** How many orbits start from seeds spread over the region the energy allows. */
  sectionOrbits: number;
  /** How many crossings each orbit makes. */
  sectionCrossings: number;
}

/** Orbits and crossings a section starts with: enough to tell islands from sea on a phone. */
const ORBITS_DEFAULT = 200;
const CROSSINGS_DEFAULT = 500;

/** A count read from a link or a field: a whole number, at least 1. */
function whole(key: string, field: 'sectionOrbits' | 'sectionCrossings'): Entry<SectionSettings> {
  return {
    key,
    write: (s) => s[field],
    read(raw, draft) {
      const count = readWhole(raw);
      if (typeof count === 'string') return count;
      if (count < 1) return `must be at least 1 (got ${count})`;
      draft[field] = count;
      return null;
    },
  };
}

export const sectionSettings: ModeSettingsSpec<SectionSettings> = {
  entries: () => [
    {
      key: 'energy',
      write: (s) => s.sectionEnergyJ ?? undefined,
      read(raw, draft) {
        const energyJ = readNumber(raw);
        if (typeof energyJ === 'string') return energyJ;
        draft.sectionEnergyJ = energyJ;
        return null;
      },
    },
    whole('orbits', 'sectionOrbits'),
    whole('crossings', 'sectionCrossings'),
  ],
  of: (base) => ({
    sectionEnergyJ: base?.sectionEnergyJ ?? null,
    sectionOrbits: base?.sectionOrbits ?? ORBITS_DEFAULT,
    sectionCrossings: base?.sectionCrossings ?? CROSSINGS_DEFAULT,
  }),
};
