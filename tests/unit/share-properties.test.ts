// Properties of the link's hash (web/src/settings/share.ts over schema.ts), over random and
// hostile input: reading never throws, never yields a value outside its range, and a written link
// reads back to exactly the settings it was written from.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import './wasm';
import { formatHash, readHash } from '../../web/src/settings/share';
import {
  G_MAG_MAX_MPS2,
  MAP_CENTRE_MAX_RAD,
  OMEGA_MAX_RADPS,
  SHAREABLE_MODES,
  THETA_MAX_RAD,
  TIME_RATE_MAX,
  TIME_RATE_MIN,
  settingKeys,
  settingsFromPreset,
  type Settings,
} from '../../web/src/settings/schema';
import { presets } from '../../web/src/presets';
import { constants } from '../../web/src/wasm/constants';
import { MAP_GRAVITY_MODES } from '../../web/src/wasm/map-grid';
import { Pendulum } from '../../web/src/wasm/pendulum';

/** Property runs: enough to meet the edges, few enough for `npm test` to stay quick. */
const RUNS = 300;

/** Why `settings` breaks a range the table promises, or null. */
function outOfRange(settings: Settings): string | null {
  const c = constants();
  const within = (value: number, min: number, max: number): boolean => value >= min && value <= max;
  const checks: [string, boolean][] = [
    ['timeRate', within(settings.timeRate, TIME_RATE_MIN, TIME_RATE_MAX)],
    ['gMagMps2', within(settings.gMagMps2, 0, G_MAG_MAX_MPS2)],
    ['thetaARad', within(settings.thetaARad, -THETA_MAX_RAD, THETA_MAX_RAD)],
    ['thetaBRad', within(settings.thetaBRad, -THETA_MAX_RAD, THETA_MAX_RAD)],
    ['omegaARadps', within(settings.omegaARadps, -OMEGA_MAX_RADPS, OMEGA_MAX_RADPS)],
    ['omegaBRadps', within(settings.omegaBRadps, -OMEGA_MAX_RADPS, OMEGA_MAX_RADPS)],
    ['dampingA', Number.isFinite(settings.dampingA) && settings.dampingA >= 0],
    ['dampingB', Number.isFinite(settings.dampingB) && settings.dampingB >= 0],
    ['mode', SHAREABLE_MODES.includes(settings.mode)],
    ['mapGravity', MAP_GRAVITY_MODES.includes(settings.mapGravity)],
    ['iconRunSecs', settings.iconRunSecs > 0 && settings.iconRunSecs <= c.iconRunMaxSecs],
    [
      'mapSize',
      settings.mapSize === null || (Number.isInteger(settings.mapSize) && within(settings.mapSize, c.map.sizeMin, c.map.sizeMax)),
    ],
    [
      'mapWindow',
      settings.mapWindow === null ||
        (Math.abs(settings.mapWindow.centreA) <= MAP_CENTRE_MAX_RAD &&
          Math.abs(settings.mapWindow.centreB) <= MAP_CENTRE_MAX_RAD &&
          settings.mapWindow.widthRad > 0 &&
          settings.mapWindow.widthRad <= 2 * Math.PI),
    ],
    ['butterflyCopies', Number.isInteger(settings.butterflyCopies) && within(settings.butterflyCopies, 1, c.butterfly.copiesMaxGpu)],
    ['butterflyEpsilonRad', settings.butterflyEpsilonRad > 0 && settings.butterflyEpsilonRad <= c.butterfly.epsilonMaxRad],
    ['presetId', presets().some((preset) => preset.id === settings.presetId)],
    ['invertAxes', typeof settings.invertAxes === 'boolean'],
  ];
  const broken = checks.filter(([, ok]) => !ok).map(([name]) => name);
  if (broken.length > 0) return broken.join(', ');
  // The links and the start together make a pendulum the simulation accepts.
  let pendulum: Pendulum | undefined;
  try {
    pendulum = new Pendulum({ ...settings.links }, settings);
    pendulum.setDamping({ cA: settings.dampingA, cB: settings.dampingB });
    return null;
  } catch (error) {
    return `the pendulum: ${String(error)}`;
  } finally {
    pendulum?.free();
  }
}

/** Reads `hash` and checks the outcome: no throw, every value in range. */
function readsSafely(hash: string): void {
  const result = readHash(hash);
  if (result === null || 'refused' in result) return;
  expect(outOfRange(result.settings), hash).toBeNull();
  for (const problem of result.problems) expect(typeof problem).toBe('string');
}

