#!/usr/bin/env bash
# Builds crates/wasm twice, one build per browser backend, into crates/wasm/pkg/<build>/
# (wasm-pack --target web, profile web-release, wasm-opt from node_modules/.bin), with Debian's
# rustc-web toolchain where rustup has no wasm32 standard library (scripts/setup.sh):
#   webgpu  wgpu's WebGPU backend only: no wgpu-core and no naga (the browser compiles WGSL)
#   webgl2  wgpu's WebGL2 backend: wgpu-core and naga translate the WGSL to GLSL in the page
# The page loads one of them (web/src/wasm/loader.ts). And crates/physics (no wgpu) twice, into
# crates/physics/pkg/<build>/, for the many-pendulum worker (web/src/worker/):
#   physics-simd    -C target-feature=+simd128: the core's f64x2 lanes (scripts/check-simd.mjs
#                   proves the f64x2 opcodes are there)
#   physics-scalar  no SIMD, for browsers without wasm simd128 (wasm-feature-detect decides)
# Warnings in the bindings fail the build. What wasm-bindgen and wasm-opt write is shipped as
# they write it.
# A build whose inputs have not changed since its last output is skipped (below).
# Usage: build-wasm.sh [webgpu|webgl2|physics-simd|physics-scalar]...   (all four by default)
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/node_modules/.bin:$HOME/.cargo/bin:$PATH"
if rustup target list --installed 2>/dev/null | grep -q '^wasm32-unknown-unknown$'; then
  toolchain=$(rustup show active-toolchain | cut -d' ' -f1)
else
  toolchain=twolinks-web
fi
builds=("$@")
[ ${#builds[@]} -gt 0 ] || builds=(webgpu webgl2 physics-simd physics-scalar)
# Rust 1.96 emits bulk-memory, sign-ext, non-trapping float-to-int and multivalue by default.
wasm_features=(--enable-bulk-memory --enable-bulk-memory-opt --enable-nontrapping-float-to-int
  --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue)
# A build whose inputs (its crates, the workspace's manifest and lock, this script) are all
# older than its last output, made with the same toolchain, is skipped: `npm run dev` with no
# Rust changed starts at once. TWOLINKS_WASM_FORCE=1 builds anyway.
stamp_dir=${CARGO_TARGET_DIR:-$PWD/target}/build-wasm
mkdir -p "$stamp_dir"
up_to_date() { # build pkg-dir
  local stamp="$stamp_dir/$1.stamp" crates
  case "$1" in
    webgpu | webgl2) crates=(core colour js render wasm) ;;
    *) crates=(core colour js physics) ;;
  esac
  [ "${TWOLINKS_WASM_FORCE:-0}" != 1 ] && [ -f "$stamp" ] && [ -d "$2" ] &&
    [ "$(cat "$stamp")" = "$toolchain" ] &&
    [ -z "$(find "${crates[@]/#/crates/}" Cargo.toml Cargo.lock scripts/build-wasm.sh \
      -path '*/pkg' -prune -o -type f -newer "$stamp" -print -quit)" ]
}
# The stamp is written before the build starts, so that an edit made during it is newer.
starting() { printf '%s\n' "$toolchain" >"$stamp_dir/$1.stamp.new"; }
built() { mv "$stamp_dir/$1.stamp.new" "$stamp_dir/$1.stamp"; }
for build in "${builds[@]}"; do
  case "$build" in
    webgpu | webgl2) pkg=crates/wasm/pkg/$build ;;
    physics-simd | physics-scalar) pkg=crates/physics/pkg/$build ;;
    *) printf 'build-wasm: unknown build "%s" (expected webgpu, webgl2, physics-simd or physics-scalar)\n' "$build" >&2; exit 2 ;;
  esac
  if up_to_date "$build" "$pkg"; then
    printf 'build-wasm: %s is up to date (TWOLINKS_WASM_FORCE=1 builds it anyway)\n' "$build" >&2
    continue
  fi
  starting "$build"
  case "$build" in
    webgpu) feature=webgpu ;;
    webgl2) feature=webgl ;;
    physics-simd | physics-scalar)
      rustflags="-D warnings"
      opt_features=("${wasm_features[@]}")
      # Other RUSTFLAGS recompile everything: the SIMD build keeps a target folder of its own
      # so that alternating builds do not rebuild each other, and the scalar one too, so that
      # both can build beside the page's builds (scripts/build-web.sh) without waiting for
      # their folder's lock.
      target_dir=${CARGO_TARGET_DIR:-$PWD/target}
      if [ "$build" = physics-simd ]; then
        rustflags="$rustflags -C target-feature=+simd128"
        opt_features+=(--enable-simd)
        target_dir=$target_dir/simd128
      else
        target_dir=$target_dir/physics-scalar
      fi
      CARGO_TARGET_DIR=$target_dir RUSTUP_TOOLCHAIN=$toolchain RUSTFLAGS="$rustflags" \
        wasm-pack --log-level warn build crates/physics --target web --profile physics-release --no-pack --no-opt \
        --out-dir "pkg/$build"
      # -O3, not -Oz: this build is small and its whole point is speed.
      wasm="crates/physics/pkg/$build/twolinks_physics_bg.wasm"
      wasm-opt "$wasm" -O3 -o "$wasm" "${opt_features[@]}"
      built "$build"
      continue
      ;;
  esac
  RUSTUP_TOOLCHAIN=$toolchain RUSTFLAGS="-D warnings" \
    wasm-pack --log-level warn build crates/wasm --target web --profile web-release --no-pack --no-opt \
    --out-dir "pkg/$build" -- --features "$feature"
  # wasm-pack ignores its wasm-opt settings for custom profiles, so size-optimise here.
  wasm="crates/wasm/pkg/$build/twolinks_wasm_bg.wasm"
  wasm-opt "$wasm" -Oz -o "$wasm" "${wasm_features[@]}"
  built "$build"
done
