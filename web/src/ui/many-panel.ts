// The "Many pendulums" section: switch the canvas to the butterfly or the chaos map, set the
// butterfly's copies and ε and the map's size and colouring, restart either, and read out what
// they show (also on the HUD). Handlers queue commands; the modes do the work
// (web/src/modes/butterfly.ts, map.ts). This reflects the session each frame.
import type { CommandQueue } from '../commands';
import type { ModeName } from '../modes/mode';
import type { Session } from '../session';
import type { MapColouring } from '../wasm/renderer';
import { byId, setText } from './dom';

/** A number field's value: NaN for empty or not a number (refused by name downstream). */
function fieldNumber(input: HTMLInputElement): number {
  const text = input.value.trim();
  return text === '' ? Number.NaN : Number(text);
}

export class ManyPanel {
  private readonly modeButtons = new Map<ModeName, HTMLButtonElement>([
    ['butterfly', byId('btn-mode-butterfly', HTMLButtonElement)],
    ['map', byId('btn-mode-map', HTMLButtonElement)],
  ]);
  private readonly butterflyControls = byId('butterfly-controls', HTMLElement);
  private readonly copies = byId('butterfly-copies', HTMLInputElement);
  private readonly epsilon = byId('butterfly-epsilon', HTMLInputElement);
  private readonly butterflyReadout = byId('butterfly-readout', HTMLElement);
  private readonly mapControls = byId('map-controls', HTMLElement);
  private readonly mapSize = byId('map-size', HTMLInputElement);
  private readonly colouring = byId('map-colouring', HTMLSelectElement);
  private readonly gravity = byId('map-gravity', HTMLSelectElement);
  private readonly mapReadout = byId('map-readout', HTMLElement);
  private readonly hud = byId('hud-mode', HTMLElement);
  private readonly hudName = byId('status-mode-name', HTMLElement);
  private readonly hudValue = byId('status-mode', HTMLElement);
  /** What the fields last showed, to notice a change from a link, storage or a refusal. */
  private shown: { copies: number; epsilonRad: number; mapSize: number | null } | null = null;

  constructor(commands: CommandQueue) {
    for (const [mode, button] of this.modeButtons) {
      button.addEventListener('click', () => commands.push({ kind: 'toggleMode', mode }));
    }
    const spec = (): void =>
      commands.push({ kind: 'butterflySpec', copies: fieldNumber(this.copies), epsilonRad: fieldNumber(this.epsilon) });
    this.copies.addEventListener('change', spec);
    this.epsilon.addEventListener('change', spec);
    for (const input of [this.copies, this.epsilon, this.mapSize]) {
      input.addEventListener('input', () => input.removeAttribute('aria-invalid'));
    }
    byId('btn-butterfly-restart', HTMLButtonElement).addEventListener('click', () => commands.push({ kind: 'butterflyRestart' }));
    this.mapSize.addEventListener('change', () => commands.push({ kind: 'mapSize', size: fieldNumber(this.mapSize) }));
    this.colouring.addEventListener('change', () =>
      commands.push({ kind: 'mapColouring', colouring: this.colouring.value === 'angles' ? 'angles' : 'flip' }),
    );
    this.gravity.addEventListener('change', () =>
      commands.push({ kind: 'mapGravity', mode: this.gravity.value === 'hold' ? 'hold' : 'follow' }),
    );
    byId('btn-map-restart', HTMLButtonElement).addEventListener('click', () => commands.push({ kind: 'mapRestart' }));
    byId('btn-map-zoom-out', HTMLButtonElement).addEventListener('click', () => commands.push({ kind: 'mapZoomOut' }));
    byId('btn-map-png', HTMLButtonElement).addEventListener('click', () => commands.push({ kind: 'mapExport', format: 'png' }));
    byId('btn-map-csv', HTMLButtonElement).addEventListener('click', () => commands.push({ kind: 'mapExport', format: 'csv' }));
  }

  /** A field the worker or the map refused: it shows the value in use again, marked. */
  refused(field: 'copies' | 'epsilon' | 'map-size'): void {
    this.shown = null;
    const input = field === 'copies' ? this.copies : field === 'epsilon' ? this.epsilon : this.mapSize;
    input.setAttribute('aria-invalid', 'true');
  }

  /** Reflects the session, the map's size in use and the modes' read-outs (each frame; cheap when unchanged). */
  sync(session: Session, mapSizeInUse: number | null, colouring: MapColouring, readouts: { butterfly: string; map: string }): void {
    for (const [mode, button] of this.modeButtons) {
      const pressed = String(session.mode === mode);
      if (button.getAttribute('aria-pressed') !== pressed) button.setAttribute('aria-pressed', pressed);
    }
    this.butterflyControls.hidden = session.mode !== 'butterfly';
    this.mapControls.hidden = session.mode !== 'map';
    const shown = this.shown;
    if (
      shown === null ||
      shown.copies !== session.butterflyCopies ||
      shown.epsilonRad !== session.butterflyEpsilonRad ||
      shown.mapSize !== (mapSizeInUse ?? session.mapSize)
    ) {
      this.shown = { copies: session.butterflyCopies, epsilonRad: session.butterflyEpsilonRad, mapSize: mapSizeInUse ?? session.mapSize };
      this.copies.value = String(session.butterflyCopies);
      this.epsilon.value = String(session.butterflyEpsilonRad);
      this.mapSize.value = this.shown.mapSize === null ? '' : String(this.shown.mapSize);
    }
    if (this.colouring.value !== colouring) this.colouring.value = colouring;
    if (this.gravity.value !== session.mapGravity) this.gravity.value = session.mapGravity;
    setText(this.butterflyReadout, session.mode === 'butterfly' ? readouts.butterfly : '');
    setText(this.mapReadout, session.mode === 'map' ? readouts.map : '');
    const hudText = session.mode === 'butterfly' ? readouts.butterfly : session.mode === 'map' ? readouts.map : '';
    this.hud.hidden = hudText === '';
    setText(this.hudName, session.mode === 'map' ? 'map' : 'butterfly');
    setText(this.hudValue, hudText);
  }
}
