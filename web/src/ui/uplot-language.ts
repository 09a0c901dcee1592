// Evaluated just before uPlot (see ./uplot.ts): uPlot builds `new Intl.NumberFormat(navigator.language)`
// when its module is evaluated, which throws "RangeError: invalid language tag: C" where the
// browser's language is not a valid tag (WebKit under LANG=C.UTF-8). For that moment only, an
// own `navigator.language` gives the safe locale instead; `restoreLanguage` removes it again.
import { isValidLocale, safeLocale } from '../locale';

let patched = false;

if (typeof navigator !== 'undefined') {
  const language: unknown = navigator.language;
  if (!isValidLocale(language) && !Object.prototype.hasOwnProperty.call(navigator, 'language')) {
    const safe = safeLocale(language);
    try {
      Object.defineProperty(navigator, 'language', { configurable: true, get: () => safe });
      patched = true;
    } catch {
      patched = false;
    }
  }
}

/** Takes the temporary `navigator.language` away (called once uPlot's module has run). */
export function restoreLanguage(): void {
  if (!patched) return;
  patched = false;
  delete (navigator as unknown as Record<string, unknown>)['language'];
}
