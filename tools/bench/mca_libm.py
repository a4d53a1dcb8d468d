#!/usr/bin/env python3
"""The library call's side of the cost model, from llvm-mca: glibc's powf
(on x86-64 the ifunc variant an FMA-capable CPU takes; on AArch64 and
riscv64 the one powf, from the cross sysroot's libm.so.6), its fall-through
path for a base in (0, 1) and a normal result, as block reciprocal
throughput and as a dependent chain (the result fed back as the next base),
beside the same figures for the emitted scalar sequence (the fmul core on a
clamped base, s = 6.35, through opt's -O2 pipeline) and for the 4-lane
vector sequence per lane, for each CPU named. The last columns turn the
ratio into the cost model's units: the call's cost that the sequence's own
TargetTransformInfo cost (from the pass's remark) implies, which is what
lib/CallCost.cpp's uncalibrated rows hold. These figures do not move with
machine load.

usage: mca_libm.py --bindir /usr/lib/llvm-22/bin --plugin build/lib/libFastpow.so
                   [--target x86_64|aarch64|riscv64] [--libm PATH] [--mcpu a,b,c]
"""
import argparse
import re
import subprocess
import sys

SEQUENCE = """
define float @seq(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}
declare float @powf(float, float)
"""


VECTOR_SEQUENCE = """
define <4 x float> @seq(<4 x float> %x) {
  %lo = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %x, <4 x float> zeroinitializer)
  %c = call <4 x float> @llvm.minnum.v4f32(<4 x float> %lo, <4 x float> splat (float 1.0))
  %r = call <4 x float> @llvm.pow.v4f32(<4 x float> %c, <4 x float> splat (float 0x4019666660000000))
  ret <4 x float> %r
}
"""

TRIPLES = {"x86_64": "x86_64-unknown-linux-gnu", "aarch64": "aarch64-unknown-linux-gnu",
           "riscv64": "riscv64-unknown-linux-gnu"}
LIBM = {"x86_64": "/lib/x86_64-linux-gnu/libm.so.6",
        "aarch64": "/usr/aarch64-linux-gnu/lib/libm.so.6",
        "riscv64": "/usr/riscv64-linux-gnu/lib/libm.so.6"}
MCPU = {"x86_64": "znver5,sapphirerapids",
        "aarch64": "neoverse-n1,neoverse-v1,neoverse-v2,neoverse-n2,apple-m1,apple-m4,"
                   "cortex-a76,cortex-a55,cortex-a510,a64fx",
        "riscv64": "sifive-u74,sifive-p670,spacemit-x60,sifive-x280"}
# Branches on the fall-through path (not taken for a base in (0, 1)).
BRANCH = re.compile(r"^(j|b\.|b\s|cbn?z|tbn?z|beq|bne|blt|bge|bltu|bgeu|beqz|bnez|bgtz|blez|bltz|bgez)")


def run(cmd, stdin=None):
    return subprocess.run(cmd, input=stdin, capture_output=True, text=True, check=True).stdout


def powf_path(bindir, libm):
    """AArch64 and riscv64: powf@GLIBC_2.27 up to its first return, its
    branches left out (llvm-objdump reads every target)."""
    powf = None
    for line in run([f"{bindir}/llvm-objdump", "-T", libm]).splitlines():
        parts = line.split()
        if parts and parts[-1] == "powf" and "GLIBC_2.27" in line and "(GLIBC" not in line:
            powf = (int(parts[0], 16), int(parts[-3], 16))
    if powf is None:
        raise SystemExit("no powf@GLIBC_2.27 in " + libm)
    out = run([f"{bindir}/llvm-objdump", "-d", "--no-show-raw-insn",
               f"--start-address={powf[0]:#x}", f"--stop-address={powf[0] + powf[1]:#x}", libm])
    body = []
    for line in out.splitlines():
        m = re.match(r"\s*[0-9a-f]+:\s+(.*)", line)
        if not m:
            continue
        # ("#" is AArch64's immediate, not a comment.)
        text = re.split(r"\s(//|<)", m.group(1).replace("\t", " ", 1))[0].strip()
        if text.startswith("ret"):
            break
        if not BRANCH.match(text):
            body.append(text)
    return body


def disassemble(libm, start, stop):
    out = run(["objdump", "-d", "--no-show-raw-insn", f"--start-address={start:#x}",
               f"--stop-address={stop:#x}", libm])
    lines = []
    for line in out.splitlines():
        m = re.match(r"\s*([0-9a-f]+):\s+(.*)", line)
        if m:
            lines.append((int(m.group(1), 16), m.group(2).split("#")[0].strip()))
    return lines


