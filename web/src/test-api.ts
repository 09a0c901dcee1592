// `window.twolinks`: a read-only view of the running app for browser tests (see the README).
import type { Vec2 } from './gravity';
import type { Renderer } from './loader';
import type { Session } from './session';
import type { Trajectory } from './trajectory';

export type Backend = 'webgpu' | 'webgl2';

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

export interface TwoLinksTestApi {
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
  /** O, a′ and b′ in CSS px of the viewport (y down). */
  points(): ScreenPoints;
  /** Frames drawn so far. */
  readonly frames: number;
  /** The recording the downloads hold: rows in the CLI's columns (trajectory.ts), oldest first. */
  trajectory(): number[][];
}

export interface RunningApp {
  readonly session: Session;
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  readonly trajectory: Trajectory;
  frames(): number;
}

/** Indices of x in `Simulation.points()` ([O, a_start, a′, p, b_start, b′] as x,y pairs). */
const POINT_O = 0;
const POINT_A_END = 2;
const POINT_B_END = 5;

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

  const api: TwoLinksTestApi = Object.freeze({
    ready,
    started,
    get backend(): Backend | null {
      if (app === null) return null;
      const backend = app.renderer.backend();
      return backend === 'webgpu' || backend === 'webgl2' ? backend : null;
    },
    state(): PendulumState {
      const sim = running().session.sim;
      const s = sim.state();
      return {
        t: s[0] ?? NaN,
        thetaA: s[1] ?? NaN,
        thetaB: s[2] ?? NaN,
        omegaA: s[3] ?? NaN,
        omegaB: s[4] ?? NaN,
        energy: sim.energy(),
      };
    },
    gravity(): Vec2 {
      const g = running().session.sim.gravity();
      return { x: g[0] ?? NaN, y: g[1] ?? NaN };
    },
    points(): ScreenPoints {
      const { session, renderer, canvas } = running();
      const p = session.sim.points();
      const view = renderer.view();
      const rect = canvas.getBoundingClientRect();
      const originXCss = rect.left + (view[0] ?? NaN);
      const originYCss = rect.top + (view[1] ?? NaN);
      const pxPerM = view[2] ?? NaN;
      const toViewport = (index: number): Vec2 => ({
        x: originXCss + (p[2 * index] ?? NaN) * pxPerM,
        y: originYCss - (p[2 * index + 1] ?? NaN) * pxPerM,
      });
      return { pivot: toViewport(POINT_O), aEnd: toViewport(POINT_A_END), bEnd: toViewport(POINT_B_END) };
    },
    trajectory(): number[][] {
      return running().trajectory.rows();
    },
    get frames(): number {
      return app?.frames() ?? 0;
    },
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
