// The control panel's buttons, slider, switch and presets, and the tilt read-out. Handlers queue
// commands; only fullscreen and the motion permission act at once (both need the click's gesture).
import type { CommandQueue } from '../commands';
import type { TiltChoice, TiltReason } from '../gravity';
import { TiltInput } from '../input/tilt';
import { presets } from '../presets';
import type { Session } from '../session';
import { byId, setText } from './dom';
import type { StatusView } from './status';

/** After permission is granted, this long without a sample means there is no sensor. */
const NO_SENSOR_AFTER_MS = 3000;

/** The tilt read-out (`#tilt-check`), in words, per automatic decision (gravity.ts TiltReason). */
export const TILT_REASON_TEXT: Record<TiltReason, string> = {
  unchecked: 'motion, sign unchecked',
  checking: 'orientation, checking motion',
  agrees: 'motion, sign checked',
  inverted: 'motion, inverted automatically',
  orientation: 'orientation only',
};

/** Where this browser has no motion sensor API at all. */
const NO_SENSOR_TEXT = 'no motion sensor here: drag to steer';
const NO_SENSOR_TITLE = 'This browser has no motion sensor (no DeviceMotionEvent): the mouse or a finger steers gravity.';

const TILT_REASON_TITLE: Record<TiltReason, string> = {
  unchecked: 'Motion steers with the sign the standard gives; no orientation data to check it against.',
  checking: 'Orientation steers while the sign of the motion samples is checked against it (hold the phone still).',
  agrees: 'Motion steers; its sign was checked against the orientation and follows the standard.',
  inverted: 'This browser reports motion the other way round than its orientation says: tilt inverts it automatically.',
  orientation: 'Only orientation (beta, gamma) is available: it steers gravity.',
};

export class Controls {
  private readonly play = byId('btn-play', HTMLButtonElement);
  private readonly useTilt = byId('btn-use-tilt', HTMLButtonElement);
  private readonly enableTilt = byId('btn-enable-tilt', HTMLButtonElement);
  private readonly rate = byId('time-rate', HTMLInputElement);
  private readonly rateOut = byId('time-rate-out', HTMLOutputElement);
  private readonly invert = byId('invert-axes', HTMLInputElement);
  private readonly presets = byId('preset', HTMLSelectElement);
  private readonly tiltRow = document.getElementById('hud-tilt');
  private readonly tiltCheck = document.getElementById('tilt-check');
  /** Where a sensor is plausible before any event (touch screen, coarse pointer). */
  private readonly sensorPlausible = TiltInput.sensorPlausible();
  private readonly permissionNeeded = TiltInput.needsPermission();
  private permissionAsked = false;
  /** No DeviceMotionEvent at all (WebKitGTK, some desktop browsers): said until orientation data comes. */
  private readonly motionApiMissing = !('DeviceMotionEvent' in window);
  private shownReason: TiltReason | 'no-sensor' | null = null;
  private shownManual = false;

  constructor(
    commands: CommandQueue,
    private readonly tilt: TiltInput,
    private readonly status: StatusView,
    private readonly app: HTMLElement,
  ) {
    const on = (id: string, handler: () => void): void => byId(id, HTMLButtonElement).addEventListener('click', handler);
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
    this.invert.addEventListener('change', () => commands.push({ kind: 'invertAxes', invert: this.invert.checked }));

    for (const preset of presets()) {
      const option = document.createElement('option');
      option.value = preset.id;
      option.textContent = preset.label;
      this.presets.append(option);
    }
    this.presets.addEventListener('change', () => commands.push({ kind: 'preset', id: this.presets.value }));

    this.setUpPermission(tilt, status);
  }

