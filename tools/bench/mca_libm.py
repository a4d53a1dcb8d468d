#!/usr/bin/env python3
"""The library call's side of the cost model, from llvm-mca: glibc's powf
(the ifunc variant an FMA-capable CPU takes, disassembled from libm.so.6),
its fall-through path for a base in (0, 1) and a normal result, as block
reciprocal throughput and as a dependent chain (the result fed back as the
next base), beside the same figures for the emitted scalar sequence (the
fmul core on a clamped base, s = 6.35, through clang's -O2 pipeline), for
each CPU named. These figures do not move with machine load.

usage: mca_libm.py --bindir /usr/lib/llvm-22/bin --plugin build/lib/libFastpow.so
                   [--libm /lib/x86_64-linux-gnu/libm.so.6] [--mcpu znver5,sapphirerapids]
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


def run(cmd, stdin=None):
    return subprocess.run(cmd, input=stdin, capture_output=True, text=True, check=True).stdout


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


def mca(bindir, mcpu, asm, iterations=200):
    out = run([f"{bindir}/llvm-mca", f"-mcpu={mcpu}", f"-iterations={iterations}"],
              "\n".join(asm) + "\n")
    rthroughput = float(re.search(r"Block RThroughput:\s*([0-9.]+)", out).group(1))
    cycles = int(re.search(r"Total Cycles:\s*([0-9]+)", out).group(1))
    return rthroughput, cycles / iterations


def sequence_asm(bindir, plugin, mcpu):
    opt = run([f"{bindir}/opt", "-O2", "-S", "-mtriple=x86_64-unknown-linux-gnu",
               f"-mcpu={mcpu}", f"-load-pass-plugin={plugin}", "-fast-specular",
               "-fast-specular-cost-model=false"], SEQUENCE)
    asm = run([f"{bindir}/llc", "-O2", f"-mcpu={mcpu}", "-o", "-"], opt)
    body, inside = [], False
    for line in asm.splitlines():
        if line.startswith("seq:"):
            inside = True
            continue
        if inside:
            s = line.split("#")[0].strip()
            if s.startswith(".Lfunc_end") or s.startswith("ret"):
                break
            if s and not s.startswith(".") and not s.endswith(":"):
                body.append(s)
    return body


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--libm", default="/lib/x86_64-linux-gnu/libm.so.6")
    ap.add_argument("--mcpu", default="znver5,sapphirerapids")
    args = ap.parse_args()
    powf = powf_fma_path(args.libm)
    print(f"glibc powf (FMA variant, {len(powf)} instructions on the fall-through path) "
          "against the emitted scalar sequence (fmul core, clamped base, s = 6.35); "
          "llvm-mca cycles per call\n")
    print("| -mcpu | powf throughput | powf chain | sequence instructions "
          "| sequence throughput | sequence chain | throughput ratio | chain ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for mcpu in args.mcpu.split(","):
        seq = sequence_asm(args.bindir, args.plugin, mcpu)
        pt, pc = mca(args.bindir, mcpu, powf)
        st, sc = mca(args.bindir, mcpu, seq)
        print(f"| {mcpu} | {pt:.1f} | {pc:.0f} | {len(seq)} | {st:.1f} | {sc:.0f} "
              f"| {pt / st:.2f}x | {pc / sc:.2f}x |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
