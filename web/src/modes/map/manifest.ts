// What the page knows of the chaos map before its chunk arrives: its key and button, the
// controls its failure disables, and its settings (settings.ts).
import type { ModeManifest } from '../mode';
import { mapSettings, type MapSettings } from './settings';

export const mapManifest: ModeManifest<'map', MapSettings> = {
  name: 'map',
  label: 'The chaos map',
  key: 'm',
  button: 'btn-mode-map',
  controls: ['btn-mode-map', 'map-size'],
  settings: mapSettings,
};
