// The settings table (web/src/settings/schema.ts) and the link's hash (share.ts): each key read
// strictly, a refusal named by key with the preset's value kept, older keys renamed, and the
// constants checked one at a time and then together. What the page shows of a refusal (the
// notice, nothing injected): tests/e2e/share.spec.ts.
import { describe, expect, test } from 'vitest';
import './wasm';
import { formatHash, HASH_MAX_CHARS, readHash } from '../../web/src/settings/share';
import { parseSettings, seedSettings, settingKeys, settingsFromPreset, toRecord, type ParsedSettings } from '../../web/src/settings/schema';
import { presetById } from '../../web/src/presets';
import { constants } from '../../web/src/wasm/constants';

/** The hash's settings, failing the test when it was refused whole or empty. */
function parsed(hash: string): ParsedSettings {
  const result = readHash(hash);
  if (result === null || 'refused' in result) throw new Error(`${hash}: ${JSON.stringify(result)}`);
  return result;
}

/** The one problem reported for `key`, or undefined. */
function problemOf(result: ParsedSettings, key: string): string | undefined {
  return result.problems.find((problem) => problem.startsWith(`${key}:`));
}

describe('the table', () => {
  test('every key a link carries, in the order links write them', () => {
    expect(settingKeys()).toEqual([
      ...constants().paramKeys,
      'theta_a',
      'theta_b',
      'omega_a',
      'omega_b',
      'g',
      'c_a',
      'c_b',
      'preset',
      'rate',
      'invert',
      'mode',
      'icon.run',
      'butterfly.copies',
      'butterfly.epsilon',
      'map.size',
      'map.gravity',
      'map.quantity',
      'map.window',
      'energy.threshold',
      'energy.from',
      'energy.to',
      'energy.samples',
      'energy.duration',
      'section.energy',
      'section.orbits',
      'section.crossings',
    ]);
  });

  test('no two settings share a key, nor a key an older link used', () => {
    const keys = settingKeys();
    expect(new Set(keys).size).toBe(keys.length);
    for (const former of ['view', 'icon_run', 'copies', 'epsilon', 'map_size', 'map_gravity', 'map_window']) {
      expect(keys).not.toContain(former);
    }
  });

  test('the seed written: every key but the ones at their "none" (map size and window, the energy curve\'s threshold and range, the section\'s energy)', () => {
    const record = toRecord(seedSettings());
    const none = new Set(['map.size', 'map.window', 'energy.threshold', 'energy.from', 'energy.to', 'section.energy']);
    expect(Object.keys(record)).toEqual(settingKeys().filter((key) => !none.has(key)));
    expect(record).toMatchObject({ preset: 'seed', mode: 'live', invert: 0, rate: 1, 'map.gravity': 'follow' });
    expect(record['theta_a']).toBe(constants().seedState.thetaARad);
  });

  test('nothing given: the seed, nothing refused', () => {
    expect(parseSettings([])).toEqual({ settings: seedSettings(), problems: [] });
    expect(readHash('')).toBeNull();
    expect(readHash('#')).toBeNull();
  });

  test('a preset is the base the other keys are taken over', () => {
    const moon = presetById('moon');
    if (moon === undefined) throw new Error('no moon preset');
    const result = parsed('#preset=moon&m_b=0.13');
    expect(result.problems).toEqual([]);
    expect(result.settings).toEqual({ ...settingsFromPreset(moon), links: { ...moon.links, m_b: 0.13 } });
  });
});

