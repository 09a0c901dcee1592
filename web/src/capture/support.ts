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
  /** The API that records (or would) here; null: neither, so Record is disabled. */
  readonly api: RecordingApi | null;
  /** Why Record is disabled, or why the last clip stopped ('' for the person's own stop). */
  readonly reason: string;
}

/** A codec WebCodecs can encode a clip in, as the encoder names it and as the MP4 writer does. */
export interface ClipCodec {
  /** The codec string VideoEncoder is configured with. */
  readonly codec: string;
  readonly name: 'avc' | 'vp9' | 'av1';
  /** In words, for the read-out. */
  readonly words: string;
}

/** Tried in this order: H.264 plays everywhere; VP9 and AV1 where H.264 has no encoder. */
const CLIP_CODECS: readonly ClipCodec[] = [
  { codec: 'avc1.64002a', name: 'avc', words: 'H.264' },
  { codec: 'vp09.00.41.08', name: 'vp9', words: 'VP9' },
  { codec: 'av01.0.09M.08', name: 'av1', words: 'AV1' },
];

/** The encoder settings of a clip of `size` at `fps`. */
export function encoderConfig(codec: ClipCodec, size: { width: number; height: number }, fps: number): VideoEncoderConfig {
  // About 0.1 bit a pixel: a trace's thin lines stay sharp; at most 20 Mbit/s.
  const bitrate = Math.min(20e6, Math.round(0.1 * size.width * size.height * fps));
  return { codec: codec.codec, ...size, bitrate, framerate: fps, ...(codec.name === 'avc' ? { avc: { format: 'avc' } } : {}) };
}

/** The first codec this browser's WebCodecs encodes a clip of `size` at `fps` in; null for none. */
export async function encodableCodec(size: { width: number; height: number }, fps: number): Promise<ClipCodec | null> {
  for (const codec of CLIP_CODECS) {
    const answer = await VideoEncoder.isConfigSupported(encoderConfig(codec, size, fps)).catch(() => null);
    if (answer?.supported === true) return codec;
  }
  return null;
}

/** The API a clip would use in this browser, without loading anything. */
export function recordingApi(): RecordingApi | null {
  if (typeof VideoEncoder === 'function' && typeof VideoFrame === 'function') return 'webcodecs';
  if (typeof MediaRecorder === 'function' && typeof HTMLCanvasElement.prototype.captureStream === 'function') return 'mediarecorder';
  return null;
}

/** Before the clips' part has started. */
export function idleRecording(): RecordingNow {
  const api = recordingApi();
  return { state: 'idle', secs: 0, bytes: 0, simSecs: 0, api, reason: api === null ? 'no-api' : '' };
}
