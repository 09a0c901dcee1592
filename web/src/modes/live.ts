// The live pendulum: its links, trace and gravity, grabbed and steered by the pointer.
import type { CanvasMode } from './mode';

export const liveMode: CanvasMode = Object.freeze<CanvasMode>({
  name: 'live',
  grabs: true,
  enter: () => true,
  leave: () => undefined,
  draw: (renderer, session) => renderer.draw(session.pendulum),
  readout: () => '',
});
