// `Pendulum`: the page's typed handle on one simulated pendulum, wrapping the generated
// `Pendulum` of the bindings (as rapier.js wraps its Raw* types). Values in and out are named objects in SI
// units and physics axes (m from the pivot O, y up; rad from +x counter-clockwise). A refused
// input throws an Error naming the field, and nothing changes.
import type { GrabTarget, Pendulum as RawPendulum } from '../../../crates/wasm/pkg/webgpu/twolinks_wasm.js';
import type { Vec2 } from '../gravity';
import { layoutReader, type LinkParams, type ParamsObject, type StartState } from './constants';
import { bindings } from './loader';

export type { GrabTarget };

/** Joint damping, N·m·s/rad: `cA` at O, `cB` at p. */
export interface Damping {
  readonly cA: number;
  readonly cB: number;
}

/**
 * The energy and its ledger: since the ledger started (t = 0, or the last jump: constants
 * changed, state set or posed), the work W done on the pendulum by gravity changes, the hand and
 * damping. `driftJ` = E − E₀ − W is then the integrator's own error, held or damped alike.
 */
export interface Energies {
  readonly totalJ: number;
  readonly kineticJ: number;
  /** With the pivot O as zero. */
  readonly potentialJ: number;
  /** E₀: the energy when the ledger started. */
  readonly initialJ: number;
  readonly workGravityJ: number;
  readonly workHandJ: number;
  /** ≤ 0: damping only takes energy. */
  readonly workDampingJ: number;
  /** E − E₀ − W. */
  readonly driftJ: number;
}

/** The links' points, m from O (y up). */
export interface LinkPointsM {
  readonly pivot: Vec2;
  readonly aStart: Vec2;
  /** a′, the outer end of link A. */
  readonly aEnd: Vec2;
  /** p, the second pivot. */
  readonly p: Vec2;
  readonly bStart: Vec2;
  /** b′, the outer end of link B (the trace follows it). */
  readonly bEnd: Vec2;
}

/** The pendulum at one moment. */
export interface PendulumSnapshot extends StartState {
  readonly tSecs: number;
  /** m/s², y up. */
  readonly gravity: Vec2;
  readonly damping: Damping;
  readonly energy: Energies;
  readonly points: LinkPointsM;
}

const SNAPSHOT_NAMES = [
  't_secs',
  'theta_a_rad',
  'theta_b_rad',
  'omega_a_radps',
  'omega_b_radps',
  'g_x_mps2',
  'g_y_mps2',
  'c_a_nms',
  'c_b_nms',
  'total_j',
  'kinetic_j',
  'potential_j',
  'initial_j',
  'work_gravity_j',
  'work_hand_j',
  'work_damping_j',
  'drift_j',
  'a_start_x_m',
  'a_start_y_m',
  'a_end_x_m',
  'a_end_y_m',
  'p_x_m',
  'p_y_m',
  'b_start_x_m',
  'b_start_y_m',
  'b_end_x_m',
  'b_end_y_m',
] as const;
type SnapshotName = (typeof SNAPSHOT_NAMES)[number];

/** Where each named number sits in the build's snapshot. */
const snapshotIndices = layoutReader((c) => c.snapshotFields, SNAPSHOT_NAMES);

function gravityOf(params: ParamsObject): Vec2 {
  return { x: params.g_x, y: params.g_y };
}

function energies(get: (name: SnapshotName) => number): Energies {
  return {
    totalJ: get('total_j'),
    kineticJ: get('kinetic_j'),
    potentialJ: get('potential_j'),
    initialJ: get('initial_j'),
    workGravityJ: get('work_gravity_j'),
    workHandJ: get('work_hand_j'),
    workDampingJ: get('work_damping_j'),
    driftJ: get('drift_j'),
  };
}

/** The handles behind the wrappers, for renderer.ts. */
const raws = new WeakMap<Pendulum, RawPendulum>();

export function rawPendulum(pendulum: Pendulum): RawPendulum {
  const raw = raws.get(pendulum);
  if (raw === undefined) throw new Error('this pendulum was freed');
  return raw;
}

export class Pendulum {
  private readonly raw: RawPendulum;
  /** The gravity last handed to the simulation (the loop compares it every frame). */
  private appliedGravity: Vec2;
  private linkChanges = 0;

  /** A pendulum with `params` (the seed's for missing keys) at `start`, t = 0, undamped. */
  constructor(params: Partial<ParamsObject>, start: StartState) {
    this.raw = new (bindings().Pendulum)(params, start.thetaARad, start.thetaBRad, start.omegaARadps, start.omegaBRadps);
    raws.set(this, this.raw);
    this.appliedGravity = gravityOf(this.raw.params());
  }

