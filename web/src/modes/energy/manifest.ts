// What the page knows of chaos by energy before its chunk arrives: its key, its panel (with the
// button that shows it), the controls its failure disables, its settings and test interface.
import type { ModeManifest } from '../mode';
import panelHtml from './panel.html?raw';
import { energySettings, type EnergySettings } from './settings';
import { energyTestApi, type EnergyTestApi } from './test-api';

export const energyManifest: ModeManifest<'energy', EnergySettings, EnergyTestApi> = {
  name: 'energy',
  label: 'Chaos by energy',
  info: "How much of the pendulum's motion is chaotic at each energy, for these links and this |g|: at each energy E, starts are drawn evenly over every state with that energy, and the curve is the share whose finite-time Lyapunov exponent λ_T exceeds the threshold λ_c (shaded: ± its standard error). It is zero near the minimum, where small swings are regular, and mostly chaotic around the dashed lines where the outer link B and then the inner link A can first go over the top. It refines as more starts come in, and a new threshold re-reads the same starts.",
  shortcut: { key: 'e', help: 'chaos by energy' },
  panel: { html: panelHtml, button: 'btn-mode-energy' },
  controls: ['btn-mode-energy', 'energy-threshold', 'energy-from', 'energy-to', 'energy-samples', 'energy-duration'],
  settings: energySettings,
  testApi: energyTestApi,
  load: () => import('./index').then(({ start }) => start),
};
