// User intents from buttons and keys. Handlers only queue them; the loop applies them in order.
import type { Settings } from './settings';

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
  /** The canvas shows the live pendulum or the seed's icon figure of this run. */
  | { readonly kind: 'view'; readonly view: CanvasView }
  /** The other view than the one shown (the Icon button, the I key). */
  | { readonly kind: 'toggleView' }
  /** A new length for the icon's run, s (checked by the renderer; refused values change nothing). */
  | { readonly kind: 'iconDuration'; readonly secs: number }
  /** Save the icon as a `sidePx` square PNG. */
  | { readonly kind: 'exportIcon'; readonly sidePx: number };

export type CanvasView = 'live' | 'icon';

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
