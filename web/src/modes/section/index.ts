// The Poincaré section: where orbits of one energy pass link A hanging straight down, swinging
// forward (θa = down, ωa > 0), plotted in (θb from down, p_b), the momentum conjugate to θb, so
// areas are kept: a regular orbit draws a closed curve, a chaotic one a scattered sea. Seeds
// spread over the region the energy allows; the worker steps them in the core's RK4 lanes (each
// crossing located on the step that passed the surface, each orbit's λ_T in tangent lanes
// beside it) and paints the picture, the points coloured by their orbit's λ_T; points appear as
// the crossings arrive. The energy comes from the field, the live pendulum, or another mode
// (a chaos-map pixel's start, through `showMode`). A click adds an orbit from that point, and
// the notice offers to swing it live.
//
// With its panel, one chunk of its own, fetched after the first frame.
import type { PointerSample } from '../../input/pointer';
import { errorMessage } from '../../errors';
import type { ParamsObject } from '../../wasm/physics';
import type { Renderer } from '../../wasm/renderer';
import type { ModeChannel, PendulumWorker } from '../../worker/client';
import type { CanvasMode, EngineKind, ModeServices, ModeSession } from '../mode';
import { SectionKey } from './key';
import { SectionPanel, type SectionField } from './panel';
import type { SectionSettings } from './settings';
import type { SectionNow, SectionTestHooks } from './test-api';
import type { SectionStarted, SectionWorkerApi } from './worker-api';

type Session = ModeSession<SectionSettings>;

/** Worker time per step request, ms: points arrive several times a second. */
const STEP_BUDGET_MS = 60;
/** The picture's largest side, device px. */
const PICTURE_MAX_PX = 1024;
/** A press that moves less than this, CSS px, is a click. */
const CLICK_SLOP_CSS = 6;
/** The plot's ground before the first points arrive (the CLI figure's, SECTION_GROUND_SRGB). */
const GROUND = new Uint8Array([246, 246, 248, 255]);

/** One orbit as the page keeps it. */
interface OrbitPoints {
  readonly seed: readonly [number, number];
  lyapunovPerSec: number | null;
  readonly points: [number, number][];
  readonly energiesJ: number[];
}

/** The running section: what the worker said of it, and its orbits so far. */
interface RunningSection extends SectionStarted {
  readonly key: string;
  readonly orbitPoints: OrbitPoints[];
  done: boolean;
  pointCount: number;
}

/** The section with its panel. */
export function start(services: ModeServices<SectionSettings>): SectionMode {
  return new SectionMode(services, () => services.pendulumWorker());
}

export class SectionMode implements CanvasMode<SectionSettings> {
  get name(): string {
    return this.services.name;
  }
  readonly grabs = false;
  readonly hud = true;
  readonly test: SectionTestHooks = {
    pendulums: () => (this.running === null ? null : { count: this.running.orbitPoints.length, engine: this.engine, spreadRad: null }),
    report: () => this.report(),
  };
  private readonly panel: SectionPanel;
  private readonly key: SectionKey;
  private channel: ModeChannel<SectionWorkerApi> | null = null;
  private engine: EngineKind = 'cpu';
  private running: RunningSection | null = null;
  /** The run being started (its key), or null. */
  private starting: string | null = null;
  /** A key the worker refused: not asked again until the settings change. */
  private refusedKey: string | null = null;
  private stepping = false;
  private shown = false;
  /** The picture last received, and whether the renderer holds it. */
  private picture: { side: number; rgba: Uint8Array; drawn: boolean } | null = null;
  private press: { id: number; xCss: number; yCss: number; moved: boolean } | null = null;
  private session: Session | null = null;

