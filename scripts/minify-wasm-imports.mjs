// Shortens the names a wasm-bindgen build imports and exports, in the .wasm and in its JS glue together.
// wasm-bindgen names each import after the JS it calls plus a 16-hex-digit hash
// (`__wbg_createRenderPipeline_0f1e…`) and the glue repeats each name as a key of its import
// object: the hashes do not compress, and in the WebGPU build (323 imports) they were ~5 KB of
// the gzipped .wasm and as much of the gzipped glue. Each import becomes a one- or two-letter
// name and the module `./<crate>_bg.js` becomes `w`, in both files. The exports the glue reads
// as `wasm.<name>` (`renderer_drawGpuButterfly`, `__wbindgen_add_to_stack_pointer` 76 times)
// become `$a`, `$b`…, except `memory`; the generated .d.ts's `InitOutput` keeps the long names
// (nothing here reads it). Nothing else changes (the other sections are copied byte for byte).
// Any surprise in the glue's shape fails the build.
// Usage: node scripts/minify-wasm-imports.mjs <pkg>/<crate>_bg.wasm <pkg>/<crate>.js
import { readFileSync, writeFileSync } from 'node:fs';

const [wasmPath, jsPath] = process.argv.slice(2);
if (wasmPath === undefined || jsPath === undefined) {
  console.error('usage: minify-wasm-imports.mjs <file>_bg.wasm <file>.js');
  process.exit(2);
}
const fail = (message) => {
  console.error(`minify-wasm-imports: ${jsPath}: ${message}`);
  process.exit(1);
};

const wasm = readFileSync(wasmPath);
let js = readFileSync(jsPath, 'utf8');

function readU32(bytes, at) {
  let value = 0;
  let shift = 0;
  for (;;) {
    const byte = bytes[at++];
    value += (byte & 0x7f) * 2 ** shift;
    shift += 7;
    if (byte < 0x80) return [value, at];
  }
}
function u32(value) {
  const out = [];
  do {
    let byte = value & 0x7f;
    value = Math.floor(value / 128);
    if (value > 0) byte |= 0x80;
    out.push(byte);
  } while (value > 0);
  return Buffer.from(out);
}
const utf8 = (text) => Buffer.concat([u32(Buffer.byteLength(text)), Buffer.from(text)]);
function readName(bytes, at) {
  const [length, start] = readU32(bytes, at);
  return [bytes.toString('utf8', start, start + length), start + length];
}
/** Skips an import's descriptor (function, table, memory, global or tag). */
function skipDescriptor(bytes, at) {
  const kind = bytes[at++];
  const limits = (p) => {
    const [flags, q] = readU32(bytes, p);
    let [, r] = readU32(bytes, q);
    if (flags & 1) [, r] = readU32(bytes, r);
    return r;
  };
  switch (kind) {
    case 0:
      return readU32(bytes, at)[1];
    case 1:
      return limits(at + 1);
    case 2:
      return limits(at);
    case 3:
      return at + 2;
    case 4:
      return readU32(bytes, at + 1)[1];
    default:
      return fail(`unknown import kind ${kind}`);
  }
}

/** Short names that are valid JS identifiers: a…Z, then two characters (aa…Z$). */
function shortName(index) {
  const first = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ';
  const rest = `${first}0123456789_$`;
  if (index < first.length) return first[index];
  const i = index - first.length;
  if (i >= first.length * rest.length) return fail('too many imports for two-character names');
  return first[Math.floor(i / rest.length)] + rest[i % rest.length];
}

const MODULE = 'w';
/** Exports keep these names: `memory` is the one an importer of the glue may read itself. */
const KEEP_EXPORTS = new Set(['memory']);
const wordEnd = '(?![A-Za-z0-9_$])';
const escape = (name) => name.replaceAll('$', '\\$');
let exportsRenamed = 0;
/** Long name → short, written beside the .wasm as <crate>_exports.json (scripts/check-simd.mjs). */
const exportNames = {};

/**
 * The export section (`start`..`end`, its body) with each export the glue reads only as
 * `wasm.<name>` renamed short, there and in the glue; an export the glue names in any other way
 * fails the build, one it never names keeps its name.
 */
