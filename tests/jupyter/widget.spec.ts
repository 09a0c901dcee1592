// twolinks.Widget in a real JupyterLab: the server from .venv-python on a free loopback port,
// with a token and a temporary root; a notebook runs `w = twolinks.Widget(); w`, and Python and
// the canvas are checked against each other: it draws, Python's gravity swings it, a drag on
// it steers Python's gravity, and snapshot() brings back a PNG. Another notebook shows the
// page's butterfly and chaos map in the widget: the copies fan out and their spread reads back,
// the map's values agree with twolinks.flip_map, and a bad mode or setting raises by name.
// Once per backend (playwright.config.ts's projects: webgpu, webgl2). TWOLINKS_WIDGET_SCREENSHOT=PATH
// also saves the WebGPU run's widget cells there (docs/widget-jupyterlab.png).
import { spawn, type ChildProcess } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { randomBytes } from 'node:crypto';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { colourStats, decodePng } from '../e2e/png';
import { freePort } from './free-port';

const root = resolve(import.meta.dirname, '..', '..');
const venvBin = join(root, '.venv-python', 'bin');

interface Lab {
  readonly url: string;
  readonly token: string;
  readonly dir: string;
  readonly process: ChildProcess;
  log: string;
}

async function startLab(): Promise<Lab> {
  const dir = mkdtempSync(join(tmpdir(), 'twolinks-jupyter-'));
  const port = await freePort();
  const token = randomBytes(16).toString('hex');
  // Its own config, runtime and IPython folders: nothing of the user's Jupyter set-up leaks in.
  const env = {
    ...process.env,
    PATH: `${venvBin}:${process.env['PATH'] ?? ''}`,
    JUPYTER_CONFIG_DIR: join(dir, 'config'),
    JUPYTER_RUNTIME_DIR: join(dir, 'runtime'),
    IPYTHONDIR: join(dir, 'ipython'),
  };
  // Every cell stays in the page: a widget scrolled far out of view keeps drawing (JupyterLab's
  // windowing would take it out of the document as the test's cells pile up).
  const notebookSettings = join(env.JUPYTER_CONFIG_DIR, 'lab', 'user-settings', '@jupyterlab', 'notebook-extension');
  mkdirSync(notebookSettings, { recursive: true });
  writeFileSync(join(notebookSettings, 'tracker.jupyterlab-settings'), JSON.stringify({ windowingMode: 'none' }));
  const notebooks = join(dir, 'notebooks');
  mkdirSync(notebooks);
  // One notebook (and kernel) per test.
  for (const name of ['widget.ipynb', 'modes.ipynb']) {
    writeFileSync(
      join(notebooks, name),
      JSON.stringify({
        cells: [{ cell_type: 'code', execution_count: null, metadata: {}, outputs: [], source: [] }],
        metadata: { kernelspec: { name: 'python3', display_name: 'Python 3', language: 'python' } },
        nbformat: 4,
        nbformat_minor: 5,
      }),
    );
  }
  const child = spawn(
    join(venvBin, 'jupyter'),
    [
      'lab',
      '--no-browser',
      // CI and this machine's sessions run as root.
      '--allow-root',
      '--ServerApp.ip=127.0.0.1',
      `--ServerApp.port=${port}`,
      '--ServerApp.port_retries=0',
      `--IdentityProvider.token=${token}`,
      `--ServerApp.root_dir=${notebooks}`,
      '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate',
      '--LabApp.news_url=None',
    ],
    { cwd: notebooks, env, stdio: ['ignore', 'pipe', 'pipe'], detached: true },
  );
  const lab: Lab = { url: `http://127.0.0.1:${port}`, token, dir, process: child, log: '' };
  const keep = (chunk: Buffer): void => {
    lab.log = (lab.log + chunk.toString()).slice(-20_000);
  };
  child.stdout.on('data', keep);
  child.stderr.on('data', keep);
  const deadline = Date.now() + 120_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`jupyter lab exited (${child.exitCode}):\n${lab.log}`);
    try {
      const response = await fetch(`${lab.url}/api/status?token=${token}`);
      if (response.ok) return lab;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) throw new Error(`jupyter lab did not answer within 120 s:\n${lab.log}`);
    await new Promise((done) => setTimeout(done, 500));
  }
}

function stopLab(lab: Lab): void {
  if (lab.process.pid !== undefined && lab.process.exitCode === null) process.kill(-lab.process.pid, 'SIGTERM');
  rmSync(lab.dir, { recursive: true, force: true });
}

