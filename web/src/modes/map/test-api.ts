// The chaos map's part of the test interface (`window.twolinks.map()`, `mapPixel()`), and what
// it reads of the running map.
import type { EngineKind, ModeTestHooks } from '../mode';
import type { MapGravityMode, MapQuantity } from '../../wasm/map-grid';

/** The map's numbers, as the panel and the test interface read them. */
export interface MapReport {
  readonly width: number;
  readonly height: number;
  /** The map's simulated time, s. */
  readonly t: number;
  readonly flippedFraction: number;
  readonly engine: EngineKind;
  /** Map seconds per wall second, recently. */
  readonly rate: number;
  /** What the start angles are measured from: the down of the gravity the map started under. */
  readonly frame: 'down';
  /** Whether the running map's gravity follows the tilt now, or is held. */
  readonly gravityMode: MapGravityMode;
  /** Cells a side of the picture shown now. */
  readonly level: number;
  /** The window of start angles from down: its centre (φa, φb) and width, rad. */
  readonly window: { readonly centreA: number; readonly centreB: number; readonly widthRad: number };
  /** Where the map's pixels are on the canvas, CSS px from its top-left (the legend is outside). */
  readonly square: { readonly leftCss: number; readonly topCss: number; readonly sideCss: number };
  /** What the running map's pixels measure. */
  readonly quantity: MapQuantity;
}

/** One pixel, as the test interface reports it. */
export interface MapPixelReport {
  readonly thetaA0: number;
  readonly thetaB0: number;
  readonly flipTimeSecs: number | null;
  /** A Lyapunov map's λ_T of the pixel so far, s⁻¹; null for a flip map (or before its first step). */
  readonly lyapunovPerSec: number | null;
}

/** Every pixel of the picture shown, with its grid's axes (`twolinks.Widget.map_values()` reads it). */
export interface MapValues {
  /** Cells a side of the picture shown. */
  readonly size: number;
  /** The map's simulated time, s: each pixel has been integrated this long. */
  readonly tSecs: number;
  readonly quantity: MapQuantity;
  /** Column i's θa₀ and row j's θb₀, rad, the seed's absolute angles (`twolinks map`'s CSV's). */
  readonly thetaA0Rad: readonly number[];
  readonly thetaB0Rad: readonly number[];
  /** The down the grid is measured from, rad. */
  readonly downRad: number;
  /** Each pixel's first flip so far, s, at j·size + i: NaN none yet, −1 never (the energy bound). */
  readonly flipTimes: Float32Array;
  /** A Lyapunov map's λ_T per pixel, s⁻¹, at j·size + i (NaN before its first step); null for a flip map. */
  readonly lyapunovPerSec: Float32Array | null;
}

/** The chaos map now: its cells a side, its time (s) and the share of pixels that have flipped. */
export interface MapNow {
  readonly width: number;
  readonly height: number;
  readonly t: number;
  readonly flippedFraction: number;
  /** The start angles are measured from the down of the gravity the map started under. */
  readonly frame: 'down';
  /** Whether the running map's gravity follows the tilt now, or is held. */
  readonly gravityMode: 'follow' | 'hold';
  /** Cells a side of the picture shown now. */
  readonly level: number;
  /** The window of start angles from down: centre (φa, φb) and width, rad. */
  readonly window: { readonly centreA: number; readonly centreB: number; readonly widthRad: number };
  /** The map's pixels on the canvas, CSS px from the canvas's top-left. */
  readonly square: { readonly leftCss: number; readonly topCss: number; readonly sideCss: number };
  /** What the running map's pixels measure: the first flip time, or λ_T. */
  readonly quantity: MapQuantity;
}

/** What the map mode gives the test interface. */
export interface MapTestHooks extends ModeTestHooks {
  report(): MapReport | null;
  pixel(i: number, j: number): Promise<MapPixelReport>;
  values(): Promise<MapValues>;
}

export interface MapTestApi {
  /** The chaos map while it shows and runs; null otherwise. */
  map(): MapNow | null;
  /**
   * Pixel (i, j) of the running map (column i: θa₀, row j: θb₀, `twolinks map`'s grid while not
   * zoomed): its start and first flip so far (null: none yet). A promise: the GPU reads it back.
   */
  mapPixel(i: number, j: number): Promise<MapPixelReport>;
  /** Every pixel of the running map and its axes. A promise: the GPU reads it back. */
  mapValues(): Promise<MapValues>;
}

/** The map's methods of the test interface; `shown` gives the map's hooks while it shows, else null. */
export function mapTestApi(shown: () => ModeTestHooks | null): MapTestApi {
  const hooks = (): MapTestHooks | null => shown() as MapTestHooks | null;
  return {
    map(): MapNow | null {
      const report = hooks()?.report() ?? null;
      if (report === null) return null;
      const { width, height, t, flippedFraction, frame, gravityMode, level, window, square, quantity } = report;
      return { width, height, t, flippedFraction, frame, gravityMode, level, window, square, quantity };
    },
    mapPixel(i: number, j: number): Promise<MapPixelReport> {
      const map = hooks();
      if (map === null) return Promise.reject(new Error('the map is not showing'));
      return map.pixel(i, j);
    },
    mapValues(): Promise<MapValues> {
      const map = hooks();
      if (map === null) return Promise.reject(new Error('the map is not showing'));
      return map.values();
    },
  };
}
