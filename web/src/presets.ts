// Starting scenarios. Selecting one rebuilds the simulation (a new pendulum, the old one freed).
// The seed's links, gravity and angles are Rust's (wasm/constants.ts); the others vary them.
import { constants, type LinkParams } from './wasm/constants';

export interface Preset {
  readonly id: string;
  readonly label: string;
  readonly links: Readonly<LinkParams>;
  /** |g|, m/s²; the direction stays whatever steers gravity (down, tilt, pointer). */
  readonly gMagMps2: number;
  readonly thetaARad: number;
  readonly thetaBRad: number;
}

const deg = (angleDeg: number): number => (angleDeg * Math.PI) / 180;

/** Uniform-rod inertia about the centre, kg·m²: m l² / 12. */
const rodInertia = (massKg: number, lengthM: number): number => (massKg * lengthM * lengthM) / 12;

let built: { readonly from: object; readonly presets: readonly Preset[] } | null = null;

/** Every preset, the seed first (built once the constants are read). */
export function presets(): readonly Preset[] {
  const c = constants();
  if (built?.from === c) return built.presets;
  const seed: Preset = {
    id: 'seed',
    label: 'Seed notebook',
    links: c.seedLinks,
    gMagMps2: Math.hypot(c.seedGravity.x, c.seedGravity.y),
    thetaARad: c.seedState.thetaARad,
    thetaBRad: c.seedState.thetaBRad,
  };
  const list: readonly Preset[] = Object.freeze([
    seed,
    { ...seed, id: 'moon', label: 'Moon, 1.62 m/s²', gMagMps2: 1.62 },
    { ...seed, id: 'mars', label: 'Mars, 3.71 m/s²', gMagMps2: 3.71 },
    {
      ...seed,
      id: 'long',
      label: 'Long links',
      links: Object.freeze({
        l_a: 0.4,
        l_b: 0.35,
        m_a: 0.2,
        m_b: 0.2,
        I_a: rodInertia(0.2, 0.4),
        I_b: rodInertia(0.2, 0.35),
        x_a: 0.2,
        x_b: 0.175,
        x_p: 0.4,
      }),
    },
    // Both links near the upright (unstable) equilibrium: tiny differences grow fast.
    { ...seed, id: 'chaotic', label: 'Near-chaotic start', thetaARad: deg(100), thetaBRad: deg(80) },
  ]);
  built = { from: c, presets: list };
  return list;
}

/** The seed notebook's scenario. */
export function seedPreset(): Preset {
  return presets()[0] as Preset;
}

export function presetById(id: string): Preset | undefined {
  return presets().find((preset) => preset.id === id);
}
