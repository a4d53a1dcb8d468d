#!/usr/bin/env python3
"""Instructions per shaded pixel of the paper's scene, three ways.

Runs each riscv64 build of test/riscv/count_shading.c (libm's powf, the
software sequence, optionally the paper rung in software, the Fastpow
instruction) under qemu-riscv64 with
`-d in_asm,exec,nochain` and counts the guest instructions executed in the
shading function (render, with fp_shade_pixel inlined) and in libm's pow
code it calls. The trap-and-emulate handler is not counted: it stands in
for the unit, and the instruction counts as one. Also counts them
statically, from the disassembly. Standard library only.

  count_insns.py --qemu Q --objdump D --nm N libm=BIN software=BIN [paper=BIN] xfastpow=BIN
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from qemu_log import executed_blocks  # noqa: E402


def symbols(nm, binary):
    """name -> (start, size) of the binary's text symbols."""
    out = subprocess.run([nm, "-S", "--defined-only", binary], check=True,
                         capture_output=True, text=True).stdout
    table = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "tTwW":
            table[parts[3]] = (int(parts[0], 16), int(parts[1], 16))
    return table


def counted_ranges(table, render):
    """The shading function and libm's pow code (powf and its helpers)."""
    names = [render] + [n for n in table
                        if re.fullmatch(r"(__)?powf(_\w+)?|__math_(oflow|uflow|invalid|may_uflow)f|checkint", n)]
    ranges, seen = [], set()
    for n in names:  # powf and __powf are one function: count it once.
        if n in table and table[n] not in seen:
            seen.add(table[n])
            ranges.append((n,) + table[n])
    return ranges


def static_count(objdump, binary, name):
    out = subprocess.run([objdump, "-d", "--no-show-raw-insn",
                          "--disassemble-symbols=" + name, binary],
                         check=True, capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if re.match(r"^\s+[0-9a-f]+:\s", line))


def dynamic_count(qemu, binary, ranges):
    """Instructions executed inside each of `ranges`, from qemu's
    translation and execution logs, and the program's own output."""
    stdout, blocks = executed_blocks([qemu, binary])
    executed = [0] * len(ranges)
    for pc, size in blocks:
        for i, (_, lo, span) in enumerate(ranges):
            if lo <= pc < lo + span:
                executed[i] += size
    fields = dict(kv.split("=") for kv in stdout.split())
    return executed, {k: int(v) for k, v in fields.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--qemu", default="qemu-riscv64")
    ap.add_argument("--objdump", default="llvm-objdump")
    ap.add_argument("--nm", default="llvm-nm")
    ap.add_argument("--check", action="store_true",
                    help="fail unless xfastpow < software < libm per shaded pixel, "
                         "xfastpow executes at most one instruction per shaded pixel "
                         "and no other build any, and xfastpow's image is the paper "
                         "build's (the paper rung in software) byte for byte")
    ap.add_argument("builds", nargs="+", help="NAME=BINARY (libm, software, xfastpow)")
    args = ap.parse_args()

    rows = {}
    for spec in args.builds:
        name, binary = spec.split("=", 1)
        table = symbols(args.nm, binary)
        render = next(n for n in table if n.endswith("_render"))
        ranges = counted_ranges(table, render)
        counts, out = dynamic_count(args.qemu, binary, ranges)
        static = static_count(args.objdump, binary, render)
        pow_static = sum(static_count(args.objdump, binary, n) for n, _, _ in ranges[1:])
        rows[name] = dict(static=static, pow_static=pow_static, executed=sum(counts),
                          in_pow=sum(counts[1:]), **out)
    # Every build shades the same scene: its specular terms are the calls.
    calls = max(r["emulated"] for r in rows.values())

    print("| build | static: shading function | static: libm pow code | "
          "executed per shaded pixel | of which in libm pow | per pixel | "
          "Fastpow instructions executed | shaded pixels |")
    print("|---|---|---|---|---|---|---|---|")
    for name, r in rows.items():
        print(f"| {name} | {r['static']} | {r['pow_static']} | "
              f"{r['executed'] / r['shaded']:.1f} | {r['in_pow'] / r['shaded']:.1f} | "
              f"{r['executed'] / r['pixels']:.1f} | {r['emulated']} | {r['shaded']} |")
    if calls:
        base = rows.get("libm", {}).get("executed", 0)
        print(f"\n{calls} specular terms (pow calls) in {next(iter(rows.values()))['shaded']} "
              "shaded pixels; instructions saved per call against libm: " +
              ", ".join(f"{n} {(base - r['executed']) / calls:.1f}"
                        for n, r in rows.items() if n != "libm"))

    if args.check:
        per = {n: r["executed"] / r["shaded"] for n, r in rows.items()}
        failures = []
        if not per["xfastpow"] < per["software"] < per["libm"]:
            failures.append(f"expected xfastpow < software < libm per shaded pixel: {per}")
        x = rows["xfastpow"]
        if not 0 < x["emulated"] <= x["shaded"]:
            failures.append(f"expected one instruction per lit pixel at most: {x}")
        if any(r["emulated"] for n, r in rows.items() if n != "xfastpow"):
            failures.append("a build without the option executed the instruction")
        if "paper" in rows and rows["paper"]["checksum"] != x["checksum"]:
            failures.append("the instruction's image differs from the paper rung's in software")
        for f in failures:
            print("FAIL:", f, file=sys.stderr)
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
