#!/usr/bin/env python3
"""Area and clock of the Fastpow unit, the merged multiplier and their references.

For each design of DESIGNS (the Fastpow unit, both cores; mul24, a plain
24x24 multiplier; fmul32, an IEEE binary32 multiplier; fastpow_fmul, that
multiplier merged with the Fastpow unit):
  * Yosys generic gates (`abc -g`, 2-input gates and MUX, plus flip-flops),
    flattened (the totals, and `ltp -noff`: the deepest path between
    flip-flops in gates) and hierarchically (the carry-save array, mul_csa,
    counted on its own);
  * with --ice40-seeds N and nextpnr-ice40 installed: iCE40 HX8K (ct256)
    LUTs and the best and worst max clock over N seeds (fmul32 and
    fastpow_fmul, whose best clocks the bound compares, over at least
    --ice40-bound-seeds, 10), inputs registered
    (a wrapper adds one register per input, so that every path of the design
    runs between flip-flops), and the stage of the critical path.
It prints markdown tables, the overheads (unit - mul24, fastpow_fmul -
fmul32) among them.

--check (the ctest hw-synth) fails when Yosys fails or warns (read_verilog
included; ABC's own notes aside), when a latch is inferred, when a design
has no cells, when the merged unit's cell overhead over fmul32 is above
MERGED_OVERHEAD_BOUND, or (with seeds) when its best clock is below
MERGED_CLOCK_BOUND x fmul32's. Only the Python standard library.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

HW = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(HW, "rtl")
GATES = "AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX"

UNIT = ["fastpow_unit.v", "fp_unpack.v", "fastpow_log.v", "fastpow_exp2.v", "mul_csa.v",
        "valid_pipe.v"]
FMUL = ["fp_unpack.v", "fmul_unpack.v", "fmul_align.v", "fmul_pack.v", "mul_csa.v", "valid_pipe.v"]
# (label, top, WIDE or None, sources)
DESIGNS = [
    ("fastpow_unit WIDE=0 (paper, 8.16)", "fastpow_unit", 0, UNIT),
    ("fastpow_unit WIDE=1 (8.16 + 16.16)", "fastpow_unit", 1, UNIT),
    ("mul24 (24x24, same pipeline)", "mul24", None, ["mul24.v", "mul_csa.v"]),
    ("fmul32 (IEEE binary32 multiplier)", "fmul32", None, ["fmul32.v"] + FMUL),
    ("fastpow_fmul (fmul32 + Fastpow, Fig. 9)", "fastpow_fmul", None,
     ["fastpow_fmul.v", "fastpow_log.v", "fastpow_exp2.v"] + FMUL),
]
# (design, its reference): the overheads printed.
OVERHEADS = [(0, 2), (1, 2), (4, 3)]
# The merged unit against fmul32 (hw/README.md): cells at most 1 + this,
# and a best iCE40 clock at least this fraction of fmul32's.
MERGED_OVERHEAD_BOUND = 0.25
MERGED_CLOCK_BOUND = 0.95


def script(top, wide, sources, flatten):
    s = ["read_verilog " + " ".join(os.path.join(RTL, f) for f in sources)]
    if wide is not None:
        s.append("chparam -set WIDE %d %s" % (wide, top))
    s.append("synth %s-top %s" % ("-flatten " if flatten else "", top))
    s.append("abc -g " + GATES)
    s.append("opt_clean")
    s.append("stat")
    if flatten:
        s.append("ltp -noff")
    return "; ".join(s)


def parse_stat(log):
    """{module: {'cells': n, 'types': {type: n}}} from the last stat."""
    last = log.rfind("Printing statistics.")
    text = log[last:] if last >= 0 else log
    mods, cur = {}, None
    for line in text.splitlines():
        m = re.match(r"^=== (.*) ===$", line.strip())
        if m:
            cur = m.group(1)
            mods[cur] = {"cells": 0, "types": {}}
            continue
        if cur is None:
            continue
        m = re.match(r"^\s+Number of cells:\s+(\d+)", line)
        if m:
            mods[cur]["cells"] = int(m.group(1))
            continue
        m = re.match(r"^\s+(\S+)\s+(\d+)$", line)
        if m and not line.strip().startswith("Number"):
            mods[cur]["types"][m.group(1)] = int(m.group(2))
    return mods


def run(cmd, workdir, name):
    logf = os.path.join(workdir, name + ".log")
    t0 = time.time()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    dt = time.time() - t0
    log = open(logf).read() if os.path.exists(logf) else ""
    return p.returncode, log + p.stdout, dt


def yosys_run(yosys, workdir, name, scr):
    return run([yosys, "-q", "-l", os.path.join(workdir, name + ".log"), "-p", scr], workdir, name)


def is_ff(t):
    return "DFF" in t or "LATCH" in t


def ports(top):
    """[(direction, range or '', name)] of a top module's header."""
    text = open(os.path.join(RTL, top + ".v")).read()
    return re.findall(r"^\s*(input|output)\s+(?:wire|reg)\s+(\[[^\]]+\])?\s*(\w+)", text, re.M)


