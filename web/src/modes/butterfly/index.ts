// The butterfly: K copies of the present pendulum, each started within ε of it, swinging under
// the same gravity as it (tilt and the mouse steer all of them), drawn under it in rainbow
// colours by index with short traces, until chaos pulls them apart. A worker steps them on the
// CPU (engine-cpu.ts: wasm, SIMD where the browser has it) up to copiesMaxCpu; beyond that the
// renderer steps and draws them on the GPU (engine-gpu.ts: WebGPU compute, f32), up to
// copiesMaxGpu. The page reads out their spread — the largest
// angle distance from the main pendulum's unperturbed twin, which swings as the main one does
// until a hand holds it — and the finite-time Lyapunov exponent its growth gives.
// Grabbing holds the main pendulum only: the copies swing on. With its panel, one chunk of its
// own, fetched after the first frame (before it only when the page opens on the butterfly).
import { errorMessage } from '../../errors';
import { constants } from '../../wasm/constants';
import type { Pendulum } from '../../wasm/pendulum';
import type { Renderer } from '../../wasm/renderer';
import type { PendulumWorker } from '../../worker/client';
import type { CanvasMode, EngineKind, ModeServices, ModeSession, ModeTestHooks } from '../mode';
import type { ButterflyReport, ButterflySpec } from './engine';
import { WorkerButterfly } from './engine-cpu';
import { GpuButterfly } from './engine-gpu';
import type { ButterflySettings } from './settings';
import { ButterflyPanel } from './panel';
import type { ButterflyWorkerApi } from './worker-api';

type Session = ModeSession<ButterflySettings>;

/**
 * Copies that hold the frame rate under `slowFps` for `slowSpellMs` are lowered to what the
 * device draws at `targetFps` (the frame's cost taken as proportional to the copies), never
 * below FEWEST_LOWERED; a notice offers to keep the count asked for.
 */
interface Lowering {
  readonly slowFps: number;
  readonly slowSpellMs: number;
  readonly targetFps: number;
}
const LOWERING: Lowering = { slowFps: 10, slowSpellMs: 2000, targetFps: 20 };
const FEWEST_LOWERED = 100;

/**
 * The lowering's thresholds, with those a test sets (`window.twolinksButterflyLowering`, before
 * the page's scripts run) in place of the defaults, so that a test of it does not hang on the
 * machine's speed: `slowFps: 1e9` finds every device slow, `slowFps: 0` none.
 */
function lowering(): Lowering {
  const given: unknown = (window as Window & { twolinksButterflyLowering?: unknown }).twolinksButterflyLowering;
  if (typeof given !== 'object' || given === null) return LOWERING;
  const field = (name: keyof Lowering): number => {
    const value: unknown = (given as Record<string, unknown>)[name];
    return typeof value === 'number' && Number.isFinite(value) && value >= 0 ? value : LOWERING[name];
  };
  return { slowFps: field('slowFps'), slowSpellMs: field('slowSpellMs'), targetFps: Math.max(1, field('targetFps')) };
}

/** The butterfly with its panel. */
export function start(services: ModeServices<ButterflySettings>): ButterflyMode {
  return new ButterflyMode(services, () => services.pendulumWorker());
}

export class ButterflyMode implements CanvasMode<ButterflySettings> {
  get name(): string {
    return this.services.name;
  }
  readonly grabs = true;
  readonly hud = true;
  readonly test: ModeTestHooks = {
    pendulums: () => {
      const report = this.report();
      return report === null ? null : { count: report.count, engine: report.engine, spreadRad: report.spreadRad };
    },
  };
  /** The copies in the worker (up to copiesMaxCpu), once a run has started there. */
  private cpu: WorkerButterfly | null = null;
  /** The copies on the GPU (more than the worker steps), while they run there. */
  private gpu: GpuButterfly | null = null;
  private readonly renderer: Renderer;
  private readonly panel: ButterflyPanel;
  private shown = false;
  private starting = false;
  private restartDue = false;
  /** The main pendulum and its time when the copies started. */
  private startedWith: { pendulum: Pendulum; tSecs: number } | null = null;
  private spec: ButterflySpec | null = null;
  private failure: string | null = null;
  /** When copies are lowered (the defaults, or a test's). */
  private readonly lowering = lowering();
  /** Frames drawn since `sinceMs`, and since when the frame rate has been under `lowering.slowFps`. */
  private frames = { count: 0, sinceMs: null as number | null, slowSinceMs: null as number | null, fps: 0 };
  /** A count the person chose to keep however slowly it draws. */
  private keptCopies: number | null = null;
  /** What the person asked for, while the page runs fewer copies (lowered, maybe more than once). */
  private loweredFrom: ButterflySpec | null = null;

  constructor(
    private readonly services: ModeServices<ButterflySettings>,
    private readonly cpuClient: () => Promise<PendulumWorker>,
  ) {
    this.renderer = services.renderer;
    this.panel = new ButterflyPanel({
      spec: (copies, epsilonRad) => services.act((session) => this.askSpec(session, { copies, epsilonRad })),
      restart: () => services.act(() => this.restart()),
    });
  }

  sync(session: Session, shown: boolean): void {
    this.panel.sync(session.modeSettings, shown, this.readout());
  }

