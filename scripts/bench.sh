#!/usr/bin/env bash
# Benchmarks on this machine, in one run: Criterion benches of the core, `twolinks bench`
# (step costs, the seed scenario per method with its angle error, energy drift over 1 h
# simulated, pendulum-steps per second of the map's ensemble by scalar step, lanes and GPU
# kernel, the map's rows by lanes, the tangent's cost, and the whole `twolinks map` on every
# core with its CPU time and cores busy), the seed notebook's own pipeline timed beside them
# (and beside `twolinks.simulate` from Python, in one process: python/bench_seed.py, the least
# time a call by timeit, then a batch of 10⁴ starts with the cores it kept busy), with the
# ratios, and the
# browser benchmark (sizes, per-frame costs, WASM against TypeScript RK4, first frame) in
# headless Chromium on both backends.
# Each part writes its figures into its dated block of docs/BENCHMARKS.md (`bench` here,
# `bench-web` by scripts/bench-web.ts), with the command and the load average.
#   scripts/bench.sh                   # full (a few minutes)
#   scripts/bench.sh --quick           # short runs, for a look (still recorded, as --quick)
#   BENCH_RECORD=0 scripts/bench.sh    # print only; docs/BENCHMARKS.md stays as it is
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
quick=()
command="bash scripts/bench.sh"
if [ "${1:-}" = "--quick" ]; then
  quick=(--quick)
  command+=" --quick"
fi

native() {
  echo "== seed pipeline (python3 tests/reference/seed_pipeline.py)"
  local seed_json seed_secs seed_error
  seed_json=$(cd tests/reference && python3 seed_pipeline.py)
  echo "$seed_json"
  seed_secs=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["seed_pipeline_secs"])' "$seed_json")
  seed_error=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["angle_error_rad"])' "$seed_json")

  echo "== from Python (python/bench_seed.py: twolinks.simulate beside the seed's pipeline, one process; a batch of 10⁴ starts)"
  .venv-python/bin/python python/bench_seed.py

  echo "== twolinks bench"
  ./target/release/twolinks bench "${quick[@]}" --seed-pipeline-secs "$seed_secs" --seed-pipeline-error "$seed_error"

  echo "== criterion (cargo bench -p twolinks-core)"
  if [ ${#quick[@]} -gt 0 ]; then
    cargo bench --quiet -p twolinks-core -- --warm-up-time 0.5 --measurement-time 1 2>&1 | grep -E "time:|^[a-z]"
  else
    cargo bench --quiet -p twolinks-core 2>&1 | grep -E "time:|^[a-z]"
  fi
}

cargo build --release --quiet -p twolinks-cli
bash scripts/build-python.sh
# The load before the first measurement: other work on this shared machine skews every figure.
read -r load1 load5 load15 _ < /proc/loadavg
native_log=$(mktemp)
trap 'rm -f "$native_log"' EXIT
native | tee "$native_log"
node scripts/bench-record.mjs bench --title "Native benchmarks, last run" --command "$command" \
  --load-before "$load1 $load5 $load15" --fence text < "$native_log"

echo "== browser (node scripts/bench-web.mjs: production build, headless Chromium)"
bash scripts/build-web.sh
BENCH_COMMAND="$command" node scripts/bench-web.mjs
