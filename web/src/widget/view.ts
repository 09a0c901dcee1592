// One view of the notebook widget: the page's live pendulum (its wasm, renderer, pointer and
// grab) on a canvas in the cell's element, and the page's other modes on the same canvas (the
// butterfly, the chaos map: modes.ts), steered by the model's traits and reporting back. The
// loop is the page's (loop.ts) cut to what a cell needs: the modes' actions, pointer, gravity,
// advance, draw; no tilt, plots or storage.
import { composeFrame } from '../capture/frame';
import { CanvasSizeTracker } from '../canvas-size';
import { errorMessage } from '../errors';
import { STANDARD_GRAVITY_MPS2, type Vec2 } from '../gravity';
import { PointerInput } from '../input/pointer';
import { Interaction, type PointerTarget } from '../interaction';
import { constants } from '../wasm/constants';
import { chooseBuild, loadWasm, panicMessage } from '../wasm/loader';
import { Pendulum } from '../wasm/pendulum';
import { Renderer } from '../wasm/renderer';
import type { ModeSession } from '../modes/mode';
import { modeSettings, type ModeSettings } from '../modes/registry';
import { gravityOf, linkParamsOf, pythonMessage, runningOf, timeRateOf, type WidgetMessage, type WidgetModel } from './model';
import { readSettings, widgetModeOf, WidgetModes, writtenSettings, type WidgetModeName } from './modes';

/** How often the state goes back to Python (traitlets sync over the kernel's channel). */
const STATE_PERIOD_MS = 100;
/** A drag steers gravity every frame; Python hears of it at most this often, and once on release. */
const GRAVITY_PERIOD_MS = 50;
/** A frame longer than this (the first after a tab was hidden) advances this much only. */
const LONGEST_FRAME_SECS = 0.25;
/** The canvas's size in the cell, CSS px. */
const WIDTH_CSS = 560;
const HEIGHT_CSS = 420;

/**
 * What the pointer acts on: the widget's pendulum, paused while `running` is off, and the
 * gravity vector itself (the page steers a direction at a chosen |g|; here |g| is the vector's).
 */
class WidgetTarget implements PointerTarget {
  paused = false;
  /** Steered by the pointer since Python last heard. */
  steered = false;
  private gravityMps2: Vec2;

  constructor(
    public pendulum: Pendulum,
    gravity: Vec2,
  ) {
    this.gravityMps2 = gravity;
  }

  /** |g| a drag keeps: the vector's, or standard gravity when Python set none. */
  get gMagMps2(): number {
    const magnitude = Math.hypot(this.gravityMps2.x, this.gravityMps2.y);
    return magnitude > 0 ? magnitude : STANDARD_GRAVITY_MPS2;
  }

  gravity(): Vec2 {
    return this.gravityMps2;
  }

  setGravity(gravity: Vec2): void {
    this.gravityMps2 = gravity;
  }

  steerByPointer(gravity: Vec2): void {
    this.gravityMps2 = gravity;
    this.steered = true;
  }
}

/** Starts graphics as the page does: WebGPU where the browser gives an adapter, else WebGL2, once more on a fresh canvas. */
async function startGraphics(canvas: HTMLCanvasElement): Promise<{ renderer: Renderer; canvas: HTMLCanvasElement }> {
  const build = await chooseBuild('auto');
  await loadWasm(build);
  try {
    return { renderer: await Renderer.create(canvas), canvas };
  } catch (error) {
    if (build !== 'webgpu') throw error;
    console.warn('TwoLinks widget: WebGPU could not draw, trying WebGL2:', error);
    const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
    canvas.replaceWith(fresh);
    await loadWasm('webgl2');
    return { renderer: await Renderer.create(fresh), canvas: fresh };
  }
}

export class PendulumView {
  private readonly status: HTMLElement;
  private readonly stage: HTMLElement;
  private stopped = false;
  private frameRequest: number | null = null;
  private running = true;
  private timeRate = 1;
  private lastFrameMs: number | null = null;
  private lastStateMs = Number.NEGATIVE_INFINITY;
  private lastGravityMs = Number.NEGATIVE_INFINITY;
  private snapshots: number[] = [];
  private mapValueRequests: number[] = [];
  private resetAsked = false;
  /** `mode_settings` and `mode_state` as last sent to Python (JSON). */
  private sentSettings = '';
  private sentModeState = '';
  private readonly panels: HTMLElement;
  private readonly noticeLine: HTMLElement;
  private parts: {
    readonly renderer: Renderer;
    readonly canvas: HTMLCanvasElement;
    readonly target: WidgetTarget;
    readonly interaction: Interaction;
    readonly pointer: PointerInput;
    readonly size: CanvasSizeTracker;
    readonly session: ModeSession<ModeSettings>;
    readonly modes: WidgetModes;
  } | null = null;
  private readonly listeners: [string, (...args: never[]) => void][] = [];

