// What the page knows of the butterfly before its chunk arrives: its key and button, the
// controls its failure disables, and its settings, how many copies and how far apart they start.
import { numeric, readWhole, type Entry } from '../../settings/entry';
import { constants } from '../../wasm/constants';
import type { ModeManifest } from '../mode';

export interface ButterflySettings {
  /** How many copies swing beside the pendulum. */
  butterflyCopies: number;
  /** How far from the pendulum they start, rad. */
  butterflyEpsilonRad: number;
}

export const butterflyManifest: ModeManifest<'butterfly', ButterflySettings> = {
  name: 'butterfly',
  label: 'The butterfly',
  key: 'b',
  button: 'btn-mode-butterfly',
  controls: ['btn-mode-butterfly', 'butterfly-copies', 'butterfly-epsilon'],
  settings: {
    entries: () => {
      const c = constants().butterfly;
      const copies: Entry<ButterflySettings> = {
        key: 'copies',
        write: (s) => s.butterflyCopies,
        read(raw, draft) {
          const count = readWhole(raw);
          if (typeof count === 'string') return count;
          const max = c.copiesMaxGpu;
          if (count < 1 || count > max) return `must be a whole number from 1 to ${max} (got ${count})`;
          draft.butterflyCopies = count;
          return null;
        },
      };
      return [
        copies,
        numeric<ButterflySettings>('epsilon', 'butterflyEpsilonRad', (value) =>
          value > 0 && value <= c.epsilonMaxRad ? null : `must be > 0 and at most ${c.epsilonMaxRad} rad (got ${value})`,
        ),
      ];
    },
    of: (base) => ({
      butterflyCopies: base?.butterflyCopies ?? constants().butterfly.copiesDefault,
      butterflyEpsilonRad: base?.butterflyEpsilonRad ?? constants().butterfly.epsilonDefaultRad,
    }),
  },
};
