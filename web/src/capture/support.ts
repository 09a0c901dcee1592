// What the page knows of clips before their chunk arrives: which browser API would record one,
// and what the test interface's `recording()` says.

/** Who encodes a clip: WebCodecs frame by frame at the clip's own rate, or MediaRecorder on what is drawn. */
export type RecordingApi = 'webcodecs' | 'mediarecorder';

export type RecordingState = 'idle' | 'recording' | 'finishing';

/** The test interface's view of the clip: `window.twolinks.recording()`. */
export interface RecordingNow {
  readonly state: RecordingState;
  /** Seconds of clip so far (the last clip's length once idle). */
  readonly secs: number;
  /** Its encoded size so far, bytes. */
  readonly bytes: number;
  /** Simulated seconds it holds (a clip plays at the page's time rate). */
  readonly simSecs: number;
  /** The main thread's time per clip frame, ms (composing the picture, handing it to the encoder). */
  readonly frameCostMs: number;
  /** The API that records (or would) here; null: neither, so Record is disabled. */
  readonly api: RecordingApi | null;
  /** Why Record is disabled, or why the last clip stopped ('' for the person's own stop). */
  readonly reason: string;
}

/**
 * WebKit on Linux (WebKitGTK, WPE): its web process crashes on the first VideoEncoder call, even
 * isConfigSupported (WebKitGTK 2.50 on GStreamer 1.22, Debian 12), so no feature test can ask.
 * There, clips go through MediaRecorder. Safari (macOS, iOS) is not Linux and keeps WebCodecs.
 */
function webCodecsCrashes(): boolean {
  const agent = navigator.userAgent;
  return agent.includes('AppleWebKit') && /\bLinux\b/.test(agent) && !/Chrome|Chromium|Android/.test(agent);
}

/** The API a clip would use in this browser, without loading anything. */
export function recordingApi(): RecordingApi | null {
  if (typeof VideoEncoder === 'function' && typeof VideoFrame === 'function' && !webCodecsCrashes()) return 'webcodecs';
  if (typeof MediaRecorder === 'function' && typeof HTMLCanvasElement.prototype.captureStream === 'function') return 'mediarecorder';
  return null;
}

/** Before the clips' part has started. */
export function idleRecording(): RecordingNow {
  const api = recordingApi();
  return { state: 'idle', secs: 0, bytes: 0, simSecs: 0, frameCostMs: 0, api, reason: api === null ? 'no-api' : '' };
}
