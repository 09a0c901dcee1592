#!/usr/bin/env bash
# The production site (what `npm run build` runs): both wasm builds, a strict type check, the
# icons, then Vite into dist/ (static, relative paths, no other host).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$PATH"
# The worker's two physics builds beside the page's two: each pair has its own target folders,
# and the page's builds spend minutes in one-core link-time optimisation, so the second core
# builds the physics meanwhile.
bash scripts/build-wasm.sh physics-simd physics-scalar &
physics=$!
trap 'kill "$physics" 2>/dev/null || true' EXIT # a failed page build stops the physics too
bash scripts/build-wasm.sh webgpu webgl2
wait "$physics"
tsc -p tsconfig.json
# The home-screen icons (web/public/icons/, not committed), drawn by the project's own renderer:
# `twolinks icon` renders the seed's icon figure natively (lavapipe on a machine without a GPU).
bash scripts/build-icons.sh
vite build --config web/vite.config.ts --logLevel warn
