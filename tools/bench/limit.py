#!/usr/bin/env python3
"""The machine's limit for each shading loop: the vectorized loop body of
every row of tools/bench/rows.c, compiled with -fast-specular for one ISA
and CPU, put through llvm-mca for that CPU. For each loop it gives the
instructions per vector iteration, the elements an iteration computes, the
throughput bound (llvm-mca's block reciprocal throughput: the busiest
resource, or the dispatch width), llvm-mca's simulated cycles per iteration
(the bound plus what the dependences and the scheduler's model add), and
both per element. With --bench (fastpow_bench's JSON, --benchmark_format=json)
it adds the measured cycles per element of the host's rows at the clock
this script measures (a chain of dependent adds), and the measured time's
share of the bound ("of bound": bound / measured; 1.00 is the machine's
limit). Compile-only for other ISAs: no timing there.

usage: limit.py --clang clang-22 --bindir /usr/lib/llvm-22/bin
                --plugin build/lib/libFastpow.so [--bench bench.json] [--isa NAME ...]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROWS = os.path.join(HERE, "rows.c")

# name, clang target flags, llvm-mca CPUs, the bench's flag set that times
# the same code on an x86 host (or None), vscale for a scalable width
# (the vector register's bits / 128 on SVE, VLEN / 64 on RVV).
ISAS = [
    ("AVX-512", ["--target=x86_64-linux-gnu", "-march=znver5"], ["znver5"], "native", 0),
    ("AVX-512", ["--target=x86_64-linux-gnu", "-march=sapphirerapids"], ["sapphirerapids"], None, 0),
    ("AVX2", ["--target=x86_64-linux-gnu", "-march=x86-64-v3"], ["znver3", "znver5"], "v3", 0),
    ("SSE2", ["--target=x86_64-linux-gnu"], ["znver3", "znver5"], "O3", 0),
    ("NEON", ["--target=aarch64-linux-gnu", "-mcpu=neoverse-v2"], ["neoverse-v2"], None, 1),
    ("SVE", ["--target=aarch64-linux-gnu", "-mcpu=neoverse-v1"], ["neoverse-v1"], None, 2),
    ("RVV", ["--target=riscv64-linux-gnu", "-mcpu=spacemit-x60"], ["spacemit-x60"], None, 4),
]

# The rows (rows.c's kernels) and the policy they are built with.
SHAPES = [
    ("clamped", "clamped", []),
    ("invariant", "invariant", []),
    ("below_only", "max(0, x)", []),
    ("per_element", "per material", []),
    ("unknown", "unclamped", []),
    ("integer", "pow(x, 35)", []),
    ("invariant", "invariant (total)", ["-mllvm", "-fast-specular-policy=total"]),
    ("below_only", "max(0, x) (total)", ["-mllvm", "-fast-specular-policy=total"]),
    ("per_element", "per material (total)", ["-mllvm", "-fast-specular-policy=total"]),
    ("unknown", "unclamped (total)", ["-mllvm", "-fast-specular-policy=total"]),
]


def compile_rows(args, isa_flags, policy, workdir):
    """The assembly of rows.c and the loop vectorizer's remarks."""
    asm = os.path.join(workdir, "rows.s")
    cmd = [args.clang, "-O3", "-S", "-o", asm, ROWS, "-DKERNEL(n)=n",
           f"-fpass-plugin={args.plugin}", "-mllvm", "-fast-specular",
           "-Rpass=loop-vectorize"] + isa_flags + policy
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(done.stderr.strip().splitlines()[-1] if done.stderr else "clang failed")
    with open(asm) as f:
        return f.read(), done.stderr


def widths(remarks):
    """Source line -> elements per vector iteration ('16', 'vscale x 4')
    times the interleave count, from -Rpass=loop-vectorize."""
    out = {}
    for m in re.finditer(r"rows\.c:(\d+):\d+: remark: vectorized loop \(vectorization width: "
                         r"(vscale x )?(\d+), interleaved count: (\d+)\)", remarks):
        # The main vector loop's remark, not its epilogue's: the most elements.
        width = (bool(m.group(2)), int(m.group(3)) * int(m.group(4)))
        line = int(m.group(1))
        if line not in out or width[1] > out[line][1]:
            out[line] = width
    return out


def kernel_lines():
    """Kernel name -> the line of its loop statement in rows.c."""
    lines = {}
    current = None
    with open(ROWS) as f:
        for number, text in enumerate(f, 1):
            m = re.match(r"\s*\w[\w ]*\bKERNEL\((\w+)\)", text)
            if m:
                current = m.group(1)
            elif current and re.match(r"\s*for \(", text):
                lines[current] = number
                current = None
    return lines


def loop_body(asm, function, triple):
    """The instructions of the function's first innermost loop, from its
    header to the branch back (a cold path placed after it is left out)."""
    m = re.search(rf"^{function}:.*?(?=^\s*\.Lfunc_end)", asm, re.S | re.M)
    if not m:
        return []
    body, header = [], None
    for line in m.group(0).splitlines():
        s = line.split("//")[0]
        if not triple.startswith("aarch64"):  # AArch64 writes immediates with '#'.
            s = s.split("#")[0]
        s = s.strip()
        if header is None:
            if "Inner Loop Header" in line:
                header = line.split(":")[0].strip()
            continue
        if not s or s.startswith(".") or s.endswith(":"):
            continue
        body.append(s)
        if re.search(rf"(?<![\w.]){re.escape(header)}(?!\w)", s):
            break
    return body


