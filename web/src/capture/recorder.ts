// The clips' encoders, in a chunk fetched when Record is first pressed (it imports nothing that
// lives in the page's first chunk, which Firefox would fetch again as a module preload). With WebCodecs each frame
// is encoded as the page hands it over, stamped with the clip's own clock, and written into an
// MP4 by Mediabunny's muxer (H.264, else VP9 or AV1: the first this browser encodes at the
// clip's size, support.ts). Else MediaRecorder records the composed canvas's stream as drawn:
// MP4 where it can (Safari, recent Chrome), else WebM. Mediabunny is the maintained successor of
// mp4-muxer, by the same author; the page's own VideoEncoder feeds it packets, so only its MP4
// writer is bundled, not its encoding and pixel-conversion machinery.
import { BufferTarget, EncodedPacket, EncodedVideoPacketSource, Mp4OutputFormat, Output } from 'mediabunny';
import { encodableCodec, encoderConfig, type ClipCodec } from './codecs';
import type { RecordingApi } from './support';

/** A finished clip: the file's bytes and its extension. */
export interface Clip {
  readonly blob: Blob;
  readonly extension: string;
}

export interface ClipRecorder {
  readonly api: RecordingApi;
  /** Its codec and container in words ("H.264 MP4"). */
  readonly format: string;
  /** Frames are handed over one by one (`add`), at the clip's own rate; else it takes what is drawn. */
  readonly paced: boolean;
  /** Encoded bytes so far. */
  readonly bytes: number;
  /** Frames handed over and not yet taken by the encoder. */
  readonly backlog: number;
  /** Takes the picture now on the source canvas as the frame at `timestampSecs` (paced recorders). */
  add(timestampSecs: number, durationSecs: number): void;
  /** Ends the clip: its file. */
  finish(): Promise<Clip>;
}

export interface RecorderOptions {
  /** Which API records (support.ts picked it; WebCodecs falls back to MediaRecorder when it has no codec). */
  readonly api: RecordingApi;
  readonly fps: number;
  /** Called when encoding fails during the clip (what was recorded may still finish). */
  readonly onError: (error: unknown) => void;
  /** A test's fault (`record-encoder`): the encoder fails after its first frames. */
  readonly faultInjected: boolean;
}

/** A key frame at least this often, s (a clip can be cut or seeked). */
const KEY_FRAME_SECS = 2;
/** MediaRecorder's containers in the order asked for. */
const RECORDER_TYPES = ['video/mp4;codecs=avc1', 'video/mp4', 'video/webm;codecs=vp9', 'video/webm'] as const;
const RECORDER_BITS_PER_SEC = 8_000_000;
/** The encoder fault a test injects (`twolinksFaults`) strikes after this many frames. */
const INJECTED_FAULT_AFTER_FRAMES = 15;

/** Starts a clip of `source` (a canvas the page composes each frame on). */
export async function startRecorder(source: HTMLCanvasElement, options: RecorderOptions): Promise<ClipRecorder> {
  if (options.api === 'webcodecs') {
    const size = { width: source.width, height: source.height };
    const codec = await encodableCodec(size, options.fps);
    if (codec !== null) return WebCodecsRecorder.start(source, codec, options);
    if (typeof MediaRecorder !== 'function') {
      throw new Error(`this browser encodes none of H.264, VP9 and AV1 at ${size.width} × ${size.height}`);
    }
  }
  return MediaStreamRecorder.start(source, options);
}

class WebCodecsRecorder implements ClipRecorder {
  readonly api = 'webcodecs';
  readonly paced = true;
  readonly format: string;
  bytes = 0;
  private added = 0;
  private failed = false;
  /** The muxer's writes, in order: the last one settles once every packet is in. */
  private written: Promise<void> = Promise.resolve();
  private readonly encoder: VideoEncoder;

