// The requestAnimationFrame loop: apply queued input, steer gravity, advance, let the canvas's
// mode draw, report. Every wasm call runs inside a guard: a Rust panic stops the loop and says
// so in #fatal; any other error is shown as a notice and the loop goes on. The optional parts
// (plots, the modes other than the home one, storage, wake lock) run inside their own guards
// (optional.ts): one that throws stops alone. The loop knows the modes only as CanvasModes.
import type { CommandQueue, Command, TapAction } from './commands';
import { errorMessage } from './errors';
import { LowPassVec2, TiltSignCheck, chosenTiltGravity, type TiltChoice } from './gravity';
import { screenAngleDeg, type TiltInput } from './input/tilt';
import type { PointerInput } from './input/pointer';
import type { Interaction } from './interaction';
import type { CanvasModes } from './modes/canvas-modes';
import { HOME_MODE, MODE_NAMES, modeSettingEntries } from './modes/registry';
import type { OptionalParts } from './optional';
import { presetById } from './presets';
import type { Session } from './session';
import { TIME_RATE_MAX, TIME_RATE_MIN, seedSettings, type Settings } from './settings/schema';
import { writeHash } from './settings/share';
import type { SettingsStore } from './settings/store';
import type { Trajectory } from './trajectory';
import type { Controls } from './ui/controls';
import type { ModeButtons } from './ui/mode-buttons';
import type { ModeInfo } from './ui/mode-info';
import type { ParamsPanel } from './ui/params-panel';
import type { Plots } from './ui/plots';
import { showFatal, type StatusView } from './ui/status';
import type { CanvasSizeTracker } from './canvas-size';
import { panicMessage } from './wasm/loader';
import type { DeviceRecovery } from './recovery';
import type { PendulumSnapshot } from './wasm/pendulum';
import type { CanvasSize, Renderer } from './wasm/renderer';
import type { WakeLockKeeper } from './wake-lock';

/** A single step advances one 60 Hz frame of simulated time. */
const SINGLE_STEP_SECS = 1 / 60;
/** Time constant of the tilt low-pass filter. */
const TILT_TAU_SECS = 0.1;

export interface LoopParts {
  readonly session: Session;
  readonly renderer: Renderer;
  readonly canvasSize: CanvasSizeTracker;
  readonly commands: CommandQueue;
  readonly pointer: PointerInput;
  readonly interaction: Interaction;
  readonly tilt: TiltInput;
  /** Null when it could not start (optional.ts). */
  readonly wakeLock: WakeLockKeeper | null;
  readonly controls: Controls;
  readonly modeButtons: ModeButtons;
  readonly modeInfo: ModeInfo;
  readonly paramsPanel: ParamsPanel;
  readonly status: StatusView;
  readonly trajectory: Trajectory;
  /** What the canvas can show. */
  readonly modes: CanvasModes;
  /** The guards of the optional parts. */
  readonly optional: OptionalParts;
  readonly store: SettingsStore;
  /** Says whether the GPU can draw; after a device loss, gets a new one. */
  readonly recovery: DeviceRecovery;
  /** Called once, after the first frame has been drawn. */
  readonly onFirstFrame: () => void;
}

/** A frame's clock: the modes' time, ms (performance.now()'s timebase), and the simulation's step, s of wall time. */
export interface FramePace {
  readonly timeMs: number;
  readonly dtSecs: number;
}

/**
 * A part that sees every frame (a recording): it may pace the frames, draw one frame at another
 * size, and takes each frame right after it is drawn, while the canvas still holds it.
 */
export interface FrameTap {
  /** This frame's clock (`device` is the browser's), or null to skip the frame. */
  pace(device: FramePace): FramePace | null;
  /** A drawing-buffer size for this frame only (a larger snapshot), else null. */
  frameSize(current: CanvasSize): CanvasSize | null;
  /** The mode has drawn this frame (same task: the canvas holds it), at simulated time `simTimeSecs`. */
  drawn(pace: FramePace, simTimeSecs: number): void;
  /** A command for the tap: start or stop a clip, or take a snapshot. */
  act(action: TapAction): void;
}