  constructor(
    private readonly model: WidgetModel,
    element: HTMLElement,
  ) {
    const root = document.createElement('div');
    root.className = 'twolinks-widget';
    root.style.cssText = 'display:inline-flex;flex-direction:column;gap:4px;font:12px system-ui,sans-serif;color:#c9d1e0';
    this.stage = document.createElement('div');
    this.stage.style.cssText = `position:relative;width:${WIDTH_CSS}px;height:${HEIGHT_CSS}px;background:#05060b;border-radius:6px;overflow:hidden`;
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-label', 'The double pendulum: drag the background to steer gravity, grab a link to fling it');
    canvas.style.cssText = 'display:block;width:100%;height:100%;touch-action:none;cursor:crosshair';
    this.stage.append(canvas);
    this.status = document.createElement('div');
    this.status.className = 'twolinks-status';
    this.status.style.cssText = 'font-variant-numeric:tabular-nums;color:#7c869a;background:#05060b;padding:2px 6px;border-radius:4px';
    this.status.textContent = 'starting…';
    this.noticeLine = document.createElement('div');
    this.noticeLine.className = 'twolinks-notice';
    this.noticeLine.setAttribute('aria-live', 'polite');
    this.noticeLine.style.cssText = 'color:#e0c080;padding:0 6px;max-width:548px';
    // The modes' panels: their fields are the modes' own, set from Python (mode_settings). In the
    // document itself, where a mode finds them by id, also when the cell is a shadow root (marimo).
    this.panels = document.createElement('div');
    this.panels.className = 'twolinks-panels';
    this.panels.hidden = true;
    document.body.append(this.panels);
    const style = document.createElement('style');
    style.textContent = OVERLAY_CSS;
    root.append(style, this.stage, this.status, this.noticeLine);
    element.append(root);
    void this.start(canvas);
  }

  /** Stops the loop and frees the GPU and the simulation (the cell was cleared or re-run). */
  dispose(): void {
    this.stopped = true;
    this.panels.remove();
    if (this.frameRequest !== null) cancelAnimationFrame(this.frameRequest);
    for (const [event, callback] of this.listeners) this.model.off(event, callback);
    for (const id of this.snapshots) this.reply({ kind: 'snapshot', id, error: 'the widget was closed before it drew again' });
    this.snapshots = [];
    for (const id of this.mapValueRequests) this.reply({ kind: 'map_values', id, error: 'the widget was closed before it drew again' });
    this.mapValueRequests = [];
    if (this.parts !== null) {
      this.parts.modes.dispose();
      this.parts.renderer.free();
      this.parts.target.pendulum.free();
      this.parts = null;
    }
  }

  private async start(initialCanvas: HTMLCanvasElement): Promise<void> {
    try {
      const { renderer, canvas } = await startGraphics(initialCanvas);
      if (this.stopped) {
        renderer.free();
        return;
      }
      const seed = constants().seedState;
      const gravity = gravityOf(this.model.get('gravity'));
      const links = linkParamsOf(this.model.get('params'), constants().paramKeys);
      const pendulum = new Pendulum({ ...links, g_x: gravity.x, g_y: gravity.y }, seed);
      const target = new WidgetTarget(pendulum, gravity);
      this.running = runningOf(this.model.get('running'));
      this.timeRate = timeRateOf(this.model.get('time_rate'));
      target.paused = !this.running;
      // What a mode sees of the widget: its pendulum, clock and the modes' settings.
      const clock = (): { running: boolean; timeRate: number } => ({ running: this.running, timeRate: this.timeRate });
      const session: ModeSession<ModeSettings> = {
        get pendulum() {
          return target.pendulum;
        },
        get paused() {
          return !clock().running;
        },
        get timeRate() {
          return clock().timeRate;
        },
        modeSettings: modeSettings(),
      };
      const modes = new WidgetModes(
        {
          canvas,
          renderer,
          panels: this.panels,
          notify: (text) => this.say(text),
          openStart: (thetaARad, thetaBRad) => this.openStart(thetaARad, thetaBRad),
          failed: (_name, why) => {
            this.say(why);
            this.setMode('live');
          },
        },
        session,
      );
      this.parts = {
        renderer,
        canvas,
        target,
        interaction: new Interaction(target),
        pointer: new PointerInput(canvas),
        size: new CanvasSizeTracker(this.stage),
        session,
        modes,
      };
      this.tell({ backend: renderer.backend() });
      this.listen();
      this.guard(() => this.takeSettings());
      this.guard(() => this.takeMode());
      this.frameRequest = requestAnimationFrame(this.frame);
    } catch (error) {
      this.fail(`The pendulum could not start: ${errorMessage(error)}`);
    }
  }

