// What the page knows of the example mode before its chunk arrives (docs/ADDING-A-MODE.md).
import type { ModeManifest } from '../../../web/src/modes/mode';
import panelHtml from './panel.html?raw';
import { exampleSettings, type ExampleSettings } from './settings';

export const exampleManifest: ModeManifest<'example', ExampleSettings> = {
  name: 'example',
  label: 'The example mode',
  info: "An example of a mode: the map's square painted in one hue, the inner link's angle θa round the colour wheel.",
  shortcut: { key: 'x', help: 'example' },
  panel: { html: panelHtml, button: 'btn-mode-example' },
  controls: ['btn-mode-example', 'example-brightness'],
  settings: exampleSettings,
  load: () => import('./index').then(({ start }) => start),
};
