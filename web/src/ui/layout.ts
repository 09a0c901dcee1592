// Which layout the page is in, as style.css decides it: its media queries set `--layout` on the
// root, so the breakpoint is written once, in the stylesheet.

/** Whether the desktop layout (a side panel beside the canvas) applies now. */
export function isDesktopLayout(): boolean {
  return getComputedStyle(document.documentElement).getPropertyValue('--layout').trim() === 'desktop';
}