  constructor(
    private readonly services: ModeServices<SectionSettings>,
    /** The worker, started on first use. */
    private readonly client: () => Promise<PendulumWorker>,
  ) {
    this.key = new SectionKey(services.canvas);
    this.panel = new SectionPanel({
      energy: (energyJ) =>
        services.act((session) => {
          if (typeof energyJ === 'string') this.refuse('energy', energyJ);
          else session.modeSettings.sectionEnergyJ = energyJ;
        }),
      liveEnergy: () => services.act((session) => (session.modeSettings.sectionEnergyJ = session.pendulum.snapshot().energy.totalJ)),
      counts: (orbits, crossings) =>
        services.act((session) => {
          for (const [field, count] of [
            ['orbits', orbits],
            ['crossings', crossings],
          ] as const) {
            if (!(Number.isInteger(count) && count >= 1)) {
              this.refuse(field, `must be a whole number, at least 1 (got ${Number.isNaN(count) ? 'nothing' : count})`);
              return;
            }
          }
          session.modeSettings.sectionOrbits = orbits;
          session.modeSettings.sectionCrossings = crossings;
        }),
    });
  }

  enter(session: Session): boolean {
    this.shown = true;
    this.session = session;
    // The worker holds one run for every mode: the section goes on where it was unless another
    // mode's run has freed it meanwhile.
    const running = this.running;
    if (running === null || this.channel?.holds(running.run) !== true) {
      this.running = null;
      this.picture = null;
    } else if (this.picture !== null) this.picture.drawn = false;
    this.refusedKey = null;
    return true;
  }

  leave(): void {
    this.shown = false;
    this.key.hide();
    this.press = null;
  }

  startedOver(): void {
    // New links or gravity: the section is of the links as they are now.
    this.refusedKey = null;
  }

  sync(session: Session, shown: boolean): void {
    const running = this.running;
    this.panel.sync(session.modeSettings, shown ? (running?.energyJ ?? null) : null, shown, shown ? this.readout() : '');
  }

  draw(renderer: Renderer, session: Session): void {
    this.session = session;
    const settings = session.modeSettings;
    // No energy given yet: the live pendulum's, as the view opens.
    settings.sectionEnergyJ ??= session.pendulum.snapshot().energy.totalJ;
    const params = straightDown(session.pendulum.params());
    const wanted = runKey(settings, params);
    if (wanted !== this.running?.key && wanted !== this.starting && wanted !== this.refusedKey) this.begin(wanted, settings, params);
    else if (this.running !== null && !this.running.done && !this.stepping && this.starting === null) this.step(renderer);
    const picture = this.picture;
    if (picture === null) renderer.drawPicture(1, GROUND);
    else if (picture.drawn) renderer.redrawPicture();
    else {
      renderer.drawPicture(picture.side, picture.rgba);
      picture.drawn = true;
    }
    const running = this.running;
    const { canvas } = this.services;
    this.key.show({
      square: renderer.mapSquare(),
      cssWidth: canvas.clientWidth,
      cssHeight: canvas.clientHeight,
      dpr: window.devicePixelRatio || 1,
      section:
        running === null
          ? null
          : { energyJ: running.energyJ, window: running.window, topPerSec: running.lyapunovTopPerSec, tauSecs: running.tauSecs },
    });
  }

  readout(): string {
    const running = this.running;
    if (running === null) return this.starting === null ? 'Section: no energy accepted yet' : 'Section: starting…';
    const lambdas = running.orbitPoints.map((orbit) => orbit.lyapunovPerSec).filter((l): l is number => l !== null);
    const range = lambdas.length === 0 ? '' : ` · λ_T ${Math.min(...lambdas).toFixed(2)}–${Math.max(...lambdas).toFixed(2)} s⁻¹`;
    const total = running.orbitPoints.length * running.crossings;
    const progress = running.done ? `${running.pointCount} points` : `${running.pointCount} of ${total} points`;
    return `E = ${formatJ(running.energyJ)} J · ${running.orbitPoints.length} orbits · ${progress}${range}`;
  }

  takePointer(samples: readonly PointerSample[], renderer: Renderer): void {
    for (const sample of samples) {
      if (sample.type === 'down') this.press = { id: sample.pointerId, xCss: sample.xCss, yCss: sample.yCss, moved: false };
      const press = this.press;
      if (press?.id !== sample.pointerId) continue;
      if (Math.hypot(sample.xCss - press.xCss, sample.yCss - press.yCss) > CLICK_SLOP_CSS) press.moved = true;
      if (sample.type === 'up') {
        this.press = null;
        if (!press.moved) this.addOrbitAt(sample.xCss, sample.yCss, renderer);
      }
    }
  }

