#!/usr/bin/env python3
"""Instructions per element of the bench's loop shapes on AArch64 (NEON,
SVE) and riscv64 (RVV), where there is no hardware to time: each shape of
tools/bench/cross_kernels.c is cross-compiled plain (-O3, libm's powf), with
-fast-specular, and on AArch64 with -fveclib=SLEEF (Debian's
libsleef-dev:arm64, the ARM peer), then run under qemu-user, which logs
every translated block and each execution of one (-d in_asm,exec,nochain).
The count for n elements less the count for none, over n, is the loop's
per element, libm's or SLEEF's instructions included. Counts, not time:
see mca_libm.py for cycles.

usage: cross_counts.py --clang /usr/lib/llvm-22/bin/clang --plugin build/lib/libFastpow.so
                       [--n 4096] [--out DIR]
"""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from qemu_log import executed_blocks  # noqa: E402

SHAPES = ["clamped", "invariant", "per_element", "below_only", "int35", "unclamped"]
# name, clang flags, qemu, qemu -cpu
CONFIGS = [
    ("aarch64 NEON", ["--target=aarch64-linux-gnu", "-march=armv8-a"], "qemu-aarch64",
     "max,sve=off"),
    ("aarch64 SVE 256 (neoverse-v1)", ["--target=aarch64-linux-gnu", "-mcpu=neoverse-v1"],
     "qemu-aarch64", "max,sve-default-vector-length=32"),
    ("aarch64 SVE 512 (a64fx)", ["--target=aarch64-linux-gnu", "-mcpu=a64fx"], "qemu-aarch64",
     "max,sve-default-vector-length=64"),
    ("riscv64 RVV 128", ["--target=riscv64-linux-gnu", "-march=rv64gcv"], "qemu-riscv64",
     "rv64,v=true,vlen=128"),
    ("riscv64 RVV 256", ["--target=riscv64-linux-gnu", "-march=rv64gcv"], "qemu-riscv64",
     "rv64,v=true,vlen=256"),
]
SLEEF_LIB = "/usr/lib/aarch64-linux-gnu/libsleefgnuabi.so.3"


def executed(qemu, cpu, exe, args, env):
    """Instructions qemu executed for the whole run."""
    _, blocks = executed_blocks([qemu, "-cpu", cpu, *env, exe, *args])
    return sum(size for _, size in blocks)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clang", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--n", type=int, default=4096, help="elements, at most 4096")
    ap.add_argument("--out", default=tempfile.mkdtemp(prefix="fastpow-cross-"))
    args = ap.parse_args()
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cross_kernels.c")
    builds = [("plain", [], []), ("fast", [f"-fpass-plugin={args.plugin}", "-mllvm", "-fast-specular"], [])]
    have_sleef = os.path.exists(SLEEF_LIB)
    print(f"Instructions executed per element under qemu-user, n = {args.n}; plain is libm's "
          "powf, fast the plugin's default (cost model on), sleef -fveclib=SLEEF "
          "-fno-math-errno"
          + ("" if have_sleef else " (not run: no libsleef-dev:arm64)") + ".\n")
    print("| ISA | shape | plain | fast | plain / fast | sleef | sleef / fast |")
    print("|---|---|---|---|---|---|---|")
    for name, flags, qemu, cpu in CONFIGS:
        exes = {}
        variants = builds + ([("sleef", ["-fveclib=SLEEF", "-fno-math-errno"], ["-L/usr/lib/aarch64-linux-gnu",
                                                               "-lsleefgnuabi"])]
                             if have_sleef and "aarch64" in name else [])
        for build, extra, link in variants:
            exe = os.path.join(args.out, f"{name.replace(' ', '-')}-{build}")
            static = [] if link else ["-static"]
            subprocess.run([args.clang, *flags, "-O3", *extra, src, "-o", exe, *static, *link,
                            "-lm"], check=True)
            exes[build] = (exe, ["-L", "/usr/aarch64-linux-gnu", "-E",
                                 "LD_LIBRARY_PATH=/usr/lib/aarch64-linux-gnu"] if link else [])
        for shape in SHAPES:
            per = {}
            for build, (exe, env) in exes.items():
                full = executed(qemu, cpu, exe, [shape, str(args.n)], env)
                none = executed(qemu, cpu, exe, [shape, "0"], env)
                per[build] = (full - none) / args.n
            sleef = per.get("sleef")
            print(f"| {name} | {shape} | {per['plain']:.1f} | {per['fast']:.1f} "
                  f"| {per['plain'] / per['fast']:.1f}x | "
                  + (f"{sleef:.1f} | {sleef / per['fast']:.1f}x |" if sleef else "- | - |"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