  private constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly output: Output,
    private readonly target: BufferTarget,
    private readonly packets: EncodedVideoPacketSource,
    codec: ClipCodec,
    private readonly fps: number,
    private readonly onError: (error: unknown) => void,
    private readonly faultInjected: boolean,
  ) {
    this.format = `${codec.words} MP4`;
    this.encoder = new VideoEncoder({
      output: (chunk, meta) => {
        this.bytes += chunk.byteLength;
        const packet = EncodedPacket.fromEncodedChunk(chunk);
        this.written = this.written.then(() => this.packets.add(packet, meta));
        this.written.catch((error: unknown) => this.fail(error));
      },
      error: (error) => this.fail(error),
    });
    this.encoder.configure(encoderConfig(codec, { width: canvas.width, height: canvas.height }, fps));
  }

  static async start(canvas: HTMLCanvasElement, codec: ClipCodec, options: RecorderOptions): Promise<WebCodecsRecorder> {
    const target = new BufferTarget();
    const output = new Output({ format: new Mp4OutputFormat({ fastStart: 'in-memory' }), target });
    const packets = new EncodedVideoPacketSource(codec.name);
    output.addVideoTrack(packets, { frameRate: options.fps });
    await output.start();
    return new WebCodecsRecorder(canvas, output, target, packets, codec, options.fps, options.onError, options.faultInjected);
  }

  get backlog(): number {
    return this.encoder.encodeQueueSize;
  }

  add(timestampSecs: number, durationSecs: number): void {
    if (this.failed) return;
    this.added += 1;
    if (this.faultInjected && this.added > INJECTED_FAULT_AFTER_FRAMES) {
      this.fail(new Error('a fault injected for testing'));
      return;
    }
    const frame = new VideoFrame(this.canvas, { timestamp: Math.round(timestampSecs * 1e6), duration: Math.round(durationSecs * 1e6) });
    try {
      this.encoder.encode(frame, { keyFrame: (this.added - 1) % Math.round(KEY_FRAME_SECS * this.fps) === 0 });
    } catch (error) {
      this.fail(error);
    } finally {
      frame.close();
    }
  }

  async finish(): Promise<Clip> {
    // A failed encoder has closed itself: what it gave before is written as it is.
    if (this.encoder.state === 'configured') await this.encoder.flush();
    await this.written;
    this.packets.close();
    await this.output.finalize();
    const buffer = this.target.buffer;
    if (buffer === null) throw new Error('the MP4 writer gave no file');
    return { blob: new Blob([buffer], { type: 'video/mp4' }), extension: 'mp4' };
  }

  private fail(error: unknown): void {
    if (this.failed) return;
    this.failed = true;
    this.onError(error);
  }
}

class MediaStreamRecorder implements ClipRecorder {
  readonly api = 'mediarecorder';
  readonly paced = false;
  readonly backlog = 0;
  bytes = 0;
  private readonly chunks: Blob[] = [];

  private constructor(
    private readonly recorder: MediaRecorder,
    private readonly type: string,
    readonly format: string,
  ) {}

  static start(canvas: HTMLCanvasElement, options: RecorderOptions): MediaStreamRecorder {
    const type = RECORDER_TYPES.find((t) => MediaRecorder.isTypeSupported(t));
    if (type === undefined) throw new Error('MediaRecorder here records neither MP4 nor WebM');
    const recorder = new MediaRecorder(canvas.captureStream(options.fps), { mimeType: type, videoBitsPerSecond: RECORDER_BITS_PER_SEC });
    const container = type.startsWith('video/mp4') ? 'MP4' : 'WebM';
    const made = new MediaStreamRecorder(recorder, type, `${container} (MediaRecorder)`);
    recorder.addEventListener('dataavailable', (event) => {
      if (event.data.size === 0) return;
      made.chunks.push(event.data);
      made.bytes += event.data.size;
    });
    recorder.addEventListener('error', (event) => options.onError(event.error ?? new Error('MediaRecorder failed')));
    // A chunk a second: the size so far is known, and a clip stopped by a fault keeps its part.
    recorder.start(1000);
    return made;
  }

  add(): void {
    // The stream takes each picture composed on the canvas by itself.
  }

  finish(): Promise<Clip> {
    return new Promise((resolve, reject) => {
      this.recorder.addEventListener('stop', () => {
        const blob = new Blob(this.chunks, { type: this.type.split(';')[0] ?? this.type });
        if (blob.size === 0) reject(new Error('MediaRecorder recorded nothing'));
        else resolve({ blob, extension: this.type.startsWith('video/mp4') ? 'mp4' : 'webm' });
      });
      if (this.recorder.state === 'inactive') reject(new Error('MediaRecorder had already stopped'));
      else this.recorder.stop();
    });
  }
}
