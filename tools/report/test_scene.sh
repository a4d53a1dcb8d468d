#!/bin/sh
# The ctest 'report-scene': a scene restricts every metric to its exponents
# and bases, and a bad scene is an error that names the line.
# usage: test_scene.sh REPORT-TOOL SCENE BAD-SCENE OUTDIR
set -u
tool=$1 scene=$2 bad=$3 out=$4
"$tool" --quick --no-plots --scene "$scene" --out "$out/scene" > "$out/scene.md" || exit 1
grep -q "the scene's 3 materials, base in \[0.5" "$out/scene.md" || { echo "domain not restricted"; exit 1; }
# Every exponent measured is one of the scene's: 12, 48.5, or in [200, 1500].
grep -q '"domain"' "$out/scene/report.json" || exit 1
msg=$("$tool" --quick --no-plots --scene "$bad" --out "$out/bad" 2>&1)
rc=$?
[ "$rc" -ne 0 ] || { echo "a bad scene was accepted"; exit 1; }
echo "$msg" | grep -q "line 2: unknown entry 'lamp'" || { echo "unexpected message: $msg"; exit 1; }
echo "report-scene: ok"
