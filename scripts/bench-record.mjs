#!/usr/bin/env node
// Writes a benchmark run's figures into docs/BENCHMARKS.md, so the figures in the repository
// are always those of the last run, with when, where and how they were measured.
//
// Each benchmark owns one marked block, `<!-- NAME:begin -->` … `<!-- NAME:end -->`; a run
// replaces its own block and leaves the rest of the file alone. A block that is not there yet
// is added at the end of the file.
//
// From a script (scripts/bench-web.ts):
//   import { recordRun } from './bench-record.mjs';
//   recordRun({ name: 'bench-web', title: '…', command: 'node scripts/bench-web.mjs', body, loadBefore });
// From the shell (scripts/bench.sh), the body on stdin:
//   node scripts/bench-record.mjs NAME --title TEXT --command TEXT [--load-before "L1 L5 L15"]
//        [--fence LANG] [--file PATH] < body
// BENCH_RECORD=0 in the environment skips the writing (a run just for a look).
import { readFileSync, renameSync, writeFileSync, existsSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repoRoot = fileURLToPath(new URL('..', import.meta.url));
export const BENCHMARKS_FILE = join(repoRoot, 'docs', 'BENCHMARKS.md');

// A name becomes part of an HTML comment and of a regular expression: keep it plain.
const NAME_PATTERN = /^[a-z][a-z0-9-]*$/;

const beginMarker = (name) => `<!-- ${name}:begin -->`;
const endMarker = (name) => `<!-- ${name}:end -->`;

function checkName(name) {
  if (!NAME_PATTERN.test(name)) throw new Error(`bench-record: bad block name ${JSON.stringify(name)} (want ${NAME_PATTERN})`);
}

const countOf = (text, part) => text.split(part).length - 1;

/**
 * `text` with the block `name` replaced by `block` (markers included in neither), or with the
 * block added at the end if it is missing. Refuses a file whose markers are broken rather than
 * guess which part is the old run.
 */
export function replaceBlock(text, name, block) {
  checkName(name);
  const begin = beginMarker(name);
  const end = endMarker(name);
  if (block.includes(`<!-- ${name}:`)) throw new Error(`bench-record: the new ${name} block contains its own marker`);
  const begins = countOf(text, begin);
  const ends = countOf(text, end);
  const wrapped = `${begin}\n${block.replace(/\n*$/, '')}\n${end}`;
  if (begins === 0 && ends === 0) {
    return `${text.replace(/\n*$/, '')}\n\n${wrapped}\n`;
  }
  const from = text.indexOf(begin);
  const to = text.indexOf(end);
  if (begins !== 1 || ends !== 1 || to < from) {
    throw new Error(`bench-record: expected one ${begin} before one ${end}, found ${begins} and ${ends}; fix the file by hand`);
  }
  return text.slice(0, from) + wrapped + text.slice(to + end.length);
}

/** Three load averages as "1.52, 0.98, 0.71 (1, 5, 15 min)". */
export function formatLoad(load) {
  return `${load.map((value) => Number(value).toFixed(2)).join(', ')} (1, 5, 15 min)`;
}

/** `2026-12-15 09:00 UTC`: minutes are enough, and UTC reads the same on every machine. */
export function formatDate(date) {
  return `${date.toISOString().slice(0, 16).replace('T', ' ')} UTC`;
}

export function machineDescription() {
  const cpu = cpus();
  return `${cpu.length} × ${cpu[0]?.model.trim() ?? 'unknown CPU'}`;
}

/** The block's text, without its markers. */
export function formatBlock({ title, command, date, machine, loadBefore, loadAfter, body, fence = null }) {
  const lines = [
    `### ${title}, ${formatDate(date)}`,
    '',
    'Written by the run itself; the next run replaces this block.',
    '',
    `- command: \`${command}\``,
    `- machine: ${machine}`,
  ];
  // The machine is shared: the load beside the figures says how far to trust them.
  if (loadBefore) lines.push(`- load average before: ${formatLoad(loadBefore)}`);
  if (loadAfter) lines.push(`- load average after: ${formatLoad(loadAfter)}`);
  lines.push('');
  const trimmed = body.replace(/^\n+|\s+$/g, '');
  if (fence === null) {
    lines.push(trimmed);
  } else {
    // A fence longer than any backtick run in the body, so the body cannot close it.
    const longest = Math.max(2, ...(trimmed.match(/`+/g) ?? []).map((run) => run.length));
    const ticks = '`'.repeat(longest + 1);
    lines.push(`${ticks}${fence}`, trimmed, ticks);
  }
  return lines.join('\n');
}

/**
 * Writes one run into `file` (docs/BENCHMARKS.md by default). Returns the path written, or
 * null when BENCH_RECORD=0 asked for no writing.
 */
export function recordRun({
  name,
  title,
  command,
  body,
  loadBefore = null,
  loadAfter = loadavg(),
  date = new Date(),
  machine = machineDescription(),
  fence = null,
  file = BENCHMARKS_FILE,
}) {
  if (process.env.BENCH_RECORD === '0') return null;
  const block = formatBlock({ title, command, date, machine, loadBefore, loadAfter, body, fence });
  const before = existsSync(file) ? readFileSync(file, 'utf8') : '# Benchmarks\n';
  const after = replaceBlock(before, name, block);
  // Write beside it, then rename: an interrupted run never leaves half a file.
  const scratch = join(dirname(file), `.${name}.${process.pid}.tmp`);
  writeFileSync(scratch, after);
  renameSync(scratch, file);
  return file;
}

function parseLoad(text, flag) {
  const values = text
    .trim()
    .split(/[\s,]+/)
    .map(Number);
  if (values.length !== 3 || !values.every(Number.isFinite)) {
    throw new Error(`bench-record: ${flag} wants three numbers (1, 5, 15 min), got ${JSON.stringify(text)}`);
  }
  return values;
}

function main(argv) {
  const [name, ...rest] = argv;
  const options = {};
  for (let i = 0; i < rest.length; i += 2) {
    const flag = rest[i];
    const value = rest[i + 1];
    if (value === undefined) throw new Error(`bench-record: ${flag} needs a value`);
    if (flag === '--title') options.title = value;
    else if (flag === '--command') options.command = value;
    else if (flag === '--load-before') options.loadBefore = parseLoad(value, flag);
    else if (flag === '--fence') options.fence = value;
    else if (flag === '--file') options.file = value;
    else throw new Error(`bench-record: unknown flag ${flag}`);
  }
  if (name === undefined || options.title === undefined || options.command === undefined) {
    throw new Error(
      'usage: node scripts/bench-record.mjs NAME --title TEXT --command TEXT [--load-before "L1 L5 L15"] [--fence LANG] [--file PATH] < body',
    );
  }
  const body = readFileSync(0, 'utf8');
  if (body.trim() === '') throw new Error(`bench-record: no figures on stdin for ${name}; nothing written`);
  const written = recordRun({ name, ...options, body });
  process.stderr.write(
    written === null ? `bench-record: BENCH_RECORD=0, ${name} not written\n` : `bench-record: wrote the ${name} block of ${written}\n`,
  );
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  try {
    main(process.argv.slice(2));
  } catch (error) {
    process.stderr.write(`${error instanceof Error ? error.message : String(error)}\n`);
    process.exit(1);
  }
}
