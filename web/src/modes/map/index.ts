// The chaos map: one pendulum per pixel, started at rest over a window of start angles measured
// from down (all of [−π, π]² until zoomed, the rest pose in the middle), coloured by the time
// to its first flip (or by its present angles). WebGPU computes it where the renderer has
// compute; otherwise a worker on the CPU does.
//
// Gravity: while gravity follows the tilt, each change acts on every pixel's pendulum, as on
// the live pendulum, so a hand's wobble is just a small push and the map keeps growing, while a
// deliberate tilt reshapes it. Nothing restarts the map by itself; "Restart map" starts every
// pixel at rest from the present down. "Hold" keeps the map's gravity while the phone moves,
// and only a map started under it skips the pixels the energy bound proves can never flip (a
// turn of gravity does work on every pendulum, so the bound needs a constant gravity).
//
// Pointer: a click (a press that hardly moves) opens that pixel's start in the live view; a
// drag pans, the wheel and a pinch zoom, down to where f32 stops telling the starts apart.
//
// With its panel, one chunk of its own, fetched after the first frame (before it only when the
// page opens on the map).
import type { PointerSample } from '../../input/pointer';
import type { Pendulum } from '../../wasm/pendulum';
import type { PendulumWorker } from '../../worker/client';
import { constants, type ParamsObject } from '../../wasm/constants';
import {
  FULL_WINDOW,
  cellStart,
  downRad,
  mapStepSecs,
  viewOfWindow,
  windowOfView,
  windowResolves,
  type MapGravityMode,
  type MapQuantity,
  type MapWindow,
} from '../../wasm/map-grid';
import type { MapColouring, Renderer } from '../../wasm/renderer';
import { errorMessage } from '../../errors';
import type { CanvasMode, EngineKind, ModeServices, ModeSession } from '../mode';
import type { MapEngine, MapRunSpec } from './engine';
import { GpuMapEngine } from './engine-gpu';
import { WorkerMapEngine } from './engine-worker';
import { exportMapCsv, exportMapPng, mapAxes } from './export';
import { MapGestures } from './gestures';
import { MapInset } from './inset';
import { MapLegend } from './legend';
import { decideLevel, firstLevel, PaceMeter } from './levels';
import { MapPanel } from './panel';
import { mapReadout } from './readout';
import { mapSizeProblem, type MapSettings } from './settings';
import type { MapPixelReport, MapReport, MapTestHooks, MapValues } from './test-api';
import { anglesAt, cellAt, pannedWindow, sameWindow, zoomedWindow } from './window-math';
import type { MapWorkerApi } from './worker-api';

type Session = ModeSession<MapSettings>;

/** A zoom or pan starts its new map once it has rested this long, ms. */
const SETTLE_MS = 200;
/** The pointer rests this long over a pixel before its inset starts (a desktop's hover), ms. */
const HOVER_REST_MS = 120;
/** Map time may fall this far behind real time before the rest is dropped, s. */
const MAX_LAG_SECS = 0.25;
/** Zoom per wheel notch (100 px of deltaY). */
const WHEEL_ZOOM_PER_NOTCH = 1.25;
/** Map time at which the fault 'gpu-lost' takes the device, s. */
const LOSE_DEVICE_AT_SECS = 0.5;

/** A level's last picture, shown while the next level's map catches up to its time. */
interface FrozenLevel {
  readonly size: number;
  readonly rgba: Uint8Array;
  readonly flipTimes: Float32Array;
  readonly tSecs: number;
  readonly flippedFraction: number;
  /** A Lyapunov map's λ_T per cell at that time, s⁻¹; null for a flip map. */
  readonly lyapunovPerSec: Float32Array | null;
  drawn: boolean;
}

/** The map with its panel. */
export function start(services: ModeServices<MapSettings>): MapMode {
  return new MapMode(services, () => services.pendulumWorker());
}

