// The "Icon" section: show the seed notebook's last figure for this run on the canvas, choose
// how long a run it draws, and save it as a PNG at 512 or 1024 px. Handlers queue commands;
// the loop composes, draws and exports (web/src/modes/icon.ts). What is shown and the run length are
// the session's (they are shared and saved with the other settings); this reflects them. The
// "Show icon" button's click is Controls' (this comes in the icon mode's chunk, after the first
// frame; the button works before, like the I key).
import type { CommandQueue } from '../commands';
import type { Session } from '../session';
import { byId, setText } from './dom';

export const EXPORT_SIDES_PX = [512, 1024] as const;

export class IconPanel {
  private readonly toggle = byId('btn-icon', HTMLButtonElement);
  private readonly duration = byId('icon-duration', HTMLInputElement);
  private readonly markers = byId('icon-markers', HTMLElement);
  private readonly exportButtons = EXPORT_SIDES_PX.map((side) => byId(`btn-icon-${side}`, HTMLButtonElement));
  /** Exports asked for and not finished: the buttons wait until none is left. */
  private exporting = 0;
  /** The run length the field last showed, to notice a change from a link or a reset. */
  private shownSecs: number | null = null;

  constructor(commands: CommandQueue) {
    this.duration.addEventListener('change', () => {
      // An empty or non-numeric field reaches the renderer as NaN and is refused by name.
      const text = this.duration.value.trim();
      commands.push({ kind: 'iconDuration', secs: text === '' ? Number.NaN : Number(text) });
    });
    EXPORT_SIDES_PX.forEach((sidePx, i) =>
      this.exportButtons[i]?.addEventListener('click', () => {
        // Disabled at once, so a double click saves one file.
        this.exporting += 1;
        this.setButtonsDisabled(true);
        commands.push({ kind: 'exportIcon', sidePx });
      }),
    );
  }

  /** The renderer took the new run length. */
  accepted(): void {
    this.duration.removeAttribute('aria-invalid');
  }

  /** The renderer refused it: the field shows the value still in use. */
  refused(secs: number): void {
    this.duration.value = String(secs);
    this.duration.setAttribute('aria-invalid', 'true');
  }

  /** An export asked for by a click has ended (saved or refused). */
  exportDone(): void {
    this.exporting = Math.max(0, this.exporting - 1);
    if (this.exporting === 0) this.setButtonsDisabled(false);
  }

  private setButtonsDisabled(disabled: boolean): void {
    for (const button of this.exportButtons) button.disabled = disabled;
  }

  /** Reflects the session in the widgets (each frame; cheap when unchanged); `readout` is the icon mode's. */
  sync(session: Session, readout: string): void {
    const showing = session.mode === 'icon';
    setText(this.toggle, showing ? 'Back to live' : 'Show icon');
    const pressed = String(showing);
    if (this.toggle.getAttribute('aria-pressed') !== pressed) this.toggle.setAttribute('aria-pressed', pressed);
    if (session.iconRunSecs !== this.shownSecs) {
      // A link, storage or a reset changed it (a refused value is put back by `refused`).
      this.shownSecs = session.iconRunSecs;
      this.duration.value = String(session.iconRunSecs);
      this.accepted();
    }
    // Only the shown picture's count: in the live view it could be an older run's.
    setText(this.markers, showing ? readout : '');
  }
}
