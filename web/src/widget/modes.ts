// The page's modes in the notebook widget: each is started from its manifest (modes/registry.ts)
// with what a mode expects of the page (ModeServices), its panel mounted out of sight so that
// the mode finds its fields (the widget's settings come from Python), and shown on the widget's
// canvas. The widget names no mode's code: the registry gives the chunk, the settings entries
// and the test interface (what Python reads back: the butterfly's spread, the map's values).
import { errorMessage } from '../errors';
import type { Entry } from '../settings/entry';
import { faultInjected } from '../optional';
import { guardedMode, type CanvasMode, type ModeServices, type ModeSession } from '../modes/mode';
import {
  HOME_MODE,
  homeMode,
  manifestOf,
  modeSettingEntries,
  modeSettings,
  modesTestApi,
  type ModeFault,
  type ModeName,
  type ModeSettings,
  type ModesTestApi,
} from '../modes/registry';
import type { Renderer } from '../wasm/renderer';
import { PendulumWorker } from '../worker/client';

/** The page's modes the widget shows, by the names Python gives them (twolinks.widget.WIDGET_MODES). */
export const WIDGET_MODES = ['live', 'butterfly', 'map'] as const satisfies readonly ModeName[];
export type WidgetModeName = (typeof WIDGET_MODES)[number];

type Mode = CanvasMode<ModeSettings>;
type Session = ModeSession<ModeSettings>;

/** What the view lends the modes. */
export interface ModesHost {
  readonly canvas: HTMLCanvasElement;
  readonly renderer: Renderer;
  /** Where the modes' panels are mounted (out of sight). */
  readonly panels: HTMLElement;
  /** A notice for the widget's message line and Python. */
  notify(text: string, reason: string): void;
  /** A mode picked a start: the live view swings it, at rest. */
  openStart(thetaARad: number, thetaBRad: number): void;
  /** A mode stopped working: the live view shows instead (`why` says so). */
  failed(name: WidgetModeName, why: string): void;
}

/** `name` as one of the widget's modes, else an error naming them. */
export function widgetModeOf(name: unknown): WidgetModeName {
  const mode = WIDGET_MODES.find((known) => known === name);
  if (mode === undefined) throw new Error(`mode must be one of ${WIDGET_MODES.join(', ')} (got ${JSON.stringify(name)})`);
  return mode;
}

/** The settings-table entries of the widget's modes, keyed as links carry them (`map.size`). */
export function widgetSettingEntries(): readonly Entry<ModeSettings>[] {
  return modeSettingEntries().filter((entry) => WIDGET_MODES.some((mode) => mode !== HOME_MODE && entry.key.startsWith(`${mode}.`)));
}

/** The settings as `mode_settings` holds them: every widget key, its value as a link writes it, null at its default. */
export function writtenSettings(settings: Readonly<ModeSettings>): Record<string, number | string | null> {
  return Object.fromEntries(widgetSettingEntries().map((entry) => [entry.key, entry.write(settings) ?? null]));
}

/**
 * `raw` (Python's `mode_settings`) read by the page's own entries onto the defaults: every key
 * known, each value one its entry takes (null: the default). Throws naming the first key refused.
 */
export function readSettings(raw: unknown): ModeSettings {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) throw new Error('mode_settings must be a dict of link keys');
  const entries = new Map(widgetSettingEntries().map((entry) => [entry.key, entry]));
  const defaults = modeSettings();
  const draft = modeSettings();
  for (const [key, value] of Object.entries(raw as Record<string, unknown>)) {
    const entry = entries.get(key);
    if (entry === undefined) throw new Error(`mode_settings has no key ${key}: the keys are ${[...entries.keys()].join(', ')}`);
    if (value === null) continue;
    const problem = entry.read(value, draft, defaults);
    if (problem !== null) throw new Error(`mode_settings ${key} ${problem}`);
  }
  return draft;
}

export class WidgetModes {
  /** The modes started so far (the home mode is always there). */
  private readonly modes = new Map<ModeName, Mode>([[HOME_MODE, homeMode]]);
  private readonly starting = new Map<ModeName, Promise<Mode>>();
  private readonly actions: { name: ModeName; work: (session: Session, nowMs: number) => void }[] = [];
  private readonly failures = new Set<ModeName>();
  private shownName: WidgetModeName = 'live';
  private shownMode: Mode = homeMode;
  /** The mode Python asked for last: a switch to a mode still starting is kept until it arrives. */
  private wanted: WidgetModeName = 'live';
  /** The modes' members of the test interface: how the widget reads a mode back. */
  readonly read: ModesTestApi;
  /**
   * This view's many-pendulum worker, once a mode asked for it. Not the page's shared one: a
   * worker holds one run at a time, and two views in a notebook (a butterfly and a CPU map)
   * would each supersede the other's run.
   */
  private worker: Promise<PendulumWorker> | null = null;

  constructor(
    private readonly host: ModesHost,
    private readonly session: Session,
  ) {
    this.read = modesTestApi((name) => (name === this.shownName ? (this.shownMode.test ?? null) : null));
  }

  /** The mode shown now. */
  get shown(): Mode {
    return this.shownMode;
  }

