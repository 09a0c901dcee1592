// Chaos by energy: the share of chaotic starts on each energy surface, against the energy, for
// the session's links and |g| (the core's chaos_by_energy, in the many-pendulum worker). The
// curve comes coarse (a batch of starts per energy) and refines pass by pass; the worker keeps
// each start's λ_T, so a new threshold is a re-read. A change of the links or |g| starts a new
// run. Gravity's direction does not enter: turning gravity turns the well with it, and the
// energies and λ_T are the same. With its panel, one chunk of its own.
import { errorMessage } from '../../errors';
import { readNumber } from '../../settings/entry';
import { byId, fieldNumber, setText } from '../../ui/dom';
import type { Renderer } from '../../wasm/renderer';
import type { ModeChannel, PendulumWorker } from '../../worker/client';
import type { CanvasMode, ModeServices, ModeSession } from '../mode';
import { EnergyPlot } from './plot';
import { ENERGY_BATCH, ENERGY_COUNT, type EnergySettings } from './settings';
import type { ChaosByEnergyNow, EnergyChaosPoint, EnergyTestHooks } from './test-api';
import type { ChaosByEnergyCurve, ChaosByEnergyStart, ChaosByEnergyStarted, EnergyWorkerApi } from './worker-api';

type Session = ModeSession<EnergySettings>;

/** Worker time per request, ms: an answer (and a redrawn curve) about ten times a second. */
const BUDGET_MS = 100;
/** The canvas under the curve: the page's background. */
const BACKGROUND = new Uint8Array([5, 6, 11, 255]);
/** Values per energy in the worker's rows. */
const ROW = 6;

/** What a run is computed for: the links, |g| and the settings that need new starts. */
interface RunSpec {
  readonly start: ChaosByEnergyStart;
  /** Compared to notice a change. */
  readonly key: string;
}

export function start(services: ModeServices<EnergySettings>): EnergyMode {
  return new EnergyMode(services, () => services.pendulumWorker());
}

export class EnergyMode implements CanvasMode<EnergySettings> {
  get name(): string {
    return this.services.name;
  }
  readonly grabs = false;
  // Its progress is in the panel and under the plot; the read-out keeps the pendulum's lines.
  readonly hud = false;
  readonly test: EnergyTestHooks = { report: () => this.report() };
  private readonly plot: EnergyPlot;
  private readonly fields = {
    controls: byId('energy-controls', HTMLElement),
    threshold: byId('energy-threshold', HTMLInputElement),
    from: byId('energy-from', HTMLInputElement),
    to: byId('energy-to', HTMLInputElement),
    samples: byId('energy-samples', HTMLInputElement),
    duration: byId('energy-duration', HTMLInputElement),
    readout: byId('energy-readout', HTMLElement),
  };
  private channel: ModeChannel<EnergyWorkerApi> | null = null;
  /** The run shown, with what it was started for. */
  private run: { spec: RunSpec; started: ChaosByEnergyStarted } | null = null;
  /** The last good curve of that run, against `thresholdPerSec`. */
  private curve: ChaosByEnergyCurve | null = null;
  private thresholdPerSec: number | null = null;
  private runs = 0;
  private busy = false;
  /** A spec the worker refused: not asked again until something changes. */
  private refusedKey: string | null = null;
  private shown = false;
  /** What the fields last showed, to notice a change from a link, storage or a reset. */
  private shownSettings: string | null = null;
  private reportCache: { curve: ChaosByEnergyCurve | null; now: ChaosByEnergyNow | null } | null = null;

  constructor(
    private readonly services: ModeServices<EnergySettings>,
    private readonly worker: () => Promise<PendulumWorker>,
  ) {
    this.plot = new EnergyPlot(services.canvas.parentElement ?? document.body);
    const { threshold, from, to, samples, duration } = this.fields;
    threshold.addEventListener('change', () => services.act((session) => this.askThreshold(session, threshold.value)));
    for (const input of [from, to, samples, duration]) {
      input.addEventListener('change', () => services.act((session) => this.askRun(session, input)));
      input.addEventListener('input', () => input.removeAttribute('aria-invalid'));
    }
    threshold.addEventListener('input', () => threshold.removeAttribute('aria-invalid'));
  }

