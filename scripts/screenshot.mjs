#!/usr/bin/env node
// The README's picture of the page: the production build (dist/, served by `vite preview`) in
// headless Chromium with WebGPU (SwiftShader), a desktop window, the seed's pendulum after a
// few seconds of its own time, written to docs/live.png.
//
//   npm run build && node scripts/screenshot.mjs [OUT.png]
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';

const { executablePath, quietArgs, webgpuArgs } = JSON.parse(readFileSync(new URL('../tests/chromium.json', import.meta.url), 'utf8'));
const repoRoot = fileURLToPath(new URL('..', import.meta.url));
const out = process.argv[2] ?? join(repoRoot, 'docs', 'live.png');
// Not 4173 (the browser tests') nor 4174 (the browser benchmark's).
const PORT = 4175;
const BASE_URL = `http://127.0.0.1:${PORT}`;
/** Simulated time before the picture: the trace has drawn a few swings. */
const SWING_SECS = 3;
const VIEWPORT = { width: 1280, height: 720 };

if (!existsSync(join(repoRoot, 'dist', 'index.html'))) {
  console.error('screenshot: dist/ is missing: run `npm run build` first');
  process.exit(1);
}

const server = spawn(
  'npx',
  ['vite', 'preview', '--config', 'web/vite.config.ts', '--host', '127.0.0.1', '--port', String(PORT), '--strictPort'],
  { cwd: repoRoot, stdio: ['ignore', 'pipe', 'inherit'], detached: true },
);
const stopServer = () => {
  try {
    process.kill(-server.pid, 'SIGTERM');
  } catch {
    // Already gone.
  }
};

try {
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('vite preview did not start within 30 s')), 30_000);
    server.stdout.on('data', (chunk) => {
      if (String(chunk).includes(`${PORT}`)) {
        clearTimeout(timer);
        resolve();
      }
    });
    server.on('exit', (code) => reject(new Error(`vite preview exited with ${code}`)));
  });
  const browser = await chromium.launch({ executablePath, args: [...quietArgs, ...webgpuArgs] });
  const page = await browser.newPage({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  await page.goto(BASE_URL);
  await page.evaluate(() => window.twolinks.ready);
  await page.waitForFunction((secs) => window.twolinks.state().t >= secs, SWING_SECS, { timeout: 120_000 });
  await page.keyboard.press('Space');
  await page.screenshot({ path: out });
  await browser.close();
  console.log(`screenshot: wrote ${out}`);
} finally {
  stopServer();
}