def mca(args, mcpu, triple, body):
    done = subprocess.run([f"{args.bindir}/llvm-mca", f"-mtriple={triple}", f"-mcpu={mcpu}",
                           "-iterations=500"], input="\n".join(body) + "\n",
                          capture_output=True, text=True)
    if done.returncode != 0:
        return None
    cycles = int(re.search(r"Total Cycles:\s*(\d+)", done.stdout).group(1))
    bound = float(re.search(r"Block RThroughput:\s*([0-9.]+)", done.stdout).group(1))
    return bound, cycles / 500.0


def host_ghz(args):
    """The host's clock: a chain of 2^30 dependent adds, one a cycle."""
    with tempfile.TemporaryDirectory() as d:
        src, exe = os.path.join(d, "clock.c"), os.path.join(d, "clock")
        with open(src, "w") as f:
            f.write("int main(void){unsigned long x=0;for(unsigned long i=0;i<(1ul<<27);++i)"
                    "__asm__ volatile(\"add $1,%0\\n\\tadd $1,%0\\n\\tadd $1,%0\\n\\tadd $1,%0\\n\\t"
                    "add $1,%0\\n\\tadd $1,%0\\n\\tadd $1,%0\\n\\tadd $1,%0\":\"+r\"(x));return (int)x&1;}\n")
        subprocess.run([args.clang, "-O2", src, "-o", exe], check=True)
        best = None
        for _ in range(3):
            start = time.perf_counter()
            subprocess.run([exe])
            elapsed = time.perf_counter() - start
            best = elapsed if best is None else min(best, elapsed)
        return (1 << 30) / best / 1e9


def bench_times(path):
    """(row, flag set index, build) -> ns per element, from fastpow_bench's
    JSON (--benchmark_out_format=json; medians where it has aggregates)."""
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        m = re.match(r"(\w+)/(\d+)/(\w+)", b["name"])
        if not m:
            continue
        out[(m.group(1), int(m.group(2)), m.group(3))] = 1e9 / b["items_per_second"]
    return out, data.get("context", {})


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clang", default="clang-22")
    ap.add_argument("--bindir", default="/usr/lib/llvm-22/bin")
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--bench", help="fastpow_bench --benchmark_format=json output")
    ap.add_argument("--flagsets", default="O3,O3_novec,native,native_novec,fastmath,fastmath_novec,"
                    "O3_fastmath,Os,v3", help="the bench's flag sets, in its order")
    ap.add_argument("--isa", action="append", help="only these ISAs (AVX-512, AVX2, SSE2, NEON, SVE, RVV)")
    args = ap.parse_args()

    times, ghz = {}, None
    if args.bench:
        times, _ = bench_times(args.bench)
        ghz = host_ghz(args)
    flagsets = args.flagsets.split(",")
    lines = kernel_lines()
    print("| ISA | llvm-mca CPU | loop | elements / iteration | instructions / iteration "
          "| vector instructions | llvm-mca bound / element | 4-pipe bound / element "
          "| llvm-mca / element | measured / element | of bound |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for isa, flags, cpus, flagset, vscale in ISAS:
        if args.isa and isa not in args.isa:
            continue
        triple = flags[0].split("=")[1]
        for policy in ([], ["-mllvm", "-fast-specular-policy=total"]):
            with tempfile.TemporaryDirectory() as d:
                try:
                    asm, remarks = compile_rows(args, flags, policy, d)
                except RuntimeError as e:
                    print(f"| {isa} | {', '.join(cpus)} | (not built: {e}) |||||||||")
                    break
            vf = widths(remarks)
            for kernel, label, shape_policy in SHAPES:
                if shape_policy != policy:
                    continue
                if lines.get(kernel, 0) not in vf:
                    print(f"| {isa} | {', '.join(cpus)} | {label} | (not vectorized: the call kept) ||||||||||")
                    continue
                scalable, lanes = vf[lines[kernel]]
                elements = lanes * (vscale if scalable else 1)
                body = loop_body(asm, kernel, triple)
                for cpu in cpus:
                    r = mca(args, cpu, triple, body) if body else None
                    if r is None:
                        print(f"| {isa} | {cpu} | {label} | | | (no loop) ||||||")
                        continue
                    mca_bound, sim = r
                    # Four vector pipes (every x86 core here; Zen 5 at 512
                    # bits, where llvm-mca's znver5 model, Zen 4's, splits
                    # each 512-bit operation in two and so is no bound).
                    vector = sum(1 for s in body if re.search(r"%[xyz]mm|%k[0-7]", s))
                    pipes = vector / 4.0
                    full_width = isa == "AVX-512" and cpu == "znver5"
                    bound = pipes if full_width else max(mca_bound, pipes)
                    measured, share = "", ""
                    build = "total" if policy else "fast"
                    index = flagsets.index(flagset) if flagset in flagsets else -1
                    ns = times.get((kernel, index, build)) if cpu == cpus[-1] or len(cpus) == 1 else None
                    if ns is not None and ghz:
                        cyc = ns * ghz
                        measured = f"{cyc:.2f}"
                        share = f"{bound / elements / cyc:.2f}"
                    width = f"{'vscale x ' if scalable else ''}{lanes}" + (f" = {elements}" if scalable else "")
                    print(f"| {isa} | {cpu} | {label} | {width} | {len(body)} | {vector if triple.startswith('x86') else ''} "
                          f"| {mca_bound / elements:.3f} | {f'{pipes / elements:.3f}' if triple.startswith('x86') else ''} "
                          f"| {sim / elements:.3f} | {measured} | {share} |")
    if ghz:
        print(f"\nHost clock, measured: {ghz:.2f} GHz (cycles per element = ns per element times it).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