def powf_fma_path(libm):
    """The FMA variant's instructions up to its first return, jumps left
    out (the path for a base in (0, 1) falls through every one)."""
    dyn = run(["objdump", "-T", libm])
    ifunc = None
    for line in dyn.splitlines():
        parts = line.split()
        if parts and parts[-1] == "powf" and " iD " in line and "GLIBC_2.27" in line:
            ifunc = int(parts[0], 16)
    if ifunc is None:
        raise SystemExit("no ifunc powf@GLIBC_2.27 in " + libm)
    # The resolver loads the default into %rax and the FMA variant into %rdx.
    variant = None
    out = run(["objdump", "-d", "--no-show-raw-insn", f"--start-address={ifunc:#x}",
               f"--stop-address={ifunc + 64:#x}", libm])
    for line in out.splitlines():
        m = re.search(r"lea\s+\S+\(%rip\),%rdx\s+#\s*([0-9a-f]+)", line)
        if m:
            variant = int(m.group(1), 16)
    if variant is None:
        raise SystemExit("the powf resolver names no FMA variant")
    body = []
    for _, text in disassemble(libm, variant, variant + 1024):
        if text.startswith("ret"):
            break
        if not text.startswith("j"):
            body.append(text)
    return body


def mca(bindir, triple, mcpu, asm, iterations=200):
    out = run([f"{bindir}/llvm-mca", f"-mtriple={triple}", f"-mcpu={mcpu}",
               f"-iterations={iterations}"], "\n".join(asm) + "\n")
    rthroughput = float(re.search(r"Block RThroughput:\s*([0-9.]+)", out).group(1))
    cycles = int(re.search(r"Total Cycles:\s*([0-9]+)", out).group(1))
    return rthroughput, cycles / iterations


def sequence_asm(bindir, plugin, triple, mcpu, ir):
    """The emitted sequence's instructions, and its TargetTransformInfo cost
    as the pass's remark gives it."""
    # The cost model off: the sequence is emitted, and its remark gives the
    # TTI cost of what was emitted (the cheapest candidate).
    opt = subprocess.run([f"{bindir}/opt", "-O2", "-S", f"-mtriple={triple}", f"-mcpu={mcpu}",
                          f"-load-pass-plugin={plugin}", "-fast-specular",
                          "-fast-specular-cost-model=false", "-pass-remarks=fastpow"],
                         input=ir, capture_output=True, text=True, check=True)
    cost = re.search(r"cost ([0-9]+) against", opt.stderr)
    opt = opt.stdout
    asm = run([f"{bindir}/llc", "-O2", f"-mcpu={mcpu}", "-o", "-"], opt)
    body, inside = [], False
    for line in asm.splitlines():
        if line.startswith("seq:"):
            inside = True
            continue
        if inside:
            s = re.split(r"\s*//|\s+#(?![-0-9])", line)[0].strip()
            if s.startswith(".Lfunc_end") or s.startswith("ret"):
                break
            if s and not s.startswith(".") and not s.endswith(":"):
                body.append(s)
    return body, int(cost.group(1)) if cost else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--target", default="x86_64", choices=sorted(TRIPLES))
    ap.add_argument("--libm")
    ap.add_argument("--mcpu")
    args = ap.parse_args()
    triple = TRIPLES[args.target]
    libm = args.libm or LIBM[args.target]
    powf = powf_fma_path(libm) if args.target == "x86_64" else powf_path(args.bindir, libm)
    print(f"glibc powf ({args.target}, {len(powf)} instructions on the fall-through path) "
          "against the emitted sequence (fmul core, clamped base, s = 6.35), scalar and "
          "4-lane vector per lane; llvm-mca cycles per call\n")
    print("| -mcpu | powf throughput | powf chain | sequence instructions "
          "| sequence throughput | sequence chain | throughput ratio | chain ratio "
          "| vector per lane | vector ratio | sequence TTI cost | implied call cost |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for mcpu in (args.mcpu or MCPU[args.target]).split(","):
        seq, cost = sequence_asm(args.bindir, args.plugin, triple, mcpu, SEQUENCE)
        vec, _ = sequence_asm(args.bindir, args.plugin, triple, mcpu, VECTOR_SEQUENCE)
        pt, pc = mca(args.bindir, triple, mcpu, powf)
        st, sc = mca(args.bindir, triple, mcpu, seq)
        vt, _ = mca(args.bindir, triple, mcpu, vec)
        implied = f"{cost * pt / st:.0f}" if cost else "-"
        print(f"| {mcpu} | {pt:.1f} | {pc + 2:.0f} | {len(seq)} | {st:.1f} | {sc:.0f} "
              f"| {pt / st:.2f}x | {(pc + 2) / sc:.2f}x | {vt / 4:.1f} | {pt / (vt / 4):.1f}x "
              f"| {cost if cost else '-'} | {implied} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
