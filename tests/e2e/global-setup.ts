// The suite tests the production build: fail at once, in words, if there is none, and warn
// when it looks older than its sources (`npm run build` rebuilds dist/ from web/ and the wasm).
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';

const root = join(import.meta.dirname, '..', '..');

/** The newest modification time under `path`, skipping folders named in `skip`. */
function newestMtimeMs(path: string, skip: readonly string[] = []): number {
  if (!existsSync(path)) return 0;
  const stat = statSync(path);
  if (!stat.isDirectory()) return stat.mtimeMs;
  const names = readdirSync(path).filter((name) => !skip.includes(name));
  return Math.max(0, ...names.map((name) => newestMtimeMs(join(path, name), skip)));
}

export default function globalSetup(): void {
  const index = join(root, 'dist', 'index.html');
  if (!existsSync(index)) {
    throw new Error('dist/index.html is missing: run `npm run build` (after `bash scripts/build-wasm.sh`) first.');
  }
  const built = statSync(index).mtimeMs;
  const sources = Math.max(
    newestMtimeMs(join(root, 'web', 'index.html')),
    newestMtimeMs(join(root, 'web', 'src'), ['bench']), // the benchmark page is not under test
    newestMtimeMs(join(root, 'crates', 'wasm', 'pkg', 'twolinks_wasm_bg.wasm')),
  );
  if (sources > built) {
    console.warn('warning: dist/ is older than web/ or the wasm package; `npm run build` to test the current code.');
  }
}
