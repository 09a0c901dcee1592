// Playwright end-to-end tests of the production build (dist/, served by `npm run preview`), in
// two projects: WebGPU (SwiftShader) runs every test; WebGL2 only the tests whose outcome
// depends on the backend (tagged ON_BOTH_BACKENDS). Each project names the backend it must get;
// tests/e2e/fixtures.ts asserts it, so a silent WebGPU → WebGL2 fallback fails.
// Chromium is Debian's (/usr/bin/chromium): Playwright cannot download its own build here
// (docs/DEVELOPING.md, "Browser tests").
import { defineConfig } from '@playwright/test';
import chromiumLaunch from './tests/chromium.json' with { type: 'json' };
import type { TwoLinksOptions } from './tests/e2e/fixtures';
import { ON_BOTH_BACKENDS } from './tests/e2e/tags';
import { EXAMPLE_PORT } from './tests/e2e/example-mode/port';

// TWOLINKS_E2E_PORT serves this checkout's dist/ on another port (with its own preview server),
// for a second checkout on the same machine while 4173 is another's.
const PORT = Number(process.env['TWOLINKS_E2E_PORT'] ?? 4173);
// Chromium's path and flags, shared with scripts/bench-web.ts.
const { executablePath: CHROMIUM, quietArgs: QUIET_ARGS, webgpuArgs: WEBGPU_ARGS } = chromiumLaunch;

export default defineConfig<TwoLinksOptions>({
  testDir: 'tests/e2e',
  globalSetup: './tests/e2e/global-setup.ts',
  // Two browsers at a time, a file each: on two cores the suite takes 11.6 min so, against
  // about 14 alone (docs/TESTING.md). Three are slower: one page's SwiftShader GPU process keeps
  // both cores busy on its own, so a third browser only adds contention. No test depends on the machine's pace: the fling runs on
  // the page's frame clock (holdFrames/stepFrame), the rest wait for simulated time or frames.
  fullyParallel: false,
  workers: 2,
  retries: 0,
  forbidOnly: !!process.env.CI,
  timeout: 60_000,
  expect: { timeout: 10_000 },
  reporter: process.env.CI ? [['list'], ['html', { open: 'never' }]] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    // Modest and dpr 1 (SwiftShader draws ~15–25 fps here). 900 × 520 still gets the desktop
    // layout (≥ 900 × 501): the panel beside a 540 × 520 canvas. mobile.spec.ts sets a phone.
    viewport: { width: 900, height: 520 },
    deviceScaleFactor: 1,
    screenshot: 'only-on-failure',
    // A trace costs ~60 % more wall time here (a screenshot per action, software rendering):
    // add `--trace=retain-on-failure` to look into a failure.
    trace: 'off',
  },
  webServer: [
    {
      command:
        PORT === 4173
          ? 'npm run preview'
          : `npx vite preview --config web/vite.config.ts --host 127.0.0.1 --port ${PORT} --strictPort --bypass-lock`,
      url: `http://127.0.0.1:${PORT}/`,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
    {
      // The page with the example mode of docs/ADDING-A-MODE.md (dist-example/, built by
      // scripts/test.sh after the production build): example-mode.spec.ts.
      command: `npx vite preview --config tests/e2e/example-mode/vite.config.ts --host 127.0.0.1 --port ${EXAMPLE_PORT} --strictPort`,
      url: `http://127.0.0.1:${EXAMPLE_PORT}/`,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
  ],
  projects: [
    {
      name: 'webgpu',
      use: {
        expectedBackend: 'webgpu',
        launchOptions: { executablePath: CHROMIUM, args: [...QUIET_ARGS, ...WEBGPU_ARGS] },
      },
    },
    {
      name: 'webgl2',
      // Only the tests whose outcome depends on the backend (ON_BOTH_BACKENDS in fixtures.ts).
      grep: new RegExp(ON_BOTH_BACKENDS.tag),
      use: {
        expectedBackend: 'webgl2',
        launchOptions: { executablePath: CHROMIUM, args: QUIET_ARGS },
      },
    },
  ],
});