describe('each key refused alone, by name, the preset’s value kept', () => {
  const cases: readonly [hash: string, key: string, why: RegExp][] = [
    ['rate=5', 'rate', /must be within 0\.1–2×/],
    ['rate=0.05', 'rate', /must be within/],
    ['g=Infinity', 'g', /not a number/],
    ['g=-1', 'g', /must be within 0–50/],
    ['omega_a=1e9', 'omega_a', /must be within -1000–1000/],
    ['theta_a=0x10', 'theta_a', /not a number/],
    ['theta_b=1e7', 'theta_b', /must be within/],
    ['theta_b=%201', 'theta_b', /not a number/],
    ['preset=pluto', 'preset', /not a known preset/],
    ['mode=%3Cb%3Eicon%3C%2Fb%3E', 'mode', /must be live, icon, butterfly, map/],
    ['icon.run=99', 'icon.run', /must be > 0 and at most/],
    ['icon.run=0', 'icon.run', /must be > 0/],
    ['m_b=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E', 'm_b', /not a number/],
    ['m_b=0', 'm_b', /m_b/],
    ['l_a=-1', 'l_a', /l_a/],
    ['c_a=-0.1', 'c_a', /c_a|damping/i],
    ['invert=yes', 'invert', /must be 0 or 1/],
    ['map.size=3', 'map.size', /must be a whole number from/],
    ['map.size=64.5', 'map.size', /not a whole number/],
    ['map.size=-64', 'map.size', /not a whole number/],
    ['map.gravity=sideways', 'map.gravity', /must be follow or hold/],
    ['map.quantity=chaos', 'map.quantity', /must be flip or lyapunov/],
    ['map.window=0,0', 'map.window', /three numbers/],
    ['map.window=0,0,0', 'map.window', /width must be > 0/],
    ['map.window=7,0,1', 'map.window', /centreA must be within/],
    ['map.window=0,x,1', 'map.window', /centreB: not a number/],
    ['butterfly.copies=0', 'butterfly.copies', /must be a whole number from 1 to/],
    ['butterfly.copies=1.5', 'butterfly.copies', /not a whole number/],
    ['butterfly.epsilon=0', 'butterfly.epsilon', /must be > 0/],
    ['butterfly.epsilon=NaN', 'butterfly.epsilon', /not a number/],
  ];
  test.each(cases)('#%s', (hash, key, why) => {
    const result = parsed(`#${hash}`);
    expect(result.problems).toHaveLength(1);
    expect(problemOf(result, key)).toMatch(why);
    expect(result.settings).toEqual(seedSettings());
  });

  test('an unknown key is named (made printable and short), the rest taken', () => {
    const result = parsed(`#zzz=1&${'<b>'.repeat(20)}=2&m_b=0.2`);
    expect(result.problems).toEqual(['zzz: unknown key, ignored', `${'?b?'.repeat(8)}…: unknown key, ignored`]);
    expect(result.settings.links.m_b).toBe(0.2);
  });

  test('a key given twice: the first kept', () => {
    const result = parsed('#rate=0.5&rate=2');
    expect(result.problems).toEqual(['rate: given twice, the first kept']);
    expect(result.settings.timeRate).toBe(0.5);
  });

  test('an older link’s view= is read as mode=', () => {
    const result = parsed('#view=icon');
    expect(result.problems).toEqual([]);
    expect(result.settings.mode).toBe('icon');
  });

  test('an older link’s mode keys without the mode’s name are read, and a refusal names the key as given', () => {
    const result = parsed('#mode=map&map_size=128&map_gravity=hold&map_window=0,0,1&copies=7&epsilon=1e-3&icon_run=2');
    expect(result.problems).toEqual([]);
    expect(result.settings).toMatchObject({
      mapSize: 128,
      mapGravity: 'hold',
      mapWindow: { centreA: 0, centreB: 0, widthRad: 1 },
      butterflyCopies: 7,
      butterflyEpsilonRad: 1e-3,
      iconRunSecs: 2,
    });
    expect(parsed('#map_size=9').problems).toEqual(['map_size: must be a whole number from 16 to 2048 (got 9)']);
    expect(parsed('#map_size=64&map.size=128').problems).toEqual(['map.size: given twice, the first kept']);
    expect(toRecord(parsed('#copies=7').settings)).toMatchObject({ 'butterfly.copies': 7 });
  });

  test('an over-long hash is refused whole, in words', () => {
    const result = readHash(`#l_a=0.3&${'x'.repeat(HASH_MAX_CHARS)}`);
    expect(result).toEqual({ refused: expect.stringMatching(/too long \(\d+ > 2000 characters\)/) as unknown });
  });

  test('the hostile hash of the page test: every bad key named, the defaults used', () => {
    const result = parsed('#m_b=<img src=x onerror=alert(1)>&l_a=-1&zzz=1');
    expect(result.problems.map((problem) => problem.split(':')[0])).toEqual(['zzz', 'm_b', 'l_a']);
    expect(result.settings).toEqual(seedSettings());
  });
});

describe('values the table takes', () => {
  test('strict decimals, JSON numbers and whole numbers', () => {
    const result = parseSettings([
      ['rate', '1.5'],
      ['theta_a', '-2.5e-1'],
      ['omega_b', 3],
      ['g', '.5'],
      ['invert', true],
      ['map.size', '128'],
      ['map.window', '0.5,-0.25,0.125'],
      ['map.gravity', 'hold'],
      ['butterfly.copies', 200],
      ['butterfly.epsilon', '1e-9'],
      ['mode', 'map'],
    ]);
    expect(result.problems).toEqual([]);
    expect(result.settings).toMatchObject({
      timeRate: 1.5,
      thetaARad: -0.25,
      omegaBRadps: 3,
      gMagMps2: 0.5,
      invertAxes: true,
      mapSize: 128,
      mapWindow: { centreA: 0.5, centreB: -0.25, widthRad: 0.125 },
      mapGravity: 'hold',
      butterflyCopies: 200,
      butterflyEpsilonRad: 1e-9,
      mode: 'map',
    });
  });

  test('constants each valid alone but not together: the preset’s constants, the view settings kept', () => {
    // I_b = 0 is fine with the seed's x_b, x_b = 0 with the seed's I_b; both at once leave
    // link B no inertia about p.
    const result = parsed('#I_b=0&x_b=0&rate=0.5&mode=icon');
    expect(result.problems).toHaveLength(1);
    expect(result.problems[0]).toMatch(/^model constants and state together: .*; the preset's used$/);
    expect(result.settings).toEqual({ ...seedSettings(), timeRate: 0.5, mode: 'icon' });
  });

  test('a written link reads back to the same settings', () => {
    const settings = { ...seedSettings(), timeRate: 0.3, mode: 'butterfly' as const, mapSize: 64, thetaBRad: -1e-7 };
    const hash = formatHash(settings);
    expect(hash.length).toBeLessThan(HASH_MAX_CHARS);
    expect(parsed(hash)).toEqual({ settings, problems: [] });
  });
});
