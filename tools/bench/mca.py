#!/usr/bin/env python3
"""Static cost of each emitted sequence: llvm-mca's instruction count and
block reciprocal throughput (cycles per call) for one pow call, scalar and
as an 8-lane vector, compiled through clang's -O2 pipeline with the plugin
and llc for one CPU. These figures do not move with machine load.

usage: mca.py --bindir /usr/lib/llvm-22/bin --plugin build/lib/libFastpow.so [--mcpu skylake-avx512]
"""
import argparse
import re
import subprocess
import sys

CLAMP = """
  %lo = call {t} @llvm.maxnum.{m}({t} %x, {t} {zero})
  %c = call {t} @llvm.minnum.{m}({t} %lo, {t} {one})"""

# name, plugin flags, the call on %c (or %x), element count
CASES = [
    ("fmul core, s = 6.35, clamped", [], "call {t} @llvm.pow.{m}({t} %c, {t} {s635})"),
    ("paper core, s = 6.35, clamped", ["-fast-specular-variant=paper"],
     "call {t} @llvm.pow.{m}({t} %c, {t} {s635})"),
    ("fmul core, s = 1425, clamped", [], "call {t} @llvm.pow.{m}({t} %c, {t} {s1425})"),
    ("total form, s = 6.35, any x", ["-fast-specular-policy=total"],
     "call {t} @llvm.pow.{m}({t} %x, {t} {s635})"),
    ("chain, s = 35 (7 multiplies)", [], "call {t} @llvm.pow.{m}({t} %x, {t} {s35})"),
    ("LLVM's own powi(x, 35), no plugin", None, "call {t} @llvm.powi.{m}.i32({t} %x, i32 35)"),
]


def module(call, lanes):
    t = "float" if lanes == 1 else f"<{lanes} x float>"
    m = "f32" if lanes == 1 else f"v{lanes}f32"

    def const(v):
        return v if lanes == 1 else f"splat (float {v})"
    fmt = dict(t=t, m=m, zero=const("0.0"), one=const("1.0"),
               s635=const("0x4019666660000000"), s1425=const("1425.0"), s35=const("35.0"))
    body = CLAMP.format(**fmt) + "\n  %r = " + call.format(**fmt)
    return (f"define {t} @seq({t} %x) {{{body}\n  ret {t} %r\n}}\n"
            .replace("splat (float 0.0)", "zeroinitializer"))


def measure(args, flags, call, lanes):
    ir = module(call, lanes)
    opt = [f"{args.bindir}/opt", "-O2", "-S", "-mtriple=x86_64-unknown-linux-gnu",
           f"-mcpu={args.mcpu}"]
    if flags is not None:
        opt += [f"-load-pass-plugin={args.plugin}", "-fast-specular",
                "-fast-specular-cost-model=false"] + flags
    optimized = subprocess.run(opt, input=ir, capture_output=True, text=True, check=True).stdout
    asm = subprocess.run([f"{args.bindir}/llc", "-O2", f"-mcpu={args.mcpu}", "-o", "-"],
                         input=optimized, capture_output=True, text=True, check=True).stdout
    body = []
    inside = False
    for line in asm.splitlines():
        if line.startswith("seq:"):
            inside = True
            continue
        if inside:
            s = line.strip()
            if s.startswith(".Lfunc_end") or s.startswith("retq"):
                break
            if s and not s.startswith((".", "#")) and not s.endswith(":"):
                body.append(s)
    mca = subprocess.run([f"{args.bindir}/llvm-mca", f"-mcpu={args.mcpu}", "-iterations=200"],
                         input="\n".join(body) + "\n", capture_output=True, text=True,
                         check=True).stdout
    rthroughput = float(re.search(r"Block RThroughput:\s*([0-9.]+)", mca).group(1))
    calls = sum(1 for s in body if s.startswith("call"))
    return len(body), rthroughput, calls


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--mcpu", default="skylake-avx512")
    args = ap.parse_args()
    print(f"llvm-mca, -mcpu={args.mcpu}: instructions and block reciprocal throughput "
          "(cycles) per call; per element for the 8-lane vector\n")
    print("| sequence | scalar instructions | scalar cycles | <8 x float> instructions "
          "| <8 x float> cycles | cycles per element |")
    print("|---|---|---|---|---|---|")
    for name, flags, call in CASES:
        n1, c1, k1 = measure(args, flags, call, 1)
        n8, c8, k8 = measure(args, flags, call, 8)
        note = " (+ calls)" if k1 or k8 else ""
        print(f"| {name}{note} | {n1} | {c1:.2f} | {n8} | {c8:.2f} | {c8 / 8:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
