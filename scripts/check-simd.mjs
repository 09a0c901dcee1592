// Proves the physics wasm builds are what their names say (scripts/build-wasm.sh): the SIMD
// build's ensemble code does its arithmetic in f64x2 lanes (wasm simd128, the 0xfd prefix ops)
// and the scalar build has no SIMD instruction at all. A build that only *declares* SIMD, or a
// scalar build that picked up +simd128, fails here.
//
// The modules are decoded by binaryen's wasm-dis (node_modules/.bin, the same binaryen as
// wasm-opt) with every feature enabled, printed as text, split into functions, and the functions reachable
// through direct calls from the ensemble's exports (MapRun.advance, ButterflyRun.advanceTo,
// ensembleSteps) are searched for f64x2 arithmetic.
// Usage: node scripts/check-simd.mjs [pkg-root]   (default crates/physics/pkg)
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

const root = process.argv[2] ?? 'crates/physics/pkg';
const ENSEMBLE_EXPORTS = ['maprun_advance', 'butterflyrun_advanceTo', 'ensembleSteps'];
/** The lane arithmetic the RK4 step must use in the SIMD build. */
const F64X2_ARITHMETIC = ['f64x2.add', 'f64x2.sub', 'f64x2.mul', 'f64x2.div'];
/** The SIMD build's ensemble code must have at least this many: one RK4 step alone has hundreds. */
const MIN_F64X2_ARITHMETIC = 50;
/** Any SIMD instruction's text starts with one of these (v128 type and all lane shapes). */
const SIMD_TEXT = /\b(v128|[if](8x16|16x8|32x4|64x2))\.[a-z_]/;

/** Code section size by the binary's own section headers (LEB128), to be sure there is code. */
function codeSectionBytes(bytes) {
  const leb = (offset) => {
    let value = 0;
    let shift = 0;
    for (;;) {
      const byte = bytes[offset++];
      if (byte === undefined) throw new Error('truncated LEB128');
      value += (byte & 0x7f) * 2 ** shift;
      shift += 7;
      if ((byte & 0x80) === 0) return { value, offset };
    }
  };
  if (bytes[0] !== 0 || bytes[1] !== 0x61 || bytes[2] !== 0x73 || bytes[3] !== 0x6d) throw new Error('not a wasm module');
  let offset = 8;
  while (offset < bytes.length) {
    const id = bytes[offset];
    const size = leb(offset + 1);
    if (id === 10) return size.value;
    offset = size.offset + size.value;
  }
  return 0;
}

/** The module as functions: name → { text, calls }, and export name → function name. */
function functions(path) {
  const wasmDis = join(import.meta.dirname, '..', 'node_modules', '.bin', 'wasm-dis');
  const text = execFileSync(wasmDis, ['--all-features', path], { encoding: 'utf8', maxBuffer: 1 << 28 });
  const funcs = new Map();
  const starts = [...text.matchAll(/^ \(func (\$\S+)/gm)];
  starts.forEach((match, k) => {
    const body = text.slice(match.index, starts[k + 1]?.index ?? text.length);
    const calls = new Set([...body.matchAll(/\(call (\$\S+)/g)].map((m) => m[1]));
    funcs.set(match[1], { body, calls });
  });
  const exports = new Map([...text.matchAll(/\(export "([^"]+)" \(func (\$\S+)\)\)/g)].map((m) => [m[1], m[2]]));
  return { funcs, exports, text };
}

function reachable(funcs, from) {
  const seen = new Set();
  const stack = [...from];
  while (stack.length > 0) {
    const name = stack.pop();
    if (seen.has(name) || !funcs.has(name)) continue;
    seen.add(name);
    for (const callee of funcs.get(name).calls) stack.push(callee);
  }
  return seen;
}

function check(build) {
  const path = join(root, build, 'twolinks_physics_bg.wasm');
  let bytes;
  try {
    bytes = new Uint8Array(readFileSync(path));
  } catch (error) {
    throw new Error(`${path} is missing (run bash scripts/build-wasm.sh ${build}): ${error.message}`, { cause: error });
  }
  if (codeSectionBytes(bytes) === 0) throw new Error(`${path} has no code section`);
  const { funcs, exports, text } = functions(path);
  // The exports keep the names wasm-bindgen gives them (class_method), as the glue reads them.
  const roots = ENSEMBLE_EXPORTS.map((name) => {
    const func = exports.get(name);
    if (func === undefined) throw new Error(`${path} does not export ${name}`);
    return func;
  });
  const ensembleCode = [...reachable(funcs, roots)].map((name) => funcs.get(name).body).join('\n');
  const count = (source, op) => source.split(`(${op}`).length - 1;
  const arithmetic = Object.fromEntries(F64X2_ARITHMETIC.map((op) => [op, count(ensembleCode, op)]));
  const total = Object.values(arithmetic).reduce((a, b) => a + b, 0);
  if (build === 'physics-simd') {
    if (total < MIN_F64X2_ARITHMETIC || arithmetic['f64x2.mul'] === 0 || arithmetic['f64x2.add'] === 0) {
      throw new Error(
        `${path}: the SIMD build's ensemble code has too little f64x2 arithmetic ` +
          `(${JSON.stringify(arithmetic)}; need f64x2.mul, f64x2.add and ${MIN_F64X2_ARITHMETIC} in all): ` +
          'was it built with -C target-feature=+simd128?',
      );
    }
    return `${build}: ${total} f64x2 arithmetic ops in the ensemble's code ${JSON.stringify(arithmetic)}`;
  }
  const simd = SIMD_TEXT.exec(text);
  if (simd !== null) {
    throw new Error(`${path}: the scalar build contains SIMD (${simd[0]}…): it must run where wasm SIMD is missing`);
  }
  return `${build}: no SIMD instruction`;
}

let failed = false;
for (const build of ['physics-simd', 'physics-scalar']) {
  try {
    console.log(`check-simd: ${check(build)}`);
  } catch (error) {
    console.error(`check-simd: ${error.message}`);
    failed = true;
  }
}
process.exit(failed ? 1 : 0);