/** Who gives the loop its frames: the browser's animation frames, or a test, one at a time. */
export interface FrameClock {
  /** The browser's frames are ignored until `release`; `step` runs each frame instead. */
  hold(): void;
  /** Runs one frame at `nowMs` (performance.now()'s timebase) while held. */
  step(nowMs: number): void;
  /** The browser's frames run the loop again. */
  release(): void;
}

export class FrameLoop implements FrameClock {
  /** Frames drawn so far. */
  frames = 0;
  private lastFrameMs: number | null = null;
  private stopped = false;
  /** A test gives the frames (`hold`): the browser's are ignored. */
  private held = false;
  /** An animation frame is requested and has not run yet. */
  private framePending = false;
  private stepPending = false;
  private tiltSeen = false;
  private shownFault: string | undefined;
  private readonly tiltFilter = new LowPassVec2(TILT_TAU_SECS);
  private readonly tiltCheck = new TiltSignCheck();
  private tiltChoice: TiltChoice | null = null;
  /** Live plots: attached after the first frame, when their chunk has arrived (main.ts). */
  private plots: Plots | null = null;
  /** Clips and snapshots: attached after the first frame, like the plots. */
  private tap: FrameTap | null = null;

  constructor(private readonly parts: LoopParts) {}

  attachPlots(plots: Plots): void {
    this.plots = plots;
  }

  attachTap(tap: FrameTap): void {
    this.tap = tap;
  }

  start(): void {
    this.requestFrame();
  }

  hold(): void {
    this.held = true;
  }

  step(nowMs: number): void {
    if (!this.held) throw new Error('FrameLoop.step: hold the frames first');
    this.frame(nowMs);
  }

  release(): void {
    this.held = false;
    this.requestFrame();
  }

  private requestFrame(): void {
    if (this.framePending || this.stopped) return;
    this.framePending = true;
    requestAnimationFrame(this.animationFrame);
  }

  /** The browser's frame: runs the loop unless a test holds the frames. */
  private readonly animationFrame = (nowMs: number): void => {
    this.framePending = false;
    if (this.held) return;
    this.frame(nowMs);
    this.requestFrame();
  };

  private readonly frame = (nowMs: number): void => {
    if (this.stopped) return;
    const wallDtSecs = this.lastFrameMs === null ? 0 : Math.max(0, (nowMs - this.lastFrameMs) / 1000);
    this.lastFrameMs = nowMs;
    const { session, renderer, status, modes, optional, canvasSize } = this.parts;
    const tap = this.tap;
    const device: FramePace = { timeMs: nowMs, dtSecs: wallDtSecs };
    const pace = tap === null ? device : optional.ask('capture', () => tap.pace(device), device);
    this.guard(() => this.applyCommands(nowMs));
    // The encoder is behind and the page waits for it: the keys and buttons still act (Stop among them).
    if (pace === null) return;
    const { timeMs, dtSecs } = pace;

    this.guard(() => {
      const size = canvasSize.takeChange();
      const oneFrame = tap === null ? null : optional.ask('capture', () => tap.frameSize(canvasSize.current()), null);
      renderer.coverCorner(oneFrame === null ? status.coveredCorner() : [0, 0]);
      if (oneFrame === null) {
        if (size !== null) renderer.resize(size);
        return;
      }
      renderer.resize(oneFrame);
      canvasSize.reapply();
    });
    let snapshot: PendulumSnapshot | null = null;
    this.guard(() => {
      this.readTilt(wallDtSecs);
      const mode = modes.current(session);
      const samples = this.parts.pointer.drain();
      if (mode.takePointer !== undefined) mode.takePointer(samples, renderer, session, nowMs);
      else this.parts.interaction.apply(samples, renderer.framing(), nowMs, mode.grabs);
      this.steerGravity();
      this.advance(dtSecs);
      snapshot = session.pendulum.snapshot();
      this.parts.trajectory.record(snapshot);
    });
    this.guard(() => {
      if (!this.parts.recovery.canDraw()) return;
      modes.current(session).draw(renderer, session, timeMs);
      const simTimeSecs = snapshot?.tSecs;
      if (tap !== null && simTimeSecs !== undefined) optional.run('capture', () => tap.drawn(pace, simTimeSecs));
      this.frames += 1;
      if (this.frames === 1) {
        // Navigation → first frame, for scripts/bench-web.ts (startTime: ms since navigation).
        performance.mark('twolinks:first-frame');
        this.parts.onFirstFrame();
      }
    });
    const plots = this.plots;
    const shown = snapshot as PendulumSnapshot | null;
    if (plots !== null && shown !== null) optional.run('plots', () => plots.update(session.pendulum, shown, nowMs));
    if (shown !== null) status.update({ source: session.source, snapshot: shown, paused: session.paused }, nowMs);
    const { store, wakeLock } = this.parts;
    optional.run('storage', () => store.maybeSave(() => session.settings(), nowMs));
    this.parts.controls.sync(session, this.tiltSeen, this.tiltChoice);
    this.parts.modeButtons.sync(session.mode);
    // Each mode's panel (a mode runs in its own guard, modes/mode.ts guardedMode).
    const shownMode = modes.current(session);
    for (const mode of modes.all()) mode.sync?.(session, mode === shownMode);
    this.parts.modeInfo.sync(shownMode.name);
    status.showModeReadout(shownMode.hud ? shownMode.name : '', shownMode.hud ? shownMode.readout() : '');
    if (wakeLock !== null) optional.run('wake-lock', () => wakeLock.want(session.source === 'tilt'));
  };

