// Bootstrap: pick and load the wasm build, start the renderer, build the scenario, start the
// loop; then the optional parts, each in its own guard (optional.ts). Anything that stops the
// pendulum before its first frame is said in words in #fatal, within READY_TIMEOUT_MS.
import './style.css';
import type { Capture } from './capture';
import { idleRecording } from './capture/support';
import { CommandQueue } from './commands';
import { listenToKeyboard } from './input/keyboard';
import { PointerInput } from './input/pointer';
import { TiltInput } from './input/tilt';
import { errorMessage } from './errors';
import { Interaction } from './interaction';
import { FrameLoop } from './loop';
import { CanvasModes } from './modes/canvas-modes';
import { guardedMode, type ModeServices, type StartMode } from './modes/mode';
import {
  HOME_MODE,
  homeMode,
  manifestOf,
  MODE_NAMES,
  modeChunks,
  mountModePanels,
  type ModeFault,
  type ModeName,
  type ModeSettings,
} from './modes/registry';
import { OptionalParts, faultInjected, type PartName } from './optional';
import { DeviceRecovery } from './recovery';
import { Session } from './session';
import { seedSettings, type ParsedSettings, type Settings } from './settings/schema';
import { formatHash, readHash } from './settings/share';
import { SettingsStore } from './settings/store';
import { Trajectory } from './trajectory';
import { CanvasSizeTracker } from './canvas-size';
import { installTestApi, type RunningApp } from './test-api';
import { Controls } from './ui/controls';
import { byId } from './ui/dom';
import { ModeButtons } from './ui/mode-buttons';
import { ModeInfo } from './ui/mode-info';
import { ParamsPanel } from './ui/params-panel';
import { isDesktopLayout, stylesApplied } from './ui/layout';
import { StatusView, showFatal } from './ui/status';
import { chooseBuild, loadWasm, loadedBuild, requestedRenderer } from './wasm/loader';
import { Renderer } from './wasm/renderer';
import { WakeLockKeeper } from './wake-lock';

/** However slow the device, the page says within this time whether the pendulum runs. */
const READY_TIMEOUT_MS = 20_000;

const testApi = installTestApi();
/** What start-up is doing, for the time-out's message. */
let startStage = 'loading the page';

function fail(message: string): void {
  if (testApi.settled()) return;
  showFatal(message);
  testApi.rejectReady(message);
}

/**
 * The WebGPU build where the browser gives an adapter, else the WebGL2 build. If the WebGPU
 * build loads but cannot draw, the WebGL2 build is tried once, on a fresh canvas (a canvas that
 * gave a WebGPU context can never give a WebGL2 one).
 */
async function startGraphics(canvas: HTMLCanvasElement): Promise<{ renderer: Renderer; canvas: HTMLCanvasElement }> {
  const request = requestedRenderer();
  const forced = request === 'webgl2';
  startStage = 'looking for a WebGPU adapter';
  const build = await chooseBuild(request);
  performance.mark('twolinks:build-chosen');
  startStage = `loading the ${build} build`;
  await loadWasm(build);
  performance.mark('twolinks:wasm-loaded');
  startStage = `starting ${build}`;
  try {
    if (build === 'webgpu' && faultInjected('webgpu-renderer')) throw new Error('a fault injected for testing');
    const renderer = await Renderer.create(canvas);
    performance.mark('twolinks:renderer-created');
    return { renderer, canvas };
  } catch (error) {
    const why = errorMessage(error);
    if (build !== 'webgpu') {
      const request = forced ? ' (WebGL2 was requested by ?renderer=webgl2)' : '';
      throw new Error(`This browser could not start graphics: WebGL2 is not available${request}. Details: ${why}`, { cause: error });
    }
    console.warn('TwoLinks: WebGPU could not draw, trying WebGL2:', error);
    const fresh = canvas.cloneNode(false) as HTMLCanvasElement;
    canvas.replaceWith(fresh);
    startStage = 'loading the webgl2 build';
    await loadWasm('webgl2');
    startStage = 'starting webgl2';
    try {
      return { renderer: await Renderer.create(fresh), canvas: fresh };
    } catch (glError) {
      throw new Error(
        'This browser could not start graphics: neither WebGPU nor WebGL2 is available. ' +
          `Details: WebGPU: ${why}; WebGL2: ${errorMessage(glError)}`,
        { cause: glError },
      );
    }
  }
}