def ice40_wrapper(top, wide):
    """A module that registers every input of `top`, so that nextpnr's clock
    covers the first stage too (IO-to-register paths are not clocked)."""
    ps = ports(top)
    decl = ", ".join("%s %s %s" % (d, r, n) for d, r, n in ps)
    regs = "".join("  reg %s %s_r;\n" % (r, n) for d, r, n in ps if d == "input" and n != "clk")
    loads = "".join(" %s_r <= %s;" % (n, n) for d, r, n in ps if d == "input" and n != "clk")
    conns = ", ".join(".%s(%s)" % (n, n if (d == "output" or n == "clk") else n + "_r")
                      for d, r, n in ps)
    param = "" if wide is None else " #(.WIDE(%d))" % wide
    return ("module %s_ice40 (%s);\n%s  always @(posedge clk) begin%s end\n"
            "  %s%s u (%s);\nendmodule\n" % (top, decl, regs, loads, top, param, conns))


# The stage a critical path ends in, from the net that its sink flip-flop
# loads (nextpnr names a packed logic cell after its LUT's output net).
STAGE_MARKERS = [("4 (round / 2^eta, pack)", ("u_pack", "u_exp2", "result")),
                 ("3 (final adder, align)", ("product", "u_align", "underflow", "sticky",
                                             "guard", "mant", "exp_field")),
                 ("2 (carry-save array)", ("csa_", "c_w_", "s_w_")),
                 ("1 (unpack, log, operand mux)", ("",))]


def stage_of(sink):
    for stage, marks in STAGE_MARKERS:
        if any(m in sink for m in marks):
            return stage
    return "?"


