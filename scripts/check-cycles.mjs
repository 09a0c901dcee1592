// Import cycles among the page's modules (web/src/**/*.ts): static, type-only and dynamic
// imports alike, since each is a dependency one module has on another. Prints every cycle
// found (as a chain of files) and exits 1 if there is one. Usage: node scripts/check-cycles.mjs
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

const root = resolve(process.argv[2] ?? 'web/src');
const files = [];
(function walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (path.endsWith('.ts')) files.push(path);
  }
})(root);

/** `import … from '…'`, `export … from '…'`, `import '…'` and `import('…')`. */
const IMPORT = /(?:import|export)\s+(?:type\s+)?(?:[^'"]*?\sfrom\s+)?['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g;
const isFile = (path) => existsSync(path) && statSync(path).isFile();
const graph = new Map();
for (const file of files) {
  const deps = new Set();
  for (const match of readFileSync(file, 'utf8').matchAll(IMPORT)) {
    const spec = match[1] ?? match[2] ?? '';
    if (!spec.startsWith('.')) continue;
    const base = resolve(dirname(file), spec);
    const found = [base, `${base}.ts`, join(base, 'index.ts')].find((path) => path.endsWith('.ts') && isFile(path));
    if (found !== undefined) deps.add(found);
  }
  graph.set(file, [...deps]);
}

const OPEN = 1;
const DONE = 2;
const state = new Map();
const stack = [];
const cycles = [];
function visit(file) {
  state.set(file, OPEN);
  stack.push(file);
  for (const dep of graph.get(file) ?? []) {
    if (state.get(dep) === OPEN) cycles.push([...stack.slice(stack.indexOf(dep)), dep].map((p) => relative(root, p)).join(' → '));
    else if (state.get(dep) === undefined) visit(dep);
  }
  stack.pop();
  state.set(file, DONE);
}
for (const file of files) if (state.get(file) === undefined) visit(file);

if (cycles.length > 0) {
  console.error(`import cycles in ${relative(process.cwd(), root) || '.'}:\n${cycles.join('\n')}`);
  process.exit(1);
}
console.log(`no import cycles among ${files.length} modules`);
