// Typed element lookup: a missing element is a bug in index.html, reported by id.

export function byId<T extends HTMLElement>(id: string, type: new () => T): T {
  const element = document.getElementById(id);
  if (!(element instanceof type)) throw new Error(`index.html: #${id} is missing or not a ${type.name}`);
  return element;
}

/** Sets text only when it changed (avoids needless layout work every frame). */
export function setText(element: HTMLElement, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}

/** A number field's value: NaN for empty or not a number (refused by name downstream). */
export function fieldNumber(input: HTMLInputElement): number {
  const text = input.value.trim();
  return text === '' ? Number.NaN : Number(text);
}
