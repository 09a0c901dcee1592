#!/usr/bin/env bash
# Sets up a fresh machine, builds the app (wasm + site into dist/) and serves it on
# http://127.0.0.1:8080 (PORT=… to change). `scripts/run.sh simulate …` runs the CLI instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PWD/node_modules/.bin:$PATH"
if [ "${1:-}" = "simulate" ]; then
  shift
  cargo build --release --quiet -p twolinks-cli
  exec ./target/release/twolinks simulate "$@"
fi
bash scripts/build-web.sh
port=${PORT:-8080}
echo "TwoLinks Web: open http://127.0.0.1:$port/ (Ctrl-C stops; phones: npm run dev:phone)"
exec vite preview --config web/vite.config.ts --host 127.0.0.1 --port "$port" --strictPort
