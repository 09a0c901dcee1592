// The "Icon" section: show the seed notebook's last figure for this run on the canvas, choose
// how long a run it draws, and save it as a PNG at 512 or 1024 px. Handlers queue commands;
// the loop composes, draws and exports (web/src/icon.ts).
import type { CanvasView, CommandQueue } from '../commands';
import { byId, setText } from './dom';

/** The seed's run: `solve_ivp(ode, [0, 1.75], …)`. */
export const SEED_ICON_DURATION_SECS = 1.75;
export const EXPORT_SIDES_PX = [512, 1024] as const;

export class IconPanel {
  /** What the canvas shows. */
  view: CanvasView = 'live';
  /** The icon run's length the renderer last accepted, s. */
  durationSecs = SEED_ICON_DURATION_SECS;
  private readonly toggle = byId('btn-icon', HTMLButtonElement);
  private readonly duration = byId('icon-duration', HTMLInputElement);
  private readonly markers = byId('icon-markers', HTMLElement);
  private readonly exportButtons = EXPORT_SIDES_PX.map((side) => byId(`btn-icon-${side}`, HTMLButtonElement));
  /** Exports asked for and not finished: the buttons wait until none is left. */
  private exporting = 0;

  constructor(commands: CommandQueue) {
    this.duration.value = String(SEED_ICON_DURATION_SECS);
    this.toggle.addEventListener('click', () =>
      commands.push({ kind: 'view', view: this.view === 'icon' ? 'live' : 'icon' }),
    );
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

  /** The renderer took the new duration. */
  acceptDuration(secs: number): void {
    this.durationSecs = secs;
    this.duration.removeAttribute('aria-invalid');
  }

  /** The renderer refused it: the field shows the value still in use. */
  refuseDuration(): void {
    this.duration.value = String(this.durationSecs);
    this.duration.setAttribute('aria-invalid', 'true');
  }

  /** Back to the seed's run length. */
  resetDuration(): void {
    this.duration.value = String(SEED_ICON_DURATION_SECS);
    this.acceptDuration(SEED_ICON_DURATION_SECS);
  }

  /** An export asked for by a click has ended (saved or refused). */
  exportDone(): void {
    this.exporting = Math.max(0, this.exporting - 1);
    if (this.exporting === 0) this.setButtonsDisabled(false);
  }

  private setButtonsDisabled(disabled: boolean): void {
    for (const button of this.exportButtons) button.disabled = disabled;
  }

  /** Reflects the state in the widgets (each frame; cheap when unchanged). */
  sync(markersPerPath: number | null): void {
    const showing = this.view === 'icon';
    setText(this.toggle, showing ? 'Back to live' : 'Show icon');
    const pressed = String(showing);
    if (this.toggle.getAttribute('aria-pressed') !== pressed) this.toggle.setAttribute('aria-pressed', pressed);
    // Only the shown picture's count: in the live view it could be an older run's.
    setText(this.markers, !showing || markersPerPath === null ? '' : `${markersPerPath} steps`);
  }
}