  /**
   * iOS 13+: motion events flow after a click grants permission. The button shows only where
   * `requestPermission` exists and a sensor is plausible (a touch screen or a coarse pointer,
   * or an orientation event with real values): desktop Chromium has `requestPermission` too.
   */
  private setUpPermission(tilt: TiltInput, status: StatusView): void {
    const enable = this.enableTilt;
    enable.hidden = !this.enableTiltWanted();
    enable.addEventListener('click', () => {
      enable.disabled = true;
      this.permissionAsked = true;
      void tilt.requestPermission().then((granted) => {
        enable.hidden = true;
        if (!granted) {
          status.notify('Tilt not allowed: drag on the background to steer gravity.', 'tilt-refused');
          return;
        }
        status.notify('Tilt enabled: tilt the phone to steer gravity.', 'tilt-enabled');
        window.setTimeout(() => {
          if (tilt.sample() === null && tilt.orientation() === null) {
            status.notify('No motion sensor found: drag to steer gravity.', 'no-sensor');
          }
        }, NO_SENSOR_AFTER_MS);
      });
    });
  }

  private toggleFullscreen(status: StatusView): void {
    const request = document.fullscreenElement === null ? this.app.requestFullscreen() : document.exitFullscreen();
    request.catch((error: unknown) => {
      status.notify(`Fullscreen refused: ${error instanceof Error ? error.message : String(error)}`, 'fullscreen-refused');
    });
  }

  /** Hidden once asked, or once motion samples flow (e.g. Chrome: requestPermission, no gesture). */
  private enableTiltWanted(): boolean {
    if (!this.permissionNeeded || this.permissionAsked || this.tilt.sample() !== null) return false;
    return this.sensorPlausible || this.tilt.orientation() !== null;
  }

  /** The automatic tilt decision in words (`#tilt-check`, `data-reason`), and a notice when it inverts. */
  private showTiltChoice(choice: TiltChoice | null, manualInvert: boolean): void {
    const reason = choice?.reason ?? (this.motionApiMissing ? 'no-sensor' : null);
    if (reason === this.shownReason && manualInvert === this.shownManual) return;
    if (reason === 'inverted' && this.shownReason !== 'inverted') {
      this.status.notify(
        'This browser reports motion the other way round than its orientation: tilt axes inverted automatically.',
        'tilt-inverted',
      );
    }
    this.shownReason = reason;
    this.shownManual = manualInvert;
    if (this.tiltRow !== null) this.tiltRow.hidden = reason === null;
    if (this.tiltCheck === null || reason === null) return;
    this.tiltCheck.dataset['reason'] = reason;
    if (reason === 'no-sensor') {
      setText(this.tiltCheck, NO_SENSOR_TEXT);
      this.tiltCheck.title = NO_SENSOR_TITLE;
      return;
    }
    const flipped = manualInvert ? ', flipped by hand' : '';
    setText(this.tiltCheck, `${TILT_REASON_TEXT[reason]}${flipped}`);
    this.tiltCheck.dataset['manual'] = manualInvert ? 'inverted' : 'off';
    this.tiltCheck.title = TILT_REASON_TITLE[reason] + (manualInvert ? ' "Invert tilt axes" flips it on top.' : '');
  }

  /** Reflects the session in the widgets (called by the loop each frame; cheap when unchanged). */
  sync(session: Session, tiltAvailable: boolean, tiltChoice: TiltChoice | null = null): void {
    setText(this.play, session.paused ? 'Play' : 'Pause');
    setText(this.rateOut, `${session.timeRate.toFixed(1)}×`);
    this.useTilt.hidden = !tiltAvailable || session.source === 'tilt';
    const enableWanted = this.enableTiltWanted();
    if (this.enableTilt.hidden === enableWanted) this.enableTilt.hidden = !enableWanted;
    this.showTiltChoice(tiltChoice, session.invertAxes);
    if (this.presets.value !== session.presetId) this.presets.value = session.presetId;
    // Settings from a link or storage move the widgets too.
    if (Math.abs(Number(this.rate.value) - session.timeRate) > 0.051) this.rate.value = String(session.timeRate);
    if (this.invert.checked !== session.invertAxes) this.invert.checked = session.invertAxes;
  }
}
