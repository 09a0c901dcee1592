// Clips and snapshots of whatever the canvas shows (live, icon, butterfly, map; a mode switch
// while recording is recorded too). "Record" (V) records a clip: with WebCodecs frame by frame
// at the clip's own steady rate, the simulation stepping 1/fps per frame however slowly the
// device draws (the page then runs slower, and says so); with MediaRecorder, what is drawn, at
// the device's rate. "Snapshot" (P) saves a PNG at 1× or 2× the drawing buffer. A finished file
// goes to the share sheet or downloads (share.ts). A clip stops cleanly at its length or size
// limit, when the tab is hidden, the GPU is lost or the encoder fails, and what was recorded is
// offered; the pendulum runs on. The encoder and muxer come in a chunk of their own
// (recorder.ts), fetched when Record is first pressed.
import type { TapAction } from '../commands';
import { errorMessage } from '../errors';
import type { FramePace, FrameTap } from '../loop';
import { byId, setText } from '../ui/dom';
import type { CanvasSize } from '../wasm/renderer';
import { clipSize, composeFrame, frameCanvas } from './frame';
import type { ClipRecorder } from './recorder';
import { captureFileName, formatBytes, shareOrDownload, type Notices } from './share';
import { faultInjected } from '../optional';
import { encodableCodec } from './codecs';
import { recordingApi, type RecordingApi, type RecordingNow, type RecordingState } from './support';

export type { RecordingNow };

/** A clip stops at this size with what it has: a phone's memory holds the whole file until it is saved. */
export const CLIP_BYTES_MAX = 256e6;
export const CLIP_SECS_MIN = 1;
export const CLIP_SECS_MAX = 300;
const CLIP_SECS_DEFAULT = 60;
/** A frame this close before the clip's next instant (in frames of the clip) is drawn at that instant. */
const SLOT_SNAP = 0.25;
/** Frames handed to the encoder and not yet taken: past this the page waits for it. */
const BACKLOG_MAX = 3;
/** An encoder that takes no frame for this long has stopped answering. */
const ENCODER_STALL_MS = 5000;
/** A 2× snapshot's long side at most, px (within every GPU's texture limit). */
const SNAPSHOT_LONG_SIDE_MAX_PX = 4096;
/** The badge and read-out are rewritten at most this often. */
const READOUT_EVERY_MS = 200;

/** Why a clip stopped, as the notice says it. */
type StopReason = '' | 'limit' | 'size-limit' | 'hidden' | 'device-lost' | 'encoder';

export interface CaptureParts {
  readonly canvas: HTMLCanvasElement;
  readonly notices: Notices;
  /** Queues a command for the loop (the buttons act in order with the keys). */
  readonly push: (action: TapAction) => void;
  /** The mode the canvas shows, for the file's name. */
  readonly mode: () => string;
  /** The run's link, for the share sheet's text. */
  readonly link: () => string;
  /** Whether the GPU draws now (false while a lost device or context is being recovered). */
  readonly canDraw: () => boolean;
  /** Simulated seconds per wall-clock second. */
  readonly timeRate: () => number;
}

interface Recording {
  readonly recorder: ClipRecorder;
  readonly g: CanvasRenderingContext2D;
  readonly fps: number;
  readonly limitSecs: number;
  readonly limitBytes: number;
  readonly mode: string;
  readonly startedMs: number;
  /** The clip's clock (paced clips): the modes' time of the frame now, ms. */
  clockMs: number;
  /** Whether the frame now is one of the clip's (every frame of an unpaced clip). */
  takeThisFrame: boolean;
  frames: number;
  /** The simulated time of the clip's first frame, s. */
  simStartSecs: number | null;
  /** Simulated seconds recorded. */
  simSecs: number;
  lastTakenMs: number;
  backlogSinceMs: number | null;
  /** The main thread's time spent taking the clip's frames (composing, handing over), ms. */
  takingMs: number;
}

