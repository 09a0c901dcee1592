// What the page is doing right now: the current simulation and how gravity is steered.
// Only the loop (and the params panel's synchronous validation) call into it.
import { DOWN, STANDARD_GRAVITY_MPS2, rotateVec, unitOr, type Vec2 } from './gravity';
import { Simulation } from './loader';
import { readLinkParams, type LinkParams } from './model';
import type { CanvasView } from './commands';
import type { Preset } from './presets';
import { SEED_ICON_RUN_SECS, SEED_SETTINGS, settingsFromPreset, type Settings } from './settings';

export type GravitySource = 'tilt' | 'pointer' | 'fixed';

export class Session {
  sim: Simulation;
  /** The preset the run started from (its id is shared and saved). */
  presetId: string;
  /** What `reset` returns to: θa, θb (rad), ωa, ωb (rad/s). */
  initialState: readonly [number, number, number, number];
  paused = false;
  /** Simulated seconds per wall-clock second, 0.1–2. */
  timeRate = 1;
  invertAxes = false;
  source: GravitySource = 'fixed';
  /** |g| of the chosen planet, m/s². */
  gMagMps2: number;
  /** Direction of gravity when the pointer or keyboard steers it (unit, physics axes). */
  fixedDir: Vec2 = DOWN;
  /** Latest filtered tilt gravity at 1× Earth (screen axes), m/s². */
  tiltGravity: Vec2 | null = null;
  dampingA = 0;
  dampingB = 0;
  /** What the canvas shows. */
  view: CanvasView = 'live';
  /** The icon's run length the renderer last accepted, s. */
  iconRunSecs = SEED_ICON_RUN_SECS;

  constructor(settings: Settings = SEED_SETTINGS) {
    this.presetId = settings.presetId;
    this.gMagMps2 = settings.gMagMps2;
    this.initialState = Session.stateOf(settings);
    this.sim = Session.build(settings, this.gravity());
    this.adoptView(settings);
  }

  private static stateOf(s: Settings): readonly [number, number, number, number] {
    return [s.thetaARad, s.thetaBRad, s.omegaARadps, s.omegaBRadps];
  }

  private static build(settings: Settings, gravity: Vec2): Simulation {
    const sim = new Simulation(
      { ...settings.links, g_x: gravity.x, g_y: gravity.y },
      settings.thetaARad,
      settings.thetaBRad,
      settings.omegaARadps,
      settings.omegaBRadps,
    );
    try {
      sim.setDamping(settings.dampingA, settings.dampingB);
    } catch (error) {
      sim.free();
      throw error;
    }
    return sim;
  }

  private adoptView(settings: Settings): void {
    this.dampingA = settings.dampingA;
    this.dampingB = settings.dampingB;
    this.timeRate = settings.timeRate;
    this.invertAxes = settings.invertAxes;
    this.view = settings.view;
    this.iconRunSecs = settings.iconRunSecs;
  }

  /** The gravity the simulation should have now, m/s², physics axes. */
  gravity(): Vec2 {
    if (this.source === 'tilt' && this.tiltGravity !== null) {
      const gScale = this.gMagMps2 / STANDARD_GRAVITY_MPS2;
      return { x: this.tiltGravity.x * gScale, y: this.tiltGravity.y * gScale };
    }
    return { x: this.fixedDir.x * this.gMagMps2, y: this.fixedDir.y * this.gMagMps2 };
  }

  linkParams(): LinkParams {
    return readLinkParams(this.sim.params());
  }

  /** What a link or storage would carry now: live constants, the run's start, view settings. */
  settings(): Settings {
    const [thetaARad, thetaBRad, omegaARadps, omegaBRadps] = this.initialState;
    return {
      presetId: this.presetId,
      links: this.linkParams(),
      gMagMps2: this.gMagMps2,
      thetaARad,
      thetaBRad,
      omegaARadps,
      omegaBRadps,
      dampingA: this.dampingA,
      dampingB: this.dampingB,
      timeRate: this.timeRate,
      invertAxes: this.invertAxes,
      view: this.view,
      iconRunSecs: this.iconRunSecs,
    };
  }

  /** A preset's scenario; damping, time rate, axes and the view stay as they are. */
  applyPreset(preset: Preset): void {
    this.applySettings(settingsFromPreset(preset, this.settings()));
  }

  /** Rebuilds the simulation from settings; the old one is freed after the new one exists. */
  applySettings(settings: Settings): void {
    const previousGMag = this.gMagMps2;
    this.gMagMps2 = settings.gMagMps2;
    let next: Simulation;
    try {
      next = Session.build(settings, this.gravity());
    } catch (error) {
      this.gMagMps2 = previousGMag;
      throw error;
    }
    const previous = this.sim;
    this.sim = next;
    this.presetId = settings.presetId;
    this.initialState = Session.stateOf(settings);
    this.adoptView(settings);
    previous.free();
  }

  gravityDown(): void {
    this.fixedDir = DOWN;
    this.source = 'fixed';
  }

  /** Arrow keys: turns the current direction by `angleDeg`, counter-clockwise positive. */
  rotateGravity(angleDeg: number): void {
    this.fixedDir = rotateVec(unitOr(this.gravity(), this.fixedDir), angleDeg);
    this.source = 'fixed';
  }

  steerByPointer(gravity: Vec2): void {
    this.fixedDir = unitOr(gravity, this.fixedDir);
    this.source = 'pointer';
  }
}
