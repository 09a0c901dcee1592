// User intents from buttons and keys. Handlers only queue them; the loop applies them in order.
import type { ModeName } from './modes/mode';
import type { Settings } from './settings/schema';
import type { MapColouring } from './wasm/renderer';
import type { MapGravityMode } from './wasm/map-grid';

export type Command =
  | { readonly kind: 'togglePause' }
  | { readonly kind: 'step' }
  | { readonly kind: 'reset' }
  | { readonly kind: 'clearTrace' }
  | { readonly kind: 'gravityDown' }
  | { readonly kind: 'rotateGravity'; readonly angleDeg: number }
  | { readonly kind: 'useTilt' }
  | { readonly kind: 'timeRate'; readonly rate: number }
  | { readonly kind: 'invertAxes'; readonly invert: boolean }
  | { readonly kind: 'preset'; readonly id: string }
  /** Settings from a link (hashchange): a new run. */
  | { readonly kind: 'applySettings'; readonly settings: Settings }
  /** "Reset to the seed": the seed scenario, default view, gravity down. */
  | { readonly kind: 'resetToSeed' }
  /** What the canvas shows. */
  | { readonly kind: 'mode'; readonly mode: ModeName }
  /** The icon if the live pendulum shows, else the live pendulum (the Icon button, the I key). */
  | { readonly kind: 'toggleIcon' }
  /** A new length for the icon's run, s (checked by the renderer; refused values change nothing). */
  | { readonly kind: 'iconDuration'; readonly secs: number }
  /** Save the icon as a `sidePx` square PNG. */
  | { readonly kind: 'exportIcon'; readonly sidePx: number }
  /** `mode` if another one shows, else the live pendulum (the mode buttons, their keys). */
  | { readonly kind: 'toggleMode'; readonly mode: ModeName }
  /** A start opened from the map: the live view swings it, and the link carries it. */
  | { readonly kind: 'openStart'; readonly thetaARad: number; readonly thetaBRad: number }
  /** The butterfly's copies and spread (checked by the worker; refused values change nothing). */
  | { readonly kind: 'butterflySpec'; readonly copies: number; readonly epsilonRad: number }
  | { readonly kind: 'butterflyRestart' }
  /** The map's cells a side (NaN: refused by name), or its colouring. */
  | { readonly kind: 'mapSize'; readonly size: number }
  | { readonly kind: 'mapColouring'; readonly colouring: MapColouring }
  | { readonly kind: 'mapRestart' }
  /** Save the map as shown: a PNG with its legend, or its flip times as CSV. */
  | { readonly kind: 'mapExport'; readonly format: 'png' | 'csv' }
  /** Whether the map's gravity follows the tilt or is held. */
  | { readonly kind: 'mapGravity'; readonly mode: MapGravityMode }
  | { readonly kind: 'mapZoomOut' };

export class CommandQueue {
  private queue: Command[] = [];

  push(command: Command): void {
    this.queue.push(command);
  }

  drain(): Command[] {
    const commands = this.queue;
    this.queue = [];
    return commands;
  }
}
