// What the page is doing right now: the current simulation and how gravity is steered.
// Only the loop (and the params panel's synchronous validation) call into it.
import { DOWN, STANDARD_GRAVITY_MPS2, rotateVec, unitOr, type Vec2 } from './gravity';
import { Simulation } from './loader';
import { readLinkParams, type LinkParams } from './model';
import { DEFAULT_PRESET, type Preset } from './presets';

export type GravitySource = 'tilt' | 'pointer' | 'fixed';

export class Session {
  sim: Simulation;
  preset: Preset;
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

  constructor(preset: Preset = DEFAULT_PRESET) {
    this.preset = preset;
    this.gMagMps2 = preset.gMagMps2;
    this.sim = Session.build(preset, this.gravity());
  }

  private static build(preset: Preset, gravity: Vec2): Simulation {
    return new Simulation(
      { ...preset.links, g_x: gravity.x, g_y: gravity.y },
      preset.thetaARad,
      preset.thetaBRad,
      0,
      0,
    );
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

  /** Rebuilds the simulation from a preset; the old one is freed after the new one exists. */
  applyPreset(preset: Preset): void {
    const previousGMag = this.gMagMps2;
    this.gMagMps2 = preset.gMagMps2;
    let next: Simulation;
    try {
      next = Session.build(preset, this.gravity());
      next.setDamping(this.dampingA, this.dampingB);
    } catch (error) {
      this.gMagMps2 = previousGMag;
      throw error;
    }
    const previous = this.sim;
    this.sim = next;
    this.preset = preset;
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