/** Types `code` into the notebook's last cell, runs it (Shift+Enter) and gives its output's text once it has run (within `timeoutMs`). */
async function runCell(page: Page, code: string, timeoutMs = 60_000): Promise<string> {
  const cells = page.locator('.jp-NotebookPanel .jp-Notebook .jp-Cell');
  // By index: Shift+Enter adds a cell below, which `last()` would then name.
  const cell = cells.nth((await cells.count()) - 1);
  await cell.locator('.cm-content').click();
  await page.keyboard.insertText(code);
  await page.keyboard.press('Shift+Enter');
  const prompt = cell.locator('.jp-InputPrompt');
  // A fresh kernel that says idle can still drop the first request: a cell never queued
  // ("[ ]", not "[*]") is run again in place.
  try {
    await expect(prompt).not.toHaveText('[ ]:', { timeout: 20_000 });
  } catch {
    await cell.locator('.cm-content').click();
    await page.keyboard.press('Control+Enter');
  }
  await expect(prompt).toHaveText(/\[\d+\]/, { timeout: timeoutMs });
  const errors = await cell.locator('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]').allInnerTexts();
  if (errors.length > 0) throw new Error(`the cell \`${code}\` failed:\n${errors.join('\n')}`);
  return (await cell.locator('.jp-OutputArea-output').allInnerTexts()).join('\n');
}

/** Runs a cell that prints one JSON value and parses it. */
async function pythonValue(page: Page, expression: string): Promise<unknown> {
  const text = await runCell(page, `import json; print(json.dumps(${expression}))`);
  return JSON.parse(text.trim()) as unknown;
}

interface WidgetState {
  readonly thetaARad: number;
  readonly thetaBRad: number;
  readonly tSecs: number;
}

async function widgetState(page: Page): Promise<WidgetState | null> {
  const state = (await pythonValue(page, 'w.state')) as number[] | null;
  if (state === null) return null;
  const [thetaARad = Number.NaN, thetaBRad = Number.NaN, , , tSecs = Number.NaN] = state;
  return { thetaARad, thetaBRad, tSecs };
}

async function canvasStats(canvas: Locator): Promise<ReturnType<typeof colourStats>> {
  return colourStats(decodePng(await canvas.screenshot()));
}

let lab: Lab | null = null;

test.beforeAll(async () => {
  lab = await startLab();
});

test.afterAll(() => {
  if (lab !== null) stopLab(lab);
});

