// What a clip's frame or a snapshot shows: the page's canvas as this frame drew it, the canvases
// drawn over it that belong to the picture (the chaos map's legend, class `canvas-overlay`, beside
// the canvas in its container), and, when asked, the read-out written in. Call it in the frame that drew the canvas: a WebGL2
// canvas is cleared once the frame is shown, and a WebGPU one hands its texture on.

/** A clip's long side at most, px (a larger canvas is scaled down). */
export const CLIP_LONG_SIDE_MAX_PX = 1920;

const BACKGROUND = '#05060b';
const INK = '#cfd6e4';
const READOUT_FONT_CSS = 12;

export interface PixelSize {
  readonly width: number;
  readonly height: number;
}

/** A clip's picture size for a canvas: its drawing buffer, the long side capped, both sides even (H.264's 4:2:0). */
export function clipSize(canvas: PixelSize): PixelSize {
  const scale = Math.min(1, CLIP_LONG_SIDE_MAX_PX / Math.max(canvas.width, canvas.height));
  const even = (px: number): number => Math.max(2, 2 * Math.floor((px * scale) / 2));
  return { width: even(canvas.width), height: even(canvas.height) };
}

/**
 * Draws `canvas` as it is now into `g`'s whole canvas, fitted whole (a canvas that changed shape
 * since a clip began is letterboxed, not stretched), with its overlays and, if `readout`, the HUD.
 */
export function composeFrame(g: CanvasRenderingContext2D, canvas: HTMLCanvasElement, readout: boolean): void {
  const { width, height } = g.canvas;
  g.fillStyle = BACKGROUND;
  g.fillRect(0, 0, width, height);
  if (canvas.width === 0 || canvas.height === 0) return;
  const scale = Math.min(width / canvas.width, height / canvas.height);
  const [w, h] = [canvas.width * scale, canvas.height * scale];
  const [x, y] = [(width - w) / 2, (height - h) / 2];
  g.drawImage(canvas, x, y, w, h);
  const box = canvas.getBoundingClientRect();
  if (box.width === 0) return;
  const pxPerCss = w / box.width;
  // The canvas's own overlays (ui/canvas-overlay.ts puts them beside it): not another widget's in
  // the same notebook, and found also where the canvas lives in a shadow root (marimo's cells).
  for (const overlay of canvas.parentElement?.querySelectorAll<HTMLCanvasElement>(':scope > canvas.canvas-overlay') ?? []) {
    if (overlay.hidden || overlay.width === 0) continue;
    const r = overlay.getBoundingClientRect();
    g.drawImage(overlay, x + (r.left - box.left) * pxPerCss, y + (r.top - box.top) * pxPerCss, r.width * pxPerCss, r.height * pxPerCss);
  }
  if (readout) drawReadout(g, x, y, pxPerCss);
}

/** The HUD's rows as shown (backend, gravity, energy, t, fps, the mode's read-out), in its corner. */
function drawReadout(g: CanvasRenderingContext2D, x: number, y: number, pxPerCss: number): void {
  const rows = [...document.querySelectorAll<HTMLElement>('#hud > div')]
    .filter((row) => !row.hidden)
    .map((row) => [...row.children].map((cell) => cell.textContent.trim()).join('  '));
  if (rows.length === 0) return;
  const fontPx = READOUT_FONT_CSS * pxPerCss;
  const pad = 8 * pxPerCss;
  const lineHeight = fontPx * 1.35;
  g.font = `${fontPx}px system-ui, sans-serif`;
  g.textBaseline = 'top';
  const textWidth = Math.max(...rows.map((row) => g.measureText(row).width));
  g.fillStyle = 'rgb(5 6 11 / 0.6)';
  g.fillRect(x + pad, y + pad, textWidth + 2 * pad, rows.length * lineHeight + pad);
  g.fillStyle = INK;
  rows.forEach((row, k) => g.fillText(row, x + 2 * pad, y + 1.5 * pad + k * lineHeight));
}

/** A canvas for frames of `size`, with a 2D context that keeps no alpha (a clip has none). */
export function frameCanvas(size: PixelSize): { canvas: HTMLCanvasElement; g: CanvasRenderingContext2D } {
  const canvas = document.createElement('canvas');
  canvas.width = size.width;
  canvas.height = size.height;
  const g = canvas.getContext('2d', { alpha: false });
  if (g === null) throw new Error('this browser gives no 2D canvas to compose the picture on');
  return { canvas, g };
}
