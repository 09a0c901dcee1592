// `window.twolinks`: a read-only view of the running app for browser tests (see the README). The
// modes add their own parts (their manifests' test interfaces, modes/registry.ts).
import type { Vec2 } from './gravity';
import { idleRecording, type RecordingNow } from './capture/support';
import type { CanvasModes } from './modes/canvas-modes';
import type { FrameClock } from './loop';
import type { ModeTestHooks, PendulumsNow } from './modes/mode';
import { modesTestApi, type ModeName, type ModesTestApi } from './modes/registry';
import type { Session } from './session';
import type { Trajectory } from './trajectory';
import { constants, type Constants } from './wasm/constants';
import type { Energies } from './wasm/pendulum';
import type { Backend, Renderer } from './wasm/renderer';

export type { Backend, Constants, Energies, ModeName, RecordingNow };
// The modes' types of the test interface (the map's `MapNow`, `MapPixelReport`).
export type * from './modes/registry';

/** The many pendulums of the mode showing: how many, who computes them, the butterfly's spread (rad). */
export type { PendulumsNow };

export interface PendulumState {
  readonly t: number;
  readonly thetaA: number;
  readonly thetaB: number;
  readonly omegaA: number;
  readonly omegaB: number;
  readonly energy: number;
}

export interface ScreenPoints {
  readonly pivot: Vec2;
  readonly aEnd: Vec2;
  readonly bEnd: Vec2;
}

export interface TwoLinksTestApi extends ModesTestApi {
  /** Resolves after the first frame is drawn; rejects with the page's fatal message. */
  readonly ready: Promise<void>;
  /**
   * Resolves once the parts started after the first frame (the plots, whose chunk is fetched
   * then) have started or failed: from then on start-up puts no more work on the main thread.
   */
  readonly started: Promise<void>;
  /** The renderer's backend; null until the renderer exists. */
  readonly backend: Backend | null;
  /** Seconds, radians from +x counter-clockwise, rad/s, joules (as the CLI). */
  state(): PendulumState;
  /** Gravity applied to the simulation, m/s², physics axes (y up). */
  gravity(): Vec2;
  /** The energy and its ledger, J: E₀, the work of gravity changes, the hand and damping, the drift E − E₀ − W. */
  energy(): Energies;
  /** O, a′ and b′ in CSS px of the viewport (y down). */
  points(): ScreenPoints;
  /** Frames drawn so far. */
  readonly frames: number;
  /** What the canvas shows. */
  readonly mode: ModeName | null;
  /** The numbers Rust owns (the seed's scenario, limits, columns), as the page read them. */
  constants(): Constants;
  /** The recording the downloads hold: rows in the CLI's columns (trajectory.ts), oldest first. */
  trajectory(): number[][];
  /** The butterfly's or the map's pendulums while one shows and runs; null otherwise. */
  pendulums(): PendulumsNow | null;
  /**
   * The test gives the frames: the browser's animation frames are ignored until
   * `releaseFrames()`, and each `stepFrame(nowMs)` runs one frame at `nowMs` (ms, in
   * performance.now()'s timebase, as event timestamps are), so simulated time and the pointer's
   * samples advance exactly as the test says.
   */
  holdFrames(): void;
  stepFrame(nowMs: number): void;
  releaseFrames(): void;
  /** The clip: idle, recording or finishing; its length (s), size (bytes), simulated seconds, API and why it stopped. */
  recording(): RecordingNow;
}

export interface RunningApp {
  readonly session: Session;
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  readonly trajectory: Trajectory;
  frames(): number;
  readonly modes: CanvasModes;
  readonly frameClock: FrameClock;
  /** The clip being recorded, or the last one. */
  recording(): RecordingNow;
}

export interface TestApiHandle {
  attach(app: RunningApp): void;
  resolveReady(): void;
  /** Everything deferred past the first frame has started (or failed). */
  resolveStarted(): void;
  rejectReady(message: string): void;
  /** Whether `ready` has resolved or rejected. */
  settled(): boolean;
}

export function installTestApi(): TestApiHandle {
  let app: RunningApp | null = null;
  let settled = false;
  let resolveReady: () => void = () => undefined;
  let rejectReady: (error: Error) => void = () => undefined;
  const ready = new Promise<void>((resolve, reject) => {
    resolveReady = resolve;
    rejectReady = reject;
  });
  ready.catch(() => undefined); // the page shows the message itself; no unhandled rejection
  let resolveStarted: () => void = () => undefined;
  const started = new Promise<void>((resolve) => {
    resolveStarted = resolve;
  });

  const running = (): RunningApp => {
    if (app === null) throw new Error('twolinks is not running yet: await window.twolinks.ready');
    return app;
  };
  /** The hooks of mode `name` while it shows, else null. */
  const shownHooks = (name: ModeName): ModeTestHooks | null => {
    const { session, modes } = running();
    return session.mode === name ? (modes.get(name)?.test ?? null) : null;
  };

  const api: TwoLinksTestApi = Object.freeze({
    ready,
    started,
    get backend(): Backend | null {
      if (app === null) return null;
      return app.renderer.backend();
    },
    state(): PendulumState {
      const s = running().session.pendulum.snapshot();
      return {
        t: s.tSecs,
        thetaA: s.thetaARad,
        thetaB: s.thetaBRad,
        omegaA: s.omegaARadps,
        omegaB: s.omegaBRadps,
        energy: s.energy.totalJ,
      };
    },
    gravity(): Vec2 {
      return running().session.pendulum.snapshot().gravity;
    },
    energy(): Energies {
      return running().session.pendulum.snapshot().energy;
    },
    points(): ScreenPoints {
      const { session, renderer, canvas } = running();
      const p = session.pendulum.snapshot().points;
      const { originCss, pxPerMCss } = renderer.framing();
      const rect = canvas.getBoundingClientRect();
      const toViewport = (m: Vec2): Vec2 => ({
        x: rect.left + originCss.x + m.x * pxPerMCss,
        y: rect.top + originCss.y - m.y * pxPerMCss,
      });
      return { pivot: toViewport(p.pivot), aEnd: toViewport(p.aEnd), bEnd: toViewport(p.bEnd) };
    },
    trajectory(): number[][] {
      return running().trajectory.rows();
    },
    get frames(): number {
      return app?.frames() ?? 0;
    },
    get mode(): ModeName | null {
      return app?.session.mode ?? null;
    },
    constants(): Constants {
      return constants();
    },
    pendulums(): PendulumsNow | null {
      const { session, modes } = running();
      return modes.get(session.mode)?.test?.pendulums?.() ?? null;
    },
    holdFrames(): void {
      running().frameClock.hold();
    },
    stepFrame(nowMs: number): void {
      running().frameClock.step(nowMs);
    },
    releaseFrames(): void {
      running().frameClock.release();
    },
    recording(): RecordingNow {
      return app?.recording() ?? idleRecording();
    },
    ...modesTestApi(shownHooks),
  });

  Object.defineProperty(window, 'twolinks', { value: api, writable: false, enumerable: true, configurable: false });

  return {
    attach(next) {
      app = next;
    },
    resolveReady: () => {
      settled = true;
      resolveReady();
    },
    rejectReady: (message) => {
      settled = true;
      rejectReady(new Error(message));
    },
    settled: () => settled,
    resolveStarted: () => resolveStarted(),
  };
}