test('the widget swings in JupyterLab, steered from Python and by the mouse', async ({ page }, testInfo) => {
  if (lab === null) throw new Error('jupyter lab did not start');
  const backend = testInfo.project.name;
  // A workspace of its own: the server keeps each workspace's open tabs, and another test's
  // notebook open beside this one would hold cells and a kernel indicator of its own.
  await page.goto(`${lab.url}/lab/workspaces/widget/tree/widget.ipynb?token=${lab.token}`);
  await expect(page.locator('.jp-Notebook-ExecutionIndicator[data-status="idle"]')).toBeVisible({ timeout: 120_000 });

  await runCell(page, 'import twolinks; w = twolinks.Widget(); w');
  const widget = page.locator('.twolinks-widget');
  const canvas = widget.locator('canvas');
  await expect(canvas).toBeVisible();
  // The view has started and reports: its status line shows the simulated time.
  await expect(widget.locator('.twolinks-status')).toHaveText(new RegExp(`${backend} · t = \\d+\\.\\d\\d s`));

  // It draws: the dark sky, the links and the rainbow trace, not one colour.
  await expect
    .poll(async () => {
      const stats = await canvasStats(canvas);
      return stats.distinctColours > 50 && stats.saturated > 30 && stats.darkFraction > 0.5;
    })
    .toBe(true);

  // Gravity toward +x from Python: from the start (44°, 44° at rest, 44° from the new down) the
  // links swing about θ = 0, the end of link A on the +x side of the pivot.
  await runCell(page, 'w.gravity = (9.8, 0); w.reset()');
  const seen: WidgetState[] = [];
  await expect
    .poll(
      async () => {
        const state = await widgetState(page);
        if (state !== null && state.tSecs > 0.3 && (seen.length === 0 || state.tSecs > (seen.at(-1)?.tSecs ?? 0) + 0.2)) seen.push(state);
        return seen.length;
      },
      // Software WebGL2 on a busy machine draws a few frames a second.
      { intervals: [300], timeout: 150_000 },
    )
    .toBeGreaterThanOrEqual(3);
  for (const state of seen) {
    expect(Math.cos(state.thetaARad), `θa = ${state.thetaARad} rad at t = ${state.tSecs} s`).toBeGreaterThan(0.3);
    expect(Math.cos(state.thetaBRad), `θb = ${state.thetaBRad} rad at t = ${state.tSecs} s`).toBeGreaterThan(0);
  }
  expect(await pythonValue(page, 'w.gravity')).toEqual([9.8, 0]);
  expect(await pythonValue(page, 'w.backend')).toBe(backend);

  // The widget in its cell and the cell that turned gravity to the right, for docs/widget-jupyterlab.png.
  const cells = page.locator('.jp-NotebookPanel .jp-Notebook .jp-Cell');
  await cells.nth(0).scrollIntoViewIfNeeded();
  const [first, second] = await Promise.all([cells.nth(0).boundingBox(), cells.nth(1).boundingBox()]);
  if (first === null || second === null) throw new Error('the first two cells have no box');
  const picture = testInfo.outputPath('widget-jupyterlab.png');
  await page.screenshot({
    path: picture,
    clip: { x: first.x, y: first.y, width: first.width, height: second.y + second.height - first.y },
  });
  const docsPicture = process.env['TWOLINKS_WIDGET_SCREENSHOT'];
  if (backend === 'webgpu' && docsPicture !== undefined && docsPicture !== '') copyFileSync(picture, resolve(root, docsPicture));

  // A drag on the background at the canvas's left edge (the links hang to the right): gravity
  // turns toward the pointer, and Python sees it.
  const box = await canvas.boundingBox();
  if (box === null) throw new Error('the canvas has no box');
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 30, y + 20);
  await page.mouse.down();
  await page.mouse.move(box.x + 20, y + 10, { steps: 5 });
  await page.mouse.move(box.x + 12, y, { steps: 5 });
  await page.mouse.up();
  await expect
    .poll(async () => {
      const [gX = Number.NaN, gY = Number.NaN] = (await pythonValue(page, 'w.gravity')) as number[];
      return { towardMinusX: gX < -9, magnitudeMps2: Math.round(Math.hypot(gX, gY) * 100) / 100 };
    })
    .toEqual({ towardMinusX: true, magnitudeMps2: 9.8 });

  // snapshot(): a round trip through the front end, awaited within one cell.
  expect(await runCell(page, "png = await w.snapshot(); print(len(png) > 1000, png[:8] == b'\\x89PNG\\r\\n\\x1a\\n')")).toContain(
    'True True',
  );
});

/** `w.mode_state` as Python holds it. */
async function modeState(page: Page): Promise<Record<string, unknown>> {
  return (await pythonValue(page, 'w.mode_state')) as Record<string, unknown>;
}

/** Runs `code`, which must raise; gives the error's type, field and message as Python says them. */
async function refusal(page: Page, code: string): Promise<string> {
  return runCell(
    page,
    `try:\n    ${code}\nexcept Exception as error:\n    print(type(error).__name__, getattr(error, 'field', None), error)\nelse:\n    print('no error')`,
  );
}

// The map's pixels against twolinks.flip_map at the same size, duration and window, as the
// page's map tests hold the page to `twolinks map`: forty of the early flips (before 0.8 s, of a
// 1 s reference) within 0.01 s (the page steps the map's own step, f32 on the GPU; flip_map f64
// at 1 ms); a pixel the reference never flips within 1 s has not flipped in the page before then.
const MAP_SIZE = 32;
const AGREEMENT = `
import json, numpy as np
m = await w.map_values()
ref = twolinks.flip_map(size=${MAP_SIZE}, duration_secs=1.0, progress=False)
page, want = m.flip_time_secs.ravel(), ref.flip_time_secs.ravel()
early = np.flatnonzero(np.isfinite(want) & (want < 0.8))
sample = early[::int(np.ceil(len(early) / 40))]
late = ~np.isfinite(want)
print(json.dumps({
    "shape": list(m.flip_time_secs.shape),
    "t": m.duration_secs,
    "axes": bool(np.allclose(m.theta_a_deg, ref.theta_a_deg) and np.allclose(m.theta_b_deg, ref.theta_b_deg)),
    "early": len(early),
    "worst_sampled_secs": float(np.max(np.abs(page[sample] - want[sample]))),
    "early_within_tolerance": int(np.sum(np.abs(page[early] - want[early]) < 0.01)),
    "late_flipped_early": int(np.sum(np.isfinite(page[late]) & (page[late] < 1.0 - 0.01))),
}))
`;

