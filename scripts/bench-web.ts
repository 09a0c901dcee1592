// The browser benchmark: gzipped sizes of the two wasm builds and of dist/, then, in headless
// Chromium with WebGPU (SwiftShader) and with WebGL2: the page weight (every file the browser
// fetches, the service worker's included, up to the first frame and in the first 10 s), the
// time from navigation to the first frame on `/`, and bench.html's figures (RK4 WASM vs
// TypeScript, ms per frame).
// Prints a markdown table, writes the same numbers to target/bench-web.json, and puts the table
// into its dated block of docs/BENCHMARKS.md (scripts/bench-record.mjs; BENCH_RECORD=0 skips it).
// Its budgets and targets are web/src/bench/budgets.ts's, shared with bench.html's own table.
// Exits non-zero only when something broke (wrong backend, RK4 implementations disagree, a
// page error), never because a figure missed its budget.
//
//   npm run bench:web            (builds dist/ first if it is missing)
//   npm run bench:web -- --startup   only the page weight and the start-up marks (5 cold loads
//                                    per path), printed; nothing written to docs/
//   npm run bench:web -- --maps      those, then the flip and Lyapunov maps' first structured
//                                    pictures (3 cold loads each per path), printed likewise
//
// Node runs this file through scripts/bench-web.mjs (which hands it TypeScript's output);
// `npm run typecheck` checks it (scripts/tsconfig.json).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium, type Browser, type BrowserContext } from '@playwright/test';
import { BUDGETS, BYTES_PER_KB, bound, budgetText, verdict, type Budget } from '../web/src/bench/budgets.ts';
import type { BenchResults, MsStats } from '../web/src/bench/results.ts';
import { median } from '../web/src/bench/stats.ts';
import type { Backend, RecordingNow } from '../web/src/test-api.ts';
import * as benchRecord from './bench-record.mjs';
import { startPreview } from './preview-server.mjs';

const { machineDescription } = benchRecord;
/** bench-record.mjs's recordRun as it reads its options (from JavaScript, TypeScript infers `null` as loadBefore's only type). */
const recordRun = benchRecord.recordRun as (options: {
  name: string;
  title: string;
  command: string;
  body: string;
  loadBefore: readonly number[] | null;
  loadAfter: readonly number[];
  date: Date;
  machine: string;
}) => string | null;

interface ChromiumSettings {
  readonly executablePath: string;
  readonly quietArgs: readonly string[];
  readonly webgpuArgs: readonly string[];
}
// Chromium's path and flags, shared with playwright.config.ts.
const {
  executablePath: CHROMIUM_PATH,
  quietArgs: QUIET_FLAGS,
  webgpuArgs: WEBGPU_FLAGS,
} = JSON.parse(readFileSync(new URL('../tests/chromium.json', import.meta.url), 'utf8')) as ChromiumSettings;

const repoRoot = fileURLToPath(new URL('..', import.meta.url));
const distDir = join(repoRoot, 'dist');
const jsonPath = join(repoRoot, 'target', 'bench-web.json');

// Not 4173: that port is `npm run preview` and the browser tests'.
const PORT = 4174;
const BASE_URL = `http://127.0.0.1:${PORT}`;

/** The page weight budgets of each path; null: none. */
const WEIGHT_BUDGETS: Record<Backend, { firstFrame: Budget; firstTenSecs: Budget | null }> = {
  webgpu: { firstFrame: BUDGETS.webgpuWeightFirstFrame, firstTenSecs: BUDGETS.webgpuWeightFirstTenSecs },
  webgl2: { firstFrame: BUDGETS.webgl2WeightFirstFrame, firstTenSecs: null },
};
/** Navigation → first frame, median, per path; null: none. */
const FIRST_FRAME_BUDGETS: Record<Backend, Budget | null> = { webgpu: BUDGETS.webgpuFirstFrame, webgl2: null };
const WEIGHT_WINDOW_MS = 10_000;

const FIRST_FRAME_LOADS = 5;
/** `--startup`: the weight and the cold loads only, no map and no bench.html. */
const STARTUP_ONLY = process.argv.includes('--startup');
/** `--maps`: the start-up figures and the maps' first structured pictures, no bench.html. */
const MAPS_ONLY = process.argv.includes('--maps');
/** Cold loads of the chaos map, for its first structured picture. */
const MAP_LOADS = 3;
/** How long after its first structured picture the map is read again (its settled size), ms. */
const MAP_SETTLE_MS = 8000;
const PAGE_READY_TIMEOUT_MS = 60_000;
const BENCH_TIMEOUT_MS = 480_000;
// A desktop window, with the panels as they open by default (controls and plots open).
const VIEWPORT = { width: 1440, height: 900 } as const;

interface BrowserRunSettings {
  readonly expectedBackend: Backend;
  readonly flags: readonly string[];
}

const RUNS: readonly BrowserRunSettings[] = [
  { expectedBackend: 'webgpu', flags: [...WEBGPU_FLAGS, ...QUIET_FLAGS] },
  { expectedBackend: 'webgl2', flags: QUIET_FLAGS },
];

/** A measurement and the things that broke while it was taken; any of them makes the exit status 1. */
interface Measured<T> {
  readonly value: T;
  readonly broken: readonly string[];
}

interface FileSize {
  readonly path: string;
  readonly rawBytes: number;
  readonly gzipBytes: number;
}

interface SizeTotal {
  readonly files: number;
  readonly rawBytes: number;
  readonly gzipBytes: number;
}

interface Sizes {
  readonly kbIs: string;
  readonly gzip: string;
  readonly wasm: Record<string, SizeTotal & { readonly paths: readonly string[] }>;
  readonly site: SizeTotal;
  readonly benchPageOnly: SizeTotal & { readonly paths: readonly string[] };
  readonly files: readonly FileSize[];
}

interface Fetched {
  readonly gzipBytes: number;
  readonly files: readonly { readonly path: string; readonly gzipBytes: number }[];
}

interface PageWeight {
  readonly firstFrame: Fetched;
  readonly firstTenSecs: Fetched;
  readonly windowMs: number;
}

/** Where start-up spends its time (web/src/main.ts marks each stage's end), ms since navigation. */
interface StagesMs {
  readonly scriptStart: number | null;
  readonly buildChosen: number | null;
  readonly wasmLoaded: number | null;
  readonly rendererCreated: number | null;
}

