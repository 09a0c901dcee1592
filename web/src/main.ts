// Bootstrap: load the wasm, build the seed's scenario, start the renderer and the loop.
// Anything that stops the app before the first frame is said in words in #fatal.
import './style.css';
import { CommandQueue } from './commands';
import { listenToKeyboard } from './input/keyboard';
import { PointerInput } from './input/pointer';
import { TiltInput } from './input/tilt';
import { IconView } from './icon';
import { Interaction } from './interaction';
import { Renderer, loadWasm } from './loader';
import { FrameLoop } from './loop';
import { errorMessage } from './model';
import { registerOffline } from './offline';
import { Session } from './session';
import { SEED_SETTINGS, type ParsedSettings, type Settings } from './settings';
import { SettingsStore } from './settings-store';
import { readHash } from './share';
import { Trajectory } from './trajectory';
import { installTestApi } from './test-api';
import { Controls } from './ui/controls';
import { byId } from './ui/dom';
import { listenToExports } from './ui/exports';
import { IconPanel } from './ui/icon-panel';
import { ParamsPanel } from './ui/params-panel';
import { Plots } from './ui/plots';
import { StatusView, showFatal } from './ui/status';
import { Viewport } from './viewport';
import { WakeLockKeeper } from './wake-lock';

/** Must match the desktop @media query in style.css. */
const DESKTOP_LAYOUT = '(min-width: 900px) and (min-height: 501px)';

const testApi = installTestApi();

function fail(message: string): void {
  showFatal(message);
  testApi.rejectReady(message);
}

/** Says what a link or storage carried that was refused (as text: nothing becomes HTML). */
function reportProblems(where: string, parsed: ParsedSettings, status: StatusView): void {
  if (parsed.problems.length === 0) return;
  status.notify(`${where}: refused ${parsed.problems.join('; ')}. Defaults used for those.`);
}

/** Precedence: the URL's hash, then localStorage, then the seed. */
function startingSettings(store: SettingsStore, status: StatusView): Settings {
  const fromHash = readHash();
  if (fromHash !== null) {
    if ('refused' in fromHash) {
      status.notify(fromHash.refused);
    } else {
      reportProblems('Link settings', fromHash, status);
      return fromHash.settings;
    }
  }
  const stored = store.load();
  if (stored !== null) {
    reportProblems('Saved settings', stored, status);
    return stored.settings;
  }
  return SEED_SETTINGS;
}

async function main(): Promise<void> {
  const app = byId('app', HTMLElement);
  // On phones the panel overlays the pendulum: start it folded (one tap opens it).
  if (!matchMedia(DESKTOP_LAYOUT).matches) byId('panel', HTMLDetailsElement).open = false;
  const stage = byId('stage', HTMLElement);
  const canvas = byId('view', HTMLCanvasElement);
  const status = new StatusView();
  // Listeners first, so no early sample or key is missed while the wasm loads.
  const commands = new CommandQueue();
  const tilt = new TiltInput();
  const pointer = new PointerInput(canvas);
  listenToKeyboard(commands);
  const viewport = new Viewport(stage);

  try {
    await loadWasm();
  } catch (error) {
    fail(errorMessage(error));
    return;
  }

  const store = new SettingsStore((text) => status.notify(text));
  const settings = startingSettings(store, status);
  let session: Session;
  try {
    session = new Session(settings);
  } catch (error) {
    try {
      session = new Session();
      status.notify(`The given settings could not start (${errorMessage(error)}): the seed is used.`);
    } catch (seedError) {
      fail(`The simulation could not start: ${errorMessage(seedError)}`);
      return;
    }
  }
  store.markApplied(session.settings());
  const trajectory = new Trajectory();

  const request = new URLSearchParams(location.search).get('renderer') === 'webgl2' ? 'webgl2' : 'auto';
  let renderer: Renderer;
  try {
    renderer = await Renderer.create(canvas, request);
  } catch (error) {
    const forced = request === 'webgl2' ? ' (WebGL2 was requested by ?renderer=webgl2)' : '';
    fail(
      `This browser could not start graphics: neither WebGPU nor WebGL2 is available${forced}. ` +
        `Details: ${errorMessage(error)}`,
    );
    return;
  }
  status.setBackend(renderer.backend());

  const controls = new Controls(commands, tilt, status, app);
  const paramsPanel = new ParamsPanel(byId('params', HTMLElement), () => session);
  const paramsSection = document.getElementById('params-title')?.parentElement ?? null;
  const plots = new Plots(paramsSection?.parentElement ?? byId('panel', HTMLElement), paramsSection);
  listenToExports(commands, () => session, trajectory, store, status);
  // A link pasted into this tab's address bar starts its run (writing the hash uses
  // history.replaceState, which fires no hashchange).
  window.addEventListener('hashchange', () => {
    const parsed = readHash();
    if (parsed === null) return;
    if ('refused' in parsed) {
      status.notify(parsed.refused);
      return;
    }
    reportProblems('Link settings', parsed, status);
    commands.push({ kind: 'applySettings', settings: parsed.settings });
  });
  const loop = new FrameLoop({
    session,
    renderer,
    viewport,
    commands,
    pointer,
    interaction: new Interaction(session),
    tilt,
    wakeLock: new WakeLockKeeper(),
    controls,
    paramsPanel,
    status,
    trajectory,
    plots,
    icon: new IconView(new IconPanel(commands), status),
    store,
    onFirstFrame: () => testApi.resolveReady(),
  });
  testApi.attach({ session, renderer, canvas, trajectory, frames: () => loop.frames });
  loop.start();
}

main().catch((error: unknown) => fail(`The page failed to start: ${errorMessage(error)}`));
registerOffline();
