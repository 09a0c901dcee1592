// A clip as a player reads it: ffprobe's view of its container and first video stream, and a
// decoded frame (Debian's ffmpeg, installed by scripts/setup.sh). No Playwright here: the
// WebDriver engine suite reads its clips with it too.
import { execFileSync } from 'node:child_process';
import { decodePng, type Image } from './png.js';

/** What ffprobe reads of a clip's first video stream and its container. */
export interface Probe {
  readonly formatName: string;
  readonly codecName: string;
  readonly width: number;
  readonly height: number;
  readonly durationSecs: number;
  /** Frames decoded (ffprobe -count_frames). */
  readonly frames: number;
  /** Each frame's presentation time, s, in order. */
  readonly frameTimesSecs: readonly number[];
}

export function probe(path: string): Probe {
  const json = execFileSync(
    'ffprobe',
    [
      '-v',
      'error',
      '-select_streams',
      'v:0',
      '-count_frames',
      '-show_entries',
      'stream=codec_name,width,height,nb_read_frames:format=format_name,duration:frame=pts_time',
      '-of',
      'json',
      path,
    ],
    { encoding: 'utf8' },
  );
  const parsed = JSON.parse(json) as {
    streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[];
    format: { format_name: string; duration: string };
    frames: { pts_time: string }[];
  };
  const stream = parsed.streams[0];
  if (stream === undefined) throw new Error(`no video stream in ${path}`);
  return {
    formatName: parsed.format.format_name,
    codecName: stream.codec_name,
    width: stream.width,
    height: stream.height,
    durationSecs: Number(parsed.format.duration),
    frames: Number(stream.nb_read_frames),
    frameTimesSecs: parsed.frames.map((f) => Number(f.pts_time)),
  };
}

/** The clip's frame at `atSecs`, decoded to RGBA by ffmpeg. */
export function frameAt(path: string, atSecs: number): Image {
  const png = execFileSync(
    'ffmpeg',
    ['-v', 'error', '-ss', String(atSecs), '-i', path, '-frames:v', '1', '-f', 'image2pipe', '-c:v', 'png', '-'],
    {
      maxBuffer: 64 * 1024 * 1024,
    },
  );
  return decodePng(png);
}
