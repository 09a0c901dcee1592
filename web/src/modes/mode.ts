// What the canvas shows is a mode: the live pendulum, the seed's icon figure of its run, the
// butterfly of copies and the chaos map. Each lives in a folder of its own (modes/<mode>/)
// behind these interfaces: its manifest, what the page knows of it from the start (its key,
// button, settings, part of the test interface), and the mode itself, which most modes bring
// in a chunk fetched after the first frame. The frame loop asks the shown mode to draw and what
// the pointer does, runs the actions its panel queues, and knows no mode by name; the page
// knows the modes only through the registry (registry.ts, chunks.ts). This file imports no
// part of the app: a mode sees the session and the page through the interfaces below.
import type { PointerSample } from '../input/pointer';
import type { Entry } from '../settings/entry';
import type { Pendulum } from '../wasm/pendulum';
import type { Renderer } from '../wasm/renderer';
import type { PendulumWorker } from '../worker/client';

/** What a mode sees of the session: the pendulum, the clock, and its own settings. */
export interface ModeSession<S> {
  readonly pendulum: Pendulum;
  readonly paused: boolean;
  /** Simulated seconds per wall-clock second. */
  readonly timeRate: number;
  /** The mode's settings, the session's own object (shared and saved): the mode writes there what it accepted. */
  readonly modeSettings: S;
}

/** A choice a notice offers: a button with `label` that runs `run`. */
export interface NoticeChoice {
  readonly label: string;
  readonly run: () => void;
}

/** What the page lends a mode when its chunk starts it. */
export interface ModeServices<S> {
  /** The mode's name (its manifest's). */
  readonly name: string;
  readonly canvas: HTMLCanvasElement;
  readonly renderer: Renderer;
  /** Says a notice in the page's message line (`reason` names it for tests). */
  notify(text: string, reason: string, choice?: NoticeChoice): void;
  /**
   * Queues work for the loop, which runs it at the start of a frame, in order with the other
   * commands, inside this mode's guard (the mode's panel queues its buttons' work here).
   */
  act(work: (session: ModeSession<S>, nowMs: number) => void): void;
  /**
   * Opens a start in the live view (at rest unless rates are given, rad/s): a new run, and the
   * address bar's link carries it.
   */
  openStart(thetaARad: number, thetaBRad: number, omegaARadps?: number, omegaBRadps?: number): void;
  /**
   * Shows mode `mode` with some of its settings first, named by their link keys without the
   * mode's name (`{ energy: -0.2 }` is `section.energy`) and checked as a link's are: a refused
   * one is named in a notice, and nothing changes.
   */
  showMode(mode: string, settings: Readonly<Record<string, number>>): void;
  /** Whether a test asked for `fault`, one its manifest names (`window.twolinksFaults`). */
  faultInjected(fault: string): boolean;
  /**
   * The many-pendulum worker its CPU engines use, started when first asked for. It holds one
   * run at a time: the page's modes share one, and each view of the notebook widget has its own.
   */
  pendulumWorker(): Promise<PendulumWorker>;
}

/** Who computes a mode's many pendulums: the GPU, or the worker on the CPU (with or without SIMD). */
export type EngineKind = 'gpu' | 'cpu-simd' | 'cpu';

/** The many pendulums a mode shows, for the test interface's `pendulums()`. */
export interface PendulumsNow {
  readonly count: number;
  readonly engine: EngineKind;
  /** The butterfly's largest angle distance from the main pendulum's twin; null where there is none. */
  readonly spreadRad: number | null;
}

/** What the test interface reads of the mode shown (see its manifest's `testApi` for the rest). */
export interface ModeTestHooks {
  /** Its many pendulums, while they run; absent for a mode that has none. */
  pendulums?(): PendulumsNow | null;
}

export interface CanvasMode<S = unknown> {
  readonly name: string;
  /** Whether a press near the links grabs them; otherwise every press steers gravity. */
  readonly grabs: boolean;
  /** Whether its read-out shows in the HUD too (under the mode's name). */
  readonly hud: boolean;
  /** Called when the canvas switches to this mode; false when it cannot be shown now. */
  enter(session: ModeSession<S>): boolean;
  /** Called when the canvas switches away. */
  leave(): void;
  /** Draws this frame. */
  draw(renderer: Renderer, session: ModeSession<S>, nowMs: number): void;
  /** What the mode's read-out says now ('' for nothing). */
  readout(): string;
  /**
   * A mode that handles the pointer itself (the map: pick, zoom, pan) takes every sample here;
   * without it, presses grab or steer gravity.
   */
  takePointer?(samples: readonly PointerSample[], renderer: Renderer, session: ModeSession<S>, nowMs: number): void;
  /** Each frame, shown or not: its panel reflects the session (cheap when nothing changed). */
  sync?(session: ModeSession<S>, shown: boolean): void;
  /** A new simulation started (a preset, a link, a reset to the seed). */
  startedOver?(): void;
  /** The GPU device was lost (recovery.ts makes a new one): what lived on it is gone. */
  deviceLost?(why: string): void;
  /** What the test interface reads of it. */
  readonly test?: ModeTestHooks;
}

