// twolinks.Widget in marimo: `marimo run` (the app view, headless, from .venv-python) on a free
// loopback port serves a notebook of two widgets, the butterfly and the chaos map, each set up
// from Python, and the browser draws both. marimo hands anywidget's ESM the same model
// interface as JupyterLab: traits both ways and custom messages.
// Once per backend (playwright.config.ts's projects: webgpu, webgl2).
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';
import { colourStats, decodePng } from '../e2e/png';
import { freePort } from './free-port';

const venvBin = join(resolve(import.meta.dirname, '..', '..'), '.venv-python', 'bin');

const APP = `import marimo

app = marimo.App()


@app.cell
def _():
    import twolinks

    butterfly = twolinks.Widget(mode="butterfly", mode_settings={"butterfly.copies": 300, "butterfly.epsilon": 0.05})
    butterfly
    return (twolinks,)


@app.cell
def _(twolinks):
    chaos_map = twolinks.Widget(mode="map", mode_settings={"map.size": 32})
    chaos_map
    return


if __name__ == "__main__":
    app.run()
`;

let server: { process: ChildProcess; url: string; dir: string; log: string } | null = null;

test.beforeAll(async () => {
  const marimo = join(venvBin, 'marimo');
  if (!existsSync(marimo)) throw new Error(`${marimo} is missing: scripts/build-python.sh installs it (python/requirements-dev.txt)`);
  const dir = mkdtempSync(join(tmpdir(), 'twolinks-marimo-'));
  writeFileSync(join(dir, 'app.py'), APP);
  const port = await freePort();
  const child = spawn(
    join(venvBin, 'marimo'),
    ['run', 'app.py', '--headless', '--host', '127.0.0.1', '--port', String(port), '--no-token'],
    {
      cwd: dir,
      // Its own home: nothing of the user's marimo set-up leaks in.
      env: { ...process.env, PATH: `${venvBin}:${process.env['PATH'] ?? ''}`, HOME: dir, XDG_CONFIG_HOME: join(dir, 'config') },
      stdio: ['ignore', 'pipe', 'pipe'],
      detached: true,
    },
  );
  const started = { process: child, url: `http://127.0.0.1:${port}`, dir, log: '' };
  const keep = (chunk: Buffer): void => void (started.log = (started.log + chunk.toString()).slice(-20_000));
  child.stdout.on('data', keep);
  child.stderr.on('data', keep);
  server = started;
  const deadline = Date.now() + 120_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`marimo exited (${child.exitCode}):\n${started.log}`);
    try {
      if ((await fetch(started.url)).ok) return;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) throw new Error(`marimo did not answer within 120 s:\n${started.log}`);
    await new Promise((done) => setTimeout(done, 500));
  }
});

test.afterAll(() => {
  if (server === null) return;
  if (server.process.pid !== undefined && server.process.exitCode === null) process.kill(-server.process.pid, 'SIGTERM');
  rmSync(server.dir, { recursive: true, force: true });
});

test('marimo run shows the butterfly and the chaos map, set up from Python', async ({ page }, testInfo) => {
  const backend = testInfo.project.name;
  // On WebGL2 the butterfly and the map both run on the CPU: each view has a worker of its own
  // (one worker holds one run, and the map's start would end the butterfly's).
  if (server === null) throw new Error('marimo did not start');
  // A slow software GPU would have the page lower the copies (and say so): not in this test.
  await page.addInitScript(() => ((window as Window & { twolinksButterflyLowering?: object }).twolinksButterflyLowering = { slowFps: 0 }));
  await page.goto(server.url);
  const widgets = page.locator('.twolinks-widget');
  await expect(widgets).toHaveCount(2, { timeout: 120_000 });
  const [butterfly, map] = [widgets.nth(0), widgets.nth(1)];
  await expect(butterfly.locator('.twolinks-status')).toContainText(`${backend} · t = `, { timeout: 120_000 });
  await expect(butterfly.locator('.twolinks-status')).toContainText('butterfly: 300 copies on the CPU', { timeout: 120_000 });
  await expect(map.locator('.twolinks-status')).toContainText(`map: 32² on ${backend === 'webgpu' ? 'the GPU' : 'the CPU'}`, {
    timeout: 120_000,
  });
  // Both run on: the map's time goes past 1 s, and the butterfly has not stopped.
  await expect(map.locator('.twolinks-status')).toContainText(/map: 32² on .* · t [1-9]/, { timeout: 120_000 });
  await expect(butterfly.locator('.twolinks-notice')).toHaveText('');
  await expect(butterfly.locator('.twolinks-status')).toContainText('butterfly: 300 copies on the CPU');
  for (const [name, widget] of [
    ['butterfly', butterfly],
    ['map', map],
  ] as const) {
    await widget.screenshot({ path: testInfo.outputPath(`marimo-${name}-${backend}.png`) });
    await expect
      .poll(async () => colourStats(decodePng(await widget.locator('canvas').first().screenshot())).distinctColours)
      .toBeGreaterThan(30);
  }
});