interface FirstFrameLoad {
  readonly stagesMs: StagesMs;
  readonly firstFrameMs: number | null;
  readonly domContentLoadedMs: number | null;
  readonly backend: Backend | null;
}

interface RecordingRun {
  readonly expectedBackend: Backend;
  readonly withoutFps: number;
  readonly withFps: number;
  readonly keptFraction: number;
  readonly clip: RecordingNow;
}

interface StructuredMap {
  readonly structuredMs: number | null;
  /** When the page was ready (window.twolinks.ready), ms from navigation. */
  readonly readyMs: number;
  readonly level: number | null;
  readonly t: number | null;
  readonly flipped?: number;
  readonly settledSize?: number | null;
  readonly readout: string;
  readonly expectedBackend: Backend;
}

/** Cold loads of one of the map's quantities, to its first structured picture. */
interface FirstMap {
  readonly loads: number;
  readonly structuredMs: readonly (number | null)[];
  readonly medianStructuredMs: number;
  /** From the page ready (the mode chosen) to the structured picture, ms. */
  readonly afterReadyMs: readonly (number | null)[];
  readonly medianAfterReadyMs: number;
  readonly levels: readonly (number | null)[];
  readonly settledSizes: readonly (number | null | undefined)[];
  readonly readouts: readonly string[];
}

/** What `--startup` prints of a path. */
interface StartupRun {
  readonly expectedBackend: Backend;
  readonly weight: PageWeight;
  readonly firstFrameMs: readonly (number | null)[];
  readonly rendererCreatedAfterWasmLoadedMs: readonly number[];
  readonly medianStagesMs: Record<string, number>;
}

/** One path's figures, as target/bench-web.json holds them. */
interface BrowserRun {
  readonly recording: RecordingRun;
  readonly expectedBackend: Backend;
  readonly flags: readonly string[];
  readonly browserVersion: string;
  readonly weight: PageWeight;
  readonly firstFrame: {
    readonly loads: number;
    readonly coldContextEachLoad: true;
    readonly viewport: typeof VIEWPORT;
    readonly firstFrameMs: readonly (number | null)[];
    readonly domContentLoadedMs: readonly (number | null)[];
    readonly medianFirstFrameMs: number | null;
    readonly medianStagesMs: Record<string, number>;
    readonly backends: readonly (Backend | null)[];
  };
  readonly firstMap: FirstMap;
  readonly firstLyapunovMap: FirstMap;
  readonly bench: BenchResults;
}

interface Report {
  readonly date: string;
  readonly command: string;
  readonly machine: string;
  readonly loadAverage1Min: { readonly before: number; readonly after: number };
  readonly loadAverage: { readonly before: readonly number[]; readonly after: readonly number[] };
  readonly sizes: Sizes;
  readonly runs: readonly BrowserRun[];
  readonly failures: readonly string[];
}

function log(message: string): void {
  // stdout is the report; progress goes to stderr.
  process.stderr.write(`bench-web: ${message}\n`);
}

function ensureBuilt(): void {
  if (existsSync(join(distDir, 'index.html')) && existsSync(join(distDir, 'bench.html'))) return;
  log('dist/ is missing or has no bench.html: building it');
  const build = spawnSync('npm', ['run', '--silent', 'build'], {
    cwd: repoRoot,
    stdio: ['ignore', process.stderr, process.stderr],
  });
  if (build.status !== 0) throw new Error(`npm run build failed (exit ${String(build.status)})`);
}

function listFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    return entry.isDirectory() ? listFiles(path) : [path];
  });
}

function measureSizes(): Measured<Sizes> {
  const broken: string[] = [];
  const files: FileSize[] = listFiles(distDir).map((path) => {
    const bytes = readFileSync(path);
    return {
      path: relative(distDir, path),
      rawBytes: bytes.length,
      gzipBytes: gzipSync(bytes, { level: 9 }).length,
    };
  });
  const total = (list: readonly FileSize[]): SizeTotal => ({
    files: list.length,
    rawBytes: list.reduce((sum, f) => sum + f.rawBytes, 0),
    gzipBytes: list.reduce((sum, f) => sum + f.gzipBytes, 0),
  });
  const wasmOf = (build: string): FileSize[] => files.filter((f) => f.path.startsWith(`assets/${build}-`) && f.path.endsWith('.wasm'));
  const builds = ['webgpu', 'webgl2', 'physics-simd', 'physics-scalar'];
  for (const build of builds) {
    if (wasmOf(build).length !== 1) broken.push(`expected one assets/${build}-*.wasm in dist/, found ${wasmOf(build).length}`);
  }
  // Files only bench.html needs (Vite names an entry's own chunks after it).
  const benchOnly = files.filter((f) => /^(bench\.html|assets\/bench-[^/]*)$/.test(f.path));
  const value: Sizes = {
    kbIs: `${BYTES_PER_KB} bytes`,
    gzip: 'node:zlib gzip, level 9, each file on its own',
    wasm: Object.fromEntries(builds.map((build) => [build, { ...total(wasmOf(build)), paths: wasmOf(build).map((f) => f.path) }])),
    site: total(files),
    benchPageOnly: { ...total(benchOnly), paths: benchOnly.map((f) => f.path) },
    files,
  };
  return { value, broken };
}

/** A context like a first visit's: cold HTTP cache, nothing carried over from the previous load. */
function freshContext(browser: Browser, options: { acceptDownloads?: boolean } = {}): Promise<BrowserContext> {
  return browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1, ...options });
}

