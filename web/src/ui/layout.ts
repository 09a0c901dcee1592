// Which layout the page is in, as style.css decides it: its media queries set `--layout` on the
// root, so the breakpoint is written once, in the stylesheet.

/** Whether the desktop layout (a side panel beside the canvas) applies now. */
export function isDesktopLayout(): boolean {
  return getComputedStyle(document.documentElement).getPropertyValue('--layout').trim() === 'desktop';
}

/**
 * Resolves once style.css applies (`--layout` is set), or at the window's load event, which
 * waits for the stylesheets (so a stylesheet that fails cannot hold the page). The built page
 * runs its module before the stylesheet it links has loaded where the network or the machine is
 * slow, and a layout read then is neither: a desktop would start with its panel folded.
 */
export function stylesApplied(): Promise<void> {
  const known = (): boolean => getComputedStyle(document.documentElement).getPropertyValue('--layout').trim() !== '';
  if (known() || document.readyState === 'complete') return Promise.resolve();
  return new Promise((resolve) => window.addEventListener('load', () => resolve(), { once: true }));
}