  private listen(): void {
    const on = (event: string, callback: (...args: never[]) => void): void => {
      this.model.on(event, callback);
      this.listeners.push([event, callback]);
    };
    on('change:gravity', () => this.guard(() => this.parts?.target.setGravity(gravityOf(this.model.get('gravity')))));
    on('change:params', () =>
      this.guard(() => this.parts?.target.pendulum.setParams(linkParamsOf(this.model.get('params'), constants().paramKeys))),
    );
    on('change:running', () =>
      this.guard(() => {
        this.running = runningOf(this.model.get('running'));
        if (this.parts !== null) this.parts.target.paused = !this.running;
      }),
    );
    on('change:time_rate', () => this.guard(() => (this.timeRate = timeRateOf(this.model.get('time_rate')))));
    on('change:mode', () => this.guard(() => this.takeMode()));
    on('change:mode_settings', () => this.guard(() => this.takeSettings()));
    on('msg:custom', (content: unknown) => {
      const message = pythonMessage(content);
      if (message?.kind === 'snapshot') this.snapshots.push(message.id);
      else if (message?.kind === 'map_values') this.mapValueRequests.push(message.id);
      else if (message?.kind === 'reset') this.resetAsked = true;
    });
  }

  /** The trait `mode`: the mode shows once it has started (its chunk is in this module). */
  private takeMode(): void {
    const parts = this.parts;
    if (parts === null) return;
    const name = widgetModeOf(this.model.get('mode'));
    void parts.modes.show(name).then(
      () => {
        if (!parts.modes.shown.grabs) parts.interaction.forget();
      },
      (error: unknown) => {
        this.say(`mode ${name} could not start: ${errorMessage(error)}`);
        this.setMode('live');
      },
    );
  }

  /**
   * The trait `mode_settings`, read by the page's own settings entries: taken whole, or refused
   * whole (the notice names the key) with the last good settings kept and sent back to Python.
   * The mode shown starts over when its settings changed.
   */
  private takeSettings(): void {
    const parts = this.parts;
    if (parts === null) return;
    let next: ModeSettings;
    try {
      next = readSettings(this.model.get('mode_settings'));
    } catch (error) {
      this.say(`${errorMessage(error)}; the settings in use are kept`);
      this.sentSettings = '';
      return;
    }
    const settings = parts.session.modeSettings;
    const before = writtenSettings(settings);
    Object.assign(settings, next);
    const after = writtenSettings(settings);
    const shown = parts.modes.name;
    if (Object.keys(after).some((key) => key.startsWith(`${shown}.`) && after[key] !== before[key])) parts.modes.restartShown();
  }

  /** Python's `mode`, set from here (a mode that failed, a start a map pixel opened). */
  private setMode(name: WidgetModeName): void {
    if (this.model.get('mode') === name) return;
    this.tell({ mode: name });
  }

  /** A start a mode picked: the live view swings it, at rest, its trace cleared. */
  private openStart(thetaARad: number, thetaBRad: number): void {
    const parts = this.parts;
    if (parts === null) return;
    parts.interaction.forget();
    parts.target.pendulum.setState({ thetaARad, thetaBRad, omegaARadps: 0, omegaBRadps: 0 });
    parts.target.pendulum.clearTrace();
    parts.modes.backHome();
    parts.modes.startedOver();
    this.setMode('live');
  }

  /** A notice: in the widget's message line, and in Python's `notice`. */
  private say(text: string): void {
    this.noticeLine.textContent = text;
    this.tell({ notice: text });
  }