/** A fresh context per load: cold HTTP cache, nothing carried over from the previous load. */
async function firstFrameOnce(browser: Browser, expectedBackend: Backend, label: string): Promise<Measured<FirstFrameLoad>> {
  const context = await freshContext(browser);
  try {
    const page = await context.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(`${BASE_URL}/`);
    const result = await page.evaluate(async (timeoutMs): Promise<FirstFrameLoad> => {
      const timeout = new Promise<never>((_, reject) =>
        setTimeout(() => {
          reject(new Error(`no first frame within ${timeoutMs} ms`));
        }, timeoutMs),
      );
      await Promise.race([window.twolinks.ready, timeout]);
      const mark = performance.getEntriesByName('twolinks:first-frame')[0];
      const [navigation] = performance.getEntriesByType('navigation') as PerformanceNavigationTiming[];
      const at = (name: string): number | null => performance.getEntriesByName(name)[0]?.startTime ?? null;
      return {
        stagesMs: {
          scriptStart: navigation?.domInteractive ?? null,
          buildChosen: at('twolinks:build-chosen'),
          wasmLoaded: at('twolinks:wasm-loaded'),
          rendererCreated: at('twolinks:renderer-created'),
        },
        firstFrameMs: mark === undefined ? null : mark.startTime,
        domContentLoadedMs: navigation?.domContentLoadedEventEnd ?? null,
        backend: window.twolinks.backend,
      };
    }, PAGE_READY_TIMEOUT_MS);
    const broken: string[] = [];
    if (result.backend !== expectedBackend) {
      broken.push(`${label}: / got backend ${String(result.backend)}, expected ${expectedBackend}`);
    }
    if (result.firstFrameMs === null) broken.push(`${label}: / has no twolinks:first-frame mark`);
    for (const message of pageErrors) broken.push(`${label}: / page error: ${message}`);
    return { value: result, broken };
  } finally {
    await context.close();
  }
}

/** Seconds the page's frame rate is counted over, with and without a clip recording. */
const RECORDING_WINDOW_SECS = 5;

/**
 * The live view's frame rate over RECORDING_WINDOW_SECS while a 30 fps clip records (V), against
 * the mean of the windows just before and just after it (the page's rate drifts as its trace
 * and plots fill: a before-only baseline would count that against the clip), and the main
 * thread's cost per clip frame (the page's own count: composing the picture and handing it to
 * the encoder). A device that keeps up should keep BUDGETS.recordingKeeps of its rate.
 */
async function recordingOnce(browser: Browser, expectedBackend: Backend, label: string): Promise<Measured<RecordingRun>> {
  const context = await freshContext(browser, { acceptDownloads: true });
  try {
    const page = await context.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(`${BASE_URL}/`);
    await page.evaluate(() => window.twolinks.started);
    const framesPerSec = (): Promise<number> =>
      page.evaluate(async (secs) => {
        const [frames, atMs] = [window.twolinks.frames, performance.now()];
        await new Promise((resolve) => setTimeout(resolve, secs * 1000));
        return ((window.twolinks.frames - frames) * 1000) / (performance.now() - atMs);
      }, RECORDING_WINDOW_SECS);
    const beforeFps = await framesPerSec();
    await page.keyboard.press('v');
    await page.waitForFunction(() => window.twolinks.recording().state === 'recording', null, { timeout: 30_000 });
    const withFps = await framesPerSec();
    const saved = page.waitForEvent('download', { timeout: 60_000 });
    await page.keyboard.press('v');
    await saved;
    await page.waitForFunction(() => window.twolinks.recording().state === 'idle', null, { timeout: 60_000 });
    const clip = await page.evaluate(() => window.twolinks.recording());
    const afterFps = await framesPerSec();
    const withoutFps = (beforeFps + afterFps) / 2;
    const broken = pageErrors.map((message) => `${label}: recording page error: ${message}`);
    if (clip.api === null) broken.push(`${label}: no recording API`);
    return { value: { expectedBackend, withoutFps, withFps, keptFraction: withFps / withoutFps, clip }, broken };
  } finally {
    await context.close();
  }
}

/** What the map's pixels measure, and when its picture counts as having structure. */
type MapQuantityMeasured = 'flip' | 'lyapunov';
/** A Lyapunov picture has structure once λ_T is read over at least this long, s. */
const LYAPUNOV_STRUCTURE_T_SECS = 2;
/** The λ_T, s⁻¹, that parts the chaotic pixels from the rest in the lab's checks. */
const LYAPUNOV_CHAOTIC_PER_SEC = 1;
/** How often a Lyapunov map's pixels are read back while waiting for structure, ms. */
const LYAPUNOV_READ_EVERY_MS = 400;

/**
 * Opening the chaos map with no size asked for, in a fresh context: from navigation to the first
 * picture with structure, the level shown then, and the size the map settled on and its pace
 * MAP_SETTLE_MS later. A flip map has structure at map time ≥ 1 s with at least 10 % of its
 * pixels flipped; a Lyapunov map at map time ≥ LYAPUNOV_STRUCTURE_T_SECS with at least 10 % of
 * its pixels on each side of LYAPUNOV_CHAOTIC_PER_SEC (chaotic and not: not one colour).
 */
async function firstStructuredMapOnce(
  browser: Browser,
  expectedBackend: Backend,
  label: string,
  quantity: MapQuantityMeasured,
): Promise<Measured<StructuredMap>> {
  const context = await freshContext(browser);
  try {
    const page = await context.newPage();
    await page.goto(`${BASE_URL}/#mode=map${quantity === 'lyapunov' ? '&map.quantity=lyapunov' : ''}`);
    const result = await page.evaluate(
      async ({ timeoutMs, settleMs, quantity, structureTSecs, chaoticPerSec, readEveryMs }) => {
        await window.twolinks.ready;
        const readyMs = performance.now();
        let lastRead = -Infinity;
        const structured = async (map: NonNullable<ReturnType<typeof window.twolinks.map>>): Promise<boolean> => {
          if (quantity === 'flip') return map.t >= 1 && map.flippedFraction >= 0.1;
          if (map.quantity !== 'lyapunov' || map.t < structureTSecs) return false;
          if (performance.now() - lastRead < readEveryMs) return false;
          lastRead = performance.now();
          // Between two levels' pictures there can be a moment with none to read.
          const values = await window.twolinks.mapValues().catch(() => null);
          if (values === null) return false;
          const lambdas = values.lyapunovPerSec;
          if (lambdas === null || values.tSecs < structureTSecs) return false;
          let chaotic = 0;
          let calm = 0;
          for (const lambda of lambdas) {
            if (lambda > chaoticPerSec) chaotic++;
            else if (!Number.isNaN(lambda)) calm++;
          }
          return chaotic >= 0.1 * lambdas.length && calm >= 0.1 * lambdas.length;
        };
        for (;;) {
          const map = window.twolinks.map();
          if (map !== null && (await structured(map))) {
            const structuredMs = performance.now();
            await new Promise((resolve) => setTimeout(resolve, settleMs));
            const settled = window.twolinks.map();
            const readout = document.getElementById('map-readout')?.textContent ?? '';
            return {
              structuredMs,
              readyMs,
              level: map.level,
              t: map.t,
              flipped: map.flippedFraction,
              settledSize: settled?.width ?? null,
              readout,
            };
          }
          if (performance.now() - readyMs > timeoutMs)
            return { structuredMs: null, readyMs, level: map?.level ?? null, t: map?.t ?? null, readout: '' };
          await new Promise((resolve) => requestAnimationFrame(resolve));
        }
      },
      {
        timeoutMs: PAGE_READY_TIMEOUT_MS,
        settleMs: MAP_SETTLE_MS,
        quantity,
        structureTSecs: LYAPUNOV_STRUCTURE_T_SECS,
        chaoticPerSec: LYAPUNOV_CHAOTIC_PER_SEC,
        readEveryMs: LYAPUNOV_READ_EVERY_MS,
      },
    );
    const link = quantity === 'flip' ? '/#mode=map' : '/#mode=map&map.quantity=lyapunov';
    const broken = result.structuredMs === null ? [`${label}: ${link} showed no structured picture in ${PAGE_READY_TIMEOUT_MS} ms`] : [];
    return { value: { ...result, expectedBackend }, broken };
  } finally {
    await context.close();
  }
}

