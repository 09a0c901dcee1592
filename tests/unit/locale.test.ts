// The locale helper (web/src/locale.ts): a tag Intl refuses (WebKit under LANG=C.UTF-8 reports
// 'C') falls back to 'en'. The page that starts under such a language: tests/e2e/locale.spec.ts.
import { expect, test } from 'vitest';
import { FALLBACK_LOCALE, isValidLocale, safeLocale } from '../../web/src/locale';

test('safeLocale: a valid tag is kept (canonical), anything else is "en"', () => {
  expect(FALLBACK_LOCALE).toBe('en');
  expect(safeLocale('de-DE')).toBe('de-DE');
  expect(safeLocale('en-us')).toBe('en-US');
  expect(safeLocale('C')).toBe('en');
  expect(safeLocale('C.UTF-8')).toBe('en');
  expect(safeLocale('')).toBe('en');
  expect(safeLocale(null)).toBe('en');
  expect(safeLocale(42)).toBe('en');
  expect(isValidLocale('C')).toBe(false);
  expect(isValidLocale('fr')).toBe(true);
  expect(() => new Intl.NumberFormat(safeLocale('C')).format(1.5)).not.toThrow();
});
