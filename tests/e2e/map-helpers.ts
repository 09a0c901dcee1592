// What the chaos map's specs share: reading the running map through `window.twolinks`, and
// `twolinks map`'s own flip times (the release binary) to compare pixels with.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import type { MapNow } from '../../web/src/test-api';
import { expect, poll } from './fixtures';

export type { MapNow };

// The CLI that scripts/test.sh (and scripts/build-icons.sh) builds: the test profile's.
const CLI = join(process.cwd(), 'target', 'debug', 'twolinks');

export function mapNow(page: Page): Promise<MapNow | null> {
  return page.evaluate(() => window.twolinks.map());
}

export function mapPixel(page: Page, i: number, j: number): Promise<{ thetaA0: number; thetaB0: number; flipTimeSecs: number | null }> {
  return page.evaluate(([i, j]) => window.twolinks.mapPixel(i, j), [i, j] as const);
}

/** Waits until the map has run `secs` of map time. */
export async function waitMapTime(page: Page, secs: number): Promise<MapNow> {
  await poll(async () => (await mapNow(page))?.t ?? -1, { timeout: 45_000, message: `map time → ${secs} s` }).toBeGreaterThanOrEqual(secs);
  const now = await mapNow(page);
  if (now === null) throw new Error('the map stopped');
  return now;
}

/** `twolinks map`'s first flip per pixel, s (null: none within T), keyed "i,j". */
export function cliFlips(size: number, durationSecs: number, gravity?: string): Map<string, number | null> {
  const out = join(mkdtempSync(join(tmpdir(), 'twolinks-map-')), 'map.csv');
  const args = ['map', '--size', String(size), '--duration', String(durationSecs), '--format', 'csv', '--out', out];
  if (gravity !== undefined) args.push('--gravity', gravity);
  execFileSync(CLI, args);
  const lines = readFileSync(out, 'utf8')
    .trim()
    .split('\n')
    .filter((line) => !line.startsWith('#'));
  const [header, ...rows] = lines;
  expect(header).toBe('i,j,theta_a0,theta_b0,flip_time');
  return new Map(
    rows.map((row) => {
      const [i, j, , , flip] = row.split(',');
      return [`${i},${j}`, flip === '' || flip === undefined ? null : Number(flip)];
    }),
  );
}