  sync(session: Session, shown: boolean): void {
    this.fields.controls.hidden = !shown;
    const s = session.modeSettings;
    const text = (value: number | null): string => (value === null ? '' : String(value));
    const key = JSON.stringify(s);
    if (key !== this.shownSettings) {
      this.shownSettings = key;
      this.fields.threshold.value = text(s.energyThresholdPerSec);
      this.fields.from.value = text(s.energyFromJ);
      this.fields.to.value = text(s.energyToJ);
      this.fields.samples.value = String(s.energySamples);
      this.fields.duration.value = String(s.energyDurationSecs);
      this.thresholdPerSec = s.energyThresholdPerSec;
    }
    const started = this.run?.started;
    if (started !== undefined) this.fields.threshold.placeholder = `default ${started.defaultThresholdPerSec.toPrecision(3)}`;
    setText(this.fields.readout, shown ? this.readout() : '');
  }

  startedOver(): void {
    this.refusedKey = null;
  }

  enter(): boolean {
    this.shown = true;
    this.plot.show(true);
    return true;
  }

  leave(): void {
    this.shown = false;
    this.plot.show(false);
  }

  draw(renderer: Renderer, session: Session): void {
    renderer.drawPicture(1, BACKGROUND);
    this.advance(session);
    const run = this.run;
    const energies = run?.started.energiesJ;
    const rangeJ: [number, number] | null =
      energies === undefined || energies.length === 0 ? null : [energies[0] ?? 0, energies[energies.length - 1] ?? 1];
    const params = run?.spec.start.params;
    const title =
      params === undefined
        ? 'Chaotic fraction against energy'
        : `Chaotic fraction against energy (these links, |g| = ${Math.hypot(params.g_x, params.g_y).toFixed(2)} m/s²)`;
    this.plot.draw(this.services.canvas, this.report(), rangeJ, title, this.caption());
  }

  readout(): string {
    const now = this.report();
    if (now === null) return 'starting…';
    const per = now.points.length === 0 ? 0 : Math.min(...now.points.map((p) => p.samples));
    return `${per}/${now.samplesPerEnergy} starts per energy${now.startsDone < now.startsTotal ? ', refining' : ''}`;
  }

  /** The curve shown, for the test interface and the plot. */
  report(): ChaosByEnergyNow | null {
    const run = this.run;
    const curve = this.curve;
    if (run === null) return null;
    if (this.reportCache?.curve === curve && curve !== null) return this.reportCache.now;
    const rows = curve?.rows ?? new Float64Array();
    const points: EnergyChaosPoint[] = [];
    for (let i = 0; i + ROW <= rows.length; i += ROW) {
      const at = (k: number): number => rows[i + k] ?? Number.NaN;
      points.push({
        energyJ: at(0),
        samples: at(1),
        chaotic: at(2),
        chaoticFraction: at(3),
        standardError: at(4),
        meanLyapunovPerSec: at(5),
      });
    }
    const { started, spec } = run;
    const now: ChaosByEnergyNow = {
      thresholdPerSec: this.thresholdPerSec ?? started.defaultThresholdPerSec,
      defaultThresholdPerSec: started.defaultThresholdPerSec,
      durationSecs: spec.start.durationSecs,
      samplesPerEnergy: spec.start.samples,
      startsDone: curve?.startsDone ?? 0,
      startsTotal: started.startsTotal,
      runs: this.runs,
      points,
      marks: started.marks,
      engine: this.channel?.engine ?? 'cpu',
    };
    this.reportCache = { curve, now };
    return now;
  }

  /** What was computed, under the plot. */
  private caption(): string {
    const now = this.report();
    if (now === null) return 'Starting the worker…';
    const per = now.points.length === 0 ? 0 : Math.min(...now.points.map((p) => p.samples));
    const threshold =
      this.thresholdPerSec === null ? `the default 2·ln(T/τ)/T = ${now.defaultThresholdPerSec.toPrecision(3)}` : now.thresholdPerSec;
    const progress = now.startsDone < now.startsTotal ? ` (refining toward ${now.samplesPerEnergy})` : '';
    return (
      `${now.points.length} energies × ${per} starts${progress}, T = ${now.durationSecs} s each. ` +
      `Chaotic: λ_T > λ_c = ${threshold} s⁻¹. Dashed: the potential's minimum and maximum, and the least ` +
      `energies at which the outer link B and the inner link A can go over the top.`
    );
  }

  /** The run the session asks for now. */
  private specOf(session: Session, changes: Partial<EnergySettings> = {}): RunSpec {
    const s = { ...session.modeSettings, ...changes };
    const gravity = session.pendulum.gravity();
    // |g| to 4 figures: a phone's tilt jitters its last digits, which do not move the curve.
    const gMag = Number(Math.hypot(gravity.x, gravity.y).toPrecision(4));
    const params = { ...session.pendulum.linkParams(), g_x: 0, g_y: -gMag };
    const start: ChaosByEnergyStart = {
      params,
      fromJ: s.energyFromJ,
      toJ: s.energyToJ,
      energies: ENERGY_COUNT,
      samples: s.energySamples,
      batch: ENERGY_BATCH,
      durationSecs: s.energyDurationSecs,
    };
    return { start, key: JSON.stringify(start) };
  }

