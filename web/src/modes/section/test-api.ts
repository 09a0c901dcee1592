// The section's part of the test interface (`window.twolinks.section()`), and what it reads of
// the running section.
import type { ModeTestHooks } from '../mode';

/** One orbit of the section. */
export interface SectionOrbitNow {
  /** Its start on the section, [θb, p_b]: rad from down, J·s (a seed, or a point clicked). */
  readonly seed: readonly number[];
  /** Its λ_T so far, s⁻¹; null before its first step. */
  readonly lyapunovPerSec: number | null;
  /** Its crossings so far, [θb, p_b] each: rad from down, J·s. */
  readonly points: readonly (readonly number[])[];
  /** The energy of the state the integrator located at each crossing, J. */
  readonly energiesJ: readonly number[];
}

/** The section now. */
export interface SectionNow {
  /** The energy every orbit has, J. */
  readonly energyJ: number;
  /** What energy errors are measured against, J: max(|E|, the potential well's depth). */
  readonly energyScaleJ: number;
  /** The least energy of a section of these links, J. */
  readonly leastEnergyJ: number;
  /** Every orbit has made its crossings. */
  readonly done: boolean;
  /** The crossings each orbit makes. */
  readonly crossings: number;
  /** The plot's window: [θb min, θb max, p_b min, p_b max], rad from down and J·s. */
  readonly window: readonly number[];
  /** The plot on the canvas, CSS px from its top-left (the key is outside it). */
  readonly square: { readonly leftCss: number; readonly topCss: number; readonly sideCss: number };
  readonly orbits: readonly SectionOrbitNow[];
}

/** What the section mode gives the test interface. */
export interface SectionTestHooks extends ModeTestHooks {
  report(): SectionNow | null;
}

export interface SectionTestApi {
  /** The section while it shows and runs; null otherwise. */
  section(): SectionNow | null;
}

/** The section's method of the test interface; `shown` gives its hooks while it shows, else null. */
export function sectionTestApi(shown: () => ModeTestHooks | null): SectionTestApi {
  return { section: () => (shown() as SectionTestHooks | null)?.report() ?? null };
}
