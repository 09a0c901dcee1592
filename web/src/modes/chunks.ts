// Each mode's chunk (all but the home mode, which is in the first one): fetched after the first
// frame, or before it when the page opens on that mode. A chunk gives what starts its mode.
import type { ModeSettings, ModeName } from './registry';
import type { CanvasMode, ModeServices } from './mode';

/** Starts a mode with what the page lends it. */
export type StartMode = (services: ModeServices<ModeSettings>) => CanvasMode<ModeSettings>;

export const MODE_CHUNKS: Partial<Record<ModeName, () => Promise<StartMode>>> = {
  icon: () => import('./icon').then(({ start }) => start),
  butterfly: () => import('./butterfly').then(({ start }) => start),
  map: () => import('./map').then(({ start }) => start),
};
