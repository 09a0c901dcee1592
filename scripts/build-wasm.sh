#!/usr/bin/env bash
# Builds crates/wasm into crates/wasm/pkg (wasm-pack --target web, profile web-release,
# wasm-opt from node_modules/.bin) with Debian's rustc-web toolchain, which has the wasm32
# standard library (scripts/setup.sh). Warnings in the bindings fail the build.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
if rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
  toolchain=$(rustup show active-toolchain | cut -d' ' -f1)
else
  toolchain=twolinks-web
fi
RUSTUP_TOOLCHAIN=$toolchain RUSTFLAGS="-D warnings" \
  wasm-pack --log-level warn build crates/wasm --target web --profile web-release --no-pack --no-opt
# wasm-pack ignores its wasm-opt settings for custom profiles, so size-optimise here. Rust
# 1.96 emits bulk-memory, sign-ext, non-trapping float-to-int and multivalue by default.
wasm=crates/wasm/pkg/twolinks_wasm_bg.wasm
wasm-opt "$wasm" -Os -o "$wasm" --enable-bulk-memory --enable-bulk-memory-opt \
  --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
  --enable-reference-types --enable-multivalue
