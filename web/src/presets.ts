// Starting scenarios. Selecting one rebuilds the simulation (new Simulation, old one freed).
import { SEED_LINKS, type LinkParams } from './model';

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

export const PRESETS: readonly Preset[] = Object.freeze([
  {
    id: 'seed',
    label: 'Seed notebook',
    links: SEED_LINKS,
    gMagMps2: 9.8,
    thetaARad: deg(44),
    thetaBRad: deg(44),
  },
  {
    id: 'moon',
    label: 'Moon, 1.62 m/s²',
    links: SEED_LINKS,
    gMagMps2: 1.62,
    thetaARad: deg(44),
    thetaBRad: deg(44),
  },
  {
    id: 'mars',
    label: 'Mars, 3.71 m/s²',
    links: SEED_LINKS,
    gMagMps2: 3.71,
    thetaARad: deg(44),
    thetaBRad: deg(44),
  },
  {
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
    gMagMps2: 9.8,
    thetaARad: deg(44),
    thetaBRad: deg(44),
  },
  {
    // Both links near the upright (unstable) equilibrium: tiny differences grow fast.
    id: 'chaotic',
    label: 'Near-chaotic start',
    links: SEED_LINKS,
    gMagMps2: 9.8,
    thetaARad: deg(100),
    thetaBRad: deg(80),
  },
]);

export const DEFAULT_PRESET: Preset = PRESETS[0] as Preset;

export function presetById(id: string): Preset | undefined {
  return PRESETS.find((preset) => preset.id === id);
}