def ice40(yosys, nextpnr, workdir, top, wide, sources, seeds):
    """(LUTs, [MHz per seed], critical sink of the slowest seed) or an error string."""
    tag = top + ("" if wide is None else "_w%d" % wide)
    wrap = os.path.join(workdir, tag + "_ice40.v")
    with open(wrap, "w") as f:
        f.write(ice40_wrapper(top, wide))
    js = os.path.join(workdir, tag + ".json")
    srcs = " ".join([wrap] + [os.path.join(RTL, f) for f in sources])
    rc, log, _ = yosys_run(yosys, workdir, tag + "_ice40",
                           "read_verilog %s; synth_ice40 -top %s_ice40 -json %s; tee -o %s stat" % (
                               srcs, top, js, os.path.join(workdir, tag + "_ice40.stat")))
    if rc != 0:
        return "%s: synth_ice40 exited %d" % (tag, rc)
    stat = open(os.path.join(workdir, tag + "_ice40.stat")).read()
    m = re.search(r"SB_LUT4\s+(\d+)", stat)
    luts = int(m.group(1)) if m else 0
    mhz, worst_sink = [], ""
    for seed in range(1, seeds + 1):
        name = "%s_seed%d" % (tag, seed)
        rc, log, _ = run([nextpnr, "--hx8k", "--package", "ct256", "--json", js, "--seed", str(seed),
                          "--log", os.path.join(workdir, name + ".log")], workdir, name)
        found = re.findall(r"Max frequency for clock '[^']*': ([\d.]+) MHz", log)
        if rc != 0 or not found:
            return "%s: nextpnr-ice40 seed %d exited %d" % (tag, seed, rc)
        mhz.append(float(found[-1]))
        # The last clock-domain critical path report: its final sink.
        rep = log[log.rfind("Critical path report for clock"):]
        rep = rep[:rep.find("Critical path report for cross-domain")] if "cross-domain" in rep else rep
        sinks = re.findall(r"Sink (\S+)", rep)
        if sinks and mhz[-1] == min(mhz):
            worst_sink = sinks[-1]
    return luts, mhz, worst_sink


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--yosys", default="yosys")
    ap.add_argument("--nextpnr", default=shutil.which("nextpnr-ice40") or "")
    ap.add_argument("--ice40-seeds", type=int, default=0,
                    help="nextpnr-ice40 seeds per design (0: no iCE40 runs)")
    ap.add_argument("--ice40-bound-seeds", type=int, default=10,
                    help="seeds for fmul32 and fastpow_fmul, whose best clocks the bound "
                         "compares (one seed's placement moves the clock by up to 10%%)")
    ap.add_argument("--workdir", default=os.path.join(os.getcwd(), "hw-synth"))
    ap.add_argument("--check", action="store_true", help="fail on errors, latches, bounds")
    ap.add_argument("--no-hier", action="store_true", help="skip the hierarchical runs")
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    errors = []
    flat, hier, depth, times = {}, {}, {}, {}
    for label, top, wide, srcs in DESIGNS:
        tag = top + ("" if wide is None else "_w%d" % wide)
        for flatten in ([True] if args.no_hier else [True, False]):
            name = tag + ("_flat" if flatten else "_hier")
            rc, log, dt = yosys_run(args.yosys, args.workdir, name, script(top, wide, srcs, flatten))
            times[name] = dt
            if rc != 0:
                errors.append("%s: yosys exited %d (log %s/%s.log)" % (name, rc, args.workdir, name))
                continue
            if re.search(r"(?<!No )[Ll]atch inferred", log):
                errors.append("%s: latch inferred" % name)
            for w in re.findall(r"^Warning:.*$", log, re.M):  # Yosys's own (not ABC's)
                errors.append("%s: yosys %s" % (name, w))
            mods = parse_stat(log)
            for mod, st in mods.items():
                if any("LATCH" in t for t in st["types"]):
                    errors.append("%s: latch cells in %s" % (name, mod))
            if flatten:
                st = mods.get(top)
                if not st or st["cells"] <= 0:
                    errors.append("%s: no cells" % name)
                flat[label] = st or {"cells": 0, "types": {}}
                m = re.findall(r"Longest topological path in \S+ \(length=(\d+)\)", log)
                depth[label] = int(m[-1]) if m else 0
            else:
                total = mods.get("design hierarchy", {"cells": 0})["cells"]
                csa = sum(s["cells"] for m, s in mods.items() if "mul_csa" in m)
                # Each module's own cells (instances of other modules aside).
                pieces = {}
                for m, st in mods.items():
                    if m == "design hierarchy":
                        continue
                    own = st["cells"] - sum(n for t, n in st["types"].items()
                                            if not t.startswith("$"))
                    # $paramod$<hash>\\mul_csa, $paramod\\valid_pipe\\STAGES=...
                    pieces[m.split("\\")[1] if m.startswith("$paramod") else m] = own
                hier[label] = (total, csa, total - csa, pieces)

    def ffs(st):
        return sum(n for t, n in st["types"].items() if is_ff(t))

    types = sorted({t for st in flat.values() for t in st["types"]})
    print("## Yosys %s, `synth -flatten; abc -g %s; opt_clean; stat; ltp -noff`\n" % (
        subprocess.run([args.yosys, "-V"], stdout=subprocess.PIPE,
                       universal_newlines=True).stdout.split()[1], GATES))
    print("| module | cells | gates | flip-flops | deepest path (gates) | " +
          " | ".join(t.strip("$_") for t in types) + " |")
    print("|---" * (5 + len(types)) + "|")
    for label, *_ in DESIGNS:
        st = flat.get(label)
        if not st:
            continue
        print("| %s | %d | %d | %d | %d | %s |" % (label, st["cells"], st["cells"] - ffs(st), ffs(st),
              depth.get(label, 0), " | ".join(str(st["types"].get(t, 0)) for t in types)))
    print("\n| overhead | cells | gates | flip-flops | cells / reference |")
    print("|---|---|---|---|---|")
    ratios = {}
    for d, r in OVERHEADS:
        st, ref = flat.get(DESIGNS[d][0]), flat.get(DESIGNS[r][0])
        if not st or not ref or not ref["cells"]:
            continue
        ratios[d] = st["cells"] / ref["cells"]
        print("| %s - %s | %+d | %+d | %+d | %.3f |" % (
            DESIGNS[d][1] + ("" if DESIGNS[d][2] is None else " WIDE=%d" % DESIGNS[d][2]),
            DESIGNS[r][1], st["cells"] - ref["cells"], (st["cells"] - ffs(st)) - (ref["cells"] - ffs(ref)),
            ffs(st) - ffs(ref), ratios[d]))
    if hier:
        print("\n## Hierarchical (`synth` without -flatten): the carry-save array on its own\n")
        print("| module | cells (hierarchy) | mul_csa cells | cells outside mul_csa (gates + flip-flops) |")
        print("|---|---|---|---|")
        for label, *_ in DESIGNS:
            if label in hier:
                total, csa, outside, _ = hier[label]
                print("| %s | %d | %d | %d |" % (label, total, csa, outside))
        ref, merged_label = DESIGNS[3][0], DESIGNS[4][0]
        if ref in hier and merged_label in hier:
            a, b = hier[ref][3], hier[merged_label][3]
            print("\nThe merged unit's overhead by piece (each module's own cells; the top "
                  "module's are its registers and muxes):\n")
            print("| piece | fmul32 | fastpow_fmul | overhead |")
            print("|---|---|---|---|")
            for m in sorted(set(a) | set(b), key=lambda m: (m not in a, m)):
                label = "(top: registers, muxes)" if m in ("fmul32", "fastpow_fmul") else m
                if m == "fastpow_fmul":
                    continue
                va = a.get(m, 0) * (2 if m == "fp_unpack" else 1)
                vb = b.get(m, 0) * (2 if m == "fp_unpack" else 1)
                if m == "fmul32":
                    vb = b.get("fastpow_fmul", 0)
                print("| %s | %d | %d | %+d |" % (label, va, vb, vb - va))
    merged = ratios.get(4)
    if merged is not None and merged > 1 + MERGED_OVERHEAD_BOUND:
        errors.append("fastpow_fmul is %.3fx fmul32's cells: above the bound 1 + %.2f" % (
            merged, MERGED_OVERHEAD_BOUND))

    if args.ice40_seeds > 0 and not args.nextpnr:
        print("\nnextpnr-ice40 not found: no iCE40 figures (apt-get install nextpnr-ice40 fpga-icestorm)")
    elif args.ice40_seeds > 0:
        print("\n## iCE40 HX8K (ct256), Yosys `synth_ice40` and nextpnr-ice40, inputs registered\n")
        print("| module | LUTs | seeds | best MHz | worst MHz | critical path ends in stage | its sink |")
        print("|---|---|---|---|---|---|---|")
        best = {}
        for i, (label, top, wide, srcs) in enumerate(DESIGNS):
            t0 = time.time()
            seeds = max(args.ice40_seeds, args.ice40_bound_seeds) if i in (3, 4) else args.ice40_seeds
            r = ice40(args.yosys, args.nextpnr, args.workdir, top, wide, srcs, seeds)
            times[(top if wide is None else "%s_w%d" % (top, wide)) + "_ice40"] = time.time() - t0
            if isinstance(r, str):
                errors.append(r)
                continue
            luts, mhz, sink = r
            best[i] = max(mhz)
            print("| %s | %d | 1..%d | %.2f | %.2f | %s | `%s` |" % (
                label, luts, len(mhz), max(mhz), min(mhz), stage_of(sink), sink))
        if 3 in best and 4 in best:
            ratio = best[4] / best[3]
            print("\nfastpow_fmul's best clock / fmul32's: %.3f (bound %.2f)" % (ratio, MERGED_CLOCK_BOUND))
            if ratio < MERGED_CLOCK_BOUND:
                errors.append("fastpow_fmul's best iCE40 clock is %.3fx fmul32's: below %.2f" % (
                    ratio, MERGED_CLOCK_BOUND))
    print("\ntime: " + ", ".join("%s %.1f s" % (k, v) for k, v in times.items()))
    for e in errors:
        print("ERROR: " + e)
    if args.check and errors:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
