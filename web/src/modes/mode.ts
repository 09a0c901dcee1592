// What the canvas shows is a mode: the live pendulum, the seed's icon figure of its run, and
// next the many-pendulum views. Each is one module behind this interface; the frame loop asks
// the current mode to draw and whether a press may grab, and knows no mode by name.
import type { Session } from '../session';
import type { Renderer } from '../wasm/renderer';

export type ModeName = 'live' | 'icon';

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
  return {
    name: mode.name,
    grabs: mode.grabs,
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

  /** `letGo` drops any grab: called when a mode that does not grab is entered. */
  constructor(
    modes: readonly CanvasMode[],
    private readonly letGo: () => void,
  ) {
    for (const mode of modes) this.modes.set(mode.name, mode);
  }

  /** The mode the session shows (live when that one is not available). */
  current(session: Session): CanvasMode {
    return this.modes.get(session.mode) ?? this.live();
  }

  get(name: ModeName): CanvasMode | undefined {
    return this.modes.get(name);
  }

  /** Shows `name` if it is available and can be entered; the session remembers it. */
  switchTo(name: ModeName, session: Session): void {
    const next = this.modes.get(name);
    if (next === undefined) return;
    const previous = this.current(session);
    if (!next.enter(session)) return;
    if (!next.grabs) this.letGo();
    if (previous !== next) previous.leave();
    session.mode = name;
  }

  /** A mode that stopped working is dropped; the canvas goes back to live if it showed it. */
  remove(name: ModeName, session: Session): void {
    if (name === 'live') return;
    const wasShown = session.mode === name;
    this.modes.get(name)?.leave();
    this.modes.delete(name);
    if (wasShown) session.mode = 'live';
  }

  private live(): CanvasMode {
    const live = this.modes.get('live');
    if (live === undefined) throw new Error('the live mode is always there');
    return live;
  }
}