  /** Runs one stage; a panic ends the loop, any other error becomes a notice. */
  private guard(stage: () => void): void {
    if (this.stopped) return;
    try {
      stage();
    } catch (error) {
      const panic = panicMessage();
      if (panic !== undefined) {
        this.stopped = true;
        showFatal(`The simulation stopped after an internal error: ${panic}`);
        return;
      }
      this.parts.status.notify(errorMessage(error), 'error');
    }
  }

  private applyCommands(nowMs: number): void {
    for (const command of this.parts.commands.drain()) this.apply(command, nowMs);
  }

  /** Drops any grab: the pointer's and the pendulum's. */
  private letGo(): void {
    const { session, interaction } = this.parts;
    interaction.forget();
    if (session.pendulum.grabbed() !== undefined) session.pendulum.release();
  }

  private apply(command: Command, nowMs: number): void {
    const { session, modes } = this.parts;
    switch (command.kind) {
      case 'togglePause':
        session.paused = !session.paused;
        break;
      case 'step':
        session.paused = true;
        this.stepPending = true;
        break;
      case 'reset':
        this.letGo();
        session.pendulum.reset();
        this.parts.trajectory.clear();
        break;
      case 'clearTrace':
        session.pendulum.clearTrace();
        break;
      case 'gravityDown':
        session.gravityDown();
        break;
      case 'rotateGravity':
        session.rotateGravity(command.angleDeg);
        break;
      case 'useTilt':
        if (this.tiltSeen) session.source = 'tilt';
        break;
      case 'timeRate':
        session.timeRate = Math.min(TIME_RATE_MAX, Math.max(TIME_RATE_MIN, command.rate));
        break;
      case 'invertAxes':
        session.invertAxes = command.invert;
        break;
      case 'preset': {
        const preset = presetById(command.id);
        if (preset === undefined) break;
        this.parts.interaction.forget();
        session.applyPreset(preset);
        this.startedOver();
        break;
      }
      case 'applySettings':
        this.applySettings(command.settings);
        break;
      case 'resetToSeed':
        this.applySettings(seedSettings());
        session.gravityDown();
        session.paused = false;
        break;
      case 'mode':
        modes.switchTo(command.mode, session);
        break;
      case 'toggleMode':
        modes.toggle(command.mode, session);
        break;
      case 'modeAction':
        command.run(session, nowMs);
        break;
      case 'openStart':
        this.openStart(command);
        break;
      case 'showMode':
        this.showMode(command.mode, command.settings);
        break;
      case 'capture': {
        const tap = this.tap;
        if (tap === null) this.parts.status.notify('Clips and snapshots are still loading: try again in a moment.', 'capture-loading');
        else this.parts.optional.run('capture', () => tap.act(command.action));
        break;
      }
    }
  }