/** A mode's settings: its entries of the settings table and its defaults. */
export interface ModeSettingsSpec<S> {
  /**
   * Its entries, in the order links write them (built once the wasm's constants are known).
   * Their keys are the mode's own: links carry them under the mode's name (`butterfly.copies`).
   */
  entries(): readonly Entry<S>[];
  /** The mode's fields, taken from `base` where given, else their defaults (a fresh object). */
  of(base?: Readonly<S>): S;
}

/** Starts a mode with what the page lends it (its chunk's export). */
export type StartMode<S> = (services: ModeServices<S>) => CanvasMode<S>;

/** What the page knows of a mode before its chunk arrives: everything but the mode itself. */
export interface ModeManifest<N extends string, S, T extends object = object, F extends string = never> {
  readonly name: N;
  /** How `#unavailable` names it when it fails. */
  readonly label: string;
  /**
   * How to read it: two or three sentences on what the view shows and how to read it, behind
   * the info button over the canvas (ui/mode-info.ts) while it shows.
   */
  readonly info: string;
  /** The key that shows it, or the live view again (its capital too), and what the key help calls it. */
  readonly shortcut?: { readonly key: string; readonly help: string };
  /**
   * Its panel: markup from its folder (panel.html), placed in the page's panel at start-up, so
   * that its button and fields work before its chunk arrives. The button that shows the mode is
   * the panel's element with the id `button`; the mode's fields are the panel's too.
   */
  readonly panel?: { readonly html: string; readonly button?: string };
  /** The buttons and fields disabled when it fails. */
  readonly controls: readonly string[];
  readonly settings: ModeSettingsSpec<S>;
  /** Its chunk, fetched after the first frame; absent for the home mode, which is in the first. */
  readonly load?: () => Promise<StartMode<S>>;
  /** Faults a test may ask of it (`window.twolinksFaults`), each with what it does. */
  readonly faults?: Readonly<Record<F, string>>;
  /** Its members of the test interface (`window.twolinks`), given its hooks while it shows, else null. */
  readonly testApi?: (shown: () => ModeTestHooks | null) => T;
}

/**
 * `mode` run inside an optional part's guard (`run` returns false once the part has failed): a
 * failed mode can no longer be entered, and the canvas draws `fallback` in its place.
 */
export function guardedMode<S>(mode: CanvasMode<S>, run: (work: () => void) => boolean, fallback: CanvasMode<S>): CanvasMode<S> {
  let failed = false;
  const guard = (work: () => void): boolean => {
    failed ||= !run(work);
    return !failed;
  };
  const takePointer = mode.takePointer?.bind(mode);
  const sync = mode.sync?.bind(mode);
  const startedOver = mode.startedOver?.bind(mode);
  const deviceLost = mode.deviceLost?.bind(mode);
  return {
    name: mode.name,
    grabs: mode.grabs,
    hud: mode.hud,
    ...(mode.test === undefined ? {} : { test: mode.test }),
    ...(takePointer === undefined
      ? {}
      : {
          takePointer: (samples, renderer, session, nowMs) => void guard(() => takePointer(samples, renderer, session, nowMs)),
        }),
    ...(sync === undefined ? {} : { sync: (session, shown) => void guard(() => sync(session, shown)) }),
    ...(startedOver === undefined ? {} : { startedOver: () => void guard(startedOver) }),
    ...(deviceLost === undefined ? {} : { deviceLost: (why) => void guard(() => deviceLost(why)) }),
    enter: (session) => {
      let entered = false;
      return guard(() => (entered = mode.enter(session))) && entered;
    },
    leave: () => void guard(() => mode.leave()),
    draw: (renderer, session, nowMs) => {
      if (!guard(() => mode.draw(renderer, session, nowMs))) fallback.draw(renderer, session, nowMs);
    },
    readout: () => {
      let text = '';
      guard(() => (text = mode.readout()));
      return text;
    },
  };
}
