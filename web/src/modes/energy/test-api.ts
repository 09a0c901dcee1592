// Chaos by energy's part of the test interface (`window.twolinks.chaosByEnergy()`): the curve
// shown, in the core's names and units.
import type { ModeTestHooks } from '../mode';

/** One energy of the curve (the core's `EnergyChaos`). */
export interface EnergyChaosPoint {
  /** E, J. */
  readonly energyJ: number;
  /** M: starts integrated at this energy so far. */
  readonly samples: number;
  /** Starts with λ_T above the threshold. */
  readonly chaotic: number;
  /** chaotic / M. */
  readonly chaoticFraction: number;
  /** √(f(1 − f)/M). */
  readonly standardError: number;
  /** The mean λ_T of the M starts, s⁻¹. */
  readonly meanLyapunovPerSec: number;
}

/** The curve shown. */
export interface ChaosByEnergyNow {
  /** λ_c in force, s⁻¹. */
  readonly thresholdPerSec: number;
  /** The default λ_c = 2·ln(T/τ)/T, s⁻¹ (in force while the threshold field is empty). */
  readonly defaultThresholdPerSec: number;
  /** T, s. */
  readonly durationSecs: number;
  /** The starts each energy gets once refined. */
  readonly samplesPerEnergy: number;
  readonly startsDone: number;
  readonly startsTotal: number;
  /** Runs started since the page opened: a new threshold starts none. */
  readonly runs: number;
  /** The energies computed so far, lowest first. */
  readonly points: readonly EnergyChaosPoint[];
  /** J: the potential's minimum, where links B and A can first flip, the maximum. */
  readonly marks: { readonly minimumJ: number; readonly outerFlipJ: number; readonly innerFlipJ: number; readonly maximumJ: number };
  /** Which build computes it. */
  readonly engine: string;
}

/** What the mode gives the test interface. */
export interface EnergyTestHooks extends ModeTestHooks {
  report(): ChaosByEnergyNow | null;
}

export interface EnergyTestApi {
  /** The chaos-by-energy curve while the view shows and a run has started; null otherwise. */
  chaosByEnergy(): ChaosByEnergyNow | null;
}

export function energyTestApi(shown: () => ModeTestHooks | null): EnergyTestApi {
  return {
    chaosByEnergy: () => (shown() as EnergyTestHooks | null)?.report() ?? null,
  };
}
