// The section's panel (panel.html): its energy (a field, or the live pendulum's), its orbits
// and crossings, and its read-out. Handlers queue the mode's actions (index.ts does the work);
// this reflects the session each frame. Its toggle button is the page's (ui/mode-buttons.ts).
import { readNumber } from '../../settings/entry';
import { byId, fieldNumber, setText } from '../../ui/dom';
import type { SectionSettings } from './settings';

/** What the panel's widgets ask the mode for. */
export interface SectionActions {
  /** An energy typed in the field, J, or why it is not a number. */
  energy(energyJ: number | string): void;
  /** The live pendulum's present energy. */
  liveEnergy(): void;
  /** New counts (NaN for an empty or non-numeric field: refused by name). */
  counts(orbits: number, crossings: number): void;
}

/** A field the mode may refuse. */
export type SectionField = 'energy' | 'orbits' | 'crossings';

export class SectionPanel {
  private readonly controls = byId('section-controls', HTMLElement);
  private readonly energy = byId('section-energy', HTMLInputElement);
  private readonly orbits = byId('section-orbits', HTMLInputElement);
  private readonly crossings = byId('section-crossings', HTMLInputElement);
  private readonly readout = byId('section-readout', HTMLElement);
  /** What the fields last showed, to notice a change from a link, storage or a refusal. */
  private shown: { energyJ: number | null; orbits: number; crossings: number } | null = null;

  constructor(actions: SectionActions) {
    this.energy.addEventListener('change', () => {
      const value = readNumber(this.energy.value.trim().replace('−', '-'));
      actions.energy(typeof value === 'string' ? `${value} (got "${this.energy.value}")` : value);
    });
    const counts = (): void => actions.counts(fieldNumber(this.orbits), fieldNumber(this.crossings));
    this.orbits.addEventListener('change', counts);
    this.crossings.addEventListener('change', counts);
    for (const input of [this.energy, this.orbits, this.crossings]) {
      input.addEventListener('input', () => input.removeAttribute('aria-invalid'));
    }
    byId('btn-section-live-energy', HTMLButtonElement).addEventListener('click', () => actions.liveEnergy());
  }

  /** A field the mode refused: it shows the value in use again, marked. */
  refused(field: SectionField): void {
    this.shown = null;
    ({ energy: this.energy, orbits: this.orbits, crossings: this.crossings })[field].setAttribute('aria-invalid', 'true');
  }

  /** Reflects the section in use (`energyJ`: the running one's), whether it shows, and its read-out. */
  sync(settings: Readonly<SectionSettings>, energyJ: number | null, showing: boolean, readout: string): void {
    this.controls.hidden = !showing;
    const now = { energyJ: energyJ ?? settings.sectionEnergyJ, orbits: settings.sectionOrbits, crossings: settings.sectionCrossings };
    const shown = this.shown;
    if (shown?.energyJ !== now.energyJ || shown.orbits !== now.orbits || shown.crossings !== now.crossings) {
      this.shown = now;
      this.energy.value = now.energyJ === null ? '' : String(Number(now.energyJ.toPrecision(6)));
      this.orbits.value = String(now.orbits);
      this.crossings.value = String(now.crossings);
    }
    setText(this.readout, showing ? readout : '');
  }
}