/** Says what a link or storage carried that was refused (as text: nothing becomes HTML). */
function reportProblems(where: string, parsed: ParsedSettings, status: StatusView): void {
  if (parsed.problems.length === 0) return;
  status.notify(`${where}: refused ${parsed.problems.join('; ')}. Defaults used for those.`, 'settings-refused');
}

/** The settings of the link the page was opened with; null when it carries none. */
function linkSettings(status: StatusView): Settings | null {
  const fromHash = readHash();
  if (fromHash === null) return null;
  if ('refused' in fromHash) {
    status.notify(fromHash.refused, 'link-too-long');
    return null;
  }
  reportProblems('Link settings', fromHash, status);
  return fromHash.settings;
}

/** The settings saved in this browser; null when there are none. */
function storedSettings(store: SettingsStore, status: StatusView): Settings | null {
  const stored = store.load();
  if (stored === null) return null;
  reportProblems('Saved settings', stored, status);
  return stored.settings;
}

async function main(): Promise<void> {
  const app = byId('app', HTMLElement);
  // The modes' panels first: their buttons and fields take input from the start.
  mountModePanels(byId('mode-panels', HTMLElement), byId('mode-keys', HTMLElement));
  await stylesApplied();
  // On phones the panel shares the screen with the canvas: start it folded (one tap opens it).
  if (!isDesktopLayout()) byId('panel', HTMLDetailsElement).open = false;
  // On a desktop the plots open as soon as their chunk arrives (after the first frame) and the
  // panel widens for them: make room now, so the pendulum does not jump once it is drawn.
  else app.classList.add('plots-open');
  const stage = byId('stage', HTMLElement);
  const status = new StatusView();
  // Listeners first, so no early sample or key is missed while the wasm loads.
  const commands = new CommandQueue();
  const tilt = new TiltInput();
  listenToKeyboard(commands);
  const canvasSize = new CanvasSizeTracker(stage);
  const optional = new OptionalParts((name) => hidePart(name, commands));

  let graphics: { renderer: Renderer; canvas: HTMLCanvasElement };
  try {
    graphics = await startGraphics(byId('canvas', HTMLCanvasElement));
  } catch (error) {
    fail(errorMessage(error));
    return;
  }
  const { renderer, canvas } = graphics;
  status.setBackend(renderer.backend());
  const pointer = new PointerInput(canvas);

  startStage = 'building the simulation';
  // Precedence: the URL's hash, then localStorage, then the seed.
  const store = optional.start('storage', () => new SettingsStore((text, reason) => status.notify(text, reason)));
  const settings =
    optional.start('share', () => linkSettings(status)) ??
    (store === null ? null : optional.start('storage', () => storedSettings(store, status))) ??
    seedSettings();
  let session: Session;
  try {
    session = new Session(settings);
  } catch (error) {
    try {
      session = new Session();
      status.notify(`The given settings could not start (${errorMessage(error)}): the seed is used.`, 'settings-refused');
    } catch (seedError) {
      fail(`The simulation could not start: ${errorMessage(seedError)}`);
      return;
    }
  }
  const storage = store ?? new SettingsStore(() => undefined);
  storage.markApplied(session.settings());
  const trajectory = new Trajectory();

  const controls = new Controls(commands, tilt, status, app);
  const paramsPanel = new ParamsPanel(byId('params', HTMLElement), () => session);
  optional.run('share', () => listenToLinks(commands, status, optional));
  const interaction = new Interaction(session);
  let capture: Capture | null = null;
  const recovery = new DeviceRecovery({
    renderer,
    canvas,
    status,
    onLost: (why) => {
      for (const mode of canvasModes.all()) mode.deviceLost?.(why);
      capture?.deviceLost();
    },
  });
  // What the canvas can show: the home mode; the other modes are added as their chunks arrive.
  const canvasModes = new CanvasModes(() => {
    interaction.forget();
    if (session.pendulum.grabbed() !== undefined) session.pendulum.release();
  });
  const loop = new FrameLoop({
    session,
    renderer,
    canvasSize,
    commands,
    pointer,
    interaction,
    tilt,
    wakeLock: optional.start('wake-lock', () => new WakeLockKeeper()),
    controls,
    modeButtons: new ModeButtons(commands),
    modeInfo: new ModeInfo(),
    paramsPanel,
    status,
    trajectory,
    modes: canvasModes,
    optional,
    store: storage,
    recovery,
    onFirstFrame: () => {
      testApi.resolveReady();
      // After the first frame, each in a chunk of its own: the plots, the modes other
      // than the home one, the downloads and links, and the service worker's registration.
      const exportsStarting = startLazily(optional, 'exports', () =>
        import('./ui/exports').then(
          ({ listenToExports }) =>
            () =>
              listenToExports(commands, () => session, trajectory, storage, status),
        ),
      );
      const modesStarting = [...modeStarts.values()].map((load) => load());
      const captureStarting = startLazily(optional, 'capture', () =>
        import('./capture').then(
          ({ Capture }) =>
            () =>
              new Capture({
                canvas,
                notices: status,
                push: (action) => commands.push({ kind: 'capture', action }),
                mode: () => session.mode,
                link: () => `${location.origin}${location.pathname}${formatHash(session.settings())}`,
                canDraw: () => recovery.canDraw(),
                timeRate: () => session.timeRate,
              }),
        ),
      ).then((started) => {
        capture = started;
        if (started !== null) loop.attachTap(started);
      });
      void Promise.allSettled([startPlots(loop, optional), ...modesStarting, exportsStarting, captureStarting]).finally(() =>
        testApi.resolveStarted(),
      );
      void startLazily(optional, 'offline', () =>
        import('./offline').then(
          ({ registerOffline }) =>
            () =>
              registerOffline(loadedBuild()?.urls ?? [], (error) => optional.fail('offline', error)),
        ),
      );
    },
  });
  const running: RunningApp = {
    session,
    renderer,
    canvas,
    trajectory,
    frames: () => loop.frames,
    modes: canvasModes,
    frameClock: loop,
    recording: () => capture?.now() ?? idleRecording(),
  };
  testApi.attach(running);

  // What the page lends a mode when its chunk starts it.
  const services = (part: ModeName): ModeServices<ModeSettings> => ({
    name: part,
    canvas,
    renderer,
    notify: (text, reason, choice) => status.notify(text, reason, choice),
    act: (work) => commands.push({ kind: 'modeAction', run: (session, nowMs) => void optional.run(part, () => work(session, nowMs)) }),
    openStart: (thetaARad, thetaBRad, omegaARadps = 0, omegaBRadps = 0) =>
      commands.push({ kind: 'openStart', thetaARad, thetaBRad, omegaARadps, omegaBRadps }),
    showMode: (mode, settings) => commands.push({ kind: 'showMode', mode, settings }),
    faultInjected: (fault) => faultInjected(fault as ModeFault),
    // The worker's client comes with the first mode that steps many pendulums, not in the first chunk.
    pendulumWorker: () => import('./worker/client').then((client) => client.sharedPendulumWorker()),
  });
  // Each mode but the home one comes with its panel in a chunk of its own; its button and key
  // work before it arrives (ModeButtons, keyboard.ts).
  const modeStarts = new Map<ModeName, () => Promise<void>>();
  for (const [name, chunk] of modeChunks()) {
    modeStarts.set(name, lazyMode(name, chunk, services(name), { canvasModes, optional, session }));
  }
  // A page opened on another mode than the home one shows it from its first frame.
  const opening = modeStarts.get(session.mode);
  if (opening !== undefined) {
    startStage = `loading ${manifestOf(session.mode).label.toLowerCase()}`;
    await opening();
  }
  startStage = 'drawing the first frame';
  loop.start();
}