  /** Keeps the worker busy while the view shows: a new run when the session asks for one, else the next batches. */
  private advance(session: Session): void {
    if (!this.shown || this.busy) return;
    const spec = this.specOf(session);
    if (spec.key !== this.run?.spec.key) {
      if (spec.key !== this.refusedKey) void this.startRun(session, spec, null);
      return;
    }
    if (this.curve !== null && this.curve.startsDone >= this.run.started.startsTotal) return;
    this.busy = true;
    this.channelOf()
      .then((channel) => channel.call('step', { budgetMs: BUDGET_MS, thresholdPerSec: this.thresholdPerSec }))
      .then((curve) => {
        // Null: another mode's run superseded this one; the next frame starts it again.
        if (curve === null) this.run = null;
        else if (curve.run === this.run?.started.run) this.curve = curve;
      })
      .catch((error: unknown) => {
        this.refusedKey = spec.key;
        this.services.notify(`Chaos by energy stopped: ${errorMessage(error)}`, 'energy-error');
      })
      .finally(() => (this.busy = false));
  }

  /**
   * Starts `spec`'s run; on success the session takes `changes` (a field's new value). A refused
   * run leaves the last good curve, and the notice names the field (Rust's words).
   */
  private async startRun(
    session: Session,
    spec: RunSpec,
    changes: { field: HTMLInputElement; settings: Partial<EnergySettings> } | null,
  ): Promise<void> {
    this.busy = true;
    try {
      const channel = await this.channelOf();
      const started = await channel.call('start', spec.start);
      this.runs += 1;
      this.run = { spec, started };
      this.curve = null;
      this.refusedKey = null;
      if (changes !== null) {
        Object.assign(session.modeSettings, changes.settings);
        changes.field.removeAttribute('aria-invalid');
      }
    } catch (error) {
      if (changes === null) this.refusedKey = spec.key;
      else {
        changes.field.setAttribute('aria-invalid', 'true');
        this.shownSettings = null;
      }
      const kept = this.run === null ? '' : ' The last good curve stays.';
      this.services.notify(`Chaos by energy refused: ${errorMessage(error)}.${kept}`, 'energy-refused');
    } finally {
      this.busy = false;
    }
  }

  /** A range, sample count or T typed in `field`: a new run if the worker takes it. */
  private askRun(session: Session, field: HTMLInputElement): void {
    const { from, to, samples, duration } = this.fields;
    const optional = (input: HTMLInputElement): number | null => (input.value.trim() === '' ? null : fieldNumber(input));
    const settings: Partial<EnergySettings> =
      field === from
        ? { energyFromJ: optional(from) }
        : field === to
          ? { energyToJ: optional(to) }
          : field === samples
            ? { energySamples: fieldNumber(samples) }
            : { energyDurationSecs: fieldNumber(duration) };
    void this.startRun(session, this.specOf(session, settings), { field, settings });
  }

  /** A threshold typed: the worker re-reads the kept λ_T against it, or refuses it by name. */
  private askThreshold(session: Session, text: string): void {
    const parsed = text.trim() === '' ? null : readNumber(text.trim());
    const thresholdPerSec = typeof parsed === 'string' ? Number.NaN : parsed;
    const refuse = (why: string): void => {
      this.fields.threshold.setAttribute('aria-invalid', 'true');
      const kept = this.report()?.thresholdPerSec;
      const still = kept === undefined ? '' : ` The curve keeps λ_c = ${kept.toPrecision(3)} s⁻¹.`;
      this.services.notify(`Threshold refused: ${why}.${still}`, 'energy-threshold-refused');
    };
    if (this.run === null) {
      refuse('there is no curve yet to re-read');
      return;
    }
    this.channelOf()
      .then((channel) => channel.call('curve', { thresholdPerSec }))
      .then((curve) => {
        if (curve === null) return;
        this.thresholdPerSec = thresholdPerSec;
        session.modeSettings.energyThresholdPerSec = thresholdPerSec;
        this.shownSettings = JSON.stringify(session.modeSettings);
        this.fields.threshold.removeAttribute('aria-invalid');
        if (curve.run === this.run?.started.run) this.curve = curve;
      })
      .catch((error: unknown) => refuse(errorMessage(error)));
  }

  private async channelOf(): Promise<ModeChannel<EnergyWorkerApi>> {
    this.channel ??= (await this.worker()).forMode<EnergyWorkerApi>(this.services.name);
    return this.channel;
  }
}
