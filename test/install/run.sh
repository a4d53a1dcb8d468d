#!/bin/sh
# The ctest 'install-example': install Fastpow into a fresh prefix, then
# configure, build and run test/install against it.
# usage: run.sh BUILD-DIR SOURCE-DIR WORK-DIR C-COMPILER CXX-COMPILER
set -eu
build=$1 src=$2 work=$3 cc=$4 cxx=$5
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
cmake -S "$src/test/install" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }
cmake --build "$work/build" > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
"$work/build/shade"