  get name(): WidgetModeName {
    return this.shownName;
  }

  /** Shows `name` once it has started (at once for one started before); the live view meanwhile. */
  async show(name: WidgetModeName): Promise<void> {
    this.wanted = name;
    const mode = await this.started(name);
    if (this.wanted !== name) return;
    if (name === this.shownName) return;
    if (!mode.enter(this.session)) {
      this.host.failed(name, `${manifestOf(name).label} cannot be shown now`);
      return;
    }
    this.shownMode.leave();
    this.shownMode = mode;
    this.shownName = name;
  }

  /** The shown mode leaves and enters again: it starts over with the session's settings. */
  restartShown(): void {
    if (this.shownName === HOME_MODE) return;
    this.shownMode.leave();
    if (!this.shownMode.enter(this.session)) this.backHome();
  }

  /** Runs the actions the modes queued (their panels' work, kept for the frame), each inside its mode's guard. */
  runActions(nowMs: number): void {
    for (const { name, work } of this.actions.splice(0)) {
      if (this.failures.has(name)) continue;
      this.guard(name, () => work(this.session, nowMs));
    }
  }

  /** Each started mode reflects the session (its hidden panel); a new simulation is told to all of them. */
  sync(): void {
    for (const [name, mode] of this.modes) mode.sync?.(this.session, name === this.shownName);
  }

  /** A new simulation started (a reset, a start a mode picked, new constants). */
  startedOver(): void {
    for (const mode of this.modes.values()) mode.startedOver?.();
  }

  /** The shown mode is dropped; the live view shows. */
  backHome(): void {
    this.wanted = 'live';
    if (this.shownName === HOME_MODE) return;
    this.shownMode.leave();
    this.shownMode = homeMode;
    this.shownName = 'live';
  }

  /** The view is gone: the shown mode leaves and its worker stops. */
  dispose(): void {
    this.backHome();
    const worker = this.worker;
    this.worker = null;
    void worker?.then(
      (client) => client.terminate(),
      () => undefined,
    );
  }

  /** This view's worker, started on the first call; one that failed to start is tried again next time. */
  private pendulumWorker(): Promise<PendulumWorker> {
    if (this.worker !== null) return this.worker;
    const starting = PendulumWorker.start();
    starting.catch(() => {
      if (this.worker === starting) this.worker = null;
    });
    this.worker = starting;
    return starting;
  }

  private started(name: WidgetModeName): Promise<Mode> {
    const mode = this.modes.get(name);
    if (mode !== undefined) return Promise.resolve(mode);
    let starting = this.starting.get(name);
    if (starting === undefined) {
      starting = this.start(name);
      this.starting.set(name, starting);
      // A mode that could not start is tried again on the next switch to it.
      starting.catch(() => undefined).finally(() => this.starting.delete(name));
    }
    return starting;
  }

  private async start(name: WidgetModeName): Promise<Mode> {
    const manifest = manifestOf(name);
    if (manifest.load === undefined) throw new Error(`${manifest.label} has no chunk to start`);
    const startMode = await manifest.load();
    const panel = this.mountPanel(manifest.panel?.html);
    const services: ModeServices<ModeSettings> = {
      name,
      canvas: this.host.canvas,
      renderer: this.host.renderer,
      notify: (text, reason) => this.host.notify(text, reason),
      act: (work) => this.actions.push({ name, work }),
      openStart: (thetaARad, thetaBRad) => this.host.openStart(thetaARad, thetaBRad),
      faultInjected: (fault) => faultInjected(fault as ModeFault),
      // The widget's modes are the live pendulum, the butterfly and the map: another mode a mode
      // hands over to (the map's "Section at this energy") is the page's.
      showMode: (mode) => this.host.notify(`the ${mode} view is the page's, not the widget's`, 'mode-unavailable'),
      pendulumWorker: () => this.pendulumWorker(),
    };
    const mode = guardedMode(startMode(services), (work) => this.guard(name, work), homeMode);
    // The mode holds its fields now: their ids go, so that another view's panel is found by its own.
    for (const element of panel?.querySelectorAll('[id]') ?? []) element.removeAttribute('id');
    this.failures.delete(name);
    this.modes.set(name, mode);
    return mode;
  }

  /** Puts a mode's panel markup where the mode's constructor finds its fields by id. */
  private mountPanel(html: string | undefined): HTMLElement | null {
    if (html === undefined) return null;
    const holder = document.createElement('div');
    holder.innerHTML = html;
    this.host.panels.append(holder);
    return holder;
  }

  /** Runs `work` of mode `name`: false (and the live view shows, the mode dropped) when it throws. */
  private guard(name: ModeName, work: () => void): boolean {
    if (this.failures.has(name)) return false;
    try {
      work();
      return true;
    } catch (error) {
      this.failures.add(name);
      this.modes.delete(name);
      if (this.shownName === name) {
        this.shownMode = homeMode;
        this.shownName = 'live';
      }
      this.host.failed(widgetModeOf(name), `${manifestOf(name).label} stopped: ${errorMessage(error)}`);
      return false;
    }
  }
}
