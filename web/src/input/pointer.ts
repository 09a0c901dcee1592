// Pointer (mouse, touch, pen) on the canvas: handlers only queue samples; the loop drains them.

export type PointerPhase = 'down' | 'move' | 'up';

export interface PointerSample {
  readonly type: PointerPhase;
  /** Relative to the canvas's top-left corner, CSS px (y down). */
  readonly xCss: number;
  readonly yCss: number;
  /** Event time, ms on the same clock as requestAnimationFrame's timestamp. */
  readonly timeMs: number;
  readonly pointerId: number;
}

export class PointerInput {
  private queue: PointerSample[] = [];

  constructor(private readonly canvas: HTMLCanvasElement) {
    canvas.addEventListener('pointerdown', (event) => {
      if (event.button !== 0 && event.pointerType === 'mouse') return;
      canvas.setPointerCapture(event.pointerId);
      event.preventDefault();
      this.push('down', event);
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!canvas.hasPointerCapture(event.pointerId)) return;
      // Coalesced events keep fast drags smooth for the velocity estimate.
      // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- lib.dom types getCoalescedEvents as always there; older Safari lacks it.
      const events = event.getCoalescedEvents?.() ?? [];
      for (const each of events.length > 0 ? events : [event]) this.push('move', each);
    });
    const end = (event: PointerEvent): void => this.push('up', event);
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    canvas.addEventListener('lostpointercapture', end);
  }

  private push(type: PointerPhase, event: PointerEvent): void {
    const rect = this.canvas.getBoundingClientRect();
    this.queue.push({
      type,
      xCss: event.clientX - rect.left,
      yCss: event.clientY - rect.top,
      timeMs: event.timeStamp,
      pointerId: event.pointerId,
    });
  }

  /** Takes every sample queued since the last call, oldest first. */
  drain(): PointerSample[] {
    const samples = this.queue;
    this.queue = [];
    return samples;
  }
}