export class MapMode implements CanvasMode<MapSettings> {
  get name(): string {
    return this.services.name;
  }
  readonly grabs = false;
  readonly hud = true;
  readonly test: MapTestHooks = {
    pendulums: () => {
      const report = this.report();
      return report === null ? null : { count: report.width * report.height, engine: report.engine, spreadRad: null };
    },
    report: () => this.report(),
    pixel: (i, j) => this.pixel(i, j),
    values: () => this.values(),
  };
  colouring: MapColouring = 'flip';
  private engine: MapEngine | null = null;
  private gpuRefused: string | null = null;
  private window: MapWindow = FULL_WINDOW;
  /** Cells a side of the running engine's map (the level being computed). */
  private size = 0;
  /** The size asked for (the link or the field); 0: the largest this device keeps at pace. */
  private requestedSize = 0;
  /** The size this device was found to keep at pace (a map with no size asked for), once known. */
  private decidedSize: number | null = null;
  /** The coarser level shown while the running one catches up, or null. */
  private frozen: FrozenLevel | null = null;
  /** A level's picture is being read back to give way to the next. */
  private promoting = false;
  /** Wall time the running level started, ms. */
  private levelStartMs = 0;
  /** The window is deeper than f32 tells apart: the CPU computes it in f64. */
  private deeperThanF32 = false;
  private shown = false;
  /** The down the running map's grid is measured from, rad, and its gravity mode. */
  private runDownRad = -Math.PI / 2;
  private runGravityMode: MapGravityMode = 'follow';
  /** What the running map measures. */
  private runQuantity: MapQuantity = 'flip';
  /** The gravity last given to a map that follows the tilt. */
  private sentGravity: { x: number; y: number } | null = null;
  /** Whether the running map is given the tilt's gravity now. */
  private gravityFollowed = true;
  /** The link constants the running map was started with, and which pendulum at which revision
   * last had them (so they are read again only when something may have changed). */
  private runModel: { key: string; pendulum: Pendulum; linksRevision: number } | null = null;
  private restartDue = false;
  private settleUntilMs: number | null = null;
  private starting = false;
  /** Where map time should be now: it follows real time (× the time rate) from the map's start. */
  private targetSecs: number | null = null;
  private lastFrameMs: number | null = null;
  private frameIntervalMs = 16;
  /** The pace of the running level's map time, map s per wall s. */
  private readonly pace = new PaceMeter();
  private readonly gestures = new MapGestures();
  private depthNoticeShown = false;
  private readonly legend: MapLegend;
  private readonly inset: MapInset;
  /** Where a mouse rests over the map (no button down), and since when; null: not over it. */
  private hover: { xCss: number; yCss: number; sinceMs: number } | null = null;
  /** The link constants and gravity the running map started under (the inset replays them). */
  private runParams: ParamsObject | null = null;

  private readonly panel: MapPanel;

