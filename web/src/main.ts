// Bootstrap: load the wasm, build the seed's scenario, start the renderer and the loop.
// Anything that stops the app before the first frame is said in words in #fatal.
import './style.css';
import { CommandQueue } from './commands';
import { listenToKeyboard } from './input/keyboard';
import { PointerInput } from './input/pointer';
import { TiltInput } from './input/tilt';
import { Interaction } from './interaction';
import { Renderer, loadWasm } from './loader';
import { FrameLoop } from './loop';
import { errorMessage } from './model';
import { Session } from './session';
import { installTestApi } from './test-api';
import { Controls } from './ui/controls';
import { byId } from './ui/dom';
import { ParamsPanel } from './ui/params-panel';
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

  let session: Session;
  try {
    session = new Session();
  } catch (error) {
    fail(`The simulation could not start: ${errorMessage(error)}`);
    return;
  }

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
    onFirstFrame: () => testApi.resolveReady(),
  });
  testApi.attach({ session, renderer, canvas, frames: () => loop.frames });
  loop.start();
}

main().catch((error: unknown) => fail(`The page failed to start: ${errorMessage(error)}`));
