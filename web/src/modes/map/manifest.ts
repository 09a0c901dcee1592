// What the page knows of the chaos map before its chunk arrives: its key, its panel (with the
// button that shows it), the controls its failure disables, its settings (settings.ts), the
// fault a test may ask of it, and its part of the test interface (test-api.ts).
import type { ModeManifest } from '../mode';
import panelHtml from './panel.html?raw';
import { mapSettings, type MapSettings } from './settings';
import { mapTestApi, type MapTestApi } from './test-api';

export const mapManifest: ModeManifest<'map', MapSettings, MapTestApi, 'gpu-map' | 'gpu-lost'> = {
  name: 'map',
  label: 'The chaos map',
  info: 'Each pixel is a start at rest: θa across and θb up, both from down, so rest is the middle. Coloured by flip time, it shows how long that pendulum swings before either link first goes over the top (black: never, proved by its energy); coloured by λ_T, it shows how fast starts next to it part: dark is regular, bright is chaotic, and the bar marks ln(T)/T, below which a start is not told from a regular one. Click a pixel to swing that start live.',
  shortcut: { key: 'm', help: 'map' },
  panel: { html: panelHtml, button: 'btn-mode-map' },
  controls: ['btn-mode-map', 'map-size'],
  settings: mapSettings,
  load: () => import('./index').then(({ start }) => start),
  faults: {
    'gpu-map': 'the GPU refuses the chaos map, so the worker computes it on the CPU',
    'gpu-lost': 'the GPU device is lost mid-map, as a driver reset takes it (the test of recovery)',
  },
  testApi: mapTestApi,
};