  /** Advances one animation frame of simulated time, s; returns the sub-steps taken. */
  advance(frameDtSecs: number): number {
    return this.raw.advance(frameDtSecs);
  }

  snapshot(): PendulumSnapshot {
    const v = this.raw.snapshot();
    const at = snapshotIndices();
    const get = (name: SnapshotName): number => v[at[name]] ?? Number.NaN;
    const point = (x: SnapshotName, y: SnapshotName): Vec2 => ({ x: get(x), y: get(y) });
    return {
      tSecs: get('t_secs'),
      thetaARad: get('theta_a_rad'),
      thetaBRad: get('theta_b_rad'),
      omegaARadps: get('omega_a_radps'),
      omegaBRadps: get('omega_b_radps'),
      gravity: point('g_x_mps2', 'g_y_mps2'),
      damping: { cA: get('c_a_nms'), cB: get('c_b_nms') },
      energy: energies(get),
      points: {
        pivot: { x: 0, y: 0 },
        aStart: point('a_start_x_m', 'a_start_y_m'),
        aEnd: point('a_end_x_m', 'a_end_y_m'),
        p: point('p_x_m', 'p_y_m'),
        bStart: point('b_start_x_m', 'b_start_y_m'),
        bEnd: point('b_end_x_m', 'b_end_y_m'),
      },
    };
  }

  /** The constants in use, gravity included. */
  params(): ParamsObject {
    return this.raw.params();
  }

  /** The link constants in use. */
  linkParams(): LinkParams {
    const { g_x, g_y, ...links } = this.raw.params();
    return links;
  }

  /** Replaces the keys given; state, time and trace go on. */
  setParams(params: Partial<ParamsObject>): void {
    this.raw.setParams(params);
    if ('g_x' in params || 'g_y' in params) this.appliedGravity = gravityOf(this.raw.params());
    if (Object.keys(params).some((key) => key !== 'g_x' && key !== 'g_y')) this.linkChanges += 1;
  }

  /** Counts the changes of the link constants (not gravity): "is it the same model?" without reading them. */
  get linksRevision(): number {
    return this.linkChanges;
  }

  /** m/s², y up; effective from the next sub-step. */
  setGravity(gravity: Vec2): void {
    this.raw.setGravity(gravity.x, gravity.y);
    this.appliedGravity = { x: gravity.x, y: gravity.y };
  }

  /** The pendulum's natural time unit τ under the gravity in use, s (NaN without gravity). */
  swingTimeSecs(): number {
    return this.raw.swingTimeSecs();
  }

  /** The gravity in use, m/s² (y up), without a snapshot. */
  gravity(): Vec2 {
    return this.appliedGravity;
  }

  setDamping(damping: Damping): void {
    this.raw.setDamping(damping.cA, damping.cB);
  }

  /** Jumps to `state`; time and trace go on. */
  setState(state: StartState): void {
    this.raw.setState(state.thetaARad, state.thetaBRad, state.omegaARadps, state.omegaBRadps);
  }

  /** Back to the start at t = 0 with an empty trace; lets go of a grab. */
  reset(): void {
    this.raw.reset();
  }

  clearTrace(): void {
    this.raw.clearTrace();
  }

  /** Holds what lies within `radiusM` of `pointM`; undefined for the background. */
  grab(pointM: Vec2, radiusM: number): GrabTarget | undefined {
    return this.raw.grab(pointM.x, pointM.y, radiusM);
  }

  /** Moves the hand to `pointM`, moving at `velocityMps`. */
  moveGrab(pointM: Vec2, velocityMps: Vec2): void {
    this.raw.moveGrab(pointM.x, pointM.y, velocityMps.x, velocityMps.y);
  }

  /**
   * Poses the pendulum by the held point while time stands still: the links turn so it is at
   * `pointM` (or as near as they reach), nearest the pose before, at rest; `t` stays.
   */
  poseGrab(pointM: Vec2): void {
    this.raw.poseGrab(pointM.x, pointM.y);
  }

  /** Lets go: the pendulum keeps the velocity the hand gave it. */
  release(): void {
    this.raw.release();
  }

  grabbed(): GrabTarget | undefined {
    return this.raw.grabbed();
  }

  /** The message of the last sub-step that went non-finite and was undone. */
  lastFault(): string | undefined {
    return this.raw.lastFault();
  }

  /** Frees the wasm memory; the pendulum is unusable afterwards. */
  free(): void {
    raws.delete(this);
    this.raw.free();
  }
}