  private readonly frame = (nowMs: number): void => {
    this.frameRequest = null;
    const parts = this.parts;
    if (this.stopped || parts === null) return;
    const dtSecs = this.lastFrameMs === null ? 0 : Math.min(LONGEST_FRAME_SECS, Math.max(0, (nowMs - this.lastFrameMs) / 1000));
    this.lastFrameMs = nowMs;
    const { renderer, target, interaction, pointer, size, session, modes } = parts;
    this.guard(() => {
      const resized = size.takeChange();
      if (resized !== null) renderer.resize(resized);
      if (this.resetAsked) {
        this.resetAsked = false;
        interaction.forget();
        target.pendulum.reset();
        modes.startedOver();
      }
      modes.runActions(nowMs);
      const mode = modes.shown;
      const samples = pointer.drain();
      if (mode.takePointer !== undefined) mode.takePointer(samples, renderer, session, nowMs);
      else interaction.apply(samples, renderer.framing(), nowMs, mode.grabs);
      const gravity = target.gravity();
      const applied = target.pendulum.gravity();
      if (applied.x !== gravity.x || applied.y !== gravity.y) target.pendulum.setGravity(gravity);
      if (this.running && dtSecs > 0) target.pendulum.advance(dtSecs * this.timeRate);
      // The mode shown now: a pointer's pick may have left the mode (a map pixel opens its start
      // live), which then must not draw again, or its legend would stay over the live view.
      modes.shown.draw(renderer, session, nowMs);
      modes.sync();
      // Same task as the draw: the canvas still holds the frame.
      if (this.snapshots.length > 0) this.takeSnapshots(parts.canvas);
      if (this.mapValueRequests.length > 0) this.sendMapValues(modes);
      this.report(nowMs);
    });
    if (this.isLive()) this.frameRequest = requestAnimationFrame(this.frame);
  };

  /** Not stopped (a stage may have stopped the view since the frame began). */
  private isLive(): boolean {
    return !this.stopped;
  }

  /** The state to Python at STATE_PERIOD_MS, a pointer's gravity at GRAVITY_PERIOD_MS; the status line. */
  private report(nowMs: number): void {
    const parts = this.parts;
    if (parts === null) return;
    const { target, renderer, modes, session } = parts;
    const snapshot = target.pendulum.snapshot();
    const told: Record<string, unknown> = {};
    if (target.steered && nowMs - this.lastGravityMs >= GRAVITY_PERIOD_MS) {
      target.steered = false;
      this.lastGravityMs = nowMs;
      const gravity = target.gravity();
      told['gravity'] = [gravity.x, gravity.y];
    }
    if (nowMs - this.lastStateMs >= STATE_PERIOD_MS) {
      this.lastStateMs = nowMs;
      told['state'] = [snapshot.thetaARad, snapshot.thetaBRad, snapshot.omegaARadps, snapshot.omegaBRadps, snapshot.tSecs];
      const g = snapshot.gravity;
      const readout = modes.shown.readout();
      this.status.textContent =
        `${renderer.backend()} · t = ${snapshot.tSecs.toFixed(2)} s · g = (${g.x.toFixed(2)}, ${g.y.toFixed(2)}) m/s² · ` +
        `E = ${snapshot.energy.totalJ.toFixed(4)} J${this.running ? '' : ' · paused'}${readout === '' ? '' : ` · ${modes.name}: ${readout}`}`;
      const settings = JSON.stringify(writtenSettings(session.modeSettings));
      if (settings !== this.sentSettings) {
        this.sentSettings = settings;
        told['mode_settings'] = JSON.parse(settings);
      }
      const modeState = JSON.stringify(this.modeState(modes, readout));
      if (modeState !== this.sentModeState) {
        this.sentModeState = modeState;
        told['mode_state'] = JSON.parse(modeState);
      }
    }
    if (Object.keys(told).length > 0) this.tell(told);
  }

  /**
   * Traits the view sets, for Python: set here, and sent in a message of their own, which Python
   * applies (python/twolinks/widget.py). Not by `save_changes`: JupyterLab's widget manager sends
   * a model's next change only once the kernel said idle after its last, and a change that
   * reached the kernel while a cell awaited (`await w.map_values()`) got no idle, so every
   * later one (the state, the mode a map pixel opened) stayed in the page.
   */
  private tell(traits: Record<string, unknown>): void {
    for (const [name, value] of Object.entries(traits)) this.model.set(name, value);
    this.model.send({ kind: 'report', traits } satisfies WidgetMessage);
  }

  /** What Python's `mode_state` reads of the mode shown: its pendulums, the map's numbers and square, its read-out. */
  private modeState(modes: WidgetModes, readout: string): Record<string, unknown> {
    const pendulums = modes.shown.test?.pendulums?.() ?? null;
    const map = modes.name === 'map' ? modes.read.map() : null;
    return {
      mode: modes.name,
      readout,
      ...(pendulums === null ? {} : { count: pendulums.count, engine: pendulums.engine, spread_rad: pendulums.spreadRad }),
      ...(map === null
        ? {}
        : {
            size: map.width,
            level: map.level,
            t_secs: map.t,
            flipped_fraction: map.flippedFraction,
            quantity: map.quantity,
            // Where the map's pixels lie on the canvas (the legend is outside them).
            square_css: { left: map.square.leftCss, top: map.square.topCss, side: map.square.sideCss },
          }),
    };
  }