export class Capture implements FrameTap {
  private readonly button = byId('btn-record', HTMLButtonElement);
  private readonly snapshotButton = byId('btn-snapshot', HTMLButtonElement);
  private readonly readout = byId('record-readout', HTMLElement);
  private readonly badge = byId('record-badge', HTMLElement);
  private readonly fpsSelect = byId('record-fps', HTMLSelectElement);
  private readonly limitInput = byId('record-limit', HTMLInputElement);
  private readonly burnReadout = byId('record-readout-burn', HTMLInputElement);
  private readonly scaleSelect = byId('snapshot-scale', HTMLSelectElement);
  private api: RecordingApi | null = recordingApi();
  private state: RecordingState = 'idle';
  private starting = false;
  private recording: Recording | null = null;
  private limitSecs = CLIP_SECS_DEFAULT;
  private reason = '';
  /** The last clip's length, size, simulated seconds and cost per frame, once it is finished. */
  private last = { secs: 0, bytes: 0, simSecs: 0, frameCostMs: 0 };
  /** The encoder's words when it failed, for the notice. */
  private encoderError = '';
  /** Why there is no recording here, once that is known. */
  private unavailable = 'this browser encodes no video (neither WebCodecs nor MediaRecorder)';
  private snapshotScale: number | null = null;
  private shownMs = 0;

  constructor(private readonly parts: CaptureParts) {
    this.button.addEventListener('click', () => parts.push('record'));
    this.snapshotButton.addEventListener('click', () => parts.push('snapshot'));
    this.limitInput.addEventListener('change', () => this.readLimit());
    document.addEventListener('visibilitychange', () => {
      if (document.hidden) this.stop('hidden');
    });
    this.showIdle();
    void this.checkEncoders();
  }

  /** The test interface's view. */
  now(): RecordingNow {
    const r = this.recording;
    const secs = r === null ? this.last.secs : clipSecs(r, r.lastTakenMs);
    const [bytes, simSecs] = r === null ? [this.last.bytes, this.last.simSecs] : [r.recorder.bytes, r.simSecs];
    const frameCostMs = r === null ? this.last.frameCostMs : r.takingMs / Math.max(1, r.frames);
    return { state: this.state, secs, bytes, simSecs, frameCostMs, api: this.api, reason: this.reason };
  }

  act(action: TapAction): void {
    if (action === 'snapshot') this.snapshotScale = Number(this.scaleSelect.value) === 2 ? 2 : 1;
    else if (this.state === 'recording') this.stop('');
    else if (this.state === 'idle') void this.start();
  }

  /** The GPU was lost: a clip stops with what it has. */
  deviceLost(): void {
    this.stop('device-lost');
  }

  pace(device: FramePace): FramePace | null {
    const r = this.recording;
    if (r === null || this.state !== 'recording') return device;
    if (!this.parts.canDraw()) {
      this.stop('device-lost');
      return device;
    }
    if (!r.recorder.paced) return device;
    if (r.recorder.backlog >= BACKLOG_MAX) {
      // The encoder is behind: the page waits for it, and stops waiting on one that has stalled.
      r.backlogSinceMs ??= device.timeMs;
      if (device.timeMs - r.backlogSinceMs > ENCODER_STALL_MS)
        this.fail(new Error(`the encoder took no frame for ${ENCODER_STALL_MS / 1000} s`));
      return null;
    }
    r.backlogSinceMs = null;
    // The clip's frame n shows the modes' time start + n/fps exactly. A device that keeps up
    // follows its own clock between those instants and lands on each (a 60 Hz display and a
    // 30 fps clip: every other frame is the clip's); one that does not steps 1/fps a frame,
    // and the page runs slower than real time while it records.
    const stepMs = 1000 / r.fps;
    const slotMs = r.startedMs + r.frames * stepMs;
    const previousMs = r.clockMs;
    r.takeThisFrame = device.timeMs >= slotMs - stepMs * SLOT_SNAP;
    r.clockMs = r.takeThisFrame ? slotMs : Math.max(previousMs, device.timeMs);
    return { timeMs: r.clockMs, dtSecs: (r.clockMs - previousMs) / 1000 };
  }

  frameSize(current: CanvasSize): CanvasSize | null {
    if (this.snapshotScale !== 2) return null;
    const longSidePx = Math.max(current.cssWidth, current.cssHeight) * current.devicePixelRatio;
    const factor = Math.min(2, SNAPSHOT_LONG_SIDE_MAX_PX / longSidePx);
    return factor > 1 ? { ...current, devicePixelRatio: current.devicePixelRatio * factor } : null;
  }