  /** A start picked by a mode: a new run in the home view, and the address bar's link carries it. */
  private openStart(start: { thetaARad: number; thetaBRad: number; omegaARadps: number; omegaBRadps: number }): void {
    const { session, optional } = this.parts;
    const { thetaARad, thetaBRad, omegaARadps, omegaBRadps } = start;
    this.applySettings({ ...session.settings(), thetaARad, thetaBRad, omegaARadps, omegaBRadps, mode: HOME_MODE });
    optional.run('share', () => void writeHash(session.settings()));
  }

  /** Mode `mode` shown with `given` of its settings (its own link keys), each read as a link's; a refused one is named. */
  private showMode(mode: string, given: Readonly<Record<string, number>>): void {
    const { session, status, modes } = this.parts;
    const name = MODE_NAMES.find((known) => known === mode);
    if (name === undefined) {
      status.notify(`There is no view called "${mode}".`, 'show-mode');
      return;
    }
    const draft = { ...session.modeSettings };
    const entries = modeSettingEntries();
    for (const [key, value] of Object.entries(given)) {
      const linkKey = `${name}.${key}`;
      const entry = entries.find((candidate) => candidate.key === linkKey);
      const problem = entry === undefined ? 'no such setting' : entry.read(value, draft, session.modeSettings);
      if (problem !== null) {
        status.notify(`${linkKey}: ${problem}`, 'show-mode');
        return;
      }
    }
    Object.assign(session.modeSettings, draft);
    modes.switchTo(name, session);
  }

  private applySettings(settings: Settings): void {
    this.parts.interaction.forget();
    this.parts.session.applySettings(settings);
    this.parts.store.markApplied(settings);
    this.startedOver();
  }

  /** A new simulation: a new recording, the panel shows its values. */
  private startedOver(): void {
    this.shownFault = undefined;
    for (const mode of this.parts.modes.all()) mode.startedOver?.();
    this.parts.trajectory.clear();
    this.parts.paramsPanel.refresh();
  }

  /** Hands the session's gravity to the simulation (its ledger books the change as work). */
  private steerGravity(): void {
    const { session } = this.parts;
    const gravity = session.gravity();
    const applied = session.pendulum.gravity();
    if (applied.x !== gravity.x || applied.y !== gravity.y) session.pendulum.setGravity(gravity);
  }

  /**
   * Latest tilt samples → filtered gravity; the first real sample (motion or orientation)
   * hands steering to tilt. The sign check (gravity.ts) picks the source and motion's sign.
   */
  private readTilt(wallDtSecs: number): void {
    const { tilt, session } = this.parts;
    const motion = tilt.sample();
    const orientation = tilt.orientation();
    const choice = this.tiltCheck.update(motion, orientation);
    this.tiltChoice = choice;
    if (choice === null) return;
    const raw = chosenTiltGravity(choice, motion, orientation, screenAngleDeg(), session.invertAxes);
    if (raw === null) return;
    if (!this.tiltSeen) {
      this.tiltSeen = true;
      session.source = 'tilt';
    }
    session.tiltGravity = this.tiltFilter.update(raw, wallDtSecs);
  }

  private advance(wallDtSecs: number): void {
    const { session } = this.parts;
    let simDtSecs = session.paused ? 0 : wallDtSecs * session.timeRate;
    if (this.stepPending) {
      this.stepPending = false;
      simDtSecs = SINGLE_STEP_SECS;
    }
    if (simDtSecs > 0) session.pendulum.advance(simDtSecs);
    const fault = session.pendulum.lastFault();
    if (fault !== undefined && fault !== this.shownFault) {
      this.shownFault = fault;
      this.parts.status.notify(`Step undone: ${fault}`, 'step-undone');
    }
  }
}