/**
 * Every file the browser fetches in a fresh context (the page's and the service worker's), by
 * when the request was sent: before the first frame, and within WEIGHT_WINDOW_MS of navigation.
 * Each distinct file counts once, as its gzip -9 size in dist/ (what a compressing host sends).
 */
async function pageWeight(browser: Browser, expectedBackend: Backend, label: string, sizes: Sizes): Promise<Measured<PageWeight>> {
  const context = await freshContext(browser);
  try {
    const broken: string[] = [];
    const requests: { url: string; atMs: number }[] = [];
    context.on('request', (request) => requests.push({ url: request.url(), atMs: Date.now() }));
    const page = await context.newPage();
    const navigationMs = Date.now();
    await page.goto(`${BASE_URL}/`);
    const firstFrameAtMs = await page.evaluate(async () => {
      await window.twolinks.ready;
      const mark = performance.getEntriesByName('twolinks:first-frame')[0];
      return performance.timeOrigin + (mark?.startTime ?? NaN);
    });
    const backend = await page.evaluate(() => window.twolinks.backend);
    if (backend !== expectedBackend) broken.push(`${label}: weight run got backend ${String(backend)}`);
    await page.waitForTimeout(Math.max(0, navigationMs + WEIGHT_WINDOW_MS - Date.now()));
    const byPath = new Map(sizes.files.map((f) => [f.path, f]));
    const fetched = (untilMs: number): Fetched => {
      const list = new Map<string, FileSize>();
      for (const { url, atMs } of requests) {
        if (atMs > untilMs || !url.startsWith(BASE_URL)) continue;
        const path = decodeURIComponent(new URL(url).pathname).replace(/^\//, '') || 'index.html';
        const file = byPath.get(path);
        if (file === undefined) broken.push(`${label}: fetched ${path}, which is not in dist/`);
        else list.set(path, file);
      }
      const files = [...list.keys()].sort().map((path) => list.get(path) as FileSize);
      return {
        gzipBytes: files.reduce((sum, f) => sum + f.gzipBytes, 0),
        files: files.map((f) => ({ path: f.path, gzipBytes: f.gzipBytes })),
      };
    };
    // The clocks are the same machine's: Date.now() here and performance.timeOrigin there.
    const value = {
      firstFrame: fetched(firstFrameAtMs),
      firstTenSecs: fetched(navigationMs + WEIGHT_WINDOW_MS),
      windowMs: WEIGHT_WINDOW_MS,
    };
    return { value, broken };
  } finally {
    await context.close();
  }
}

/**
 * Serves bench.html cross-origin isolated (COOP + COEP added on the way in), which gives it a
 * 5 µs performance.now() instead of 100 µs: `advance` takes well under 0.1 ms. The app's own
 * loads above are left as a plain static server sends them.
 */
async function isolate(context: BrowserContext): Promise<void> {
  await context.route(`${BASE_URL}/**`, async (route) => {
    const response = await route.fetch();
    await route.fulfill({
      response,
      headers: {
        ...response.headers(),
        'cross-origin-opener-policy': 'same-origin',
        'cross-origin-embedder-policy': 'require-corp',
      },
    });
  });
}

async function benchPage(browser: Browser, expectedBackend: Backend, label: string): Promise<Measured<BenchResults>> {
  const context = await freshContext(browser);
  try {
    await isolate(context);
    const page = await context.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(`${BASE_URL}/bench.html`);
    await page.waitForFunction(() => window.benchResults !== undefined, null, { timeout: BENCH_TIMEOUT_MS });
    const results = await page.evaluate(() => window.benchResults);
    if (results === undefined) throw new Error(`${label}: bench.html set window.benchResults, then it was gone`);
    const broken: string[] = [];
    if (!results.ok) broken.push(`${label}: bench.html failed: ${String(results.error)}`);
    if (results.backend !== expectedBackend) {
      broken.push(`${label}: bench.html got backend ${String(results.backend)}, expected ${expectedBackend}`);
    }
    if (results.rk4 !== null && !results.rk4.check.agree) {
      broken.push(`${label}: WASM and TypeScript RK4 disagree (max |Δθ| ${results.rk4.check.maxAngleDiffRad} rad)`);
    }
    for (const message of pageErrors) broken.push(`${label}: bench.html page error: ${message}`);
    if (!results.crossOriginIsolated) log(`${label}: bench.html was not cross-origin isolated: timer steps are coarse`);
    return { value: results, broken };
  } finally {
    await context.close();
  }
}

/** The medians of each start-up stage over the loads. */
function medianStages(loads: readonly FirstFrameLoad[]): Record<string, number> {
  const keys = Object.keys(loads[0]?.stagesMs ?? {}) as (keyof StagesMs)[];
  return Object.fromEntries(keys.map((key) => [key, median(loads.map((l) => l.stagesMs[key] ?? NaN))]));
}

/** One path in its own browser: the start-up figures, then (unless `startupOnly`) the rest. */
async function runBrowser(
  { expectedBackend, flags }: BrowserRunSettings,
  sizes: Sizes,
  startupOnly: boolean,
  mapsOnly: boolean,
): Promise<Measured<{ startup: StartupRun; maps: readonly FirstMap[]; full: BrowserRun | null }>> {
  const label = `${expectedBackend} run`;
  const broken: string[] = [];
  /** The value of a measurement, its breakages kept. */
  const take = <T>(measured: Measured<T>): T => {
    broken.push(...measured.broken);
    return measured.value;
  };
  log(`${label}: launching headless Chromium (${flags.includes('--enable-unsafe-webgpu') ? 'WebGPU' : 'no WebGPU'} flags)`);
  const browser = await chromium.launch({ executablePath: CHROMIUM_PATH, headless: true, args: [...flags] });
  try {
    const weight = take(await pageWeight(browser, expectedBackend, label, sizes));
    log(`${label}: ${kb(weight.firstFrame.gzipBytes)} to the first frame, ${kb(weight.firstTenSecs.gzipBytes)} in 10 s`);
    const loads: FirstFrameLoad[] = [];
    for (let i = 0; i < FIRST_FRAME_LOADS; i++) loads.push(take(await firstFrameOnce(browser, expectedBackend, label)));
    const firstFrames = loads.map((l) => l.firstFrameMs).filter((value) => value !== null);
    log(`${label}: first frame ${firstFrames.map((value) => value.toFixed(0)).join(', ')} ms`);
    const startup: StartupRun = {
      expectedBackend,
      weight,
      firstFrameMs: loads.map((l) => l.firstFrameMs),
      rendererCreatedAfterWasmLoadedMs: loads.map((l) => (l.stagesMs.rendererCreated ?? NaN) - (l.stagesMs.wasmLoaded ?? NaN)),
      medianStagesMs: medianStages(loads),
    };
    if (startupOnly) return { value: { startup, maps: [], full: null }, broken };
    log(`${label}: running the map and bench.html`);
    const mapLoads = async (quantity: MapQuantityMeasured): Promise<FirstMap> => {
      const maps: StructuredMap[] = [];
      for (let i = 0; i < MAP_LOADS; i++) maps.push(take(await firstStructuredMapOnce(browser, expectedBackend, label, quantity)));
      const afterReady = maps.map((m) => (m.structuredMs === null ? null : m.structuredMs - m.readyMs));
      log(
        `${label}: first structured ${quantity} map ${each(maps.map((m) => m.structuredMs))} ms (after the page was ready: ${each(afterReady)} ms)`,
      );
      return {
        loads: MAP_LOADS,
        structuredMs: maps.map((m) => m.structuredMs),
        medianStructuredMs: median(maps.map((m) => m.structuredMs).filter((v) => v !== null)),
        afterReadyMs: afterReady,
        medianAfterReadyMs: median(afterReady.filter((v) => v !== null)),
        levels: maps.map((m) => m.level),
        settledSizes: maps.map((m) => m.settledSize),
        readouts: maps.map((m) => m.readout),
      };
    };
    const firstMap = await mapLoads('flip');
    const firstLyapunovMap = await mapLoads('lyapunov');
    const maps = [firstMap, firstLyapunovMap];
    if (mapsOnly) return { value: { startup, maps, full: null }, broken };
    const bench = take(await benchPage(browser, expectedBackend, label));
    const recording = take(await recordingOnce(browser, expectedBackend, label));
    log(
      `${label}: ${recording.withoutFps.toFixed(1)} fps, ${recording.withFps.toFixed(1)} fps recording ` +
        `(${(100 * recording.keptFraction).toFixed(0)} %), ${recording.clip.frameCostMs.toFixed(2)} ms a clip frame`,
    );
    const full: BrowserRun = {
      recording,
      expectedBackend,
      flags,
      browserVersion: browser.version(),
      weight,
      firstFrame: {
        loads: FIRST_FRAME_LOADS,
        coldContextEachLoad: true,
        viewport: VIEWPORT,
        firstFrameMs: loads.map((l) => l.firstFrameMs),
        domContentLoadedMs: loads.map((l) => l.domContentLoadedMs),
        medianFirstFrameMs: firstFrames.length > 0 ? median(firstFrames) : null,
        medianStagesMs: startup.medianStagesMs,
        backends: loads.map((l) => l.backend),
      },
      firstMap,
      firstLyapunovMap,

      bench,
    };
    return { value: { startup, maps, full }, broken };
  } finally {
    await browser.close();
  }
}

// ---- report ----

const kb = (bytes: number): string => `${(bytes / BYTES_PER_KB).toFixed(1)} KB`;
const ms = (value: number | null | undefined, digits = 2): string =>
  typeof value === 'number' && Number.isFinite(value) ? value.toFixed(digits) : '—';
const mSteps = (stepsPerSec: number): string => (Number.isFinite(stepsPerSec) ? `${(stepsPerSec / 1e6).toFixed(2)} M` : '—');
const triple = (s: MsStats | undefined): string => (s ? `${ms(s.meanMs, 3)} / ${ms(s.medianMs, 3)} / ${ms(s.p95Ms, 3)}` : '—');
/** A weight against its budget: `175 KB ✔`; nothing without a budget. */
const weightVerdict = (bytes: number, budget: Budget | null): string =>
  budget === null ? '' : `${budget.value} ${budget.unit} ${verdict(budget, bytes / BYTES_PER_KB)}`;

/** Every budget and target, as a table: what the ✔ and ✘ below are judged by. */
function budgetsTable(): string[] {
  const lines = ['| budget or target | bound | what it measures |', '|---|---:|---|'];
  for (const [name, budget] of Object.entries(BUDGETS))
    lines.push(`| ${budget.kind} \`${name}\` | ${bound(budget)} | ${budget.measures} |`);
  return lines;
}

/** The report's tables, without a heading (printed under one, and written into docs/BENCHMARKS.md). */
function markdown(report: Report): string {
  const { sizes, runs } = report;
  const lines: string[] = [];
  lines.push(
    `Headless Chromium ${runs[0]?.browserVersion ?? '?'} on ${report.machine}; ` +
      `1-min load average ${report.loadAverage1Min.before.toFixed(2)} before, ${report.loadAverage1Min.after.toFixed(2)} after.`,
  );
  lines.push('');
  lines.push('Budgets and targets (web/src/bench/budgets.ts); a miss is marked ✘ below and fails nothing:');
  lines.push('');
  lines.push(...budgetsTable());
  lines.push('');
  lines.push(`Sizes: gzip level 9 per file (node:zlib), summed; KB = ${BYTES_PER_KB} bytes.`);
  lines.push('');
  lines.push('| file | raw | gzipped |');
  lines.push('|---|---:|---:|');
  for (const [build, wasm] of Object.entries(sizes.wasm)) {
    lines.push(`| ${build} wasm (${wasm.paths.join(', ')}) | ${kb(wasm.rawBytes)} | ${kb(wasm.gzipBytes)} |`);
  }
  lines.push(
    `| whole site: dist/, ${sizes.site.files} files (bench page included) | ${kb(sizes.site.rawBytes)} | ${kb(sizes.site.gzipBytes)} |`,
  );
  lines.push(
    `| of which bench-page-only files (${sizes.benchPageOnly.files}) | ${kb(sizes.benchPageOnly.rawBytes)} | ${kb(sizes.benchPageOnly.gzipBytes)} |`,
  );
  lines.push('');
  lines.push(
    `Page weight at ${VIEWPORT.width}×${VIEWPORT.height}: every file the browser fetched (the service worker's included), gzip -9 each.`,
  );
  lines.push('');
  lines.push('| path | to the first frame | budget | in the first 10 s | budget |');
  lines.push('|---|---:|---:|---:|---:|');
  for (const r of runs) {
    const budget = WEIGHT_BUDGETS[r.expectedBackend];
    lines.push(
      `| ${r.expectedBackend} | ${kb(r.weight.firstFrame.gzipBytes)} | ${weightVerdict(r.weight.firstFrame.gzipBytes, budget.firstFrame)} ` +
        `| ${kb(r.weight.firstTenSecs.gzipBytes)} | ${weightVerdict(r.weight.firstTenSecs.gzipBytes, budget.firstTenSecs)} |`,
    );
  }
  lines.push('');
  for (const r of runs) {
    const before = new Set(r.weight.firstFrame.files.map((f) => f.path));
    const files = r.weight.firstTenSecs.files.map(
      (f) => `${f.path} ${kb(f.gzipBytes)}${before.has(f.path) ? '' : ' (after the first frame)'}`,
    );
    lines.push(`- ${r.expectedBackend}: ${files.join('; ')}`);
  }
  lines.push('');
  const header = runs.map((r) => r.expectedBackend);
  lines.push(`| measure | ${header.join(' | ')} |`);
  lines.push(`|---|${header.map(() => '---:').join('|')}|`);
  const rowOf = (name: string, cell: (run: BrowserRun) => string): void => {
    lines.push(`| ${name} | ${runs.map(cell).join(' | ')} |`);
  };
  rowOf('backend got (/ and bench.html)', (r) => `${[...new Set(r.firstFrame.backends)].join(',')} / ${String(r.bench.backend)}`);
  rowOf(`navigation → first frame on /, median of ${FIRST_FRAME_LOADS} cold loads, ms`, (r) => {
    const budget = FIRST_FRAME_BUDGETS[r.expectedBackend];
    const value = r.firstFrame.medianFirstFrameMs;
    return `${ms(value, 0)}${budget === null || value === null ? '' : ` (budget ${budget.value} ${verdict(budget, value)})`}`;
  });
  rowOf('… each load, ms', (r) => r.firstFrame.firstFrameMs.map((v) => ms(v, 0)).join(', '));
  const mapRows = (title: string, first: (run: BrowserRun) => FirstMap): void => {
    rowOf(`opening → first structured picture (${title}), median of ${MAP_LOADS} cold loads, ms`, (r) =>
      ms(first(r).medianStructuredMs, 0),
    );
    rowOf('… each load, ms', (r) =>
      first(r)
        .structuredMs.map((v) => ms(v, 0))
        .join(', '),
    );
    rowOf('… from the page ready (the mode chosen): median / each load, ms', (r) =>
      [
        ms(first(r).medianAfterReadyMs, 0),
        first(r)
          .afterReadyMs.map((v) => ms(v, 0))
          .join(', '),
      ].join(' / '),
    );
    rowOf(
      '… the level shown then / the size settled on (cells a side)',
      (r) => `${first(r).levels.join(', ')} / ${first(r).settledSizes.join(', ')}`,
    );
    rowOf(`… the map's read-out ${MAP_SETTLE_MS / 1000} s after`, (r) => first(r).readouts[0] ?? '—');
  };
  mapRows('/#mode=map: map t ≥ 1 s, ≥ 10 % flipped', (r) => r.firstMap);
  mapRows(
    `/#mode=map&map.quantity=lyapunov: map t ≥ ${LYAPUNOV_STRUCTURE_T_SECS} s, ≥ 10 % of pixels each side of λ_T = ${LYAPUNOV_CHAOTIC_PER_SEC} s⁻¹`,
    (r) => r.firstLyapunovMap,
  );
  rowOf('… medians: DOM interactive / build chosen / wasm loaded / renderer created, ms', (r) =>
    Object.values(r.firstFrame.medianStagesMs)
      .map((v) => ms(v, 0))
      .join(' / '),
  );
  rowOf('sim.advance(1/60) mean / median / p95, ms', (r) => triple(r.bench.frameCost?.advance));
  rowOf('renderer.draw mean / median / p95, ms', (r) => triple(r.bench.frameCost?.draw));
  rowOf('plots.update (panel open) mean / median / p95, ms', (r) => triple(r.bench.frameCost?.plots));
  rowOf(`advance + draw + plots mean / median / p95, ms (${budgetText(BUDGETS.frameTotal)})`, (r) => triple(r.bench.frameCost?.total));
  rowOf('… max, ms', (r) => ms(r.bench.frameCost?.total.maxMs));
  rowOf('icon: composeIcon under a new gravity mean / median / p95, ms', (r) => triple(r.bench.iconCost?.compose));
  rowOf('icon: drawIcon mean / median / p95, ms', (r) => triple(r.bench.iconCost?.draw));
  rowOf('rAF interval median, ms', (r) => ms(r.bench.frameCost?.rafIntervalMedianMs));
  rowOf(
    'performance.now() step on bench.html, ms',
    (r) => `${ms(r.bench.frameCost?.timerResolutionMs, 3)}${r.bench.crossOriginIsolated ? ' (isolated)' : ''}`,
  );
  rowOf('RK4 WASM, steps/s (median)', (r) => mSteps(r.bench.rk4?.wasm.medianStepsPerSec ?? NaN));
  rowOf('RK4 TypeScript, steps/s (median)', (r) => mSteps(r.bench.rk4?.ts.medianStepsPerSec ?? NaN));
  rowOf('WASM / TypeScript', (r) => (r.bench.rk4 ? `${r.bench.rk4.wasmOverTs.toFixed(2)}×` : '—'));
  rowOf('RK4 agreement after 1000 × 1 ms: max \\|Δθ\\|, rad', (r) =>
    r.bench.rk4 ? r.bench.rk4.check.maxAngleDiffRad.toExponential(2) : '—',
  );
  const cpu = (r: BrowserRun): BenchResults['cpuEnsemble'] => r.bench.cpuEnsemble;
  rowOf('ensemble, scalar physics wasm, pendulum-steps/s (median of 3)', (r) => mSteps(cpu(r)?.scalar.medianPendulumStepsPerSec ?? NaN));
  rowOf('ensemble, SIMD physics wasm, pendulum-steps/s (median of 3)', (r) => mSteps(cpu(r)?.simd.medianPendulumStepsPerSec ?? NaN));
  rowOf(`SIMD / scalar (${budgetText(BUDGETS.simdOverScalar)})`, (r) => {
    const ratio = cpu(r)?.simdOverScalar;
    return ratio === undefined ? '—' : `${ratio.toFixed(2)}× ${verdict(BUDGETS.simdOverScalar, ratio)}`;
  });
  for (const [k, b] of (runs[0]?.bench.cpuEnsemble?.butterfly ?? []).entries()) {
    rowOf(
      `butterfly 10⁴ copies, worker ms per 1/60 s frame, dt ${b.dtSecs * 1000} ms, mean / median / p95 (${budgetText(BUDGETS.butterflyFrame)})`,
      (r) => triple(cpu(r)?.butterfly[k]?.workMs),
    );
  }
  rowOf(`map 256², updates/s with a 25 ms budget (${budgetText(BUDGETS.cpuMapUpdates)})`, (r) => {
    const map = cpu(r)?.map;
    return map ? `${map.updatesPerSec.toFixed(1)} ${verdict(BUDGETS.cpuMapUpdates, map.updatesPerSec)}` : '—';
  });
  rowOf('… map worker ms per update mean / median / p95; map s per s', (r) => {
    const map = cpu(r)?.map;
    return map ? `${triple(map.workMs)}; ${map.mapSecsPerSec.toFixed(3)}` : '—';
  });
  rowOf(`GPU map 1024², pendulum-steps/s (median of 3 fenced trials; ${budgetText(BUDGETS.gpuMapSteps)} on a real GPU)`, (r) =>
    r.bench.gpuMap ? mSteps(r.bench.gpuMap.pendulumStepsPerSec) : '— (no compute)',
  );
  rowOf('GPU map 1024², frame interval mean / median / p95, ms; map s per s', (r) =>
    r.bench.gpuMap ? `${triple(r.bench.gpuMap.frameInterval)}; ${r.bench.gpuMap.mapSecsPerSec.toFixed(3)}` : '—',
  );
  rowOf('butterfly 10⁴ copies drawn: main-thread ms mean / median / p95; frame interval median, ms', (r) => {
    const b = r.bench.butterflyDraw;
    return b ? `${triple(b.draw)}; ${ms(b.frameInterval.medianMs)}` : '—';
  });
  rowOf('GPU butterfly 10⁵ copies, pendulum-steps/s (median of 3 fenced trials)', (r) =>
    r.bench.gpuButterfly ? mSteps(r.bench.gpuButterfly.pendulumStepsPerSec) : '— (no compute)',
  );
  rowOf("GPU butterfly 10⁴ copies stepped and drawn: frame interval mean / median / p95, ms; copies' s per s", (r) =>
    r.bench.gpuButterfly ? `${triple(r.bench.gpuButterfly.frameInterval)}; ${r.bench.gpuButterfly.copiesSecsPerSec.toFixed(3)}` : '—',
  );
  rowOf(
    `live view, page fps over ${RECORDING_WINDOW_SECS} s: without (mean of before and after) / recording a 30 fps clip ` +
      `(${BUDGETS.recordingKeeps.kind}: keeps ${bound(BUDGETS.recordingKeeps)} where the device keeps up)`,
    (r) => {
      const rec = r.recording;
      const keptPercent = 100 * rec.keptFraction;
      return `${rec.withoutFps.toFixed(1)} / ${rec.withFps.toFixed(1)} (${keptPercent.toFixed(0)} % ${verdict(BUDGETS.recordingKeeps, keptPercent)})`;
    },
  );
  rowOf('… clip: API, main-thread ms per clip frame (compose + hand to the encoder), s, MB', (r) => {
    const clip = r.recording.clip;
    return `${String(clip.api)}, ${ms(clip.frameCostMs)}, ${clip.secs.toFixed(1)}, ${(clip.bytes / 1e6).toFixed(2)}`;
  });
  lines.push('');
  const sample = runs[0]?.bench;
  if (sample?.frameCost && sample.rk4) {
    lines.push(
      `Frames: ${sample.frameCost.frames} after ${sample.frameCost.warmupFrames} warm-up, canvas ` +
        `${sample.frameCost.canvasCssWidth}×${sample.frameCost.canvasCssHeight} CSS px at dpr ${sample.frameCost.devicePixelRatio}; ` +
        'main-thread time only (WebGPU: draw encodes and submits, the GPU work is asynchronous). ' +
        `RK4: ${sample.rk4.trials} interleaved trials per implementation, aimed at ≥ ${sample.rk4.minTrialMs} ms each ` +
        `(shortest: ${runs.map((r) => ms(r.bench.rk4?.shortestTrialMs, 0)).join(' / ')} ms), dt = 1 ms; ` +
        'one rk4Steps call per trial, so the JS↔WASM boundary cost is negligible.',
    );
  }
  const cpuSample = sample?.cpuEnsemble;
  if (cpuSample) {
    lines.push('');
    lines.push(
      `CPU many-pendulum path: ensembleSteps on ${cpuSample.simd.pendulums} pendulums of the map's grid (seed, at rest, RK4 at 1 ms, ` +
        'none retired), both physics builds in bench.html, 3 interleaved trials of ≥ 0.5 s each; the butterfly (10⁴ copies ' +
        'and the twin at (2, 2.5) rad, gravity turning) and the 256² map (RK4 at 2 ms, unreachable cells skipped, ' +
        `flip colouring, stepMap(1 s, 25 ms) back to back for 3 s) through the worker (${cpuSample.workerEngine}); ` +
        'worker time per frame includes colouring and copying out.',
    );
  }
  if (report.failures.length > 0) {
    lines.push('');
    lines.push('**Broken:**');
    for (const failure of report.failures) lines.push(`- ${failure}`);
  }
  return lines.join('\n');
}

/** What `--startup` prints: each path's weight and start-up marks, and the files fetched. */
function startupText(runs: readonly StartupRun[]): string {
  const lines: string[] = [];
  for (const r of runs) {
    const created = r.rendererCreatedAfterWasmLoadedMs;
    const budget = WEIGHT_BUDGETS[r.expectedBackend];
    lines.push(
      `${r.expectedBackend}: ${kb(r.weight.firstFrame.gzipBytes)} to the first frame, ` +
        `${kb(r.weight.firstTenSecs.gzipBytes)} in 10 s (budget ${bound(budget.firstFrame)} / ` +
        `${budget.firstTenSecs === null ? '—' : bound(budget.firstTenSecs)}); renderer-created − wasm-loaded ` +
        `${created.map((v) => v.toFixed(0)).join(', ')} ms (median ${median(created).toFixed(0)}); ` +
        `first frame median ${median(r.firstFrameMs.filter((v) => v !== null)).toFixed(0)} ms`,
    );
    const before = new Set(r.weight.firstFrame.files.map((f) => f.path));
    for (const f of r.weight.firstTenSecs.files) {
      lines.push(`  ${f.path} ${kb(f.gzipBytes)}${before.has(f.path) ? '' : ' (after the first frame)'}`);
    }
  }
  return `${lines.join('\n')}\n`;
}

/** Each of `values`, ms, whole. */
function each(values: readonly (number | null)[]): string {
  return values.map((v) => ms(v, 0)).join(', ');
}

/** What `--maps` prints: each path's maps, from navigation and from the page ready, and the load. */
function mapsText(runs: readonly { backend: Backend; maps: readonly FirstMap[] }[], loadBefore: number[], loadAfter: number[]): string {
  const lines = runs.flatMap(({ backend, maps }) =>
    maps.map(
      (map, k) =>
        `${backend}: ${k === 0 ? 'flip' : 'Lyapunov'} map, first structured picture: from navigation ${each(map.structuredMs)} ms ` +
        `(median ${ms(map.medianStructuredMs, 0)}), from the page ready ${each(map.afterReadyMs)} ms (median ${ms(map.medianAfterReadyMs, 0)}); ` +
        `level ${map.levels.join(', ')}, settled at ${map.settledSizes.join(', ')} cells a side`,
    ),
  );
  lines.push(`load average before ${loadBefore.map((v) => v.toFixed(2)).join(' ')}, after ${loadAfter.map((v) => v.toFixed(2)).join(' ')}`);
  return `${lines.join('\n')}\n`;
}

/** The command a reader can run again: bench.sh passes its own, npm gives its script's name. */
function commandLine(): string {
  if (process.env['BENCH_COMMAND']) return process.env['BENCH_COMMAND'];
  if (process.env['npm_lifecycle_event'] === 'bench:web') return 'npm run bench:web';
  return 'node scripts/bench-web.mjs';
}

async function main(): Promise<void> {
  // Other work on the machine skews every timing: keep the load beside the figures.
  const loadBefore = loadavg();
  const loadAverageBefore = loadBefore[0] ?? NaN;
  ensureBuilt();
  const failures: string[] = [];
  const sizesMeasured = measureSizes();
  failures.push(...sizesMeasured.broken);
  const sizes = sizesMeasured.value;
  const stopServer = await startPreview(PORT, '/bench.html');
  const onSignal = (): void => {
    stopServer();
    process.exit(130);
  };
  process.on('SIGINT', onSignal);
  process.on('SIGTERM', onSignal);
  const startups: StartupRun[] = [];
  const mapRuns: { backend: Backend; maps: readonly FirstMap[] }[] = [];
  const runs: BrowserRun[] = [];
  try {
    for (const run of RUNS) {
      const measured = await runBrowser(run, sizes, STARTUP_ONLY, MAPS_ONLY);
      failures.push(...measured.broken);
      startups.push(measured.value.startup);
      mapRuns.push({ backend: run.expectedBackend, maps: measured.value.maps });
      if (measured.value.full !== null) runs.push(measured.value.full);
    }
  } finally {
    stopServer();
  }
  if (STARTUP_ONLY || MAPS_ONLY) {
    process.stdout.write(startupText(startups));
    if (MAPS_ONLY) process.stdout.write(mapsText(mapRuns, loadBefore, loadavg()));
    for (const failure of failures) log(`broken: ${failure}`);
    process.exitCode = failures.length > 0 ? 1 : 0;
    return;
  }
  const date = new Date();
  const loadAfter = loadavg();
  const report: Report = {
    date: date.toISOString(),
    command: commandLine(),
    machine: machineDescription(),
    loadAverage1Min: { before: loadAverageBefore, after: loadAfter[0] ?? NaN },
    loadAverage: { before: loadBefore, after: loadAfter },
    sizes,
    runs,
    failures,
  };
  mkdirSync(join(repoRoot, 'target'), { recursive: true });
  writeFileSync(jsonPath, `${JSON.stringify(report, null, 2)}\n`);
  const tables = markdown(report);
  process.stdout.write(`## Browser benchmark (${report.date})\n\n${tables}\n`);
  log(`wrote ${relative(repoRoot, jsonPath)} (${statSync(jsonPath).size} bytes)`);
  if (failures.length > 0) {
    // A broken run's figures would replace good ones: the JSON keeps them, the docs do not.
    log(`FAILED: ${failures.length} thing(s) broke; docs/BENCHMARKS.md left as it was`);
    process.exitCode = 1;
    return;
  }
  const written = recordRun({
    name: 'bench-web',
    title: 'Browser benchmark, last run',
    command: report.command,
    body: tables,
    loadBefore,
    loadAfter,
    date,
    machine: report.machine,
  });
  log(
    written === null ? 'BENCH_RECORD=0: docs/BENCHMARKS.md left as it was' : `wrote the bench-web block of ${relative(repoRoot, written)}`,
  );
}

main().catch((error: unknown) => {
  process.stderr.write(`bench-web: ${error instanceof Error ? (error.stack ?? error.message) : String(error)}\n`);
  process.exit(1);
});
