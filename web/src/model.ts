// The model constants as the front end sees them, and a checked read of `Simulation.params()`.

export const PARAM_KEYS = ['l_a', 'l_b', 'm_a', 'm_b', 'I_a', 'I_b', 'x_a', 'x_b', 'x_p'] as const;
export type ParamKey = (typeof PARAM_KEYS)[number];

/** The boundary's params object: SI units, gravity in physics axes (y up). */
export type ParamsObject = Record<ParamKey | 'g_x' | 'g_y', number>;

/** Link constants only (gravity is steered separately). */
export type LinkParams = Record<ParamKey, number>;

/** The seed notebook's constants. */
export const SEED_LINKS: Readonly<LinkParams> = Object.freeze({
  l_a: 0.2,
  l_b: 0.15,
  m_a: 0.1,
  m_b: 0.1,
  I_a: 5e-6,
  I_b: 5e-6,
  x_a: 0.1,
  x_b: 0.075,
  x_p: 0.2,
});

/** Narrows whatever `params()` returns (a plain object from wasm) to link constants. */
export function readLinkParams(value: unknown): LinkParams {
  if (typeof value !== 'object' || value === null) {
    throw new Error(`params() returned ${typeof value}, not an object`);
  }
  const record = value as Record<string, unknown>;
  const out: Partial<LinkParams> = {};
  for (const key of PARAM_KEYS) {
    const field = record[key];
    if (typeof field !== 'number') throw new Error(`params().${key} is not a number`);
    out[key] = field;
  }
  return out as LinkParams;
}

/** The message of anything thrown (wasm-bindgen throws `Error`s; be lenient with strings). */
export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message;
  if (typeof error === 'string') return error;
  return String(error);
}
