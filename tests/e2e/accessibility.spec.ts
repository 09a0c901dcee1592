// Accessibility: axe-core (WCAG 2.x A and AA rules and its best practices) over the page in each
// mode (live, icon, butterfly, map, energy, section; switched with the page's own keys I, B, M, E and S) on a desktop
// and on a phone. A violation of moderate, serious or critical impact fails the test; minor
// ones are listed on it. The canvas keeps drawing while axe reads the document.
import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import type { ModeName } from '../../web/src/test-api';
import { expect, poll, test, type TwoLinks } from './fixtures';

const VIEWPORTS = {
  desktop: { width: 1280, height: 720 },
  phone: { width: 390, height: 844 },
} as const;

/** The key that shows each mode (from live); live is where the page opens. */
const MODE_KEYS: Readonly<Record<ModeName, string | null>> = { live: null, icon: 'i', butterfly: 'b', map: 'm', energy: 'e', section: 's' };

/** Impacts a violation of which fails the test (axe's scale: minor, moderate, serious, critical). */
const FAILING_IMPACTS: ReadonlySet<string> = new Set(['moderate', 'serious', 'critical']);

async function showMode(app: TwoLinks, page: Page, mode: ModeName): Promise<void> {
  const key = MODE_KEYS[mode];
  if (key !== null) {
    await app.blur();
    await page.keyboard.press(key);
  }
  await poll(() => page.evaluate(() => window.twolinks.mode)).toBe(mode);
  if (mode === 'butterfly' || mode === 'map' || mode === 'section')
    await poll(() => page.evaluate(() => window.twolinks.pendulums() !== null)).toBe(true);
  await app.waitFrames(2);
}

for (const [device, viewport] of Object.entries(VIEWPORTS)) {
  test.describe(`on a ${device} (${viewport.width} × ${viewport.height})`, () => {
    test.use({ viewport });

    for (const mode of Object.keys(MODE_KEYS) as ModeName[]) {
      test(`${mode}: no axe violation above minor`, async ({ app, page }) => {
        await showMode(app, page, mode);
        const results = await new AxeBuilder({ page })
          .withTags(['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa', 'best-practice'])
          .analyze();
        const summary = (v: (typeof results.violations)[number]): string =>
          `${v.impact ?? 'unknown'} ${v.id} (${v.help}): ${v.nodes.map((node) => node.target.join(' ')).join(', ')}`;
        const minor = results.violations.filter((v) => !FAILING_IMPACTS.has(v.impact ?? ''));
        if (minor.length > 0) test.info().annotations.push({ type: 'minor axe findings', description: minor.map(summary).join('\n') });
        expect(results.violations.filter((v) => FAILING_IMPACTS.has(v.impact ?? '')).map(summary)).toEqual([]);
      });
    }
  });
}