  drawn(pace: FramePace, simTimeSecs: number): void {
    if (this.snapshotScale !== null) {
      this.snapshotScale = null;
      this.snapshot();
    }
    const r = this.recording;
    if (r === null || this.state !== 'recording' || !r.takeThisFrame) return;
    const takingMs = performance.now();
    composeFrame(r.g, this.parts.canvas, this.burnReadout.checked);
    if (r.recorder.paced) r.recorder.add(r.frames / r.fps, 1 / r.fps);
    r.takingMs += performance.now() - takingMs;
    r.frames += 1;
    // From the first frame's simulated time to this one's, and this frame's own share (1/fps).
    r.simStartSecs ??= simTimeSecs;
    r.simSecs = simTimeSecs - r.simStartSecs + (r.recorder.paced ? this.parts.timeRate() / r.fps : 0);
    r.lastTakenMs = pace.timeMs;
    const secs = clipSecs(r, pace.timeMs);
    if (secs >= r.limitSecs) this.stop('limit');
    else if (r.recorder.bytes >= r.limitBytes) this.stop('size-limit');
    else if (pace.timeMs - this.shownMs >= READOUT_EVERY_MS) {
      this.shownMs = pace.timeMs;
      this.showRecording(r, secs, pace);
    }
  }

  /** Which encoders this browser has: Record is disabled, with the reason beside it, when none. */
  private async checkEncoders(): Promise<void> {
    if (this.api !== 'webcodecs') return;
    if ((await encodableCodec(clipSize(this.parts.canvas), Number(this.fpsSelect.value))) !== null) return;
    this.api = typeof MediaRecorder === 'function' ? 'mediarecorder' : null;
    this.showIdle();
  }

  /** The longest clip, read strictly: whole seconds from 1 to 300; anything else is refused by name and the last good value kept. */
  private readLimit(): void {
    const text = this.limitInput.value.trim();
    const secs = /^\d{1,3}$/.test(text) ? Number(text) : NaN;
    if (secs >= CLIP_SECS_MIN && secs <= CLIP_SECS_MAX) {
      this.limitSecs = secs;
      return;
    }
    this.parts.notices.notify(
      `Longest clip: "${text}" is not a whole number of seconds from ${CLIP_SECS_MIN} to ${CLIP_SECS_MAX}; it stays ${this.limitSecs} s.`,
      'record-limit-refused',
    );
    this.limitInput.value = String(this.limitSecs);
  }

  private async start(): Promise<void> {
    const api = this.api;
    if (api === null || this.starting) return;
    this.starting = true;
    this.button.disabled = true;
    setText(this.readout, 'Starting the recorder…');
    try {
      const fps = Number(this.fpsSelect.value) === 60 ? 60 : 30;
      const { canvas, g } = frameCanvas(clipSize(this.parts.canvas));
      composeFrame(g, this.parts.canvas, this.burnReadout.checked);
      const { startRecorder } = await import('./recorder');
      const recorder = await startRecorder(canvas, {
        api,
        fps,
        onError: (error) => this.fail(error),
        faultInjected: faultInjected('record-encoder'),
      });
      const nowMs = performance.now();
      this.recording = {
        recorder,
        g,
        fps,
        limitSecs: this.limitSecs,
        limitBytes: testLimitBytes() ?? CLIP_BYTES_MAX,
        mode: this.parts.mode(),
        startedMs: nowMs,
        clockMs: nowMs,
        takeThisFrame: true,
        frames: 0,
        simStartSecs: null,
        simSecs: 0,
        lastTakenMs: nowMs,
        backlogSinceMs: null,
        takingMs: 0,
      };
      this.state = 'recording';
      this.reason = '';
      this.button.textContent = 'Stop';
      this.button.setAttribute('aria-pressed', 'true');
      this.badge.hidden = false;
      setText(this.badge, '0.0 s');
      setText(
        this.readout,
        recorder.paced
          ? `Recording ${recorder.format} at ${fps} fps.`
          : `Recording ${recorder.format}: the clip follows this device's frame rate.`,
      );
    } catch (error) {
      this.reason = 'encoder';
      this.parts.notices.notify(`Recording could not start: ${errorMessage(error)}. The pendulum runs on.`, 'record-failed');
      this.showIdle();
    } finally {
      this.starting = false;
      this.button.disabled = this.api === null;
    }
  }

  private fail(error: unknown): void {
    if (this.recording === null) return;
    this.encoderError = errorMessage(error);
    this.stop('encoder');
  }