  /** New copies and spread from the panel: a refused field is marked there. */
  private askSpec(session: Session, spec: ButterflySpec): void {
    this.loweredFrom = null;
    const copiesBefore = session.modeSettings.butterflyCopies;
    void this.setSpec(session, spec).then((accepted) => {
      if (!accepted) this.panel.refused(spec.copies !== copiesBefore ? 'copies' : 'epsilon');
    });
  }

  enter(session: Session): boolean {
    this.shown = true;
    this.restartDue = true;
    this.spec = { copies: session.modeSettings.butterflyCopies, epsilonRad: session.modeSettings.butterflyEpsilonRad };
    return true;
  }

  leave(): void {
    this.shown = false;
    this.cpu?.stop();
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
        session.modeSettings.butterflyCopies = spec.copies;
        session.modeSettings.butterflyEpsilonRad = spec.epsilonRad;
        this.spec = spec;
        return true;
      },
      (error: unknown) => {
        const was = this.spec ?? { copies: session.modeSettings.butterflyCopies, epsilonRad: session.modeSettings.butterflyEpsilonRad };
        this.services.notify(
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
      this.gpu.frame(pendulum, tSecs - startedAt.tSecs, nowMs);
      return;
    }
    const cpu = this.cpu;
    if (cpu === null) renderer.draw(pendulum);
    else cpu.draw(renderer, pendulum);
    if (cpu !== null && startedAt !== null && !this.starting) cpu.request(pendulum, tSecs - startedAt.tSecs);
  }

  readout(): string {
    const report = this.report();
    if (report === null) return this.shown ? 'starting…' : '';
    const ftle = report.ftlePerSec === null ? '—' : `${report.ftlePerSec.toFixed(2)} /s`;
    return `${report.count} copies on ${ENGINE_LABELS[report.engine]} · spread ${report.spreadRad.toExponential(2)} rad · λ ${ftle}`;
  }

  report(): ButterflyReport | null {
    if (this.spec === null) return null;
    if (this.gpu !== null && this.startedWith !== null) return this.gpu.report();
    return this.cpu?.report(this.spec) ?? null;
  }

  /** The frame rate over half-second windows; a slow spell lowers the copies (see LOWERING). */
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
    if (f.fps >= this.lowering.slowFps) {
      f.slowSinceMs = null;
      return;
    }
    f.slowSinceMs ??= nowMs - elapsedMs;
    const spec = this.spec;
    if (
      spec === null ||
      nowMs - f.slowSinceMs < this.lowering.slowSpellMs ||
      spec.copies <= FEWEST_LOWERED ||
      this.keptCopies === spec.copies
    )
      return;
    this.lower(session, spec, f.fps);
  }

  /**
   * Fewer copies, for `lowering.targetFps`; the notice offers to keep the count the person asked for, also
   * when copies already lowered are lowered again.
   */
  private lower(session: Session, running: ButterflySpec, fps: number): void {
    const copies = Math.max(FEWEST_LOWERED, Math.floor((running.copies * fps) / this.lowering.targetFps));
    const asked = this.loweredFrom ?? running;
    this.frames.slowSinceMs = null;
    void this.setSpec(session, { ...running, copies }).then((accepted) => {
      if (!accepted) return;
      this.loweredFrom = asked;
      this.services.notify(
        `${running.copies} copies drew ${fps.toFixed(1)} fps here: now ${copies}, for about ${this.lowering.targetFps} fps.`,
        'butterfly-lowered',
        {
          label: `Keep ${asked.copies}`,
          run: () => {
            this.keptCopies = asked.copies;
            this.loweredFrom = null;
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
    const pendulum = session.pendulum;
    if (spec.copies > constants().butterfly.copiesMaxCpu) {
      // More copies than the worker steps: on the GPU, where the renderer computes (else refused).
      // A refusal keeps the copies that run; new ones replace them.
      const gpu = new GpuButterfly(this.renderer, pendulum, spec, (message) => this.fail(message));
      this.gpu?.stop();
      this.gpu = gpu;
      this.cpu?.stop();
      this.began(pendulum);
      return;
    }
    this.starting = true;
    try {
      const cpu = (this.cpu ??= new WorkerButterfly((await this.cpuClient()).forMode<ButterflyWorkerApi>(this.services.name), (message) =>
        this.fail(message),
      ));
      const tSecs = pendulum.snapshot().tSecs;
      await cpu.start(pendulum, spec);
      this.stopGpu();
      this.began(pendulum, tSecs);
    } finally {
      this.starting = false;
    }
  }

  /** A run began around `pendulum` at its time `tSecs`. */
  private began(pendulum: Pendulum, tSecs = pendulum.snapshot().tSecs): void {
    this.failure = null;
    this.startedWith = { pendulum, tSecs };
  }

  private stopGpu(): void {
    if (this.gpu === null) return;
    this.gpu.stop();
    this.gpu = null;
  }

  private fail(message: string): void {
    if (message !== this.failure) this.services.notify(`The butterfly stopped: ${message}`, 'butterfly-error');
    this.failure = message;
  }
}

const ENGINE_LABELS: Record<EngineKind, string> = {
  gpu: 'the GPU',
  'cpu-simd': 'the CPU (SIMD)',
  cpu: 'the CPU',
};
