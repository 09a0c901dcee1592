#!/usr/bin/env bash
# Every check of the project: formatting, lints, Rust tests (unit, reference, property, CLI,
# native offscreen rendering), the Python reference tests against the seed's own sympy/scipy
# method, and the browser tests (Playwright, WebGPU and WebGL2) against the production build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PATH"

echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy -D warnings"
cargo clippy --workspace --all-targets --quiet -- -D warnings
echo "== cargo test"
cargo test --workspace --quiet
echo "== reference tests (sympy KanesMethod, scipy solve_ivp)"
cargo build --release --quiet -p twolinks-cli
python3 -m pytest -q -p no:cacheprovider tests/reference
echo "== production build (wasm, tsc, vite)"
bash scripts/build-web.sh
echo "== the physics builds: SIMD opcodes in the SIMD build's ensemble code, none in the scalar build"
node scripts/check-simd.mjs
echo "== one boundary: only web/src/wasm/ imports the generated bindings; the tests type-check"
outside=$(grep -rlE --include='*.ts' 'crates/(wasm|physics)/pkg' web/src | grep -v '^web/src/wasm/' || true)
if [ -n "$outside" ]; then
  printf 'these import the generated bindings directly (use web/src/wasm/ instead):\n%s\n' "$outside" >&2
  exit 1
fi
echo "== a room for each mode: only its folder and the registry name a mode (the wasm boundary and the benchmark page may); no import cycles"
for mode in live icon butterfly map; do
  named=$(grep -rnE --include='*.ts' "['\"]$mode['\"]|\b${mode^}Mode\b|modes/$mode\b" web/src |
    grep -vE "^web/src/(modes/($mode/|registry\.ts|chunks\.ts)|wasm/|bench/)" || true)
  [ -z "$named" ] || { printf 'these name the %s mode outside web/src/modes/%s/ (use modes/registry.ts):\n%s\n' "$mode" "$mode" "$named" >&2; exit 1; }
done
node scripts/check-cycles.mjs
npx tsc -p tests/e2e/tsconfig.json
echo "== browser tests (Playwright: webgpu and webgl2 projects)"
CI=1 npx playwright test
echo "== browser tests on WebKit and Firefox (W3C WebDriver: tests/engines)"
bash tests/engines/run.sh
