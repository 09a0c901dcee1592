// The "Icon" section: show the seed notebook's last figure for this run on the canvas, choose
// how long a run it draws, and save it as a PNG at 512 or 1024 px. Handlers queue the mode's
// actions; the loop runs them, and the mode composes, draws and exports (index.ts). What is
// shown and the run length are the session's (they are shared and saved with the other
// settings); this reflects them. The "Show icon" button's click is the page's (ui/mode-buttons.ts:
// this comes in the icon mode's chunk, after the first frame; the button works before, like the I key).
import { byId, setText } from '../../ui/dom';

/** What the panel's widgets ask the mode for. */
export interface IconActions {
  /** A new run length, s (NaN for an empty or non-numeric field: refused by name). */
  duration(secs: number): void;
  /** Save the icon as a `sidePx` square PNG. */
  export(sidePx: number): void;
}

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

  constructor(actions: IconActions) {
    this.duration.addEventListener('change', () => {
      // An empty or non-numeric field reaches the renderer as NaN and is refused by name.
      const text = this.duration.value.trim();
      actions.duration(text === '' ? Number.NaN : Number(text));
    });
    EXPORT_SIDES_PX.forEach((sidePx, i) =>
      this.exportButtons[i]?.addEventListener('click', () => {
        // Disabled at once, so a double click saves one file.
        this.exporting += 1;
        this.setButtonsDisabled(true);
        actions.export(sidePx);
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

  /**
   * Reflects the session's run length, whether the icon shows and its read-out in the widgets
   * (each frame; cheap when unchanged).
   */
  sync(runSecs: number, showing: boolean, readout: string): void {
    setText(this.toggle, showing ? 'Back to live' : 'Show icon');
    if (runSecs !== this.shownSecs) {
      // A link, storage or a reset changed it (a refused value is put back by `refused`).
      this.shownSecs = runSecs;
      this.duration.value = String(runSecs);
      this.accepted();
    }
    // Only the shown picture's count: in the live view it could be an older run's.
    setText(this.markers, showing ? readout : '');
  }
}
