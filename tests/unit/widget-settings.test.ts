// The notebook widget's settings: Python checks `mode_settings` against a copy of the widget's
// settings table (python/twolinks/mode_settings.json), and that copy must say what the page's
// own entries accept. Each key's bounds are taken, and just past them refused, by its entry;
// the JSON is the table as web/src/widget/settings-table.ts builds it from Rust's constants.
// TWOLINKS_WRITE_WIDGET_SETTINGS=1 writes the JSON anew.
import { readFileSync, writeFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import './wasm';
import { modeSettings } from '../../web/src/modes/registry';
import { widgetSettingEntries } from '../../web/src/widget/modes';
import { widgetSettingsTable, type SettingRule } from '../../web/src/widget/settings-table';

const JSON_PATH = new URL('../../python/twolinks/mode_settings.json', import.meta.url);

/** Values the rule takes and values it refuses, for the page's entry to judge alike. */
function probes(rule: SettingRule): { taken: unknown[]; refused: unknown[] } {
  switch (rule.kind) {
    case 'whole':
      return { taken: [rule.min, rule.max], refused: [rule.min - 1, rule.max + 1, rule.min + 0.5, 'many', true] };
    case 'number':
      return { taken: [rule.max, rule.max / 1e6], refused: [rule.above, rule.max * 1.0001, Number.NaN, 'small', true] };
    case 'choice':
      return { taken: [...rule.choices], refused: ['', `${rule.choices[0] ?? ''}!`, 1] };
    case 'window':
      return {
        taken: [`0,0,${rule.width_max_rad}`, `${rule.centre_max_rad},${-rule.centre_max_rad},0.001`],
        refused: [`0,0,0`, `0,0,${rule.width_max_rad * 1.0001}`, `${rule.centre_max_rad * 1.0001},0,1`, '0,0', 'a,b,c', 3],
      };
  }
}

describe("the widget's settings table", () => {
  const table = widgetSettingsTable();

  test('has every key of the modes the widget shows, in the order links write them', () => {
    expect(Object.keys(table)).toEqual(widgetSettingEntries().map((entry) => entry.key));
    expect(Object.keys(table)).toEqual(expect.arrayContaining(['butterfly.copies', 'butterfly.epsilon', 'map.size', 'map.quantity']));
  });

  test.each(Object.entries(table))('%s: its rule takes what the page takes, and refuses what it refuses', (key, row) => {
    const entry = widgetSettingEntries().find((candidate) => candidate.key === key);
    if (entry === undefined) throw new Error(`no entry ${key}`);
    const { taken, refused } = probes(row.rule);
    for (const value of taken) expect(entry.read(value, modeSettings(), modeSettings()), `${key} = ${String(value)}`).toBeNull();
    for (const value of refused) expect(entry.read(value, modeSettings(), modeSettings()), `${key} = ${String(value)}`).not.toBeNull();
  });

  test("Python's copy is this table", () => {
    const written = `${JSON.stringify(table, null, 2)}\n`;
    if (process.env['TWOLINKS_WRITE_WIDGET_SETTINGS'] === '1') writeFileSync(JSON_PATH, written);
    expect(readFileSync(JSON_PATH, 'utf8'), 'TWOLINKS_WRITE_WIDGET_SETTINGS=1 npx vitest run tests/unit/widget-settings.test.ts').toBe(
      written,
    );
  });
});
