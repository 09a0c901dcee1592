// What the page knows of the Poincaré section before its chunk arrives: its key, its panel
// (with the button that shows it), the controls its failure disables, its settings and its part
// of the test interface.
import type { ModeManifest } from '../mode';
import panelHtml from './panel.html?raw';
import { sectionSettings, type SectionSettings } from './settings';
import { sectionTestApi, type SectionTestApi } from './test-api';

export const sectionManifest: ModeManifest<'section', SectionSettings, SectionTestApi> = {
  name: 'section',
  label: 'The Poincaré section',
  info: 'Each dot is one moment an orbit of the stated energy passes link A hanging straight down, swinging forward: across, link B’s angle θb from down; up, its momentum p_b (J·s). An orbit that keeps to a closed curve is regular, one that scatters dots over a region is chaotic; the colour is its λ_T (dark: regular, bright: chaotic), and the grey curve is as far as the energy reaches. Click a point to add an orbit from there and swing it live.',
  shortcut: { key: 's', help: 'section' },
  panel: { html: panelHtml, button: 'btn-mode-section' },
  controls: ['btn-mode-section', 'section-energy', 'btn-section-live-energy', 'section-orbits', 'section-crossings'],
  settings: sectionSettings,
  load: () => import('./index').then(({ start }) => start),
  testApi: sectionTestApi,
};
