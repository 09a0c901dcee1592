#!/usr/bin/env bash
# The notebook widget's front end: web/src/widget/ and the page's modules it imports, with both
# wasm builds of crates/wasm and both of crates/physics (the worker's, for the butterfly and the map on
# the CPU; scripts/build-wasm.sh) inlined, bundled by Vite
# (web/vite.widget.config.ts) into one ES module, python/twolinks/static/widget.js, which
# twolinks.Widget hands to anywidget and the wheel ships. Rebuilt only when a source is newer
# than it. scripts/build-python.sh and scripts/check-wheel.sh run it before maturin.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=python/twolinks/static/widget.js

fail() { printf 'build-widget: error: %s\n' "$*" >&2; exit 1; }
[ -x node_modules/.bin/vite ] || fail "node_modules/.bin/vite is missing: run npm ci (scripts/setup.sh does)"
bash scripts/build-wasm.sh webgpu webgl2 physics-simd physics-scalar 2> >(grep -v " is up to date " >&2) || fail "scripts/build-wasm.sh failed"
if [ -f "$OUT" ] && [ -z "$(find web/src web/vite.widget.config.ts crates/wasm/pkg crates/physics/pkg package-lock.json \
  scripts/build-widget.sh -newer "$OUT" -type f -print -quit)" ]; then
  exit 0
fi
printf 'build-widget: bundling web/src/widget/ into %s (vite)\n' "$OUT"
node_modules/.bin/vite build --config web/vite.widget.config.ts --logLevel warn \
  || fail "vite could not build the widget (web/vite.widget.config.ts)"
[ -s "$OUT" ] || fail "vite wrote no $OUT"
