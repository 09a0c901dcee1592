// What the clip and snapshot specs share: recording through the page's own controls, and the
// files it gave (read by ffprobe and ffmpeg: clip-probe.ts).
import { readFile } from 'node:fs/promises';
import type { Download, Page } from '@playwright/test';
import type { RecordingNow } from '../../web/src/test-api';
export { clipSize, CLIP_LONG_SIDE_MAX_PX } from '../../web/src/capture/frame';
import { poll } from './fixtures';
import { decodePng, type Image } from './png';
export { frameAt, probe, type Probe } from './clip-probe';

export function recordingNow(page: Page): Promise<RecordingNow> {
  return page.evaluate(() => window.twolinks.recording());
}

/**
 * Presses V, waits for `secs` of clip (then runs `during`, while it still records), presses V
 * again: the download the page gives, and the clip's report.
 */
export async function recordClip(
  page: Page,
  secs: number,
  during: () => Promise<void> = () => Promise.resolve(),
): Promise<{ download: Download; report: RecordingNow }> {
  await page.evaluate(() => window.twolinks.started);
  await page.keyboard.press('v');
  await poll(async () => (await recordingNow(page)).state, { message: 'the clip starts', timeout: 20_000 }).toBe('recording');
  await poll(async () => (await recordingNow(page)).secs, { message: `${secs} s of clip`, timeout: 60_000 }).toBeGreaterThanOrEqual(secs);
  await during();
  const saved = page.waitForEvent('download', { timeout: 30_000 });
  await page.keyboard.press('v');
  const download = await saved;
  await poll(async () => (await recordingNow(page)).state, { message: 'the clip is finished' }).toBe('idle');
  return { download, report: await recordingNow(page) };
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
