#!/usr/bin/env python3
"""Table I of the paper on LLVM's scheduling models of real RISC-V cores.

For each build NAME=BINARY=RUNNER (tools/xfastpow/CMakeLists.txt: riscv64
Linux with glibc, bare-metal picolibc rv64 and rv32, with and without F),
runs the program under qemu (RUNNER: qemu-riscv64, or qemu-system-riscv32/64
with its options) with every translated block and each execution of one
logged, and takes the instructions executed between table1_begin(k) and
table1_end(k) in the program's second pass (table1_main.c):
  1: one powf call, 2: one Phong pixel with powf, 3: the same pixel with
  the Fastpow instruction, 4: one float multiply (fmul.s, or __mulsf3).
The instruction traps into the runtime's emulation under qemu; its handler
is left out and the instruction counted once, as the core with the unit
executes it. The straight-line trace goes to llvm-mca -iterations=1 for
each core (-mcpu): the cycles of one run through it. llvm-mca has no model
of the custom instruction: it is given as `mul rd, rs1, rs2` (its operands
and result, so the dependences stay) and each one then costs the model's
fmul.s latency instead of mul's, since the unit is merged into the
floating-point multiplier. What the models leave out: branch prediction
(every branch is taken as the trace went), caches and memory (every load
hits), and a call and a return are plain jumps (-call-latency=1: the
callee's instructions are in the trace; llvm-mca's default 100 cycles
per call would count them twice).

  table1.py [--check] [--mca M] [--mc C] [--nm N] [--cpus a,b] NAME=BINARY=RUNNER...
Standard library only.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from qemu_log import executed_trace  # noqa: E402

CPUS = "sifive-u74,sifive-p670,spacemit-x60"
ATTRS = "+m,+a,+f,+d,+c"
REGIONS = {1: "one powf", 2: "pixel, powf", 3: "pixel, instruction", 4: "one multiply"}
CUSTOM0 = 0x0B


def symbols(nm, binary):
    out = subprocess.run([nm, "--defined-only", binary], check=True, capture_output=True,
                         text=True).stdout
    table = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3:
            table[parts[2]] = int(parts[0], 16)
    return table


def trace(runner, binary):
    """The program's exit status and output, and the executed blocks."""
    run, executed = executed_trace(shlex.split(runner) + [binary], check=False, timeout=600)
    return run.returncode, run.stdout + run.stderr, [insns for _, insns in executed]


def regions(executed, begin, end):
    """[(region number, [instruction words])] in order: the blocks after each
    table1_begin until table1_end, a fastpow instruction counted once and
    its trap handler left out."""
    out, inside, skip_to = [], None, None
    for block in executed:
        if not block:
            continue
        start = block[0][0]
        if start == begin:
            inside = []
            continue
        if start == end:
            if inside is not None:
                out.append(inside)
            inside = None
            continue
        if inside is None:
            continue
        for pc, word in block:
            if skip_to is not None:
                if pc != skip_to:
                    break
                skip_to = None
            inside.append(word)
            if word is not None and word & 0x7F == CUSTOM0 and word & 3 == 3:
                skip_to = pc + 4  # the handler runs next; resume after it
                break
    return out


def as_mul(word):
    """`mul rd, rs1, rs2` with the fastpow instruction's registers."""
    return (1 << 25) | (word & 0x01FFF000 & ~0x7000) | (word & 0xF80) | 0x33


def disassemble(mc, triple, words):
    """{word: assembly text} through llvm-mc."""
    lines = []
    for w in words:
        n = 2 if w & 3 != 3 else 4
        lines.append(" ".join("0x%02x" % ((w >> (8 * i)) & 0xFF) for i in range(n)))
    out = subprocess.run([mc, "--disassemble", "-triple=" + triple, "-mattr=" + ATTRS,
                          "--show-encoding"], input="\n".join(lines) + "\n",
                         capture_output=True, text=True).stdout
    text = {}
    for line in out.splitlines():
        m = re.match(r"^\s+(.*?)\s*# encoding: \[(.*)\]", line)
        if not m:
            continue
        bs = [int(b, 16) for b in m.group(2).split(",")]
        w = sum(b << (8 * i) for i, b in enumerate(bs))
        text[w] = m.group(1).replace("\t", " ")
    return text


def mca(mcabin, cpu, asm):
    out = subprocess.run([mcabin, "-mtriple=riscv64", "-mcpu=" + cpu, "-mattr=" + ATTRS,
                          "-iterations=1", "-call-latency=1"], input=asm, capture_output=True, text=True)
    m = re.search(r"Total Cycles:\s+(\d+)", out.stdout)
    if not m:
        raise RuntimeError("llvm-mca -mcpu=%s: %s" % (cpu, out.stderr.strip()[:400]))
    return int(m.group(1))


