// A lost GPU device (a driver reset, a browser reclaiming the GPU of a background tab) or a lost
// WebGL2 context: drawing stops, a new device is asked for on the same canvas (for WebGL2, once
// the browser gives the context back), and drawing goes on through it. The
// simulation never stops, and nothing but what lived on the GPU is lost: the chaos map moves
// to the CPU (the mode itself does it), the butterfly's copies and the trace are drawn again from the next frame.
import { errorMessage } from './errors';
import type { StatusView } from './ui/status';
import type { Renderer } from './wasm/renderer';

export interface RecoveryParts {
  readonly renderer: Renderer;
  readonly canvas: HTMLCanvasElement;
  readonly status: StatusView;
  /** Told once per loss, before the new device is asked for (the map leaves the GPU). */
  readonly onLost: (why: string) => void;
}

/** Why drawing stopped when the browser takes a WebGL2 context away. */
const CONTEXT_LOST = 'the WebGL2 context was lost';

export class DeviceRecovery {
  private state: 'working' | 'waiting' | 'recovering' | 'failed' = 'working';

  constructor(private readonly parts: RecoveryParts) {
    // A WebGL2 context is taken away (a phone reclaiming the GPU of a background tab) and given
    // back by the browser, which it does only when the loss was answered with preventDefault().
    // Nothing of the modes' lived in it but textures drawn again each frame (the CPU map's
    // picture is uploaded again by the renderer), so the modes are not told.
    const { canvas, status } = parts;
    canvas.addEventListener('webglcontextlost', (event) => {
      event.preventDefault();
      if (this.state !== 'working') return;
      this.state = 'waiting';
      status.notify(`The GPU stopped (${CONTEXT_LOST}): waiting for the browser to give it back…`, 'gpu-lost');
    });
    canvas.addEventListener('webglcontextrestored', () => {
      if (this.state === 'waiting') this.restart(CONTEXT_LOST, 'and was started again.');
    });
  }

  /** Whether the renderer can draw now; the first call after a device loss starts the recovery. */
  canDraw(): boolean {
    if (this.state !== 'working') return false;
    const { renderer, status, onLost } = this.parts;
    const why = renderer.deviceLost();
    if (why === null) return true;
    onLost(why);
    status.notify(`The GPU stopped (${why}): starting it again…`, 'gpu-lost');
    this.restart(why, 'and was started again; the chaos map is computed on the CPU from now on.');
    return false;
  }

  /** Asks for a new device on the canvas and draws through it once it comes. */
  private restart(why: string, startedAgain: string): void {
    const { renderer, canvas, status } = this.parts;
    this.state = 'recovering';
    renderer.recover(canvas).then(
      () => {
        this.state = 'working';
        status.notify(`The GPU stopped (${why}) ${startedAgain}`, 'gpu-lost');
      },
      (error: unknown) => {
        this.state = 'failed';
        status.notify(
          `The GPU stopped (${why}) and could not be started again (${errorMessage(error)}): the pendulum runs on undrawn. Reload the page to see it.`,
          'gpu-lost',
        );
      },
    );
  }
}
