// The control panel's buttons, slider, checkbox and presets. Handlers queue commands;
// only fullscreen and the iOS motion permission act at once (both need the click's gesture).
import type { CommandQueue } from '../commands';
import { TiltInput } from '../input/tilt';
import { PRESETS } from '../presets';
import type { Session } from '../session';
import { byId, setText } from './dom';
import type { StatusView } from './status';

/** After permission is granted, this long without a sample means there is no sensor. */
const NO_SENSOR_AFTER_MS = 3000;

export class Controls {
  private readonly play = byId('btn-play', HTMLButtonElement);
  private readonly useTilt = byId('btn-use-tilt', HTMLButtonElement);
  private readonly enableTilt = byId('btn-enable-tilt', HTMLButtonElement);
  private readonly rate = byId('time-rate', HTMLInputElement);
  private readonly rateOut = byId('time-rate-out', HTMLOutputElement);
  private readonly invert = byId('invert-axes', HTMLInputElement);
  private readonly presets = byId('preset', HTMLSelectElement);

  constructor(
    commands: CommandQueue,
    tilt: TiltInput,
    status: StatusView,
    private readonly app: HTMLElement,
  ) {
    const on = (id: string, handler: () => void): void =>
      byId(id, HTMLButtonElement).addEventListener('click', handler);
    on('btn-play', () => commands.push({ kind: 'togglePause' }));
    on('btn-step', () => commands.push({ kind: 'step' }));
    on('btn-reset', () => commands.push({ kind: 'reset' }));
    on('btn-clear', () => commands.push({ kind: 'clearTrace' }));
    on('btn-down', () => commands.push({ kind: 'gravityDown' }));
    on('btn-use-tilt', () => commands.push({ kind: 'useTilt' }));

    const fullscreen = byId('btn-fullscreen', HTMLButtonElement);
    fullscreen.hidden = !document.fullscreenEnabled;
    fullscreen.addEventListener('click', () => this.toggleFullscreen(status));

    this.rate.addEventListener('input', () => {
      const rate = Number(this.rate.value);
      if (Number.isFinite(rate)) commands.push({ kind: 'timeRate', rate });
    });
    this.invert.addEventListener('change', () =>
      commands.push({ kind: 'invertAxes', invert: this.invert.checked }),
    );

    for (const preset of PRESETS) {
      const option = document.createElement('option');
      option.value = preset.id;
      option.textContent = preset.label;
      this.presets.append(option);
    }
    this.presets.addEventListener('change', () => commands.push({ kind: 'preset', id: this.presets.value }));

    this.setUpPermission(tilt, status);
  }

  /** iOS 13+ only: motion events flow after a click grants permission. */
  private setUpPermission(tilt: TiltInput, status: StatusView): void {
    const enable = this.enableTilt;
    enable.hidden = !TiltInput.needsPermission();
    enable.addEventListener('click', () => {
      enable.disabled = true;
      void tilt.requestPermission().then((granted) => {
        enable.hidden = true;
        if (!granted) {
          status.notify('Tilt not allowed: drag on the background to steer gravity.');
          return;
        }
        status.notify('Tilt enabled: tilt the phone to steer gravity.');
        window.setTimeout(() => {
          if (tilt.sample() === null) status.notify('No motion sensor found: drag to steer gravity.');
        }, NO_SENSOR_AFTER_MS);
      });
    });
  }

  private toggleFullscreen(status: StatusView): void {
    const request =
      document.fullscreenElement === null ? this.app.requestFullscreen() : document.exitFullscreen();
    request.catch((error: unknown) => {
      status.notify(`Fullscreen refused: ${error instanceof Error ? error.message : String(error)}`);
    });
  }

  /** Reflects the session in the widgets (called by the loop each frame; cheap when unchanged). */
  sync(session: Session, tiltAvailable: boolean): void {
    setText(this.play, session.paused ? 'Play' : 'Pause');
    setText(this.rateOut, `${session.timeRate.toFixed(1)}×`);
    this.useTilt.hidden = !tiltAvailable || session.source === 'tilt';
    // Samples already flow (e.g. Chrome, which has requestPermission but needs no gesture).
    if (tiltAvailable) this.enableTilt.hidden = true;
    if (this.presets.value !== session.presetId) this.presets.value = session.presetId;
    // Settings from a link or storage move the widgets too.
    if (Math.abs(Number(this.rate.value) - session.timeRate) > 0.051) this.rate.value = String(session.timeRate);
    if (this.invert.checked !== session.invertAxes) this.invert.checked = session.invertAxes;
  }
}
