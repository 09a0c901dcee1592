// The status read-out (backend, gravity source and vector, energy, time, fps) and notices.
import type { GravitySource } from '../session';
import type { PendulumSnapshot } from '../wasm/pendulum';
import { byId, setText } from './dom';

const MESSAGE_SHOWN_MS = 8000;
/** A notice that offers a choice stays up longer. */
const ACTION_SHOWN_MS = 20000;

/** A choice a notice offers: a button with `label` that runs `run` (and closes the notice). */
export interface NoticeAction {
  readonly label: string;
  readonly run: () => void;
}
const FPS_WINDOW_MS = 500;
/** The covered corner grows in steps this large, CSS px: a read-out's changing digits do not move the map. */
const COVER_STEP_CSS = 24;

export interface StatusSnapshot {
  readonly source: GravitySource;
  readonly snapshot: PendulumSnapshot;
  readonly paused: boolean;
}

export class StatusView {
  private readonly hud = byId('hud', HTMLElement);
  /** The corner over the canvas that holds the read-out. */
  private readonly corner = byId('read-out', HTMLElement);
  private readonly backend = byId('status-backend', HTMLElement);
  private readonly source = byId('gravity-source', HTMLElement);
  private readonly gravity = byId('status-gravity', HTMLElement);
  private readonly energy = byId('status-energy', HTMLElement);
  private readonly time = byId('status-time', HTMLElement);
  private readonly fps = byId('status-fps', HTMLElement);
  private readonly message = byId('message', HTMLElement);
  private readonly modeRow = byId('hud-mode', HTMLElement);
  private readonly modeName = byId('status-mode-name', HTMLElement);
  private readonly modeValue = byId('status-mode', HTMLElement);
  private messageTimer: number | undefined;
  private fpsWindowStartMs: number | null = null;
  private fpsFrames = 0;
  private coveredCss: readonly [number, number] = [0, 0];

  constructor() {
    new ResizeObserver(() => this.measureCover()).observe(this.corner);
  }

  /**
   * The canvas's top-left corner the read-out covers, CSS px `[width, height]` (the map and its
   * legend keep clear of it), in steps of COVER_STEP_CSS; [0, 0] while it is hidden.
   */
  coveredCorner(): readonly [number, number] {
    return this.coveredCss;
  }

  private measureCover(): void {
    const hud = this.corner;
    const step = (css: number): number => (css > 0 ? Math.ceil(css / COVER_STEP_CSS) * COVER_STEP_CSS : 0);
    const shown = hud.offsetWidth > 0 && hud.offsetHeight > 0;
    this.coveredCss = shown ? [step(hud.offsetLeft + hud.offsetWidth), step(hud.offsetTop + hud.offsetHeight)] : [0, 0];
  }

  setBackend(backend: string): void {
    setText(this.backend, backend);
  }

  /** The read-out of the mode shown, under its name (each frame); hidden while `text` is empty. */
  showModeReadout(name: string, text: string): void {
    this.modeRow.hidden = text === '';
    // While a mode's line shows, the read-out keeps one size (styles.css), so that the corner
    // the map keeps clear of does not move it as the line's numbers change.
    this.hud.classList.toggle('with-mode', text !== '');
    setText(this.modeName, name);
    setText(this.modeValue, text);
  }

  /**
   * A short notice; it fades after a few seconds. `reason` names what happened in
   * `#message[data-reason]` (for tests and styles), whatever the words.
   */
  notify(text: string, reason: string, action?: NoticeAction): void {
    setText(this.message, text);
    this.message.dataset['reason'] = reason;
    this.message.hidden = false;
    this.message.classList.toggle('has-action', action !== undefined);
    if (action !== undefined) {
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = action.label;
      button.addEventListener('click', () => {
        this.message.hidden = true;
        action.run();
      });
      this.message.append(' ', button);
    }
    window.clearTimeout(this.messageTimer);
    this.messageTimer = window.setTimeout(
      () => {
        this.message.hidden = true;
      },
      action === undefined ? MESSAGE_SHOWN_MS : ACTION_SHOWN_MS,
    );
  }

  update(snapshot: StatusSnapshot, nowMs: number): void {
    setText(this.source, snapshot.source);
    const { gravity, energy, tSecs } = snapshot.snapshot;
    setText(this.gravity, `(${gravity.x.toFixed(2)}, ${gravity.y.toFixed(2)}) m/s²`);
    setText(this.energy, `${energy.totalJ.toFixed(5)} J`);
    setText(this.time, `${tSecs.toFixed(2)} s${snapshot.paused ? ' (paused)' : ''}`);
    this.fpsFrames += 1;
    if (this.fpsWindowStartMs === null) {
      this.fpsWindowStartMs = nowMs;
      this.fpsFrames = 0;
    } else if (nowMs - this.fpsWindowStartMs >= FPS_WINDOW_MS) {
      const fps = (1000 * this.fpsFrames) / (nowMs - this.fpsWindowStartMs);
      setText(this.fps, fps.toFixed(0));
      this.fpsWindowStartMs = nowMs;
      this.fpsFrames = 0;
    }
  }
}

/** Replaces the canvas with words: the app cannot go on. */
export function showFatal(text: string): void {
  const fatal = document.getElementById('fatal');
  if (fatal === null) return;
  fatal.textContent = text;
  fatal.hidden = false;
  document.body.classList.add('has-fatal');
}