/** Values an attacker or a broken link might put after a key. */
const hostileValue = fc.oneof(
  fc.string(),
  fc.string({ unit: 'grapheme' }),
  fc.double().map(String),
  fc.integer().map(String),
  fc.constantFrom(
    'Infinity',
    '-Infinity',
    'NaN',
    '1e400',
    '-1e400',
    '0x10',
    '0b1',
    '1_000',
    ' 1',
    '1 ',
    '',
    '-0',
    '1e-400',
    '<script>alert(1)</script>',
    '%00',
    '%F0%9F%98%80',
    '__proto__',
    'constructor',
    '9'.repeat(41),
    '1,2,3',
    '0,0,6.2831853071795',
    'follow',
    'hold',
    'map',
    'seed',
  ),
);

/** Keys the table knows, some it does not, and ones that poke at objects. */
const hostileKey = fc.oneof(
  fc.constantFrom(...settingKeys(), 'view', '__proto__', 'constructor', 'toString', 'hasOwnProperty'),
  fc.string(),
);

describe('reading a hash never throws and never leaves a range', () => {
  test('any string at all', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 300 }), (text) => {
        readsSafely(text);
        readsSafely(`#${text}`);
      }),
      { numRuns: RUNS },
    );
  });

  test('key=value pairs of known and unknown keys with hostile values', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(hostileKey, hostileValue), { maxLength: 30 }), (pairs) => {
        const query = new URLSearchParams();
        for (const [key, value] of pairs) query.append(key, value);
        readsSafely(`#${query.toString()}`);
        // …and written raw, unescaped, as a hand-edited link would be.
        readsSafely(`#${pairs.map(([key, value]) => `${key}=${value}`).join('&')}`);
      }),
      { numRuns: RUNS },
    );
  });
});

/** A finite double in [min, max], never −0 (a link writes it as "0"). */
const between = (min: number, max: number): fc.Arbitrary<number> =>
  fc.double({ min, max, noNaN: true }).map((value) => (Object.is(value, -0) ? 0 : value));

/** Any settings the page could hold: a preset, then every other setting anywhere in its range. */
function anySettings(): fc.Arbitrary<Settings> {
  const c = constants();
  const positive = (max: number): fc.Arbitrary<number> => between(Number.MIN_VALUE, max);
  return fc
    .record({
      preset: fc.constantFrom(...presets()),
      // Scaling every link constant by a positive factor keeps the links valid.
      scale: between(0.25, 4),
      timeRate: between(TIME_RATE_MIN, TIME_RATE_MAX),
      gMagMps2: between(0, G_MAG_MAX_MPS2),
      thetaARad: between(-THETA_MAX_RAD, THETA_MAX_RAD),
      thetaBRad: between(-THETA_MAX_RAD, THETA_MAX_RAD),
      omegaARadps: between(-OMEGA_MAX_RADPS, OMEGA_MAX_RADPS),
      omegaBRadps: between(-OMEGA_MAX_RADPS, OMEGA_MAX_RADPS),
      dampingA: between(0, 1),
      dampingB: between(0, 1),
      invertAxes: fc.boolean(),
      mode: fc.constantFrom(...SHAREABLE_MODES),
      iconRunSecs: positive(c.iconRunMaxSecs),
      mapSize: fc.option(fc.integer({ min: c.map.sizeMin, max: c.map.sizeMax })),
      mapGravity: fc.constantFrom(...MAP_GRAVITY_MODES),
      mapWindow: fc.option(
        fc.record({
          centreA: between(-MAP_CENTRE_MAX_RAD, MAP_CENTRE_MAX_RAD),
          centreB: between(-MAP_CENTRE_MAX_RAD, MAP_CENTRE_MAX_RAD),
          widthRad: positive(2 * Math.PI),
        }),
      ),
      butterflyCopies: fc.integer({ min: 1, max: c.butterfly.copiesMaxGpu }),
      butterflyEpsilonRad: positive(c.butterfly.epsilonMaxRad),
    })
    .map(({ preset, scale, ...rest }) => {
      const base = settingsFromPreset(preset);
      const links = Object.fromEntries(Object.entries(base.links).map(([key, value]) => [key, value * scale])) as Settings['links'];
      return { ...base, ...rest, links };
    });
}

test('a written link reads back to the same settings, with nothing refused', () => {
  fc.assert(
    fc.property(anySettings(), (settings) => {
      const hash = formatHash(settings);
      expect(readHash(hash)).toEqual({ settings, problems: [] });
    }),
    { numRuns: RUNS },
  );
});
