// The words of anything thrown.

/** The message of anything thrown (wasm-bindgen throws `Error`s; be lenient with strings). */
export function errorMessage(error: unknown): string {
  if (error instanceof Error) return error.message;
  if (typeof error === 'string') return error;
  return String(error);
}
