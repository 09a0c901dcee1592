// The chaos map's panel (panel.html): its size, colouring and gravity, restart,
// zoom out, the PNG and CSV, and its read-out. Handlers queue the mode's actions (index.ts does
// the work); this reflects the session each frame. Its toggle button is the page's
// (ui/mode-buttons.ts).
import { byId, fieldNumber, setText } from '../../ui/dom';
import type { MapGravityMode } from '../../wasm/map-grid';
import type { MapColouring } from '../../wasm/renderer';
import type { MapSettings } from './settings';

/** The "Colour by" choices: the first flip, the angles now, λ_T (a map of that quantity). */
const MAP_COLOURINGS: readonly MapColouring[] = ['flip', 'angles', 'lyapunov'];

/** What the panel's widgets ask the mode for. */
export interface MapActions {
  /** Cells a side (NaN for an empty or non-numeric field: refused by name). */
  size(size: number): void;
  colouring(colouring: MapColouring): void;
  gravity(mode: MapGravityMode): void;
  restart(): void;
  zoomOut(): void;
  /** Save the map as shown: a PNG with its legend, or its flip times as CSV. */
  export(format: 'png' | 'csv'): void;
  /** The Poincaré section at the energy of the pixel last hovered or long-pressed. */
  section(): void;
}

export class MapPanel {
  private readonly controls = byId('map-controls', HTMLElement);
  private readonly size = byId('map-size', HTMLInputElement);
  private readonly colouring = byId('map-colouring', HTMLSelectElement);
  private readonly gravity = byId('map-gravity', HTMLSelectElement);
  private readonly readout = byId('map-readout', HTMLElement);
  /** What the size field last showed, to notice a change from a link, storage or a refusal. */
  private shown: { size: number | null } | null = null;

  constructor(actions: MapActions) {
    this.size.addEventListener('input', () => this.size.removeAttribute('aria-invalid'));
    this.size.addEventListener('change', () => actions.size(fieldNumber(this.size)));
    this.colouring.addEventListener('change', () => {
      const chosen = MAP_COLOURINGS.find((colouring) => colouring === this.colouring.value);
      if (chosen !== undefined) actions.colouring(chosen);
    });
    this.gravity.addEventListener('change', () => actions.gravity(this.gravity.value === 'hold' ? 'hold' : 'follow'));
    const on = (id: string, handler: () => void): void => byId(id, HTMLButtonElement).addEventListener('click', handler);
    on('btn-map-restart', () => actions.restart());
    on('btn-map-zoom-out', () => actions.zoomOut());
    on('btn-map-png', () => actions.export('png'));
    on('btn-map-csv', () => actions.export('csv'));
    on('btn-map-section', () => actions.section());
  }

  /** The energy of the pixel last picked, J, which "Section at this energy" takes (null: none yet). */
  offerSection(energyJ: number | null): void {
    const button = this.sectionButton;
    button.disabled = energyJ === null;
    const text = energyJ === null ? 'Section at this energy' : `Section at ${energyJ.toFixed(4).replace('-', '−')} J`;
    setText(button, text);
  }

  private readonly sectionButton = byId('btn-map-section', HTMLButtonElement);

  /** The size the map refused: the field shows the value in use again, marked. */
  refused(): void {
    this.shown = null;
    this.size.setAttribute('aria-invalid', 'true');
  }

  /**
   * Reflects the session's settings, whether the map shows, its size in use, its colouring and
   * its read-out (each frame; cheap when unchanged).
   */
  sync(settings: Readonly<MapSettings>, showing: boolean, sizeInUse: number | null, colouring: MapColouring, readout: string): void {
    this.controls.hidden = !showing;
    const size = sizeInUse ?? settings.mapSize;
    if (this.shown?.size !== size) {
      this.shown = { size };
      this.size.value = size === null ? '' : String(size);
    }
    if (this.colouring.value !== colouring) this.colouring.value = colouring;
    if (this.gravity.value !== settings.mapGravity) this.gravity.value = settings.mapGravity;
    setText(this.readout, showing ? readout : '');
  }
}
