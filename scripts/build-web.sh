#!/usr/bin/env bash
# The production site: the wasm package, a strict type check, then Vite into dist/ (static,
# relative paths, no other host).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$PATH"
bash scripts/build-wasm.sh
tsc -p tsconfig.json
vite build --config web/vite.config.ts --logLevel warn
