// What the page knows of the icon view before its chunk arrives: its key and button, the
// controls its failure disables, and its one setting, how long a run it draws.
import { numeric } from '../../settings/entry';
import { constants } from '../../wasm/constants';
import type { ModeManifest } from '../mode';

export interface IconSettings {
  /** How long a run the icon draws, s. */
  iconRunSecs: number;
}

export const iconManifest: ModeManifest<'icon', IconSettings> = {
  name: 'icon',
  label: 'The icon view',
  key: 'i',
  button: 'btn-icon',
  controls: ['btn-icon', 'btn-icon-512', 'btn-icon-1024', 'icon-duration'],
  settings: {
    entries: () => {
      const maxSecs = constants().iconRunMaxSecs;
      return [
        numeric<IconSettings>('icon_run', 'iconRunSecs', (value) =>
          value > 0 && value <= maxSecs ? null : `must be > 0 and at most ${maxSecs} s (got ${value})`,
        ),
      ];
    },
    of: (base) => ({ iconRunSecs: base?.iconRunSecs ?? constants().seedRunSecs }),
  },
};
