// What the engine tests read in the page: the app's `window.twolinks` (web/src/test-api.ts,
// restated here so this suite type-checks without the wasm bindings) and the probe's error list
// (serve.ts).
export interface PendulumState {
  readonly t: number;
  readonly thetaA: number;
  readonly thetaB: number;
  readonly omegaA: number;
  readonly omegaB: number;
  readonly energy: number;
}

export interface Vec2 {
  readonly x: number;
  readonly y: number;
}

export interface ScreenPoints {
  readonly pivot: Vec2;
  readonly aEnd: Vec2;
  readonly bEnd: Vec2;
}

export interface TwoLinksTestApi {
  readonly ready: Promise<void>;
  readonly started: Promise<void>;
  readonly backend: 'webgpu' | 'webgl2' | null;
  state(): PendulumState;
  gravity(): Vec2;
  points(): ScreenPoints;
  readonly frames: number;
  trajectory(): number[][];
  map(): {
    width: number;
    height: number;
    t: number;
    flippedFraction: number;
    frame: 'down';
    gravityMode: 'follow' | 'hold';
    level: number;
    square: { leftCss: number; topCss: number; sideCss: number };
  } | null;
  mapPixel(i: number, j: number): Promise<{ thetaA0: number; thetaB0: number; flipTimeSecs: number | null }>;
  chaosByEnergy(): {
    thresholdPerSec: number;
    startsDone: number;
    startsTotal: number;
    points: { energyJ: number; samples: number; chaoticFraction: number; standardError: number }[];
    marks: { minimumJ: number; outerFlipJ: number; innerFlipJ: number; maximumJ: number };
    engine: string;
  } | null;
  section(): {
    energyJ: number;
    energyScaleJ: number;
    done: boolean;
    square: { leftCss: number; topCss: number; sideCss: number };
    orbits: { seed: number[]; lyapunovPerSec: number | null; points: number[][]; energiesJ: number[] }[];
  } | null;
  pendulums(): { count: number; engine: 'gpu' | 'cpu-simd' | 'cpu'; spreadRad: number | null } | null;
  recording(): {
    state: 'idle' | 'recording' | 'finishing';
    secs: number;
    bytes: number;
    simSecs: number;
    api: 'webcodecs' | 'mediarecorder' | null;
    reason: string;
  };
}

declare global {
  interface Window {
    readonly twolinks?: TwoLinksTestApi;
    /** Filled by /__engines/probe.js from before the app's first script. */
    readonly __enginesErrors?: string[];
    /** Set by the harness: how `twolinks.ready` settled ('ready' or 'failed: …'). */
    __enginesReady?: string;
    /** Set by the tilt test: the sample a synthetic sensor keeps sending, and its timer. */
    __enginesMotion?: { x: number; y: number; z: number };
    __enginesMotionTimer?: number | undefined;
    /** Set by the clip test: the last file the page saved. */
    __enginesSaved?: Blob;
  }
}
