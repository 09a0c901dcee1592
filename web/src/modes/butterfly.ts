// The butterfly: K copies of the present pendulum, each started within ε of it, swinging under
// the same gravity as it (tilt and the mouse steer all of them), drawn under it in rainbow
// colours by index with short traces, until chaos pulls them apart. A worker steps them on the
// CPU (wasm, SIMD where the browser has it) up to copiesMaxCpu; beyond that the renderer steps
// and draws them on the GPU (WebGPU compute, f32), up to copiesMaxGpu. The page reads out their spread — the largest
// angle distance from the main pendulum's unperturbed twin, which swings as the main one does
// until a hand holds it — and the finite-time Lyapunov exponent its growth gives.
// Grabbing holds the main pendulum only: the copies swing on.
import { errorMessage } from '../errors';
import type { Session } from '../session';
import type { StatusView } from '../ui/status';
import type { CpuButterflyFrame, EnsembleClient } from '../worker/ensemble-client';
import { constants } from '../wasm/constants';
import type { Pendulum } from '../wasm/pendulum';
import type { Renderer } from '../wasm/renderer';
import type { EnsembleEngine } from './map-engine';
import type { CanvasMode } from './mode';

/** Worker time per update, ms: the copies keep real time where the CPU allows it. */
const BUDGET_MS = 12;
/** The GPU copies' spread is read back this often, ms (four bytes each time). */
const SPREAD_READ_MS = 250;
/**
 * Copies that hold the frame rate under SLOW_FPS for SLOW_SPELL_MS are lowered to what the
 * device draws at TARGET_FPS (the frame's cost taken as proportional to the copies), never
 * below FEWEST_LOWERED; a notice offers to keep the count asked for.
 */
const SLOW_FPS = 10;
const SLOW_SPELL_MS = 2000;
const TARGET_FPS = 20;
const FEWEST_LOWERED = 100;

export interface ButterflyReport {
  readonly count: number;
  readonly engine: EnsembleEngine;
  readonly spreadRad: number;
  readonly ftlePerSec: number | null;
  /** The butterfly's time since its copies started, s. */
  readonly tSecs: number;
}

export interface ButterflySpec {
  readonly copies: number;
  readonly epsilonRad: number;
}

export class ButterflyMode implements CanvasMode {
  readonly name = 'butterfly';
  readonly grabs = true;
  private client: EnsembleClient | null = null;
  private shown = false;
  private run = 0;
  private starting = false;
  private restartDue = false;
  private inFlight = false;
  private latest: CpuButterflyFrame | null = null;
  /** The main pendulum and its time when the copies started. */
  private startedWith: { pendulum: Pendulum; tSecs: number } | null = null;
  private spec: ButterflySpec | null = null;
  private failure: string | null = null;
  /** The copies on the GPU (more than the worker steps), while they run there. */
  private gpu: { spreadRad: number; readPending: boolean; lastReadMs: number } | null = null;
  /** Frames drawn since `sinceMs`, and since when the frame rate has been under SLOW_FPS. */
  private frames = { count: 0, sinceMs: null as number | null, slowSinceMs: null as number | null, fps: 0 };
  /** A count the person chose to keep however slowly it draws. */
  private keptCopies: number | null = null;

  constructor(
    private readonly cpuClient: () => Promise<EnsembleClient>,
    private readonly status: StatusView,
    private readonly renderer: Renderer,
  ) {}

  enter(session: Session): boolean {
    this.shown = true;
    this.restartDue = true;
    this.spec = { copies: session.butterflyCopies, epsilonRad: session.butterflyEpsilonRad };
    return true;
  }

  leave(): void {
    this.shown = false;
    this.run += 1;
    this.latest = null;
    this.startedWith = null;
    this.stopGpu();
  }

  /** Starts the copies over around the main pendulum's present state. */
  restart(): void {
    this.restartDue = true;
  }