/**
 * A link pasted into this tab's address bar starts its run (writing the hash uses
 * history.replaceState, which fires no hashchange).
 */
function listenToLinks(commands: CommandQueue, status: StatusView, optional: OptionalParts): void {
  window.addEventListener('hashchange', () =>
    optional.run('share', () => {
      const parsed = readHash();
      if (parsed === null) return;
      if ('refused' in parsed) {
        status.notify(parsed.refused, 'link-too-long');
        return;
      }
      reportProblems('Link settings', parsed, status);
      commands.push({ kind: 'applySettings', settings: parsed.settings });
    }),
  );
}

/**
 * Mode `name`, which comes in a chunk of its own (with its panel), fetched by the function
 * returned (once; later calls wait for the same). Until it arrives a switch to it waits for it
 * (CanvasModes.expect). The mode is an optional part of the same name: it starts, and then runs,
 * in its guard. A mode that did not arrive (the chunk or the mode failed) is no longer waited for.
 */
function lazyMode(
  name: ModeName,
  chunk: () => Promise<StartMode<ModeSettings>>,
  services: ModeServices<ModeSettings>,
  { canvasModes, optional, session }: { canvasModes: CanvasModes; optional: OptionalParts; session: Session },
): () => Promise<void> {
  if (optional.hasFailed(name)) return () => Promise.resolve();
  canvasModes.expect([name]);
  let starting: Promise<void> | null = null;
  return () =>
    (starting ??= startLazily(optional, name, () => chunk().then((start) => () => start(services)))
      .then((mode) => {
        if (mode !== null)
          canvasModes.add(
            name,
            guardedMode(mode, (work) => optional.run(name, work), homeMode),
          );
      })
      .finally(() => {
        if (canvasModes.get(name) === undefined) canvasModes.remove(name, session);
      }));
}

