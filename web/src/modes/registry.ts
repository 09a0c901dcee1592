// The modes the page has, in the order it lists them. Each mode brings everything from its
// folder through its manifest (mode.ts): its panel, key, settings and their link keys, its
// chunk, its faults and its part of the test interface. The settings table, the session, the
// keyboard, the loop and main.ts know the modes only through this file. A new mode is a folder
// and a line in MODES.
import type { Entry } from '../settings/entry';
import { butterflyManifest } from './butterfly/manifest';
import { energyManifest } from './energy/manifest';
import { iconManifest } from './icon/manifest';
import { liveManifest, liveMode } from './live';
import { mapManifest } from './map/manifest';
import { sectionManifest } from './section/manifest';
import type { CanvasMode, ModeManifest, ModeTestHooks, StartMode } from './mode';

export type { MapNow, MapPixelReport, MapValues } from './map/test-api';
export { MAP_CENTRE_MAX_RAD, mapSizeProblem } from './map/settings';

/** Every mode, in the order the page lists them (and links write their settings). */
export const MODES = [liveManifest, iconManifest, butterflyManifest, mapManifest, energyManifest, sectionManifest] as const;

type AnyManifest = (typeof MODES)[number];
/** The intersection of a union's members. */
type Every<U> = (U extends unknown ? (x: U) => void : never) extends (x: infer I) => void ? I : never;

export type ModeName = AnyManifest['name'];
export const MODE_NAMES: readonly ModeName[] = MODES.map((mode) => mode.name);

/** What the canvas shows first, and falls back to when a mode cannot be shown. */
export const HOME_MODE: ModeName = liveManifest.name;
/** The home mode itself: always there, in the first chunk. */
export const homeMode: CanvasMode = liveMode;

/** What each manifest of the union `M` declares. */
type Declared<M> = M extends ModeManifest<string, infer S, infer T, infer F> ? { settings: S; testApi: T; fault: F } : never;
type SettingsOf<M> = Declared<M>['settings'];
type FaultsOf<M> = Declared<M>['fault'];
type TestApiOf<M> = Declared<M>['testApi'];

/** Every mode's settings together (a session holds them; links and storage carry them). */
export type ModeSettings = Every<SettingsOf<AnyManifest>>;

/** Every mode's faults a test may ask for (`window.twolinksFaults`). */
export type ModeFault = FaultsOf<AnyManifest>;

/** The modes' members of the test interface. */
export type ModesTestApi = Every<TestApiOf<AnyManifest>>;

/** Every mode's settings, taken from `base` where given, else each mode's defaults (a fresh object). */
export function modeSettings(base?: Readonly<ModeSettings>): ModeSettings {
  return Object.assign({}, ...MODES.map((mode) => mode.settings.of(base as never))) as ModeSettings;
}

/** The key a link carries for `mode`'s own key `key`. */
function linkKey(mode: ModeName, key: string): string {
  return `${mode}.${key}`;
}

/** The modes' entries of the settings table, in the order links write them, each key under its mode's name. */
export function modeSettingEntries(): readonly Entry<ModeSettings>[] {
  return MODES.flatMap((mode) =>
    (mode.settings.entries() as readonly Entry<ModeSettings>[]).map((entry) => ({ ...entry, key: linkKey(mode.name, entry.key) })),
  );
}

/** `manifest` as the page holds every mode's: over all the modes' settings. */
export function manifestOf(name: ModeName): ModeManifest<ModeName, ModeSettings> {
  const manifest = MODES.find((mode) => mode.name === name);
  if (manifest === undefined) throw new Error(`no mode is called ${name}`);
  return manifest as unknown as ModeManifest<ModeName, ModeSettings>;
}

/** Each mode's chunk that starts it (all but the home mode, which is in the first chunk). */
export function modeChunks(): readonly (readonly [ModeName, () => Promise<StartMode<ModeSettings>>])[] {
  return MODES.flatMap((mode) => {
    const { load } = manifestOf(mode.name);
    return load === undefined ? [] : [[mode.name, load] as const];
  });
}

/** The modes' methods of the test interface; `shown(name)` gives that mode's hooks while it shows, else null. */
export function modesTestApi(shown: (name: ModeName) => ModeTestHooks | null): ModesTestApi {
  const parts = MODES.map((mode) => {
    const { testApi } = manifestOf(mode.name);
    return testApi?.(() => shown(mode.name)) ?? {};
  });
  return Object.assign({}, ...parts) as ModesTestApi;
}

/** Where each mode's panel goes, in the registry's order, and the keys' help line names them. */
export function mountModePanels(panels: HTMLElement, keyHelp: HTMLElement): void {
  for (const mode of MODES) {
    const { panel, shortcut } = manifestOf(mode.name);
    if (panel !== undefined) {
      const template = document.createElement('template');
      template.innerHTML = panel.html;
      panels.append(template.content);
    }
    if (shortcut !== undefined) {
      const kbd = document.createElement('kbd');
      kbd.textContent = shortcut.key.toUpperCase();
      keyHelp.append(kbd, ` ${shortcut.help} · `);
    }
  }
}

/** Every mode's faults, with what each does (docs and tests read it). */
export function modeFaults(): Readonly<Record<string, string>> {
  return Object.assign({}, ...MODES.map((mode) => manifestOf(mode.name).faults ?? {})) as Record<string, string>;
}

/** The link keys older links used for the modes' settings, and the key each became. */
export function modeFormerKeys(): ReadonlyMap<string, string> {
  return new Map(
    MODES.flatMap((mode) =>
      (mode.settings.entries() as readonly Entry<unknown>[]).flatMap((entry) =>
        (entry.formerKeys ?? []).map((former) => [former, linkKey(mode.name, entry.key)] as const),
      ),
    ),
  );
}
