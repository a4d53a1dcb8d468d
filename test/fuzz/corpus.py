#!/usr/bin/env python3
"""Corpus run: the pass over every IR test file of the repository under each
policy (the verifier after each pass), and the bundled C and C++ programs
compiled by clang with the plugin at -O0 to -O3, with and without
-ffast-math. Nothing may crash or fail to verify.

usage: corpus.py --bindir DIR --plugin LIB --clang-plugin-flags="FLAGS" --root DIR
"""
import argparse
import glob
import os
import shlex
import subprocess
import sys
import tempfile

PASSES = ["fastpow", "fastpow<policy=total>", "fastpow<policy=leave>",
          "fastpow<variant=paper;double;no-cost-model>",
          "function(fastpow),fastpow-widen-cold,function(loop-vectorize),fastpow-finalize"]
PROGRAMS = ["tools/demo/shade.c", "tools/bench/rows.c", "test/exec/kernels.c",
            "test/exec/kernels_total.c", "test/exec/kernels_std.cpp"]
# Files whose RUN lines expect opt to fail (malformed pipelines).
EXPECTED_ERRORS = {"bad-pipeline.ll", "params.ll"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--clang-plugin-flags", required=True)
    ap.add_argument("--root", required=True)
    args = ap.parse_args()
    opt, clang = os.path.join(args.bindir, "opt"), os.path.join(args.bindir, "clang")
    failures, runs = [], 0
    files = sorted(glob.glob(os.path.join(args.root, "test/lit/**/*.ll"), recursive=True))
    for path in files:
        if os.path.basename(path) in EXPECTED_ERRORS:
            continue
        for passes in PASSES:
            runs += 1
            r = subprocess.run([opt, f"-load-pass-plugin={args.plugin}", "-verify-each",
                                f"-passes={passes}", "-disable-output", path],
                               capture_output=True, text=True)
            if r.returncode != 0:
                failures.append(f"opt -passes='{passes}' {path}: {r.stderr.strip()[:300]}")
    with tempfile.TemporaryDirectory() as tmp:
        for prog in PROGRAMS:
            src = os.path.join(args.root, prog)
            for level in ["-O0", "-O1", "-O2", "-O3"]:
                for extra in [[], ["-ffast-math"]]:
                    runs += 1
                    cmd = ([clang] + shlex.split(args.clang_plugin_flags) +
                           ["-mllvm", "-fast-specular", level, "-DKERNEL(n)=k_##n",
                            "-I", os.path.join(args.root, "include"), "-c", src,
                            "-o", os.path.join(tmp, "out.o"), "-mllvm", "-verify-machineinstrs"]
                           + extra)
                    r = subprocess.run(cmd, capture_output=True, text=True)
                    if r.returncode != 0:
                        failures.append(f"{' '.join(cmd)}: {r.stderr.strip()[:300]}")
    for f in failures:
        print("FAIL", f)
    print(f"corpus: {len(files)} IR files x {len(PASSES)} pipelines, "
          f"{len(PROGRAMS)} programs x 4 levels x 2")
    print(f"{runs - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