/**
 * Starts optional part `name` from a chunk of its own, which is not fetched once the part has
 * failed; a chunk that cannot be fetched fails the part. The started part, or null.
 */
function startLazily<T>(optional: OptionalParts, name: PartName, load: () => Promise<() => T>): Promise<T | null> {
  if (optional.hasFailed(name)) return Promise.resolve(null);
  return load().then(
    (start) => optional.start(name, start),
    (error: unknown) => {
      optional.fail(name, error);
      return null;
    },
  );
}

/** Loads the plots (a chunk of their own) and hands them to the loop. */
function startPlots(loop: FrameLoop, optional: OptionalParts): Promise<void> {
  return startLazily(optional, 'plots', () =>
    import('./ui/plots').then(({ Plots }) => () => {
      const paramsSection = document.getElementById('params-title')?.parentElement ?? null;
      return new Plots(paramsSection?.parentElement ?? byId('panel', HTMLElement), paramsSection);
    }),
  ).then((plots) => {
    if (plots !== null) loop.attachPlots(plots);
  });
}

/** What a part that failed showed is hidden or disabled, so no control does nothing. */
function hidePart(name: PartName, commands: CommandQueue): void {
  const disable = (...ids: string[]): void => {
    for (const id of ids) {
      const element = document.getElementById(id);
      if (element instanceof HTMLButtonElement || element instanceof HTMLInputElement) element.disabled = true;
    }
  };
  switch (name) {
    case 'plots':
      document.getElementById('plots')?.setAttribute('hidden', '');
      document.getElementById('app')?.classList.remove('plots-open');
      break;
    case 'exports':
      disable('btn-csv', 'btn-json', 'btn-share', 'btn-reset-seed');
      break;
    case 'capture':
      disable('btn-record', 'btn-snapshot');
      break;
    default: {
      const mode = MODE_NAMES.find((m) => m === name);
      if (mode === undefined) break;
      disable(...manifestOf(mode).controls);
      commands.push({ kind: 'mode', mode: HOME_MODE });
      break;
    }
  }
}

window.setTimeout(
  () => fail(`The pendulum did not start within ${READY_TIMEOUT_MS / 1000} s (still ${startStage}). Reload the page to try again.`),
  READY_TIMEOUT_MS,
);
main().catch((error: unknown) => fail(`The page failed to start: ${errorMessage(error)}`));