interface Agreement {
  readonly shape: number[];
  readonly t: number;
  readonly axes: boolean;
  readonly early: number;
  readonly worst_sampled_secs: number;
  readonly early_within_tolerance: number;
  readonly late_flipped_early: number;
}

async function expectMapAgrees(page: Page): Promise<void> {
  const agreement = JSON.parse((await runCell(page, AGREEMENT)).trim()) as Agreement;
  const said = JSON.stringify(agreement);
  expect(agreement.shape).toEqual([MAP_SIZE, MAP_SIZE]);
  expect(agreement.t).toBeGreaterThanOrEqual(1);
  expect(agreement.axes, "the map's axes are flip_map's").toBe(true);
  expect(agreement.early, 'pixels that flip before 0.8 s').toBeGreaterThan(20);
  expect(agreement.worst_sampled_secs, `the worst sampled early flip against flip_map, s: ${said}`).toBeLessThan(0.01);
  expect(agreement.late_flipped_early, `pixels flip_map never flips within 1 s that flipped before it in the page: ${said}`).toBe(0);
}

/**
 * Waits until `w.mode_state` satisfies the Python expression `condition` (of `state`), and gives
 * it. Each look is a cell of its own: the kernel takes the view's updates between cells.
 */
async function waitModeState(page: Page, condition: string, timeoutSecs = 240): Promise<Record<string, unknown>> {
  let seen: { met: boolean; state: Record<string, unknown> } = { met: false, state: {} };
  await expect
    .poll(
      async () => {
        seen = (await pythonValue(page, `(lambda state: {"met": bool(${condition}), "state": state})(w.mode_state)`)) as typeof seen;
        return seen.met;
      },
      { intervals: [2000], timeout: timeoutSecs * 1000, message: condition },
    )
    .toBe(true);
  return seen.state;
}

/** Waits until the map shown has run `tSecs` of map time at `size` cells a side. */
function waitMapTime(page: Page, size: number, tSecs: number): Promise<Record<string, unknown>> {
  return waitModeState(page, `state.get("mode") == "map" and state.get("size") == ${size} and state.get("t_secs", 0) >= ${tSecs}`);
}

