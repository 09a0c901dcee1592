// Tick values, one algorithm for each kind of axis: the plots' (round numbers, about `count` of
// them) and the chaos map's angle axes (round degrees). `twolinks map` draws its axes with the
// same rule (crates/colour ticks.rs); tests/fixtures/ticks.json holds the cases both test.

/**
 * Ticks at round numbers (1, 2, 2.5 or 5 times a power of ten) from `lo` to `hi`: the finest
 * such step that puts at most `count` + 1 steps between them (so at most `count` + 2 ticks, and
 * at least 2 when `count` is 4 or more: the step chosen is under twice `(hi − lo) / (count + 1)`).
 */
export function niceTicks(lo: number, hi: number, count: number): number[] {
  if (!(Number.isFinite(lo) && Number.isFinite(hi)) || hi <= lo || count < 1) return [];
  const power = 10 ** Math.floor(Math.log10((hi - lo) / count));
  const step = ([1, 2, 2.5, 5, 10].find((m) => (hi - lo) / (m * power) <= count + 1) ?? 10) * power;
  return stepsWithin(lo, hi, step);
}

/** How many degree ticks an angle axis aims for. */
const ANGLE_AXIS_TICKS = 5;
const DEG = Math.PI / 180;

/**
 * About five round degree values within [minRad, maxRad]: steps of 1, 2 or 5 times a power of
 * ten, the first at least a quarter of the span, and 90° for a span of more than 240° up to
 * the whole circle, as a reader of angles expects.
 */
export function degreeTicks(minRad: number, maxRad: number): number[] {
  const lo = minRad / DEG;
  const hi = maxRad / DEG;
  if (!(Number.isFinite(lo) && Number.isFinite(hi)) || hi <= lo) return [];
  const raw = (hi - lo) / (ANGLE_AXIS_TICKS - 1);
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((candidate) => candidate >= raw) ?? 10 * power;
  return stepsWithin(lo, hi, raw > 60 && raw <= 90 ? 90 : step);
}

/** A degree tick's label: at most four significant digits, no trailing zeros, negative with a
 * minus sign, not a hyphen (`twolinks map`'s number_label gives the same for the ticks above). */
export function degreeLabel(degrees: number): string {
  const rounded = Math.abs(degrees) < 1e-9 ? 0 : degrees;
  const text = Number.isInteger(rounded)
    ? String(rounded)
    : rounded
        .toPrecision(4)
        .replace(/(\.\d*?)0+$/, '$1')
        .replace(/\.$/, '');
  return text.replace('-', '−');
}

/** The multiples of `step` from `lo` to `hi` (their ends within rounding of a step count),
 * each rounded to the step's decimals, never −0. */
function stepsWithin(lo: number, hi: number, step: number): number[] {
  // −3 × 0.1 is −0.30000000000000004; `+ 0` turns −0, which would print as "-0", into 0.
  const decimals = Math.min(20, Math.max(0, 1 - Math.floor(Math.log10(step))));
  const ticks: number[] = [];
  for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k++) ticks.push(Number((k * step).toFixed(decimals)) + 0);
  return ticks;
}
