// What the page knows of the butterfly before its chunk arrives: its key, its panel (with the
// button that shows it), the controls its failure disables, and its settings.
import type { ModeManifest } from '../mode';
import panelHtml from './panel.html?raw';
import { butterflySettings, type ButterflySettings } from './settings';

export const butterflyManifest: ModeManifest<'butterfly', ButterflySettings> = {
  name: 'butterfly',
  label: 'The butterfly',
  info: "Copies of the pendulum started a hair apart (ε radians around the present state), all stepped together. While the motion is regular they stay one pendulum; where it is chaotic they fan out, and the read-out's spread grows like e^(λt). λ is ln(spread/ε)/t, the spread being the copies' largest angle distance from the main pendulum's twin: the Lyapunov exponent while the spread is small; once it nears a radian the copies have parted and λ falls.",
  shortcut: { key: 'b', help: 'butterfly' },
  panel: { html: panelHtml, button: 'btn-mode-butterfly' },
  controls: ['btn-mode-butterfly', 'butterfly-copies', 'butterfly-epsilon'],
  settings: butterflySettings,
  load: () => import('./index').then(({ start }) => start),
};
