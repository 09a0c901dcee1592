#!/usr/bin/env bash
# The production site (what `npm run build` runs): both wasm builds, a strict type check, the
# icons, then Vite into dist/ (static, relative paths, no other host).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$PATH"
bash scripts/build-wasm.sh
tsc -p tsconfig.json
# The home-screen icons (web/public/icons/, not committed), drawn by the project's own renderer:
# `twolinks icon` renders the seed's icon figure natively (lavapipe on a machine without a GPU).
bash scripts/build-icons.sh
vite build --config web/vite.config.ts --logLevel warn