  /**
   * New copies and spread: kept if the worker accepts them (the session then remembers them),
   * refused with a notice naming the problem otherwise, and the running copies go on.
   */
  setSpec(session: Session, spec: ButterflySpec): Promise<boolean> {
    return this.startRun(session, spec).then(
      () => {
        session.butterflyCopies = spec.copies;
        session.butterflyEpsilonRad = spec.epsilonRad;
        this.spec = spec;
        return true;
      },
      (error: unknown) => {
        const was = this.spec ?? { copies: session.butterflyCopies, epsilonRad: session.butterflyEpsilonRad };
        this.status.notify(
          `Butterfly refused: ${errorMessage(error)}. Still ${was.copies} copies within ${was.epsilonRad} rad.`,
          'butterfly-refused',
        );
        return false;
      },
    );
  }

  draw(renderer: Renderer, session: Session, nowMs: number): void {
    this.watchFrameRate(session, nowMs);
    const pendulum = session.pendulum;
    const tSecs = pendulum.snapshot().tSecs;
    const started = this.startedWith;
    // A new simulation (preset, settings) or a reset starts the copies over.
    if (started !== null && (started.pendulum !== pendulum || tSecs < started.tSecs)) this.restartDue = true;
    if (this.restartDue && !this.starting && this.spec !== null) {
      this.restartDue = false;
      void this.startRun(session, this.spec).catch((error: unknown) => this.fail(errorMessage(error)));
    }
    const startedAt = this.startedWith;
    if (this.gpu !== null && startedAt !== null && !this.starting) {
      renderer.advanceGpuButterfly(pendulum, tSecs - startedAt.tSecs);
      renderer.drawGpuButterfly(pendulum);
      this.readGpuSpread(nowMs);
      return;
    }
    const latest = this.latest;
    if (latest !== null) renderer.drawButterfly(pendulum, latest.angles.subarray(2));
    else renderer.draw(pendulum);
    if (startedAt !== null && !this.inFlight && !this.starting) this.request(session, tSecs - startedAt.tSecs);
  }

  readout(): string {
    const report = this.report();
    if (report === null) return this.shown ? 'starting…' : '';
    const ftle = report.ftlePerSec === null ? '—' : `${report.ftlePerSec.toFixed(2)} /s`;
    return `${report.count} copies on ${ENGINE_LABELS[report.engine]} · spread ${report.spreadRad.toExponential(2)} rad · λ ${ftle}`;
  }

  report(): ButterflyReport | null {
    const gpu = this.gpu;
    if (gpu !== null && this.spec !== null && this.startedWith !== null) {
      const tSecs = this.renderer.gpuButterflyTimeSecs();
      const { spreadRad } = gpu;
      return {
        count: this.spec.copies,
        engine: 'gpu',
        spreadRad,
        ftlePerSec: tSecs > 0 && spreadRad > 0 ? Math.log(spreadRad / this.spec.epsilonRad) / tSecs : null,
        tSecs,
      };
    }
    const latest = this.latest;
    if (latest === null || this.client === null || this.spec === null) return null;
    return {
      count: this.spec.copies,
      engine: this.client.engine,
      spreadRad: latest.spreadRad,
      ftlePerSec: latest.ftlePerSec,
      tSecs: latest.tSecs,
    };
  }

  /** The frame rate over half-second windows; a slow spell lowers the copies (see SLOW_FPS). */
  private watchFrameRate(session: Session, nowMs: number): void {
    const f = this.frames;
    f.count += 1;
    if (f.sinceMs === null || this.starting || this.startedWith === null) {
      f.sinceMs = nowMs;
      f.count = 0;
      f.slowSinceMs = null;
      return;
    }
    const elapsedMs = nowMs - f.sinceMs;
    if (elapsedMs < 500) return;
    f.fps = (1000 * f.count) / elapsedMs;
    f.sinceMs = nowMs;
    f.count = 0;
    if (f.fps >= SLOW_FPS) {
      f.slowSinceMs = null;
      return;
    }
    f.slowSinceMs ??= nowMs - elapsedMs;
    const spec = this.spec;
    if (spec === null || nowMs - f.slowSinceMs < SLOW_SPELL_MS || spec.copies <= FEWEST_LOWERED || this.keptCopies === spec.copies) return;
    this.lower(session, spec, f.fps);
  }

