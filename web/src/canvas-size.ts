// Tracks the canvas container's size (CSS px) and devicePixelRatio; the loop applies changes.
import type { CanvasSize } from './wasm/renderer';

export class CanvasSizeTracker {
  private cssWidth: number;
  private cssHeight: number;
  private applied: CanvasSize | null = null;

  constructor(container: HTMLElement) {
    const rect = container.getBoundingClientRect();
    this.cssWidth = rect.width;
    this.cssHeight = rect.height;
    new ResizeObserver((entries) => {
      const box = entries[entries.length - 1]?.contentRect;
      if (box === undefined) return;
      this.cssWidth = box.width;
      this.cssHeight = box.height;
    }).observe(container);
    // Some phones report the new size only after rotation settles: re-read then.
    window.addEventListener('orientationchange', () => {
      const next = container.getBoundingClientRect();
      this.cssWidth = next.width;
      this.cssHeight = next.height;
      this.applied = null;
    });
  }

  /** The size the canvas should have now. */
  current(): CanvasSize {
    return {
      cssWidth: Math.max(1, this.cssWidth),
      cssHeight: Math.max(1, this.cssHeight),
      devicePixelRatio: window.devicePixelRatio || 1,
    };
  }

  /** The next `takeChange` gives the size again (a frame was drawn at another size). */
  reapply(): void {
    this.applied = null;
  }

  /** The size to apply if it changed since the last call, else null. */
  takeChange(): CanvasSize | null {
    const size = this.current();
    const previous = this.applied;
    if (
      previous !== null &&
      previous.cssWidth === size.cssWidth &&
      previous.cssHeight === size.cssHeight &&
      previous.devicePixelRatio === size.devicePixelRatio
    ) {
      return null;
    }
    this.applied = size;
    return size;
  }
}
