// The seed model's right-hand side and classic RK4 in TypeScript: a line-for-line port of
// crates/core/src/model.rs (`Model::new`, `derivative`, undamped) and
// crates/core/src/integrate/rk4.rs (`rk4_step`), so the benchmark races the same work.
// Math.sin/Math.cos stand in for the core's fdlibm-style `sin_cos`; both are within an ulp,
// which is why the page checks agreement to 1e-9 rad rather than bit-for-bit.
import type { ParamsObject } from '../wasm/constants';

/** The constant groups of the equations, precomputed once as in `Model::new`. */
export class SeedModel {
  /** `M₃₃ = I_a + m_a x_a² + m_b x_p²`, kg·m². */
  readonly mAa: number;
  /** `M₄₄ = I_b + m_b x_b²`, kg·m². */
  readonly mBb: number;
  /** `m_b x_p x_b`: amplitude of `M₃₄ = m_b x_p x_b cos(θa − θb)`, kg·m². */
  readonly kAb: number;
  /** `m_a x_a + m_b x_p`, kg·m. */
  readonly qA: number;
  /** `m_b x_b`, kg·m. */
  readonly qB: number;
  readonly gXMps2: number;
  readonly gYMps2: number;

  constructor(p: Readonly<ParamsObject>) {
    this.mAa = p.I_a + p.m_a * p.x_a * p.x_a + p.m_b * p.x_p * p.x_p;
    this.mBb = p.I_b + p.m_b * p.x_b * p.x_b;
    this.kAb = p.m_b * p.x_p * p.x_b;
    this.qA = p.m_a * p.x_a + p.m_b * p.x_p;
    this.qB = p.m_b * p.x_b;
    this.gXMps2 = p.g_x;
    this.gYMps2 = p.g_y;
  }

  /**
   * `ẋ = M⁻¹·F` at `x = (θa, θb, ωa, ωb)`, written into `out`: the 2×2 speed block by Cramer's
   * rule, `cos(θa − θb)` and `sin(θb − θa)` from the angles' own sines and cosines.
   */
  derivative(x: Float64Array, out: Float64Array): void {
    const thetaA = x[0] ?? NaN;
    const thetaB = x[1] ?? NaN;
    const omegaA = x[2] ?? NaN;
    const omegaB = x[3] ?? NaN;
    const sinA = Math.sin(thetaA);
    const cosA = Math.cos(thetaA);
    const sinB = Math.sin(thetaB);
    const cosB = Math.cos(thetaB);
    const cosAb = cosA * cosB + sinA * sinB;
    const sinBa = sinB * cosA - cosB * sinA;
    const gX = this.gXMps2;
    const gY = this.gYMps2;
    const kAb = this.kAb;
    // The seed has no damping: model.rs's c terms are zero and left out here.
    const fA = this.qA * (gY * cosA - gX * sinA) + kAb * omegaB * omegaB * sinBa;
    const fB = this.qB * (gY * cosB - gX * sinB) - kAb * omegaA * omegaA * sinBa;
    const mAa = this.mAa;
    const mBb = this.mBb;
    const mAb = kAb * cosAb;
    const invDet = 1 / (mAa * mBb - mAb * mAb);
    out[0] = omegaA;
    out[1] = omegaB;
    out[2] = (mBb * fA - mAb * fB) * invDet;
    out[3] = (mAa * fB - mAb * fA) * invDet;
  }
}

/** Scratch for one RK4 step, allocated once so the timed loop allocates nothing (as in Rust). */
export class Rk4Scratch {
  readonly k1 = new Float64Array(4);
  readonly k2 = new Float64Array(4);
  readonly k3 = new Float64Array(4);
  readonly k4 = new Float64Array(4);
  readonly stage = new Float64Array(4);
}

/** `out = y + h·k`, component-wise (`scalar::axpy`). */
function axpy(y: Float64Array, h: number, k: Float64Array, out: Float64Array): void {
  for (let i = 0; i < 4; i++) out[i] = (y[i] ?? NaN) + h * (k[i] ?? NaN);
}

/** One RK4 step of `hSecs` in place: `x ← x + h/6·(k₁ + 2k₂ + 2k₃ + k₄)` (`rk4_step`). */
export function rk4Step(model: SeedModel, x: Float64Array, hSecs: number, s: Rk4Scratch): void {
  const halfH = 0.5 * hSecs;
  model.derivative(x, s.k1);
  axpy(x, halfH, s.k1, s.stage);
  model.derivative(s.stage, s.k2);
  axpy(x, halfH, s.k2, s.stage);
  model.derivative(s.stage, s.k3);
  axpy(x, hSecs, s.k3, s.stage);
  model.derivative(s.stage, s.k4);
  const sixthH = hSecs / 6;
  for (let i = 0; i < 4; i++) {
    const k1 = s.k1[i] ?? NaN;
    const k2 = s.k2[i] ?? NaN;
    const k3 = s.k3[i] ?? NaN;
    const k4 = s.k4[i] ?? NaN;
    x[i] = (x[i] ?? NaN) + sixthH * (k1 + 2 * (k2 + k3) + k4);
  }
}

/** `steps` RK4 steps of `dtSecs` from `state` (not modified); returns the final state. */
export function rk4StepsTs(model: SeedModel, state: ArrayLike<number>, steps: number, dtSecs: number): Float64Array {
  if (state.length !== 4) throw new Error('state must hold 4 numbers: thetaA, thetaB, omegaA, omegaB');
  const x = Float64Array.from(state);
  const scratch = new Rk4Scratch();
  for (let step = 0; step < steps; step++) rk4Step(model, x, dtSecs, scratch);
  return x;
}
