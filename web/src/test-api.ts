// `window.twolinks`: a read-only view of the running app for browser tests (see the README).
import type { Vec2 } from './gravity';
import type { ButterflyMode } from './modes/butterfly';
import type { MapMode, MapPixelReport } from './modes/map';
import type { EnsembleEngine } from './modes/map-engine';
import type { ModeName } from './modes/mode';
import type { Session } from './session';
import type { Trajectory } from './trajectory';
import { constants, type Constants } from './wasm/constants';
import type { Energies } from './wasm/pendulum';
import type { Backend, Renderer } from './wasm/renderer';

export type { Backend, Constants, EnsembleEngine, Energies, MapPixelReport, ModeName };

/** The chaos map now: its cells a side, its time (s) and the share of pixels that have flipped. */
export interface MapNow {
  readonly width: number;
  readonly height: number;
  readonly t: number;
  readonly flippedFraction: number;
  /** The start angles are measured from the down of the gravity the map started under. */
  readonly frame: 'down';
  /** Whether the running map's gravity follows the tilt now, or is held. */
  readonly gravityMode: 'follow' | 'hold';
  /** Cells a side of the picture shown now. */
  readonly level: number;
  /** The window of start angles from down: centre (φa, φb) and width, rad. */
  readonly window: { readonly centreA: number; readonly centreB: number; readonly widthRad: number };
  /** The map's pixels on the canvas, CSS px from the canvas's top-left. */
  readonly square: { readonly leftCss: number; readonly topCss: number; readonly sideCss: number };
}

/** The many pendulums of the mode showing: how many, who computes them, the butterfly's spread (rad). */
export interface EnsembleNow {
  readonly count: number;
  readonly engine: EnsembleEngine;
  /** The butterfly's largest angle distance from the main pendulum's twin; null for the map. */
  readonly spreadRad: number | null;
}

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
  /** The chaos map while it shows and runs; null otherwise. */
  map(): MapNow | null;
  /**
   * Pixel (i, j) of the running map (column i: θa₀, row j: θb₀, `twolinks map`'s grid while not
   * zoomed): its start and first flip so far (null: none yet). A promise: the GPU reads it back.
   */
  mapPixel(i: number, j: number): Promise<MapPixelReport>;
  /** The butterfly's or the map's pendulums while one shows and runs; null otherwise. */
  ensemble(): EnsembleNow | null;
}

export interface RunningApp {
  readonly session: Session;
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  readonly trajectory: Trajectory;
  frames(): number;
  readonly butterfly: ButterflyMode | null;
  readonly map: MapMode | null;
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

  const api: TwoLinksTestApi = Object.freeze({
    ready,
    started,
    get backend(): Backend | null {
      if (app === null) return null;
      const backend = app.renderer.backend();
      return backend === 'webgpu' || backend === 'webgl2' ? backend : null;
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
    map(): MapNow | null {
      const { session, map } = running();
      const report = session.mode === 'map' ? (map?.report() ?? null) : null;
      if (report === null) return null;
      const { width, height, t, flippedFraction, frame, gravityMode, level, window, square } = report;
      return { width, height, t, flippedFraction, frame, gravityMode, level, window, square };
    },
    mapPixel(i: number, j: number): Promise<MapPixelReport> {
      const { session, map } = running();
      if (session.mode !== 'map' || map === null) return Promise.reject(new Error('the map is not showing'));
      return map.pixel(i, j);
    },
    ensemble(): EnsembleNow | null {
      const { session, map, butterfly } = running();
      if (session.mode === 'butterfly') {
        const report = butterfly?.report() ?? null;
        return report === null ? null : { count: report.count, engine: report.engine, spreadRad: report.spreadRad };
      }
      if (session.mode === 'map') {
        const report = map?.report() ?? null;
        return report === null ? null : { count: report.width * report.height, engine: report.engine, spreadRad: null };
      }
      return null;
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
