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

# The older kind of project, with only the C++ compiler set (the C one is
# CMake's default, gcc here), built with Unix Makefiles; then the installed
# plugin is touched, and the next build must compile the sources again.
cmake -S "$src/test/install/legacy" -B "$work/legacy" -G "Unix Makefiles" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_CXX_COMPILER="$cxx" > "$work.legacy.configure.log" 2>&1 ||
  { cat "$work.legacy.configure.log"; exit 1; }
cmake --build "$work/legacy" > "$work.legacy.build.log" 2>&1 || { cat "$work.legacy.build.log"; exit 1; }
"$work/legacy/shade_cxx"
plugin=$(find "$work/prefix" -name libFastpow.so)
for build in "$work/build" "$work/legacy"; do
  cmake --build "$build" > "$work.rebuild.log" 2>&1 || { cat "$work.rebuild.log"; exit 1; }
  if grep -q "Building" "$work.rebuild.log"; then
    echo "an unchanged build compiled again:"; cat "$work.rebuild.log"; exit 1
  fi
done
# A new plugin, as an upgrade installs it (dated ahead: a file system's
# timestamps may count whole seconds).
touch -d "@$(($(date +%s) + 5))" "$plugin"
for build in "$work/build" "$work/legacy"; do
  cmake --build "$build" > "$work.rebuild.log" 2>&1 || { cat "$work.rebuild.log"; exit 1; }
  if ! grep -q "Building.*/shade\.c" "$work.rebuild.log"; then
    echo "a new plugin did not recompile the shading in $build:"; cat "$work.rebuild.log"; exit 1
  fi
done
echo "install example: both projects recompile when the plugin changes"

# A GCC project (no plugin): its loops call the installed runtime's vector
# variants, which give the scalar reference's bits.
if command -v gcc > /dev/null; then
  cmake -S "$src/test/install/gcc" -B "$work/gcc" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_C_COMPILER=gcc > "$work.gcc.configure.log" 2>&1 || { cat "$work.gcc.configure.log"; exit 1; }
  cmake --build "$work/gcc" -v > "$work.gcc.build.log" 2>&1 || { cat "$work.gcc.build.log"; exit 1; }
  nm $(find "$work/gcc" -name 'loops.c.o') | grep -q ' U _ZGV.N[0-9]*vv_fastpowf_fmul' ||
    { echo "the GCC project's loops call no vector variant"; exit 1; }
  "$work/gcc/gcc_vector"
fi
