// A locale that Intl accepts. Some browsers report a language Intl refuses: WebKit run under
// LANG=C.UTF-8 gives navigator.language === 'C', and `new Intl.NumberFormat('C')` throws
// "RangeError: invalid language tag: C". Anything locale-dependent should ask here.

/** The fallback when the browser's language is not a valid BCP 47 tag. */
export const FALLBACK_LOCALE = 'en';

/** Whether Intl takes `tag` as a locale (a well-formed BCP 47 language tag). */
export function isValidLocale(tag: unknown): tag is string {
  if (typeof tag !== 'string' || tag === '') return false;
  try {
    return Intl.getCanonicalLocales(tag).length === 1;
  } catch {
    return false;
  }
}

/** `candidate` (navigator.language by default) canonicalised, or 'en' if Intl refuses it. */
// eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- lib.dom types navigator as always there; Node (the unit tests) before 21 has none.
export function safeLocale(candidate: unknown = globalThis.navigator?.language): string {
  if (!isValidLocale(candidate)) return FALLBACK_LOCALE;
  return Intl.getCanonicalLocales(candidate)[0] ?? FALLBACK_LOCALE;
}
