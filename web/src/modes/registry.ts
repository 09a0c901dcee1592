// The modes the page has, in the order it lists them, and what it knows of each before its
// chunk arrives (their manifests): names, keys, buttons, settings and parts of the test
// interface. The settings table, the session, the keyboard, the loop and main.ts know the
// modes only through this file; their chunks are chunks.ts's. A new mode is a folder and a
// line in each list here.
import type { Entry } from '../settings/entry';
import { butterflyManifest, type ButterflySettings } from './butterfly/manifest';
import { iconManifest, type IconSettings } from './icon/manifest';
import { liveManifest, liveMode } from './live';
import { mapManifest } from './map/manifest';
import type { MapSettings } from './map/settings';
import { mapTestApi, type MapTestApi } from './map/test-api';
import type { CanvasMode, ModeManifest, ModeTestHooks } from './mode';

export type { MapNow, MapPixelReport } from './map/test-api';
export { MAP_CENTRE_MAX_RAD, mapSizeProblem } from './map/settings';

/** Every mode, in the order the page lists them. */
export const MODES = [liveManifest, iconManifest, butterflyManifest, mapManifest] as const;

export type ModeName = (typeof MODES)[number]['name'];
export const MODE_NAMES: readonly ModeName[] = MODES.map((mode) => mode.name);

/** What the canvas shows first, and falls back to when a mode cannot be shown. */
export const HOME_MODE: ModeName = liveManifest.name;
/** The home mode itself: always there, in the first chunk. */
export const homeMode: CanvasMode = liveMode;

/** Every mode's settings together (a session holds them; links and storage carry them). */
export type ModeSettings = IconSettings & ButterflySettings & MapSettings;

/** The modes' settings in the order links write them (after the pendulum's). */
const SETTINGS_ORDER = [mapManifest, butterflyManifest, iconManifest] as const;

/** Every mode's settings, taken from `base` where given, else each mode's defaults (a fresh object). */
export function modeSettings(base?: Readonly<ModeSettings>): ModeSettings {
  return Object.assign({}, ...SETTINGS_ORDER.map((mode) => mode.settings.of(base))) as ModeSettings;
}

/** The modes' entries of the settings table, in the order links write them. */
export function modeSettingEntries(): readonly Entry<ModeSettings>[] {
  return SETTINGS_ORDER.flatMap((mode): readonly Entry<ModeSettings>[] => mode.settings.entries());
}

/** The manifest of `name`. */
export function manifestOf(name: ModeName): ModeManifest<ModeName, unknown> {
  const manifest = MODES.find((mode) => mode.name === name);
  if (manifest === undefined) throw new Error(`no mode is called ${name}`);
  return manifest;
}

/** The modes' parts of the test interface. */
export type ModesTestApi = MapTestApi;

/** The modes' methods of the test interface; `shown(name)` gives that mode's hooks while it shows, else null. */
export function modesTestApi(shown: (name: ModeName) => ModeTestHooks | null): ModesTestApi {
  return { ...mapTestApi(() => shown(mapManifest.name)) };
}