function renameExports(start, end) {
  const [count, first] = readU32(wasm, start);
  const entries = [u32(count)];
  const names = [];
  let p = first;
  for (let i = 0; i < count; i++) {
    let name;
    [name, p] = readName(wasm, p);
    const descriptorStart = p;
    [, p] = readU32(wasm, p + 1); // kind byte, then the index
    names.push(name);
    entries.push(null, wasm.subarray(descriptorStart, p));
  }
  if (p !== end) fail('the export section did not parse to its end');
  let next = 0;
  names.forEach((name, i) => {
    let out = name;
    // As a property or a string anywhere (`x.name`, `'name'`): a function of the glue may
    // share an export's name (`export function constants`), a read of it may not.
    const uses = (js.match(new RegExp(`(?<=[.'"])${escape(name)}${wordEnd}`, 'g')) ?? []).length;
    const reads = new RegExp(`(?<![A-Za-z0-9_$.])wasm\\.${escape(name)}${wordEnd}`, 'g');
    const readCount = (js.match(reads) ?? []).length;
    if (!KEEP_EXPORTS.has(name) && uses > 0) {
      if (readCount !== uses) fail(`export ${name} is named ${uses - readCount} times other than as wasm.${name}`);
      let short;
      do short = `$${shortName(next++)}`;
      while (names.includes(short) || js.includes(`wasm.${short}`));
      js = js.replace(reads, () => `wasm.${short}`);
      out = short;
      exportNames[name] = short;
      exportsRenamed++;
    }
    entries[1 + 2 * i] = utf8(out);
  });
  const body = Buffer.concat(entries);
  return Buffer.concat([Buffer.from([7]), u32(body.length), body]);
}
if (wasm.readUInt32LE(0) !== 0x6d736100) fail(`${wasmPath} is not a wasm module`);
const parts = [wasm.subarray(0, 8)];
let at = 8;
let renamed = 0;
while (at < wasm.length) {
  const id = wasm[at];
  const [size, start] = readU32(wasm, at + 1);
  const end = start + size;
  if (id === 7) {
    parts.push(renameExports(start, end));
    at = end;
    continue;
  }
  if (id !== 2) {
    parts.push(wasm.subarray(at, end));
    at = end;
    continue;
  }
  const [count, first] = readU32(wasm, start);
  const entries = [u32(count)];
  let p = first;
  let moduleName = null;
  for (let i = 0; i < count; i++) {
    let module;
    let name;
    [module, p] = readName(wasm, p);
    [name, p] = readName(wasm, p);
    const descriptorStart = p;
    p = skipDescriptor(wasm, p);
    if (moduleName !== null && module !== moduleName) fail(`imports from two modules (${moduleName}, ${module})`);
    moduleName = module;
    const short = shortName(i);
    const key = new RegExp(`^( {8})${name.replaceAll('$', '\\$')}(: function\\()`, 'm');
    if (js.split(name).length !== 2 || !key.test(js)) fail(`import ${name} is not exactly one key of the import object`);
    js = js.replace(key, `$1"${short}"$2`);
    entries.push(utf8(MODULE), utf8(short), wasm.subarray(descriptorStart, p));
    renamed++;
  }
  if (p !== end) fail('the import section did not parse to its end');
  if (moduleName !== null) {
    const moduleKey = `"${moduleName}": import0,`;
    if (js.split(moduleKey).length !== 2) fail(`the import object is not returned as ${moduleKey}`);
    js = js.replace(moduleKey, `"${MODULE}": import0,`);
  }
  const body = Buffer.concat(entries);
  parts.push(Buffer.from([2]), u32(body.length), body);
  at = end;
}
const out = Buffer.concat(parts);
// The result must still compile, and import exactly the keys the glue now provides.
const imports = WebAssembly.Module.imports(new WebAssembly.Module(out));
for (const { module, name } of imports) {
  if (module !== MODULE || !js.includes(`"${name}": function(`)) fail(`import ${module}.${name} has no key in the glue`);
}
// And export every name the glue now reads.
const exported = new Set(WebAssembly.Module.exports(new WebAssembly.Module(out)).map((e) => e.name));
for (const [, name] of js.matchAll(/(?<![A-Za-z0-9_$.])wasm\.([A-Za-z0-9_$]+)/g)) {
  if (!exported.has(name)) fail(`the glue reads wasm.${name}, which is not exported`);
}
writeFileSync(wasmPath, out);
writeFileSync(wasmPath.replace(/_bg\.wasm$/, '_exports.json'), `${JSON.stringify(exportNames, null, 1)}\n`);
writeFileSync(jsPath, js);
console.error(`minify-wasm-imports: ${renamed} imports and ${exportsRenamed} exports renamed (${wasm.length} → ${out.length} bytes)`);