  /** Fewer copies, for TARGET_FPS; the notice offers to keep the count asked for. */
  private lower(session: Session, asked: ButterflySpec, fps: number): void {
    const copies = Math.max(FEWEST_LOWERED, Math.floor((asked.copies * fps) / TARGET_FPS));
    this.frames.slowSinceMs = null;
    void this.setSpec(session, { ...asked, copies }).then((accepted) => {
      if (!accepted) return;
      this.status.notify(
        `${asked.copies} copies drew ${fps.toFixed(1)} fps here: now ${copies}, for about ${TARGET_FPS} fps.`,
        'butterfly-lowered',
        {
          label: `Keep ${asked.copies}`,
          run: () => {
            this.keptCopies = asked.copies;
            void this.setSpec(session, asked);
          },
        },
      );
    });
  }

  /** The GPU device was lost (recovery.ts): the copies on it are gone; they start again. */
  deviceLost(): void {
    this.gpu = null;
    this.restartDue = true;
  }

  private async startRun(session: Session, spec: ButterflySpec): Promise<void> {
    const c = constants().butterfly;
    if (spec.copies > c.copiesMaxCpu) {
      this.startOnGpu(session, spec);
      return;
    }
    this.starting = true;
    try {
      const client = (this.client ??= await this.cpuClient());
      const pendulum = session.pendulum;
      const snapshot = pendulum.snapshot();
      const gravity = pendulum.gravity();
      await client.startButterfly({
        start: {
          thetaARad: snapshot.thetaARad,
          thetaBRad: snapshot.thetaBRad,
          omegaARadps: snapshot.omegaARadps,
          omegaBRadps: snapshot.omegaBRadps,
        },
        params: { ...pendulum.linkParams(), g_x: gravity.x, g_y: gravity.y },
        copies: spec.copies,
        epsilonRad: spec.epsilonRad,
        dtSecs: constants().butterfly.dtSecs,
      });
      this.run += 1;
      this.latest = null;
      this.failure = null;
      this.stopGpu();
      this.startedWith = { pendulum, tSecs: snapshot.tSecs };
    } finally {
      this.starting = false;
    }
  }

  /** More copies than the worker steps: on the GPU, where the renderer computes (else refused). */
  private startOnGpu(session: Session, spec: ButterflySpec): void {
    const c = constants().butterfly;
    if (!this.renderer.supportsCompute()) {
      throw new Error(
        `more than ${c.copiesMaxCpu} copies need a GPU that computes (WebGPU), and this page draws with WebGL2 (got ${spec.copies})`,
      );
    }
    const pendulum = session.pendulum;
    this.renderer.startGpuButterfly(pendulum, spec.copies, spec.epsilonRad);
    this.run += 1;
    this.latest = null;
    this.failure = null;
    this.gpu = { spreadRad: spec.epsilonRad, readPending: false, lastReadMs: -Infinity };
    this.startedWith = { pendulum, tSecs: pendulum.snapshot().tSecs };
  }

  private stopGpu(): void {
    if (this.gpu === null) return;
    this.gpu = null;
    this.renderer.stopGpuButterfly();
  }

  private readGpuSpread(nowMs: number): void {
    const gpu = this.gpu;
    if (gpu === null || gpu.readPending || nowMs - gpu.lastReadMs < SPREAD_READ_MS) return;
    gpu.readPending = true;
    gpu.lastReadMs = nowMs;
    const run = this.run;
    this.renderer
      .gpuButterflySpread()
      .then((spreadRad) => {
        if (run === this.run) gpu.spreadRad = spreadRad;
      })
      .catch((error: unknown) => this.fail(errorMessage(error)))
      .finally(() => (gpu.readPending = false));
  }

  private request(session: Session, toTSecs: number): void {
    const client = this.client;
    if (client === null) return;
    this.inFlight = true;
    const run = this.run;
    client
      .stepButterfly(toTSecs, session.pendulum.gravity(), BUDGET_MS)
      .then((frame) => {
        if (run === this.run && this.shown) this.latest = frame;
      })
      .catch((error: unknown) => this.fail(errorMessage(error)))
      .finally(() => (this.inFlight = false));
  }

  private fail(message: string): void {
    if (message !== this.failure) this.status.notify(`The butterfly stopped: ${message}`, 'butterfly-error');
    this.failure = message;
  }
}

const ENGINE_LABELS: Record<EnsembleEngine, string> = {
  gpu: 'the GPU',
  'cpu-simd': 'the CPU (SIMD)',
  cpu: 'the CPU',
};
