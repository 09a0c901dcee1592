// How to read the view shown: its manifest's `info`, behind a button over the canvas, beside
// where a mode's legend stands. The button opens and closes the text (Escape closes it); the
// text follows the mode shown.
import { MODES } from '../modes/registry';
import { byId, setText } from './dom';

export class ModeInfo {
  private readonly button = byId('mode-info-button', HTMLButtonElement);
  private readonly text = byId('mode-info', HTMLElement);
  private shown: string | null = null;

  constructor() {
    this.button.addEventListener('click', () => this.open(this.text.hidden));
    document.addEventListener('keydown', (event) => {
      if (event.key === 'Escape' && !this.text.hidden) this.open(false);
    });
  }

  /** Says how to read `shown`, the mode on the canvas (each frame; cheap when unchanged). */
  sync(shown: string): void {
    if (shown === this.shown) return;
    this.shown = shown;
    const manifest = MODES.find((mode) => mode.name === shown);
    this.button.hidden = manifest === undefined;
    if (manifest === undefined) {
      this.open(false);
      return;
    }
    setText(this.text, manifest.info);
    const what = `How to read ${manifest.label.charAt(0).toLowerCase()}${manifest.label.slice(1)}`;
    this.button.setAttribute('aria-label', what);
    this.button.title = what;
  }

  private open(open: boolean): void {
    this.text.hidden = !open;
    this.button.setAttribute('aria-expanded', String(open));
  }
}