  /** Ends the clip and offers it: to the share sheet, or as a download. */
  private stop(reason: StopReason): void {
    const r = this.recording;
    if (r === null || this.state !== 'recording') return;
    this.state = 'finishing';
    this.reason = reason;
    this.badge.hidden = true;
    this.button.disabled = true;
    setText(this.readout, 'Finishing the clip…');
    const secs = clipSecs(r, r.lastTakenMs);
    const said = stopSentence(reason, r, this.encoderError);
    r.recorder.finish().then(
      (clip) => {
        this.last = { secs, bytes: clip.blob.size, simSecs: r.simSecs, frameCostMs: r.takingMs / Math.max(1, r.frames) };
        const file = new File([clip.blob], captureFileName(r.mode, clip.extension), { type: clip.blob.type });
        shareOrDownload(file, 'clip', this.parts.link(), this.parts.notices, said);
        this.finished();
      },
      (error: unknown) => {
        this.last = { secs: 0, bytes: 0, simSecs: 0, frameCostMs: 0 };
        if (!r.recorder.paced && r.recorder.bytes === 0) {
          // A MediaRecorder that gave nothing (one with no encoder behind it, as WebKitGTK
          // without GStreamer's H.264 one) never will: Record says so from now on.
          this.unavailable = "this browser's MediaRecorder recorded nothing";
          this.api = null;
        }
        this.parts.notices.notify(`${said}The clip could not be finished: ${errorMessage(error)}. The pendulum runs on.`, 'record-failed');
        this.finished();
      },
    );
  }

  private finished(): void {
    this.recording = null;
    this.encoderError = '';
    this.state = 'idle';
    this.button.textContent = 'Record';
    this.button.setAttribute('aria-pressed', 'false');
    this.button.disabled = this.api === null;
    this.showIdle();
  }

  /** Saves what the canvas shows now (this frame, at the size it was drawn) as a PNG. */
  private snapshot(): void {
    const source = this.parts.canvas;
    const { canvas, g } = frameCanvas({ width: source.width, height: source.height });
    composeFrame(g, source, this.burnReadout.checked);
    const mode = this.parts.mode();
    canvas.toBlob((blob) => {
      if (blob === null) {
        this.parts.notices.notify('The snapshot could not be made: the browser gave no PNG.', 'snapshot-failed');
        return;
      }
      const file = new File([blob], captureFileName(mode, 'png'), { type: 'image/png' });
      shareOrDownload(file, 'snapshot', this.parts.link(), this.parts.notices, '');
    }, 'image/png');
  }

  private showIdle(): void {
    this.button.disabled = this.api === null;
    this.badge.hidden = true;
    const text =
      this.api === null
        ? `Recording is not available: ${this.unavailable}.`
        : this.api === 'mediarecorder'
          ? "This browser records with MediaRecorder: the clip follows this device's frame rate."
          : '';
    this.reason = this.api === null ? 'no-api' : this.reason;
    setText(this.readout, text);
  }

  private showRecording(r: Recording, secs: number, pace: FramePace): void {
    const realSecs = (performance.now() - r.startedMs) / 1000;
    // Slower than real time: the page waits for the frames the clip needs (paced clips only).
    const pageRate = r.recorder.paced && realSecs > 1 ? (pace.timeMs - r.startedMs) / 1000 / realSecs : 1;
    const slow = pageRate < 0.95;
    const text = `${secs.toFixed(1)} s · ${formatBytes(r.recorder.bytes)}`;
    setText(this.badge, slow ? `${text} · page at ${pageRate.toFixed(2)}×` : text);
    const why = slow ? ` The page runs at ${pageRate.toFixed(2)}× so the clip plays smoothly.` : '';
    setText(this.readout, `Recording ${r.recorder.format}: ${text}.${why} Press Stop or V to end it (at most ${r.limitSecs} s).`);
  }
}

/** The clip's length so far, s: its frames at its rate, or (MediaRecorder) the time recorded up to `atMs`. */
function clipSecs(r: Recording, atMs: number): number {
  return r.recorder.paced ? r.frames / r.fps : (atMs - r.startedMs) / 1000;
}

/** What the notice says first about why a clip stopped ('' for the person's own stop). */
function stopSentence(reason: StopReason, r: Recording, encoderError: string): string {
  switch (reason) {
    case '':
      return '';
    case 'limit':
      return `The clip reached its ${r.limitSecs} s limit. `;
    case 'size-limit':
      return `The clip reached the ${formatBytes(r.limitBytes)} size limit. `;
    case 'hidden':
      return 'Recording stopped: the tab was hidden. ';
    case 'device-lost':
      return 'Recording stopped: the GPU was lost. ';
    case 'encoder':
      return `Recording stopped: the encoder failed (${encoderError}). `;
  }
}

/** A smaller size limit a test sets (`window.twolinksRecordingLimitBytes`, before the page's scripts run). */
function testLimitBytes(): number | null {
  const limit: unknown = (window as Window & { twolinksRecordingLimitBytes?: unknown }).twolinksRecordingLimitBytes;
  return typeof limit === 'number' && limit > 0 ? limit : null;
}
