// One numeric input per model constant, |g| and the joint damping. A refused value shows the
// simulation's own message next to its field; the simulation keeps its last valid parameters.
import { errorMessage } from '../errors';
import type { Session } from '../session';
import type { ParamKey } from '../wasm/constants';
import { panicMessage } from '../wasm/loader';
import { showFatal } from './status';

type FieldKey = ParamKey | 'g' | 'c_a' | 'c_b';

interface FieldSpec {
  readonly key: FieldKey;
  /** Symbol and subscript, as the seed writes them (l_a → l with subscript a). */
  readonly symbol: string;
  readonly subscript: string;
  readonly unit: string;
  readonly meaning: string;
}

const FIELDS: readonly FieldSpec[] = [
  { key: 'l_a', symbol: 'l', subscript: 'a', unit: 'm', meaning: 'length of link A' },
  { key: 'l_b', symbol: 'l', subscript: 'b', unit: 'm', meaning: 'length of link B' },
  { key: 'm_a', symbol: 'm', subscript: 'a', unit: 'kg', meaning: 'mass of link A' },
  { key: 'm_b', symbol: 'm', subscript: 'b', unit: 'kg', meaning: 'mass of link B' },
  { key: 'I_a', symbol: 'I', subscript: 'a', unit: 'kg·m²', meaning: 'inertia of A about its CG' },
  { key: 'I_b', symbol: 'I', subscript: 'b', unit: 'kg·m²', meaning: 'inertia of B about its CG' },
  { key: 'x_a', symbol: 'x', subscript: 'a', unit: 'm', meaning: 'pivot O to CG of A' },
  { key: 'x_p', symbol: 'x', subscript: 'p', unit: 'm', meaning: 'pivot O to pivot p' },
  { key: 'x_b', symbol: 'x', subscript: 'b', unit: 'm', meaning: 'pivot p to CG of B' },
  { key: 'g', symbol: '|g|', subscript: '', unit: 'm/s²', meaning: 'gravity magnitude' },
  { key: 'c_a', symbol: 'c', subscript: 'a', unit: 'N·m·s', meaning: 'damping at O' },
  { key: 'c_b', symbol: 'c', subscript: 'b', unit: 'N·m·s', meaning: 'damping at p' },
];

interface Field {
  readonly spec: FieldSpec;
  readonly input: HTMLInputElement;
  readonly error: HTMLElement;
}

export class ParamsPanel {
  private readonly fields: Field[] = [];

  constructor(
    container: HTMLElement,
    private readonly session: () => Session,
  ) {
    for (const spec of FIELDS) this.fields.push(this.build(container, spec));
    this.refresh();
  }

  private build(container: HTMLElement, spec: FieldSpec): Field {
    const id = `param-${spec.key}`;
    const row = document.createElement('div');
    row.className = 'field';
    const label = document.createElement('label');
    label.htmlFor = id;
    label.title = spec.meaning;
    const symbol = document.createElement('span');
    symbol.className = 'symbol';
    symbol.append(spec.symbol);
    if (spec.subscript !== '') {
      const sub = document.createElement('sub');
      sub.textContent = spec.subscript;
      symbol.append(sub);
    }
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = spec.unit;
    label.append(symbol, ' ', unit);

    const input = document.createElement('input');
    input.id = id;
    input.type = 'number';
    input.step = 'any';
    input.inputMode = 'decimal';
    input.name = spec.key;
    input.setAttribute('aria-describedby', `${id}-error`);

    const error = document.createElement('span');
    error.id = `${id}-error`;
    error.className = 'field-error';
    error.setAttribute('role', 'alert');

    row.append(label, input, error);
    container.append(row);
    const field = { spec, input, error };
    input.addEventListener('input', () => this.apply(field));
    return field;
  }

  /** Shows the current session's values and clears every message (after a preset or reset). */
  refresh(): void {
    const session = this.session();
    let links: Record<ParamKey, number> | null = null;
    try {
      links = session.linkParams();
    } catch (error) {
      console.error(error);
    }
    for (const field of this.fields) {
      const key = field.spec.key;
      let value: number | undefined;
      if (key === 'g') value = session.gMagMps2;
      else if (key === 'c_a') value = session.dampingA;
      else if (key === 'c_b') value = session.dampingB;
      else value = links?.[key];
      if (value !== undefined) field.input.value = String(value);
      this.setError(field, null);
    }
  }

  private apply(field: Field): void {
    const text = field.input.value.trim();
    const value = Number(text);
    // Infinity passes on: the simulation's own check names the rule ("must be finite").
    if (text === '' || Number.isNaN(value)) {
      const name = field.spec.key === 'g' ? '|g|' : field.spec.key;
      this.setError(field, `${name} must be a number`);
      return;
    }
    try {
      this.setError(field, this.set(field.spec.key, value));
    } catch (error) {
      const panic = panicMessage();
      if (panic !== undefined) showFatal(`The simulation stopped: ${panic}`);
      this.setError(field, errorMessage(error));
    }
  }

  /** Applies one value; returns a message if the front end itself refuses it. */
  private set(key: FieldKey, value: number): string | null {
    const session = this.session();
    switch (key) {
      case 'g':
        if (!Number.isFinite(value)) return `|g| must be finite (got ${value})`;
        if (!(value >= 0)) return `|g| must be >= 0 (got ${value})`;
        session.gMagMps2 = value; // the loop applies it to the current direction
        return null;
      case 'c_a':
        session.pendulum.setDamping({ cA: value, cB: session.dampingB });
        session.dampingA = value;
        return null;
      case 'c_b':
        session.pendulum.setDamping({ cA: session.dampingA, cB: value });
        session.dampingB = value;
        return null;
      default:
        session.pendulum.setParams({ [key]: value });
        return null;
    }
  }

  private setError(field: Field, message: string | null): void {
    field.error.textContent = message ?? '';
    field.error.hidden = message === null;
    if (message === null) field.input.removeAttribute('aria-invalid');
    else field.input.setAttribute('aria-invalid', 'true');
  }
}
