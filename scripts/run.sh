#!/usr/bin/env bash
# Sets up a fresh machine and runs the main job: the seed notebook's scenario through the
# `twolinks` CLI (CSV on stdout). Extra arguments go to `twolinks simulate`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PATH"
cargo build --release --quiet -p twolinks-cli
exec ./target/release/twolinks simulate "$@"