  /** The map's values for Python's `map_values()`: its flip times (and λ_T) as float32 buffers. */
  private sendMapValues(modes: WidgetModes): void {
    const ids = this.mapValueRequests;
    this.mapValueRequests = [];
    const fail = (error: string): void => {
      for (const id of ids) this.reply({ kind: 'map_values', id, error });
    };
    if (modes.name !== 'map') {
      fail(`the widget shows ${modes.name}, not the map: set mode = 'map' first`);
      return;
    }
    modes.read.mapValues().then(
      (values) => {
        const map = {
          size: values.size,
          t_secs: values.tSecs,
          quantity: values.quantity,
          theta_a0_rad: values.thetaA0Rad,
          theta_b0_rad: values.thetaB0Rad,
          down_rad: values.downRad,
          lyapunov: values.lyapunovPerSec !== null,
        };
        // Copies: the engine's arrays may be views into memory it keeps.
        const buffers = [values.flipTimes, ...(values.lyapunovPerSec === null ? [] : [values.lyapunovPerSec])].map(
          (array) => new Float32Array(array).buffer,
        );
        for (const id of ids) this.model.send({ kind: 'map_values', id, error: null, map } satisfies WidgetMessage, undefined, buffers);
      },
      (error: unknown) => fail(`the map could not be read: ${errorMessage(error)}`),
    );
  }

  private takeSnapshots(canvas: HTMLCanvasElement): void {
    const ids = this.snapshots;
    this.snapshots = [];
    // The canvas with what is drawn over it (the map's legend), as the page's snapshots show it.
    const picture = document.createElement('canvas');
    picture.width = canvas.width;
    picture.height = canvas.height;
    const g = picture.getContext('2d');
    if (g === null) {
      for (const id of ids) this.reply({ kind: 'snapshot', id, error: 'the browser gave no 2D canvas to compose the picture' });
      return;
    }
    composeFrame(g, canvas, false);
    // Encoded now: toBlob waits for the main thread's idle time, which a notebook busy with a
    // map on a software GPU gave only after 7 s, close to Python's time-out.
    const png = pngBytes(picture.toDataURL('image/png'));
    if (png === null) {
      for (const id of ids) this.reply({ kind: 'snapshot', id, error: 'the browser gave no PNG of the canvas' });
      return;
    }
    for (const id of ids) this.model.send({ kind: 'snapshot', id, error: null } satisfies WidgetMessage, undefined, [png.buffer]);
  }

  private reply(message: WidgetMessage): void {
    this.model.send({ ...message });
  }

  /** Runs one stage; a Rust panic stops the view, any other error is said in the status line. */
  private guard(stage: () => void): void {
    if (this.stopped) return;
    try {
      stage();
    } catch (error) {
      const panic = panicMessage();
      if (panic !== undefined) this.fail(`The simulation stopped after an internal error: ${panic}`);
      else this.status.textContent = errorMessage(error);
    }
  }

  private fail(message: string): void {
    this.status.textContent = message;
    this.status.style.color = '#ff8a80';
    this.status.setAttribute('role', 'alert');
    this.stopped = true;
    for (const id of this.snapshots) this.reply({ kind: 'snapshot', id, error: message });
    this.snapshots = [];
    for (const id of this.mapValueRequests) this.reply({ kind: 'map_values', id, error: message });
    this.mapValueRequests = [];
  }
}

/** The PNG's bytes of a `data:image/png;base64,…` URL, or null for another (a browser that could not encode it gives `data:,`). */
function pngBytes(dataUrl: string): Uint8Array<ArrayBuffer> | null {
  const prefix = 'data:image/png;base64,';
  if (!dataUrl.startsWith(prefix)) return null;
  const text = atob(dataUrl.slice(prefix.length));
  const bytes = new Uint8Array(text.length);
  for (let k = 0; k < text.length; k++) bytes[k] = text.charCodeAt(k);
  return bytes;
}

/** The page's styles for what the modes draw over the canvas (style.css's), within the widget. */
const OVERLAY_CSS = `
.twolinks-widget .canvas-overlay { position: absolute; inset: 0; width: 100%; height: 100%; pointer-events: none; }
.twolinks-widget [id='map-inset'] { position: absolute; width: 152px; padding: 6px; border-radius: 8px; background: #10131c;
  border: 1px solid #2a3142; pointer-events: none; }
.twolinks-widget [id='map-inset'] canvas { display: block; width: 152px; height: 152px; }
.twolinks-widget [id='map-inset'] p { margin: 4px 0 0; font-size: 11px; line-height: 1.3; }
.twolinks-widget [id='map-inset'][data-flipped='true'] { border-color: #ff4d4d; }
`;
