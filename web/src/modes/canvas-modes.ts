// The modes the page has now, and which one shows. The session's `mode` says which one should;
// CanvasModes enters it when that changes. Modes whose chunk is on its way are expected: a
// switch to one is kept in the session and shows once it arrives.
import type { Session } from '../session';
import type { CanvasMode } from './mode';
import { HOME_MODE, homeMode, type ModeName, type ModeSettings } from './registry';

type Mode = CanvasMode<ModeSettings>;

export class CanvasModes {
  private readonly modes = new Map<ModeName, Mode>([[HOME_MODE, homeMode]]);
  /** Modes on their way (a chunk fetched after the first frame): added later, or removed. */
  private readonly coming = new Set<ModeName>();
  /** The mode last entered. */
  private shown: Mode | null = null;

  /** `letGo` drops any grab: called when a mode that does not grab is entered. */
  constructor(private readonly letGo: () => void) {}

  /**
   * The mode the session shows, entered if it is not yet (the session's mode may come from a
   * link or settings); the home mode when that one is not available or cannot be entered now.
   */
  current(session: Session): Mode {
    const wanted = this.modes.get(session.mode) ?? homeMode;
    if (wanted === this.shown) return wanted;
    if (this.enter(wanted, session)) return wanted;
    session.mode = HOME_MODE;
    if (this.shown !== homeMode) this.enter(homeMode, session);
    return homeMode;
  }

  get(name: ModeName): Mode | undefined {
    return this.modes.get(name);
  }

  /** Every mode the page has now. */
  all(): IterableIterator<Mode> {
    return this.modes.values();
  }

  /** Whether `name` can be shown in this page (now, or once it has arrived). */
  has(name: ModeName): boolean {
    return this.modes.has(name) || this.coming.has(name);
  }

  /**
   * `names` will be added later (`add`). Until then the canvas shows the home mode, and a switch
   * to one of them is kept in the session, so that it shows as soon as it is added.
   */
  expect(names: readonly ModeName[]): void {
    for (const name of names) if (!this.modes.has(name)) this.coming.add(name);
  }

  /** Adds a mode that was expected (or a new one); it shows from the next frame if the session names it. */
  add(name: ModeName, mode: Mode): void {
    this.modes.set(name, mode);
    this.coming.delete(name);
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

  /** `name` if another mode shows, else the home mode (the mode buttons, their keys). */
  toggle(name: ModeName, session: Session): void {
    this.switchTo(session.mode === name ? HOME_MODE : name, session);
  }

  /**
   * A mode that stopped working (or never arrived) is dropped; the canvas goes back to the home
   * mode if it showed it or was waiting for it.
   */
  remove(name: ModeName, session: Session): void {
    if (name === HOME_MODE) return;
    this.coming.delete(name);
    const mode = this.modes.get(name);
    if (mode !== undefined && mode === this.shown) {
      mode.leave();
      this.shown = null;
    }
    this.modes.delete(name);
    if (session.mode === name) session.mode = HOME_MODE;
  }

  private enter(next: Mode, session: Session): boolean {
    if (!next.enter(session)) return false;
    if (!next.grabs) this.letGo();
    const previous = this.shown;
    this.shown = next;
    if (previous !== null && previous !== next) previous.leave();
    return true;
  }
}