  /** Starts the section `key` names; the running one stays until the worker accepts it. */
  private begin(key: string, settings: Readonly<SectionSettings>, params: ParamsObject): void {
    const energyJ = settings.sectionEnergyJ;
    if (energyJ === null) return;
    this.starting = key;
    const { sectionOrbits: orbits, sectionCrossings: crossings } = settings;
    this.channelNow()
      .then((channel) => channel.call('start', { params, energyJ, orbits, crossings }))
      .then((started) => {
        if (this.starting !== key) return;
        this.running = {
          ...started,
          key,
          orbitPoints: seedsOf(started.seeds),
          done: false,
          pointCount: 0,
        };
        this.picture = null;
      })
      .catch((error: unknown) => {
        if (this.starting !== key) return;
        const message = errorMessage(error);
        const field: SectionField = message.includes('orbits') ? 'orbits' : message.includes('crossings') ? 'crossings' : 'energy';
        this.refusedKey = key;
        this.refuse(field, message);
      })
      .finally(() => {
        if (this.starting === key) this.starting = null;
      });
  }

  /** One step of the running section: its new points and picture. */
  private step(renderer: Renderer): void {
    const running = this.running;
    const channel = this.channel;
    if (running === null || channel === null) return;
    this.stepping = true;
    const side = Math.min(PICTURE_MAX_PX, Math.max(16, Math.round(renderer.mapSquare().sideCss * (window.devicePixelRatio || 1))));
    channel
      .call('step', { run: running.run, budgetMs: STEP_BUDGET_MS, side })
      .then((frame) => {
        if (this.running !== running || frame.run !== running.run) return;
        const { crossings } = frame;
        for (let k = 0; k + 4 < crossings.length; k += 5) {
          const orbit = running.orbitPoints[crossings[k] ?? -1];
          if (orbit === undefined) continue;
          orbit.points.push([crossings[k + 1] ?? Number.NaN, crossings[k + 2] ?? Number.NaN]);
          orbit.energiesJ.push(crossings[k + 3] ?? Number.NaN);
          running.pointCount++;
        }
        frame.lyapunovPerSec.forEach((lambda, index) => {
          const orbit = running.orbitPoints[index];
          if (orbit !== undefined) orbit.lyapunovPerSec = Number.isNaN(lambda) ? null : lambda;
        });
        running.done = frame.done;
        running.lyapunovTopPerSec = frame.lyapunovTopPerSec;
        this.picture = { side: frame.side, rgba: frame.rgba, drawn: false };
        // The next slice at once, not at the next frame: software rendering draws a few frames
        // a second, and the worker would wait on them.
        if (this.shown && !running.done) {
          this.stepping = false;
          this.step(renderer);
        }
      })
      .catch((error: unknown) => {
        if (this.running === running && !channel.holds(running.run)) {
          // Another mode's run freed it meanwhile: the section starts again at the next frame.
          this.running = null;
          this.picture = null;
        } else if (this.running === running && this.shown)
          this.services.notify(`The section stopped: ${errorMessage(error)}`, 'section-failed');
        running.done = true;
      })
      .finally(() => {
        if (this.running !== running || running.done || !this.shown) this.stepping = false;
      });
  }

