#!/bin/sh
# The ctest 'rust': test/rust built by cargo with the plugin loaded into
# rustc, its tests comparing every loop's results with the runtime; the
# build's remarks must name each loop in src/lib.rs and say it vectorized.
# usage: run.sh CARGO PLUGIN RUNTIME-DIR WORK-DIR [ENV...]
set -eu
cargo=$1 plugin=$2 runtime=$3 work=$4
shift 4
src=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cd "$src"
env "$@" RUSTC_BOOTSTRAP=1 RUSTFLAGS="-Z llvm-plugins=$plugin -C remark=fastpow -C debuginfo=line-tables-only" \
  FASTPOW_OPTIONS="-fast-specular" FASTPOW_RUNTIME_DIR="$runtime" CARGO_TARGET_DIR="$work/target" \
  "$cargo" test --release --offline -- --nocapture > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
cat "$work/log"
for line in 33 39 45; do
  grep -q "src/lib.rs:$line:[0-9]* fastpow (success): replaced 'llvm.pow.f32'.*the loop vectorized" "$work/log" ||
    { echo "no remark says src/lib.rs:$line's powf was replaced in a vectorized loop"; exit 1; }
done
