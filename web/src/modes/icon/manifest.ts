// What the page knows of the icon view before its chunk arrives: its key, its panel (with the
// button that shows it), the controls its failure disables, and its one setting.
import type { ModeManifest } from '../mode';
import panelHtml from './panel.html?raw';
import { iconSettings, type IconSettings } from './settings';

export const iconManifest: ModeManifest<'icon', IconSettings> = {
  name: 'icon',
  label: 'The icon view',
  info: "The seed notebook's last figure, for this run: the path of both link ends from the start over the icon run's seconds, the trace that became the apps' icon. The markers are the link ends at the start and at the end; change the run's length in the panel and save it as a PNG.",
  shortcut: { key: 'i', help: 'icon' },
  panel: { html: panelHtml, button: 'btn-icon' },
  controls: ['btn-icon', 'btn-icon-512', 'btn-icon-1024', 'icon-duration'],
  settings: iconSettings,
  load: () => import('./index').then(({ start }) => start),
};
