#!/usr/bin/env bash
# Builds crates/wasm twice, one build per browser backend, into crates/wasm/pkg/<build>/
# (wasm-pack --target web, profile web-release, wasm-opt from node_modules/.bin), with Debian's
# rustc-web toolchain where rustup has no wasm32 standard library (scripts/setup.sh):
#   webgpu  wgpu's WebGPU backend only: no wgpu-core and no naga (the browser compiles WGSL)
#   webgl2  wgpu's WebGL2 backend: wgpu-core and naga translate the WGSL to GLSL in the page
# The page loads one of them (web/src/wasm/loader.ts). Warnings in the bindings fail the build.
# Usage: build-wasm.sh [webgpu|webgl2]...   (both by default)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
if rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
  toolchain=$(rustup show active-toolchain | cut -d' ' -f1)
else
  toolchain=twolinks-web
fi
builds=("$@")
[ ${#builds[@]} -gt 0 ] || builds=(webgpu webgl2)
for build in "${builds[@]}"; do
  case "$build" in
    webgpu) feature=webgpu ;;
    webgl2) feature=webgl ;;
    *) printf 'build-wasm: unknown build "%s" (expected webgpu or webgl2)\n' "$build" >&2; exit 2 ;;
  esac
  RUSTUP_TOOLCHAIN=$toolchain RUSTFLAGS="-D warnings" \
    wasm-pack --log-level warn build crates/wasm --target web --profile web-release --no-pack --no-opt \
    --out-dir "pkg/$build" -- --features "$feature"
  # wasm-pack ignores its wasm-opt settings for custom profiles, so size-optimise here. Rust
  # 1.96 emits bulk-memory, sign-ext, non-trapping float-to-int and multivalue by default.
  wasm="crates/wasm/pkg/$build/twolinks_wasm_bg.wasm"
  wasm-opt "$wasm" -Oz -o "$wasm" --enable-bulk-memory --enable-bulk-memory-opt \
    --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
    --enable-reference-types --enable-multivalue
done
