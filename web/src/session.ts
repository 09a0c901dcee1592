// What the page is doing right now: the current pendulum, what the canvas shows and how
// gravity is steered. Only the loop (and the params panel's synchronous validation) call into it;
// a mode sees it as a ModeSession (modes/mode.ts), its own settings in `modeSettings`.
import { DOWN, STANDARD_GRAVITY_MPS2, rotateVec, unitOr, type Vec2 } from './gravity';
import type { ModeSession } from './modes/mode';
import { HOME_MODE, modeSettings, type ModeName, type ModeSettings } from './modes/registry';
import type { Preset } from './presets';
import { seedSettings, settingsFromPreset, type Settings } from './settings/schema';
import type { LinkParams, StartState } from './wasm/constants';
import { Pendulum } from './wasm/pendulum';

export type GravitySource = 'tilt' | 'pointer' | 'fixed';

export class Session implements ModeSession<ModeSettings> {
  pendulum: Pendulum;
  /** The preset the run started from (its id is shared and saved). */
  presetId: string;
  /** What `reset` returns to. */
  initialState: StartState;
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
  mode: ModeName = HOME_MODE;
  /** The modes' settings, as each mode last accepted them (they write here). */
  modeSettings: ModeSettings;

  constructor(settings: Settings = seedSettings()) {
    this.presetId = settings.presetId;
    this.gMagMps2 = settings.gMagMps2;
    this.initialState = Session.stateOf(settings);
    this.modeSettings = modeSettings(settings);
    this.pendulum = Session.build(settings, this.gravity());
    this.adoptViewSettings(settings);
  }

  private static stateOf(s: Settings): StartState {
    return { thetaARad: s.thetaARad, thetaBRad: s.thetaBRad, omegaARadps: s.omegaARadps, omegaBRadps: s.omegaBRadps };
  }

  private static build(settings: Settings, gravity: Vec2): Pendulum {
    const pendulum = new Pendulum({ ...settings.links, g_x: gravity.x, g_y: gravity.y }, Session.stateOf(settings));
    try {
      pendulum.setDamping({ cA: settings.dampingA, cB: settings.dampingB });
    } catch (error) {
      pendulum.free();
      throw error;
    }
    return pendulum;
  }

  private adoptViewSettings(settings: Settings): void {
    this.dampingA = settings.dampingA;
    this.dampingB = settings.dampingB;
    this.timeRate = settings.timeRate;
    this.invertAxes = settings.invertAxes;
    this.mode = settings.mode;
    this.modeSettings = modeSettings(settings);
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
    return this.pendulum.linkParams();
  }

  /** What a link or storage would carry now: live constants, the run's start, view settings. */
  settings(): Settings {
    return {
      presetId: this.presetId,
      links: this.linkParams(),
      gMagMps2: this.gMagMps2,
      ...this.initialState,
      dampingA: this.dampingA,
      dampingB: this.dampingB,
      timeRate: this.timeRate,
      invertAxes: this.invertAxes,
      mode: this.mode,
      ...modeSettings(this.modeSettings),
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
    let next: Pendulum;
    try {
      next = Session.build(settings, this.gravity());
    } catch (error) {
      this.gMagMps2 = previousGMag;
      throw error;
    }
    const previous = this.pendulum;
    this.pendulum = next;
    this.presetId = settings.presetId;
    this.initialState = Session.stateOf(settings);
    this.adoptViewSettings(settings);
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