  constructor(
    private readonly services: ModeServices<MapSettings>,
    /** The worker, started on first use (the CPU path). */
    private readonly cpuClient: () => Promise<PendulumWorker>,
  ) {
    const { canvas } = services;
    this.legend = new MapLegend(canvas);
    this.inset = new MapInset(canvas.parentElement ?? document.body);
    this.panel = new MapPanel({
      size: (size) => services.act((session) => this.setSize(session, size)),
      colouring: (colouring) => services.act((session) => this.setColouring(session, colouring)),
      gravity: (mode) => services.act((session) => (session.modeSettings.mapGravity = mode)),
      restart: () => services.act(() => this.restart()),
      zoomOut: () => services.act(() => this.zoomOut()),
      export: (format) => services.act(() => this.export(format)),
      section: () => {
        if (this.pickedEnergyJ !== null) services.showMode('section', { energy: this.pickedEnergyJ });
      },
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!this.shown || event.pointerType !== 'mouse' || event.buttons !== 0) return;
      const rect = canvas.getBoundingClientRect();
      this.hover = { xCss: event.clientX - rect.left, yCss: event.clientY - rect.top, sinceMs: performance.now() };
    });
    canvas.addEventListener('pointerleave', () => {
      this.hover = null;
      this.inset.hide();
    });
    canvas.addEventListener(
      'wheel',
      (event) => {
        if (!this.shown) return;
        event.preventDefault();
        const rect = canvas.getBoundingClientRect();
        const factor = WHEEL_ZOOM_PER_NOTCH ** (event.deltaY / 100);
        this.zoomAt(event.clientX - rect.left, event.clientY - rect.top, factor, performance.now());
      },
      { passive: false },
    );
  }

  enter(session: Session): boolean {
    this.shown = true;
    this.restartDue = true;
    this.requestedSize = session.modeSettings.mapSize ?? 0;
    this.session = session;
    this.window = session.modeSettings.mapWindow === null ? FULL_WINDOW : windowOfView(session.modeSettings.mapWindow);
    this.colouring = colouringFor(session.modeSettings.mapQuantity, this.colouring);
    return true;
  }

  /**
   * "Colour by": λ_T is a map of its own quantity (the tangent is stepped beside each state), so
   * choosing it, or the flip time after it, starts the map over; the angles show either.
   */
  private setColouring(session: Session, colouring: MapColouring): void {
    const quantity: MapQuantity = colouring === 'lyapunov' ? 'lyapunov' : colouring === 'flip' ? 'flip' : session.modeSettings.mapQuantity;
    this.colouring = colouring;
    if (quantity !== session.modeSettings.mapQuantity) {
      session.modeSettings.mapQuantity = quantity;
      this.restartDue = true;
    }
  }

  /** The session the map last entered with: the link carries its window. */
  private session: Session | null = null;

  leave(): void {
    this.shown = false;
    this.legend.hide();
    this.inset.hide();
    this.hover = null;
    this.engine?.stop();
    this.gestures.clear();
  }

  sync(session: Session, shown: boolean): void {
    this.panel.sync(session.modeSettings, shown, this.sizeInUse(), this.colouring, this.readout());
    this.panel.offerSection(this.pickedEnergyJ);
  }

  /** A map size from the panel: kept if Rust's limits allow it (the map starts over), else refused by name. */
  private setSize(session: Session, size: number): void {
    const problem = mapSizeProblem(size);
    if (problem !== null) {
      const inUse = this.sizeInUse() ?? session.modeSettings.mapSize;
      this.services.notify(`Map size refused: it ${problem}.${inUse === null ? '' : ` Still ${inUse}.`}`, 'map-size-refused');
      this.panel.refused();
      return;
    }
    session.modeSettings.mapSize = size;
    this.restart(size);
  }

  /** Starts the map over now (the restart button), with `size` cells a side if given. */
  restart(size?: number): void {
    if (size !== undefined) this.requestedSize = size;
    this.restartDue = true;
  }

  /** Saves the map as shown (a PNG with its legend) or its flip times (a CSV); says when done. */
  export(format: 'png' | 'csv'): void {
    const engine = this.engine;
    if (engine === null || this.starting || this.session === null) {
      this.services.notify('The map is not running yet: nothing to save.', 'map-export-failed');
      return;
    }
    const shown = {
      engine,
      size: this.size,
      window: this.window,
      downRad: this.runDownRad,
      colouring: this.colouring,
      tauSecs: this.session.pendulum.swingTimeSecs(),
      quantity: this.runQuantity,
    };
    (format === 'png' ? exportMapPng(shown) : exportMapCsv(shown))
      .then(() => this.services.notify(`Map saved as ${format.toUpperCase()}.`, 'map-saved'))
      .catch((error: unknown) => this.services.notify(`The map could not be saved: ${errorMessage(error)}`, 'map-export-failed'));
  }

  /** Back to every start, [−π, π]². */
  zoomOut(): void {
    this.setWindowNow(FULL_WINDOW);
    this.restartDue = true;
  }

  /** The window from now on, kept in the session for the link (null there for the full one). */
  private setWindowNow(window: MapWindow): void {
    this.window = window;
    if (this.session !== null) this.session.modeSettings.mapWindow = window === FULL_WINDOW ? null : viewOfWindow(window);
  }

  draw(renderer: Renderer, session: Session, nowMs: number): void {
    if (this.lastFrameMs !== null) this.frameIntervalMs = nowMs - this.lastFrameMs;
    this.lastFrameMs = nowMs;
    this.watchModel(session);
    // A map started under "hold" skipped the pixels its bound ruled out: following the tilt
    // needs every pixel, so it starts over.
    if (session.modeSettings.mapGravity === 'follow' && this.runGravityMode === 'hold' && this.engine !== null) this.restartDue = true;
    // A link or a reset asked for the other quantity: a map of it, coloured by it.
    if (session.modeSettings.mapQuantity !== this.runQuantity && this.engine !== null && !this.starting) {
      this.colouring = colouringFor(session.modeSettings.mapQuantity, this.colouring);
      this.restartDue = true;
    }
    if (this.settleUntilMs !== null && nowMs >= this.settleUntilMs) {
      this.settleUntilMs = null;
      this.restartDue = true;
    }
    if (this.restartDue && !this.starting) this.start(session);
    const engine = this.engine;
    if (engine === null || this.targetSecs === null) {
      renderer.drawPicture(1, BLACK);
      return;
    }
    this.gravityFollowed = session.modeSettings.mapGravity === 'follow' && this.runGravityMode === 'follow';
    if (this.gravityFollowed) this.followGravity(engine, session);
    const wallDtSecs = Math.min(this.frameIntervalMs, 250) / 1000;
    if (!session.paused) {
      // A device that cannot keep up owes at most MAX_LAG_SECS: it runs as fast as it can, not
      // in bursts after a pause or a slow spell. A level on its way to a finer one runs as fast
      // as it can (that measures the device, and catches up to the level shown).
      const realTime = this.targetSecs + wallDtSecs * session.timeRate;
      this.targetSecs = this.refining() ? engine.tSecs + MAX_LAG_SECS : Math.min(realTime, engine.tSecs + MAX_LAG_SECS);
    }
    const frozen = this.frozen;
    engine.frame(renderer, this.targetSecs, this.colouring, nowMs, frozen === null);
    if (frozen !== null) {
      if (frozen.drawn) renderer.redrawPicture();
      else renderer.drawPicture(frozen.size, frozen.rgba);
      frozen.drawn = true;
      // The finer level is shown once it has caught up with the coarser one's time.
      if (engine.tSecs >= frozen.tSecs) {
        this.frozen = null;
        if (!this.refining()) this.targetSecs = engine.tSecs;
      }
    } else if (this.refining()) this.considerPromotion(engine, nowMs);
    this.showInset(renderer, nowMs);
    this.inset.frame(wallDtSecs);
    const canvas = this.services.canvas;
    this.legend.show({
      square: renderer.mapSquare(),
      window: this.window,
      colouring: this.colouring,
      tauSecs: session.pendulum.swingTimeSecs(),
      ...(this.runQuantity === 'lyapunov' ? { lyapunov: { topPerSec: engine.lyapunovTopPerSec, tSecs: engine.tSecs } } : {}),
      cssWidth: canvas.clientWidth,
      cssHeight: canvas.clientHeight,
      dpr: window.devicePixelRatio || 1,
    });
    this.pace.add(engine.tSecs, nowMs);
    // The test of recovery: the device goes as a driver reset would take it, mid-map.
    if (engine.kind === 'gpu' && engine.tSecs >= LOSE_DEVICE_AT_SECS && this.services.faultInjected('gpu-lost')) renderer.loseDevice();
  }

  /**
   * The GPU device was lost (recovery.ts makes a new one): what the GPU computed is gone, and
   * the CPU computes the map from now on, since a GPU lost once may be lost again.
   */
  deviceLost(why: string): void {
    this.gpuRefused = why;
    this.engine?.stop();
    this.engine = null;
    this.targetSecs = null;
    this.restartDue = true;
  }

  readout(): string {
    const report = this.report();
    if (report === null) return this.gpuRefused === null ? 'starting…' : 'starting on the CPU…';
    return mapReadout(report, {
      runningSize: this.size,
      catchingUp: this.frozen !== null,
      finalSize: this.finalSize(),
      sizeAsked: this.requestedSize > 0,
      zoom: (2 * Math.PI) / (this.window.phiAMaxRad - this.window.phiAMinRad),
      f64: this.deeperThanF32,
    });
  }

  /** The running map's numbers; null before it has started. */
  report(): MapReport | null {
    const engine = this.engine;
    const frozen = this.frozen;
    // A finer level starting behind a coarser one shown: the coarser one's numbers.
    if (engine === null || (this.starting && frozen === null) || this.targetSecs === null) return null;
    const size = this.finalSize() ?? this.size;
    return {
      width: size,
      height: size,
      t: frozen?.tSecs ?? engine.tSecs,
      flippedFraction: frozen?.flippedFraction ?? engine.flippedCount / (this.size * this.size),
      engine: engine.kind,
      rate: this.pace.pace,
      frame: 'down',
      gravityMode: this.gravityFollowed ? 'follow' : 'hold',
      level: frozen?.size ?? this.size,
      window: viewOfWindow(this.window),
      square: (({ leftCss, topCss, sideCss }) => ({ leftCss, topCss, sideCss }))(this.services.renderer.mapSquare()),
      quantity: this.runQuantity,
    };
  }

  /** Gives a map that follows the tilt the gravity now, when it changed. */
  private followGravity(engine: MapEngine, session: Session): void {
    const gravity = session.pendulum.gravity();
    const sent = this.sentGravity;
    if (sent !== null && sent.x === gravity.x && sent.y === gravity.y) return;
    engine.setGravity(gravity);
    this.sentGravity = { x: gravity.x, y: gravity.y };
  }

  /** Pixel (i, j) of the picture shown (its level's grid): its start and its first flip so far. */
  async pixel(i: number, j: number): Promise<MapPixelReport> {
    const engine = this.engine;
    // While a finer level starts, the coarser one's picture shows: it is what is read.
    if (engine === null || (this.starting && this.frozen === null)) throw new Error('the map is not running');
    const frozen = this.frozen;
    const size = frozen?.size ?? this.size;
    if (!Number.isInteger(i) || !Number.isInteger(j) || i < 0 || j < 0 || i >= size || j >= size) {
      throw new Error(`pixel (${i}, ${j}) is outside the ${size} × ${size} map`);
    }
    const start = cellStart(size, this.window, this.runDownRad, i, j);
    if (frozen !== null) {
      const t = frozen.flipTimes[j * size + i] ?? Number.NaN;
      const lambda = frozen.lyapunovPerSec?.[j * size + i] ?? Number.NaN;
      return { ...start, flipTimeSecs: Number.isNaN(t) || t < 0 ? null : t, lyapunovPerSec: Number.isNaN(lambda) ? null : lambda };
    }
    const [flipTimeSecs, lyapunovPerSec] = await Promise.all([
      engine.pixelFlipSecs(i, j),
      this.runQuantity === 'lyapunov' ? engine.pixelLyapunovPerSec(i, j) : Promise.resolve(null),
    ]);
    return { ...start, flipTimeSecs, lyapunovPerSec };
  }

  /** Every pixel of the picture shown (its level's grid), with the grid's axes. */
  async values(): Promise<MapValues> {
    const engine = this.engine;
    // While a finer level starts, the coarser one's picture shows: it is what is read.
    if (engine === null || (this.starting && this.frozen === null)) throw new Error('the map is not running');
    const frozen = this.frozen;
    const size = frozen?.size ?? this.size;
    const quantity = this.runQuantity;
    // The time of the read-back below: the engine steps on only in later frames.
    const tSecs = frozen?.tSecs ?? engine.tSecs;
    const [flipTimes, lyapunovPerSec] =
      frozen !== null
        ? [frozen.flipTimes, frozen.lyapunovPerSec]
        : await Promise.all([engine.flipTimes(), quantity === 'lyapunov' ? engine.lyapunovExponents() : Promise.resolve(null)]);
    return { size, tSecs, quantity, ...mapAxes(size, this.window, this.runDownRad), downRad: this.runDownRad, flipTimes, lyapunovPerSec };
  }

  /** The map's cells a side (the size it refines to, once known), or null before one runs. */
  sizeInUse(): number | null {
    return this.size > 0 && this.engine !== null ? (this.finalSize() ?? this.size) : null;
  }

  /** Cells a side of the picture shown now. */
  private shownSize(): number {
    return this.frozen?.size ?? this.size;
  }

  /** The size the map ends at: the one asked for, or the one this device was found to keep; null while unknown. */
  private finalSize(): number | null {
    return this.requestedSize > 0 ? this.requestedSize : this.decidedSize;
  }

  /** Whether the running level will give way to a finer one (or is still being measured). */
  private refining(): boolean {
    const final = this.finalSize();
    return final === null || this.size < final || this.frozen !== null;
  }

  /** Once the running level is ready and measured: refine it, or settle on it (a size not asked for). */
  private considerPromotion(engine: MapEngine, nowMs: number): void {
    const session = this.session;
    if (this.promoting || this.starting || session === null) return;
    const decision = decideLevel({
      size: this.size,
      requested: this.requestedSize,
      ceiling: this.autoCeiling(engine),
      quantity: this.runQuantity,
      tSecs: engine.tSecs,
      ageMs: nowMs - this.levelStartMs,
      pace: this.pace.pace,
    });
    if (decision.kind === 'wait') return;
    if (decision.kind === 'settle') {
      // This device's size: the map follows real time from here.
      this.decidedSize = this.size;
      this.targetSecs = engine.tSecs;
      return;
    }
    const next = decision.size;
    this.promoting = true;
    const tSecs = engine.tSecs;
    const flippedFraction = engine.flippedCount / (this.size * this.size);
    const size = this.size;
    const lyapunov = this.runQuantity === 'lyapunov';
    Promise.all([engine.picture(this.colouring), engine.flipTimes(), lyapunov ? engine.lyapunovExponents() : Promise.resolve(null)])
      .then(([rgba, flipTimes, lyapunovPerSec]) => {
        if (engine !== this.engine || this.size !== size || this.restartDue) return;
        this.frozen = { size, rgba, flipTimes, tSecs, flippedFraction, lyapunovPerSec, drawn: false };
        this.startLevel(session, next);
      })
      .catch((error: unknown) => {
        // No picture to hold: settle on this level rather than show an empty one.
        this.decidedSize = this.size;
        this.services.notify(`The map stays at ${size}²: ${errorMessage(error)}`, 'map-error');
      })
      .finally(() => (this.promoting = false));
  }

  /** The largest map the page picks by itself on this engine (Rust's defaults). */
  private autoCeiling(engine: MapEngine): number {
    const c = constants().map;
    return engine.kind === 'gpu' ? c.sizeGpuDefault : c.sizeCpuDefault;
  }

  /** The engine of the running map, or null. */
  engineKind(): EngineKind | null {
    return this.engine?.kind ?? null;
  }

  takePointer(samples: readonly PointerSample[], renderer: Renderer, _session: Session, nowMs: number): void {
    for (const action of this.gestures.take(samples, nowMs)) {
      switch (action.kind) {
        case 'press':
          this.hover = null;
          break;
        case 'click':
          this.pick(action.xCss, action.yCss, renderer);
          break;
        case 'pan':
          this.pan(action.dxCss, action.dyCss, renderer, nowMs);
          break;
        case 'zoom':
          this.zoomAt(action.xCss, action.yCss, action.factor, nowMs);
          break;
        case 'longPressEnded':
          this.inset.hide();
          break;
      }
    }
  }

  /** The inset for a resting mouse, or for a finger held still (a long press). */
  private showInset(renderer: Renderer, nowMs: number): void {
    let at: { xCss: number; yCss: number } | null = null;
    if (this.gestures.pressing) {
      at = this.gestures.longPress(nowMs);
    } else if (this.hover !== null && nowMs - this.hover.sinceMs >= HOVER_REST_MS) at = this.hover;
    if (at === null) return;
    const cell = this.cellAt(at.xCss, at.yCss, renderer);
    const params = this.runParams;
    if (cell === null || params === null) {
      this.inset.hide();
      return;
    }
    if (this.inset.shows(cell.i, cell.j) || this.insetPending) return;
    this.insetPending = true;
    const { xCss, yCss } = at;
    const down = this.runDownRad;
    this.pixel(cell.i, cell.j)
      .then((pixel) => {
        const canvas = this.services.canvas;
        this.inset.show(
          // The grid's absolute start, less the down it is measured from.
          { ...pixel, i: cell.i, j: cell.j, phiA0: pixel.thetaA0 - down, phiB0: pixel.thetaB0 - down, params },
          xCss,
          yCss,
          canvas.clientWidth,
          canvas.clientHeight,
        );
        this.pickedEnergyJ = this.inset.startEnergyJ();
      })
      .catch(() => this.inset.hide())
      .finally(() => (this.insetPending = false));
  }

  /** A pixel's start and flip are being read for the inset. */
  private insetPending = false;
  /** The energy of the start last shown in the inset, J: a section can be taken at it. */
  private pickedEnergyJ: number | null = null;

  private pick(xCss: number, yCss: number, renderer: Renderer): void {
    const cell = this.cellAt(xCss, yCss, renderer);
    if (cell === null) return;
    const start = cellStart(this.shownSize(), this.window, this.runDownRad, cell.i, cell.j);
    this.services.openStart(start.thetaA0, start.thetaB0);
  }

  /** The cell under a point of the canvas (CSS px), or null outside the map. */
  private cellAt(xCss: number, yCss: number, renderer: Renderer): { i: number; j: number } | null {
    return cellAt(renderer.mapSquare(), this.shownSize(), xCss, yCss);
  }

  private pan(dxCss: number, dyCss: number, renderer: Renderer, nowMs: number): void {
    this.setWindow(pannedWindow(this.window, dxCss, dyCss, renderer.mapSquare().sideCss), nowMs);
  }

  /** Scales the window by `factor` (< 1 zooms in) about the point under (x, y). */
  private zoomAt(xCss: number, yCss: number, factor: number, nowMs: number): void {
    if (!Number.isFinite(factor) || factor <= 0 || this.size === 0) return;
    const at = anglesAt(this.services.renderer.mapSquare(), this.window, xCss, yCss);
    this.setWindow(zoomedWindow(this.window, at, factor), nowMs);
  }

  private setWindow(next: MapWindow, nowMs: number): void {
    // A wheel-out at the full view changes nothing: no new map for it.
    if (sameWindow(next, this.window)) return;
    // Past f32's resolution the CPU computes the window in f64, down to f64's.
    if (!windowResolves(this.size, next, this.runDownRad, 64)) {
      if (!this.depthNoticeShown) {
        const cellRad = (this.window.phiAMaxRad - this.window.phiAMinRad) / this.size;
        this.services.notify(
          `The map is as deep as f64 tells its starts apart (cells of ${cellRad.toExponential(1)} rad): zoom out to go on.`,
          'map-depth',
        );
      }
      this.depthNoticeShown = true;
      return;
    }
    this.depthNoticeShown = false;
    this.setWindowNow(next);
    this.settleUntilMs = nowMs + SETTLE_MS;
  }

  /** New link constants make another pendulum: its map starts over. */
  private watchModel(session: Session): void {
    const { pendulum } = session;
    const model = this.runModel;
    if (model !== null && (model.pendulum !== pendulum || model.linksRevision !== pendulum.linksRevision)) {
      if (JSON.stringify(pendulum.linkParams()) !== model.key) this.restartDue = true;
      this.runModel = { ...model, pendulum, linksRevision: pendulum.linksRevision };
    }
  }

  /** Starts the map over: its first level, coarse if it is to refine. */
  private start(session: Session): void {
    this.restartDue = false;
    this.decidedSize = null;
    this.frozen = null;
    this.startLevel(session, firstLevel(this.requestedSize));
  }

  /** Starts a map of `size` cells a side under the pendulum's model and gravity now, on the GPU if it can. */
  private startLevel(session: Session, size: number): void {
    const pendulum = session.pendulum;
    const gravity = pendulum.gravity();
    this.runDownRad = downRad(gravity);
    this.runGravityMode = session.modeSettings.mapGravity;
    this.runQuantity = session.modeSettings.mapQuantity;
    this.sentGravity = gravity;
    this.runModel = { key: JSON.stringify(pendulum.linkParams()), pendulum, linksRevision: pendulum.linksRevision };
    const params = { ...pendulum.linkParams(), g_x: gravity.x, g_y: gravity.y };
    this.runParams = params;
    const c = constants().map;
    const window = windowResolves(size, this.window, this.runDownRad, 64) ? this.window : FULL_WINDOW;
    // A window deeper than f32 resolves is the CPU's (f64), even where the GPU computes.
    this.deeperThanF32 = !windowResolves(size, window, this.runDownRad, 32);
    const useGpu = this.gpuRefused === null && this.services.renderer.supportsCompute() && !this.deeperThanF32;
    const run = {
      size,
      window,
      pendulum,
      params,
      dtSecs: mapStepSecs(params),
      tMaxSecs: c.tMaxSecs,
      gravity: session.modeSettings.mapGravity,
      quantity: this.runQuantity,
    };
    this.setWindowNow(run.window);
    if (useGpu) {
      try {
        if (this.services.faultInjected('gpu-map')) throw new Error('a fault injected for testing');
        if (!(this.engine instanceof GpuMapEngine)) {
          this.engine?.stop();
          this.engine = new GpuMapEngine(this.services.renderer);
        }
        void this.engine.start(run, this.colouring);
        this.started(size);
        return;
      } catch (error) {
        // A refused limit or a map too large for this GPU: the CPU computes it instead.
        this.gpuRefused = errorMessage(error);
        this.engine?.stop();
        this.engine = null;
        this.services.notify(`The GPU cannot compute this map (${this.gpuRefused}): the CPU does.`, 'map-gpu-refused');
      }
    }
    this.startOnCpu(run);
  }

  private startOnCpu(run: MapRunSpec): void {
    this.starting = true;
    const previous = this.engine;
    const onError = (message: string): void => this.services.notify(`The map stopped: ${message}`, 'map-error');
    this.cpuClient()
      .then(async (client) => {
        const engine =
          previous instanceof WorkerMapEngine ? previous : new WorkerMapEngine(client.forMode<MapWorkerApi>(this.services.name), onError);
        if (engine !== previous) previous?.stop();
        this.engine = engine;
        await engine.start(run, this.colouring);
        if (this.shown) this.started(run.size);
      })
      .catch((error: unknown) => {
        this.engine = null;
        this.services.notify(`The map could not start: ${errorMessage(error)}`, 'map-error');
      })
      .finally(() => (this.starting = false));
  }

  private started(size: number): void {
    this.size = size;
    this.levelStartMs = performance.now();
    this.targetSecs = 0;
    this.pace.reset();
  }
}

/** The colouring a map of `quantity` shows: its own, unless the angles are asked for. */
function colouringFor(quantity: MapQuantity, colouring: MapColouring): MapColouring {
  if (colouring === 'angles') return colouring;
  return quantity === 'lyapunov' ? 'lyapunov' : 'flip';
}

/** Drawn while the first map starts. */
const BLACK = new Uint8Array([0, 0, 0, 255]);