def latency(mcabin, cpu, insn):
    out = subprocess.run([mcabin, "-mtriple=riscv64", "-mcpu=" + cpu, "-mattr=" + ATTRS,
                          "-instruction-tables"], input=insn + "\n", capture_output=True,
                         text=True).stdout
    m = re.search(r"^\s+\d+\s+(\d+)\s+[\d.]+.*" + re.escape(insn.split()[0]), out, re.M)
    return int(m.group(1)) if m else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--mca", default="llvm-mca")
    ap.add_argument("--mc", default="llvm-mc")
    ap.add_argument("--nm", default="llvm-nm")
    ap.add_argument("--cpus", default=CPUS)
    ap.add_argument("runs", nargs="+", metavar="NAME=BINARY=RUNNER")
    args = ap.parse_args()
    cpus, unmodelled = [], []
    for c in args.cpus.split(","):  # (LLVM 19 has no SpacemiT X60 model)
        probe = subprocess.run([args.mca, "-mtriple=riscv64", "-mcpu=" + c, "-mattr=" + ATTRS],
                               input="add a0, a0, a1\n", capture_output=True, text=True)
        (cpus if probe.returncode == 0 else unmodelled).append(c)
    errors, rows = [], []
    lat = {c: (latency(args.mca, c, "fmul.s fa0, fa1, fa2"), latency(args.mca, c, "mul a0, a1, a2"))
           for c in cpus}
    for spec in args.runs:
        name, binary, runner = spec.split("=", 2)
        syms = symbols(args.nm, binary)
        rc, output, executed = trace(runner, binary)
        if rc != 0:
            errors.append("%s: the program exited %d: %s" % (name, rc, output.strip()[-300:]))
            continue
        found = regions(executed, syms["table1_begin"], syms["table1_end"])
        if len(found) != 8:
            errors.append("%s: %d regions in the trace, not 8" % (name, len(found)))
            continue
        triple = "riscv32" if "rv32" in name else "riscv64"
        second = dict(zip((1, 2, 3, 4), found[4:]))
        words = {w for ws in second.values() for w in ws}
        words |= {as_mul(w) for w in words if w & 0x7F == CUSTOM0}
        text = disassemble(args.mc, triple, sorted(words))
        missing = [w for w in words if w & 0x7F != CUSTOM0 and w not in text]
        if missing:
            errors.append("%s: llvm-mc cannot read %d instructions (e.g. 0x%08x)" % (
                name, len(missing), missing[0]))
            continue
        row = {"name": name}
        for k, ws in second.items():
            insns = sum(1 for w in ws if w & 0x7F == CUSTOM0)
            asm = "\n".join(text[as_mul(w)] if w & 0x7F == CUSTOM0 else text[w] for w in ws) + "\n"
            row[k] = {"instructions": len(ws), "fastpow": insns,
                      "cycles": {c: mca(args.mca, c, asm) + insns * (lat[c][0] - lat[c][1])
                                 for c in cpus}}
        if row[3]["fastpow"] != 1 or row[1]["fastpow"] or row[2]["fastpow"] or row[4]["fastpow"]:
            errors.append("%s: fastpow instructions per region %d/%d/%d, not 0/0/1" % (
                name, row[1]["fastpow"], row[2]["fastpow"], row[3]["fastpow"]))
        for c in cpus:
            if row[3]["cycles"][c] >= row[2]["cycles"][c]:
                errors.append("%s on %s: the instruction's pixel takes %d cycles, libm's %d" % (
                    name, c, row[3]["cycles"][c], row[2]["cycles"][c]))
        rows.append(row)

    print("Cycles from llvm-mca (LLVM %s scheduling models, -iterations=1) on the "
          "instructions each region executed under qemu; the instruction at each "
          "model's fmul.s latency (%s).\n" % (
              subprocess.run([args.mca, "--version"], capture_output=True, text=True)
              .stdout.split("version")[1].split()[0] if True else "",
              ", ".join("%s %d" % (c, lat[c][0]) for c in cpus)))
    print("| build | core | one multiply: instructions | cycles | one powf: instructions | cycles "
          "| pixel with powf: instructions | cycles | pixel with the instruction: instructions "
          "| cycles | pixel speed-up |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        for c in cpus:
            print("| %s | %s | %d | %d | %d | %d | %d | %d | %d | %d | %.1fx |" % (
                row["name"], c, row[4]["instructions"], row[4]["cycles"][c],
                row[1]["instructions"], row[1]["cycles"][c],
                row[2]["instructions"], row[2]["cycles"][c], row[3]["instructions"],
                row[3]["cycles"][c], row[2]["cycles"][c] / row[3]["cycles"][c]))
    for c in unmodelled:
        print("\nThis llvm-mca has no scheduling model for %s: left out." % c)
    for e in errors:
        print("ERROR: " + e)
    if args.check and errors:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
