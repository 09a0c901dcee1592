// Loads the page's WebGPU wasm build in Node through the page's own loader (web/src/wasm/loader.ts),
// so the wrappers (constants, Pendulum, the map's grid) run as they do in the page: creating a
// simulation and reading Rust's constants need no GPU. The loader fetches the build's `.wasm` by
// its file URL, which Node's fetch does not serve: file URLs are read from disk here.
// Needs `bash scripts/build-wasm.sh webgpu` first (or the production build).
import { readFile } from 'node:fs/promises';
import { fileURLToPath } from 'node:url';
import { loadWasm } from '../../web/src/wasm/loader';

const networkFetch = globalThis.fetch;

function urlOf(input: RequestInfo | URL): URL {
  if (input instanceof URL) return input;
  return new URL(typeof input === 'string' ? input : input.url);
}

globalThis.fetch = async (input: RequestInfo | URL, init?: RequestInit): Promise<Response> => {
  const url = urlOf(input);
  if (url.protocol !== 'file:') return networkFetch(input, init);
  const path = fileURLToPath(url);
  const bytes = await readFile(path).catch((error: unknown) => {
    throw new Error(`${path} is missing (bash scripts/build-wasm.sh webgpu): ${String(error)}`);
  });
  return new Response(bytes, { headers: { 'content-type': 'application/wasm' } });
};

await loadWasm('webgpu');
