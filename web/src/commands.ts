// User intents from buttons and keys. Handlers only queue them; the loop applies them in order.
import type { ModeName } from './modes/registry';
import type { Session } from './session';
import type { Settings } from './settings/schema';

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
  /** `mode` if another one shows, else the home mode (the mode buttons, their keys). */
  | { readonly kind: 'toggleMode'; readonly mode: ModeName }
  /** A mode's own work (its panel's buttons and fields), run in the mode's guard. */
  | { readonly kind: 'modeAction'; readonly run: (session: Session, nowMs: number) => void }
  /** A start a mode picked: the home view swings it (at rest unless rates are given), and the link carries it. */
  | {
      readonly kind: 'openStart';
      readonly thetaARad: number;
      readonly thetaBRad: number;
      readonly omegaARadps: number;
      readonly omegaBRadps: number;
    }
  /** A mode shown by another, with some of its settings (its own link keys) first. */
  | { readonly kind: 'showMode'; readonly mode: string; readonly settings: Readonly<Record<string, number>> }
  /** Start or stop a clip of the canvas, or save a snapshot of it. */
  | { readonly kind: 'capture'; readonly action: TapAction };

export type TapAction = 'record' | 'snapshot';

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
