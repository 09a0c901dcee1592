// The codecs a clip is encoded in through WebCodecs, and how its encoder is configured: asked by
// the panel (is there any?) and by the recorder (which one?). It lives with the clips, not in
// the page's first chunk, and imports nothing of the page's.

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
