// The live pendulum: its links, trace and gravity, grabbed and steered by the pointer. It is
// always there (in the first chunk): the canvas shows it until another mode is chosen, and
// falls back to it when one cannot be shown.
import type { CanvasMode, ModeManifest } from '../mode';

export const liveManifest: ModeManifest<'live', object> = {
  name: 'live',
  label: 'The live pendulum',
  info: "The seed's two compound links swinging in real time; the rainbow trace follows the end of the outer link, its colour running with time. Gravity is the arrow you steer: tilt the phone, or drag the background with the mouse. Press near a link to grab it and fling it.",
  controls: [],
  settings: { entries: () => [], of: () => ({}) },
};

export const liveMode: CanvasMode = Object.freeze<CanvasMode>({
  name: liveManifest.name,
  grabs: true,
  hud: false,
  enter: () => true,
  leave: () => undefined,
  draw: (renderer, session) => renderer.draw(session.pendulum),
  readout: () => '',
});
