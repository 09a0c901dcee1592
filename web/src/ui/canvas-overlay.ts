// A 2D canvas over the page's canvas that belongs to the picture (a mode's axes and key): clips
// and snapshots draw it over the canvas (class canvas-overlay, capture/frame.ts). It is redrawn
// only when what it shows changes.

/** What an overlay is drawn for: its size, and whatever else it shows. */
export interface OverlayView {
  readonly cssWidth: number;
  readonly cssHeight: number;
  readonly dpr: number;
}

export class CanvasOverlay {
  private readonly overlay: HTMLCanvasElement;
  private drawnKey = '';

  constructor(canvas: HTMLCanvasElement, id: string) {
    this.overlay = document.createElement('canvas');
    this.overlay.id = id;
    this.overlay.className = 'canvas-overlay';
    this.overlay.setAttribute('aria-hidden', 'true');
    this.overlay.hidden = true;
    canvas.after(this.overlay);
  }

  hide(): void {
    this.overlay.hidden = true;
    this.drawnKey = '';
  }

  /** Shows it, drawn by `draw` (on a context in CSS px, cleared) when `view` differs from the last. */
  show<V extends OverlayView>(view: V, draw: (g: CanvasRenderingContext2D, view: V) => void): void {
    this.overlay.hidden = false;
    const key = JSON.stringify(view);
    if (key === this.drawnKey) return;
    this.drawnKey = key;
    const { overlay } = this;
    overlay.width = Math.round(view.cssWidth * view.dpr);
    overlay.height = Math.round(view.cssHeight * view.dpr);
    const g = overlay.getContext('2d');
    if (g === null) return;
    g.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    g.clearRect(0, 0, view.cssWidth, view.cssHeight);
    draw(g, view);
  }
}
