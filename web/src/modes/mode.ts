// What the canvas shows is a mode: the live pendulum, the seed's icon figure of its run, the
// butterfly of copies and the chaos map. Each is one module behind this interface; the frame
// loop asks the current mode to draw and what the pointer does, and knows no mode by name.
// The session's `mode` says which one shows; CanvasModes enters it when that changes.
import type { PointerSample } from '../input/pointer';
import type { Session } from '../session';
import type { Renderer } from '../wasm/renderer';

export type ModeName = 'live' | 'icon' | 'butterfly' | 'map';
/** Every mode, in the order the page lists them. */
export const MODE_NAMES: readonly ModeName[] = ['live', 'icon', 'butterfly', 'map'];

export interface CanvasMode {
  readonly name: ModeName;
  /** Whether a press near the links grabs them; otherwise every press steers gravity. */
  readonly grabs: boolean;
  /** Called when the canvas switches to this mode; false when it cannot be shown now. */
  enter(session: Session): boolean;
  /** Called when the canvas switches away. */
  leave(): void;
  /** Draws this frame. */
  draw(renderer: Renderer, session: Session, nowMs: number): void;
  /** What the mode's read-out says now ('' for nothing). */
  readout(): string;
  /**
   * A mode that handles the pointer itself (the map: pick, zoom, pan) takes every sample here;
   * without it, presses grab or steer gravity.
   */
  takePointer?(samples: readonly PointerSample[], renderer: Renderer, session: Session, nowMs: number): void;
}

/**
 * `mode` run inside an optional part's guard (`run` returns false once the part has failed): a
 * failed mode can no longer be entered, and the canvas draws `fallback` in its place.
 */
export function guardedMode(mode: CanvasMode, run: (work: () => void) => boolean, fallback: CanvasMode): CanvasMode {
  let failed = false;
  const guard = (work: () => void): boolean => {
    failed ||= !run(work);
    return !failed;
  };
  const takePointer = mode.takePointer?.bind(mode);
  return {
    name: mode.name,
    grabs: mode.grabs,
    ...(takePointer === undefined
      ? {}
      : {
          takePointer: (samples, renderer, session, nowMs) =>
            void guard(() => takePointer(samples, renderer, session, nowMs)),
        }),
    enter: (session) => {
      let entered = false;
      return guard(() => (entered = mode.enter(session))) && entered;
    },
    leave: () => void guard(() => mode.leave()),
    draw: (renderer, session, nowMs) => {
      if (!guard(() => mode.draw(renderer, session, nowMs))) fallback.draw(renderer, session, nowMs);
    },
    readout: () => {
      let text = '';
      guard(() => (text = mode.readout()));
      return text;
    },
  };
}

/** The modes the page has, and which one shows. */
export class CanvasModes {
  private readonly modes = new Map<ModeName, CanvasMode>();
  /** Modes on their way (a chunk fetched after the first frame): added later, or removed. */
  private readonly coming = new Set<ModeName>();
  /** The mode last entered. */
  private shown: CanvasMode | null = null;

  /** `letGo` drops any grab: called when a mode that does not grab is entered. */
  constructor(
    modes: readonly CanvasMode[],
    private readonly letGo: () => void,
  ) {
    for (const mode of modes) this.modes.set(mode.name, mode);
  }

  /**
   * The mode the session shows, entered if it is not yet (the session's mode may come from a
   * link or settings); live when that one is not available or cannot be entered now.
   */
  current(session: Session): CanvasMode {
    const wanted = this.modes.get(session.mode) ?? this.live();
    if (wanted === this.shown) return wanted;
    if (this.enter(wanted, session)) return wanted;
    session.mode = 'live';
    const live = this.live();
    if (this.shown !== live) this.enter(live, session);
    return live;
  }

  get(name: ModeName): CanvasMode | undefined {
    return this.modes.get(name);
  }

  /** Whether `name` can be shown in this page (now, or once it has arrived). */
  has(name: ModeName): boolean {
    return this.modes.has(name) || this.coming.has(name);
  }

  /**
   * `names` will be added later (`add`). Until then the canvas shows live, and a switch to one
   * of them is kept in the session, so that it shows as soon as it is added.
   */
  expect(names: readonly ModeName[]): void {
    for (const name of names) if (!this.modes.has(name)) this.coming.add(name);
  }

  /** Adds a mode that was expected (or a new one); it shows from the next frame if the session names it. */
  add(mode: CanvasMode): void {
    this.modes.set(mode.name, mode);
    this.coming.delete(mode.name);
  }

  /** Shows `name` if it is available and can be entered; the session remembers it. */
  switchTo(name: ModeName, session: Session): void {
    const next = this.modes.get(name);
    if (next === undefined) {
      if (this.coming.has(name)) session.mode = name;
      return;
    }
    // Shown already: the session may still name a mode on its way, which this switch drops.
    if (next === this.shown || this.enter(next, session)) session.mode = name;
  }

  /**
   * A mode that stopped working (or never arrived) is dropped; the canvas goes back to live if
   * it showed it or was waiting for it.
   */
  remove(name: ModeName, session: Session): void {
    if (name === 'live') return;
    this.coming.delete(name);
    const mode = this.modes.get(name);
    if (mode !== undefined && mode === this.shown) {
      mode.leave();
      this.shown = null;
    }
    this.modes.delete(name);
    if (session.mode === name) session.mode = 'live';
  }

  private enter(next: CanvasMode, session: Session): boolean {
    if (!next.enter(session)) return false;
    if (!next.grabs) this.letGo();
    const previous = this.shown;
    this.shown = next;
    if (previous !== null && previous !== next) previous.leave();
    return true;
  }

  private live(): CanvasMode {
    const live = this.modes.get('live');
    if (live === undefined) throw new Error('the live mode is always there');
    return live;
  }
}
