// The icon mode: the seed's icon figure for the running simulation (recomposed at most every
// RECOMPOSE_MS while its gravity or parameters move), drawn on the canvas, and saved as a PNG
// drawn offscreen by the same renderer. A press steers gravity (no links are on screen). With its
// panel, one chunk of its own, which main.ts fetches after the first frame (before it only when
// the page opens on the icon), like the many-pendulum modes (many.ts).
import type { CommandQueue } from '../commands';
import { errorMessage } from '../errors';
import type { Session } from '../session';
import { download } from '../ui/download';
import { IconPanel } from '../ui/icon-panel';
import type { StatusView } from '../ui/status';
import type { Renderer } from '../wasm/renderer';
import type { CanvasMode } from './mode';

/** Steering gravity reshapes the icon; recomposing ten times a second keeps that live and cheap. */
const RECOMPOSE_MS = 100;

export function iconFileName(sidePx: number): string {
  return `twolinks-icon-${sidePx}.png`;
}

/** RGBA8 rows (sRGB, top to bottom) → a PNG, encoded by the browser. */
export function encodePng(pixels: Uint8Array, sidePx: number): Promise<Blob> {
  const canvas = document.createElement('canvas');
  canvas.width = sidePx;
  canvas.height = sidePx;
  const context = canvas.getContext('2d');
  if (context === null) return Promise.reject(new Error('this browser cannot encode pictures (no 2D canvas)'));
  // A copy into a fresh ArrayBuffer (ImageData refuses views that could be shared memory).
  const rgba = new Uint8ClampedArray(pixels);
  context.putImageData(new ImageData(rgba, sidePx, sidePx), 0, 0);
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the PNG could not be encoded')) : resolve(blob)), 'image/png'),
  );
}

/** The icon mode with its panel. */
export function startIconMode(commands: CommandQueue, status: StatusView): IconMode {
  return new IconMode(new IconPanel(commands), status);
}

export class IconMode implements CanvasMode {
  readonly name = 'icon';
  readonly grabs = false;
  /** Markers per path of the composed picture; null before the first. */
  private markers: number | null = null;
  private lastComposeMs = -Infinity;
  private shownError: string | null = null;

  constructor(
    readonly panel: IconPanel,
    private readonly status: StatusView,
  ) {}

  enter(): boolean {
    this.invalidate();
    return true;
  }

  leave(): void {
    // The picture stays composed: coming back shows it at once.
  }

  /** Draws the icon, recomposed if due; the live picture while there is none yet. */
  draw(renderer: Renderer, session: Session, nowMs: number): void {
    if (this.markers === null || nowMs - this.lastComposeMs >= RECOMPOSE_MS) this.compose(renderer, session, nowMs);
    if (this.markers === null) renderer.draw(session.pendulum);
    else renderer.drawIcon();
  }

  readout(): string {
    return this.markers === null ? '' : `${this.markers} steps`;
  }

  /** A new run length: kept if the renderer composes with it, refused with a notice otherwise. */
  setDuration(renderer: Renderer, session: Session, secs: number, nowMs: number): void {
    try {
      this.markers = renderer.composeIcon(session.pendulum, secs);
      this.lastComposeMs = nowMs;
      session.iconRunSecs = secs;
      this.panel.accepted();
    } catch (error) {
      this.panel.refused(session.iconRunSecs);
      this.status.notify(`Icon run refused: ${errorMessage(error)}. Still ${session.iconRunSecs} s.`, 'icon-run-refused');
    }
  }

  /** Starts a PNG export of this run's icon; the file downloads when the GPU is done. */
  export(renderer: Renderer, session: Session, sidePx: number, nowMs: number): void {
    if (!this.compose(renderer, session, nowMs)) {
      // Never save an older run's picture as this one.
      this.status.notify(`Not saved: ${this.shownError ?? 'the icon could not be composed'}`, 'icon-not-saved');
      this.panel.exportDone();
      return;
    }
    let pending: Promise<Uint8Array>;
    try {
      pending = renderer.exportIcon(sidePx);
    } catch (error) {
      this.status.notify(`The icon could not be saved: ${errorMessage(error)}`, 'icon-not-saved');
      this.panel.exportDone();
      return;
    }
    pending
      .then((pixels) => encodePng(pixels, sidePx))
      .then((png) => {
        download(png, iconFileName(sidePx));
        this.status.notify(`Saved ${iconFileName(sidePx)} (${sidePx}×${sidePx} px).`, 'icon-saved');
      })
      .catch((error: unknown) => this.status.notify(`The icon could not be saved: ${errorMessage(error)}`, 'icon-not-saved'))
      .finally(() => this.panel.exportDone());
  }

  /** A new simulation: compose its icon at the next frame. */
  invalidate(): void {
    this.lastComposeMs = -Infinity;
  }

  /** True if the renderer now holds this run's icon. */
  private compose(renderer: Renderer, session: Session, nowMs: number): boolean {
    this.lastComposeMs = nowMs;
    try {
      this.markers = renderer.composeIcon(session.pendulum, session.iconRunSecs);
      this.shownError = null;
      return true;
    } catch (error) {
      // Said once; the last good picture (if any) stays on the canvas.
      const message = `The icon could not be composed: ${errorMessage(error)}`;
      if (message !== this.shownError) this.status.notify(message, 'icon-not-composed');
      this.shownError = message;
      return false;
    }
  }
}