test("the widget shows the page's butterfly and chaos map, read back from Python", async ({ page }, testInfo) => {
  if (lab === null) throw new Error('jupyter lab did not start');
  const backend = testInfo.project.name;
  await page.goto(`${lab.url}/lab/workspaces/modes/tree/modes.ipynb?token=${lab.token}`);
  await expect(page.locator('.jp-Notebook-ExecutionIndicator[data-status="idle"]')).toBeVisible({ timeout: 120_000 });
  await runCell(
    page,
    `import twolinks; w = twolinks.Widget(mode_settings={"butterfly.copies": 400, "butterfly.epsilon": 0.05, "map.size": ${MAP_SIZE / 2}}); w`,
  );
  const widget = page.locator('.twolinks-widget');
  const canvas = widget.locator('canvas').first();
  await expect(widget.locator('.twolinks-status')).toHaveText(new RegExp(`${backend} · t = `));

  // The butterfly: copies fanned out from the start, their spread read back in Python. A slow
  // software GPU would have the page lower the copies (and say so): not in this test.
  await page.evaluate(() => ((window as Window & { twolinksButterflyLowering?: object }).twolinksButterflyLowering = { slowFps: 0 }));
  await runCell(page, "w.mode = 'butterfly'");
  const butterfly = await waitModeState(
    page,
    'state.get("mode") == "butterfly" and state.get("count") == 400 and state.get("spread_rad") is not None',
  );
  expect(butterfly['engine'], 'up to 10 000 copies: the worker').toMatch(/^cpu/);
  expect(butterfly['spread_rad'] as number, 'the copies start within ε = 0.05 rad and spread').toBeGreaterThan(0);
  expect(butterfly['readout']).toContain('400 copies on the CPU');
  await expect(widget.locator('.twolinks-status')).toContainText('butterfly: 400 copies');
  await expect
    .poll(async () => (await canvasStats(canvas)).distinctColours, { message: 'the copies in rainbow colours' })
    .toBeGreaterThan(50);

  // New settings from Python while it shows: the copies start over as asked, as after a link.
  await runCell(page, 'w.mode_settings = {"butterfly.copies": 200, "butterfly.epsilon": 0.01}');
  const fewer = await waitModeState(page, 'state.get("count") == 200 and "200 copies" in state.get("readout", "")');
  expect(fewer['mode']).toBe('butterfly');
  await expect(widget.locator('.twolinks-status')).toContainText('butterfly: 200 copies');

  // A bad mode or setting raises in Python naming it, and what the widget uses is kept.
  expect(await refusal(page, "w.mode = 'icon'")).toContain("ParameterError mode mode must be one of 'live', 'butterfly', 'map'");
  expect(await refusal(page, 'w.mode_settings = {"butterfly.copies": 0}')).toContain(
    'ParameterError butterfly.copies butterfly.copies must be a whole number',
  );
  expect(await refusal(page, 'w.mode_settings = {"map.quantity": "energy"}')).toContain('ParameterError map.quantity');
  expect(await pythonValue(page, '[w.mode, w.mode_settings["butterfly.copies"], w.mode_settings["butterfly.epsilon"]]')).toEqual([
    'butterfly',
    200,
    0.01,
  ]);
  expect((await modeState(page))['count'], 'the view still runs the last good copies').toBe(200);

  // The map: the grid of starts coloured by flip time; a new size from Python starts it over at
  // that size, and its values are flip_map's.
  await runCell(page, "w.mode = 'map'");
  await waitMapTime(page, MAP_SIZE / 2, 0.2);
  await runCell(page, `w.mode_settings = {"map.size": ${MAP_SIZE}}`);
  await waitMapTime(page, MAP_SIZE, 1.05);
  await expect.poll(async () => (await canvasStats(canvas)).distinctColours, { message: 'the map and its legend' }).toBeGreaterThan(30);
  expect((await modeState(page))['engine']).toBe(backend === 'webgpu' ? 'gpu' : 'cpu-simd');
  await expectMapAgrees(page);

  // The snapshot is the picture as shown: the map and, right of its square, its legend. Its
  // time-out is long: with a software GPU drawing the map on two busy cores, the kernel hears
  // the view 10 to 20 s late here (Python's `w.state` lags the view's status line as much).
  const snapshot = decodePng(
    Buffer.from(
      (await runCell(page, 'import base64; png = await w.snapshot(timeout_secs=60); print(base64.b64encode(png).decode())')).trim(),
      'base64',
    ),
  );
  const square = (await modeState(page))['square_css'] as { left: number; top: number; side: number };
  await saveShot(widget, testInfo.outputPath(`widget-map-${backend}.png`));
  // The snapshot is at the canvas's drawing-buffer size: CSS px here (deviceScaleFactor 1).
  const legend = colourStats(snapshot, [{ x: 0, y: 0, width: Math.ceil(square.left + square.side) + 2, height: snapshot.height }]);
  expect(legend.saturated, "the legend's colour bar in the snapshot").toBeGreaterThan(200);
  expect(legend.distinctColours, "the legend's colour bar and labels in the snapshot").toBeGreaterThan(20);

  // A click on a pixel opens its start in the live view: Python's mode reads 'live' again, and
  // (paused, so it stays there) its state is that start, at rest.
  const [i, j] = [MAP_SIZE - 8, 8];
  const axes = (await pythonValue(
    page,
    `(lambda m: [float(m.theta_a_rad[${i}]), float(m.theta_b_rad[${j}])])(await w.map_values())`,
  )) as number[];
  await runCell(page, 'w.running = False');
  // The cells above pushed the widget out of view: the person scrolls back to it.
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  if (box === null) throw new Error('the canvas has no box');
  const cellCss = square.side / MAP_SIZE;
  await page.mouse.click(box.x + square.left + (i + 0.5) * cellCss, box.y + square.top + square.side - (j + 0.5) * cellCss);
  await expect.poll(async () => pythonValue(page, 'w.mode'), { message: "the click sets Python's mode back" }).toBe('live');
  await expect
    .poll(async () => {
      const state = (await pythonValue(page, 'w.state')) as number[];
      return [...state.slice(0, 4).map((value) => Math.round(value * 1e6) / 1e6)];
    })
    .toEqual([...axes.map((value) => Math.round(value * 1e6) / 1e6), 0, 0]);
  await saveShot(widget, testInfo.outputPath(`widget-picked-${backend}.png`));
  // The live view has no legend: right of where the map was, only the sky and its grey stars.
  const rightOfMap = [{ x: 0, y: 0, width: Math.ceil(square.left + square.side) + 2, height: snapshot.height }];
  expect(colourStats(decodePng(await canvas.screenshot()), rightOfMap).saturated, "the map's legend is gone").toBeLessThan(20);
});

/** The widget's cell as the person sees it, saved for a look at what the test checked. */
async function saveShot(widget: Locator, path: string): Promise<void> {
  await widget.scrollIntoViewIfNeeded();
  await widget.screenshot({ path });
}
