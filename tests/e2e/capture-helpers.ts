// What the clip and snapshot specs share: recording through the page's own controls, and reading
// the file it gave with ffprobe and ffmpeg (Debian's ffmpeg, installed by scripts/setup.sh).
import { execFileSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import type { Download, Page } from '@playwright/test';
import type { RecordingNow } from '../../web/src/test-api';
export { clipSize, CLIP_LONG_SIDE_MAX_PX } from '../../web/src/capture/frame';
import { expect, poll } from './fixtures';
import { decodePng, type Image } from './png';

export function recordingNow(page: Page): Promise<RecordingNow> {
  return page.evaluate(() => window.twolinks.recording());
}

/** Presses V, waits for `secs` of clip, presses V again: the download the page gives, and the clip's report. */
export async function recordClip(page: Page, secs: number): Promise<{ download: Download; report: RecordingNow }> {
  await page.evaluate(() => window.twolinks.started);
  await page.keyboard.press('v');
  await poll(async () => (await recordingNow(page)).state, { message: 'the clip starts', timeout: 20_000 }).toBe('recording');
  await poll(async () => (await recordingNow(page)).secs, { message: `${secs} s of clip`, timeout: 60_000 }).toBeGreaterThanOrEqual(secs);
  const saved = page.waitForEvent('download', { timeout: 30_000 });
  await page.keyboard.press('v');
  const download = await saved;
  await poll(async () => (await recordingNow(page)).state, { message: 'the clip is finished' }).toBe('idle');
  return { download, report: await recordingNow(page) };
}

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

/** The canvas's drawing buffer, px. */
export function canvasPixels(page: Page): Promise<{ width: number; height: number }> {
  return page.evaluate(() => {
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    return { width: canvas.width, height: canvas.height };
  });
}

export async function downloadedPng(download: Download): Promise<Image> {
  return decodePng(await readFile(await download.path()));
}

export { expect };