  /** A click on the plot: an orbit from that point, and the offer to swing it live. */
  private addOrbitAt(xCss: number, yCss: number, renderer: Renderer): void {
    const running = this.running;
    const channel = this.channel;
    if (running === null || channel === null) return;
    const square = renderer.mapSquare();
    const u = (xCss - square.leftCss) / square.sideCss;
    const v = (yCss - square.topCss) / square.sideCss;
    if (!(u >= 0 && u <= 1 && v >= 0 && v <= 1)) return;
    const [t0, t1, p0, p1] = running.window;
    const thetaBRad = t0 + u * (t1 - t0);
    const pB = p1 - v * (p1 - p0);
    channel
      .call('add', { thetaBRad, pB })
      .then((added) => {
        if (this.running !== running || added.run !== running.run) return;
        running.orbitPoints[added.orbit] = { seed: [thetaBRad, pB], lyapunovPerSec: null, points: [], energiesJ: [] };
        running.done = false;
        const [thetaA, thetaB, omegaA, omegaB] = added.state;
        const degrees = Math.round((thetaBRad * 180) / Math.PI);
        this.services.notify(`Orbit ${added.orbit + 1} added from θb ${degrees}°, p_b ${pB.toPrecision(3)} J·s.`, 'section-orbit-added', {
          label: 'Swing it live',
          // Computed under gravity straight down: turned to the live pendulum's down now.
          run: () => {
            const { x, y } = this.session?.pendulum.snapshot().gravity ?? { x: 0, y: -1 };
            const turnRad = Math.atan2(y, x) + Math.PI / 2;
            this.services.openStart(thetaA + turnRad, thetaB + turnRad, omegaA, omegaB);
          },
        });
      })
      .catch((error: unknown) => this.services.notify(`No orbit there: ${errorMessage(error)}`, 'section-point-refused'));
  }

  /** A field's value refused: named in a notice; the settings go back to the running section's. */
  private refuse(field: SectionField, why: string): void {
    const label = { energy: 'Energy (J)', orbits: 'Orbits', crossings: 'Crossings per orbit' }[field];
    this.services.notify(`${label}: ${why}`, `section-${field}`);
    this.panel.refused(field);
    const running = this.running;
    const settings = this.session?.modeSettings;
    if (running !== null && settings !== undefined) {
      settings.sectionEnergyJ = running.energyJ;
      settings.sectionOrbits = running.orbits;
      settings.sectionCrossings = running.crossings;
      this.refusedKey = null;
    }
  }

  private async channelNow(): Promise<ModeChannel<SectionWorkerApi>> {
    if (this.channel !== null) return this.channel;
    const client = await this.client();
    const channel = client.forMode<SectionWorkerApi>(this.services.name);
    this.channel = channel;
    this.engine = channel.engine;
    return channel;
  }

  private report(): SectionNow | null {
    const running = this.running;
    if (running === null || !this.shown) return null;
    return {
      energyJ: running.energyJ,
      energyScaleJ: running.energyScaleJ,
      leastEnergyJ: running.leastEnergyJ,
      done: running.done,
      crossings: running.crossings,
      window: running.window,
      square: (({ leftCss, topCss, sideCss }) => ({ leftCss, topCss, sideCss }))(this.services.renderer.mapSquare()),
      orbits: running.orbitPoints.map((orbit) => ({
        seed: [...orbit.seed],
        lyapunovPerSec: orbit.lyapunovPerSec,
        points: orbit.points.map(([theta, p]) => [theta, p]),
        energiesJ: [...orbit.energiesJ],
      })),
    };
  }
}

/**
 * `params` with its gravity turned straight down: a section's points are measured from down,
 * so a tilt (which turns gravity, not its size) leaves the section as it is.
 */
function straightDown(params: ParamsObject): ParamsObject {
  return { ...params, g_x: 0, g_y: -Math.hypot(params.g_x, params.g_y) };
}

/** What a run is made of: a new one when any of it changes. */
function runKey(settings: Readonly<SectionSettings>, params: ParamsObject): string {
  return JSON.stringify([settings.sectionEnergyJ, settings.sectionOrbits, settings.sectionCrossings, params]);
}

/** Each orbit from its start, `[θb, p_b]` after another. */
function seedsOf(starts: readonly number[]): OrbitPoints[] {
  const orbits: OrbitPoints[] = [];
  for (let k = 0; k + 1 < starts.length; k += 2) {
    orbits.push({ seed: [starts[k] ?? Number.NaN, starts[k + 1] ?? Number.NaN], lyapunovPerSec: null, points: [], energiesJ: [] });
  }
  return orbits;
}

/** An energy as the read-out and the key give it: four decimals, a true minus sign. */
export function formatJ(energyJ: number): string {
  return energyJ.toFixed(4).replace('-', '−');
}
