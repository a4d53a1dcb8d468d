#!/usr/bin/env python3
"""Yosys area comparison of the Fastpow unit and a plain 24x24 multiplier.

Synthesizes, to generic gates (Yosys `abc -g`, 2-input gates and MUX, plus
flip-flops), each design of DESIGNS:
  fastpow_unit WIDE=0 (the paper's 8.16 unit), fastpow_unit WIDE=1, mul24
once flattened (the totals) and once hierarchically (the carry-save array,
mul_csa, counted on its own), and prints markdown tables: cells, gates,
flip-flops, cells by type, and the unit's overhead = unit - mul24.

--check (the ctest hw-synth) fails when Yosys fails or warns (read_verilog
included; ABC's own notes aside), when a latch is inferred, or when a unit
has no cells. Only the Python standard library.
"""
import argparse
import os
import re
import subprocess
import sys
import time

HW = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(HW, "rtl")
GATES = "AND,NAND,OR,NOR,XOR,XNOR,ANDNOT,ORNOT,MUX"

# (label, top, WIDE or None, sources)
DESIGNS = [
    ("fastpow_unit WIDE=0 (paper, 8.16)", "fastpow_unit", 0, ["fastpow_unit.v", "mul_csa.v"]),
    ("fastpow_unit WIDE=1 (8.16 + 16.16)", "fastpow_unit", 1, ["fastpow_unit.v", "mul_csa.v"]),
    ("mul24 (24x24, same pipeline)", "mul24", None, ["mul24.v", "mul_csa.v"]),
]


def script(top, wide, sources, flatten):
    s = ["read_verilog " + " ".join(os.path.join(RTL, f) for f in sources)]
    if wide is not None:
        s.append("chparam -set WIDE %d %s" % (wide, top))
    s.append("synth %s-top %s" % ("-flatten " if flatten else "", top))
    s.append("abc -g " + GATES)
    s.append("opt_clean")
    s.append("stat")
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


def run(yosys, workdir, name, scr):
    logf = os.path.join(workdir, name + ".log")
    t0 = time.time()
    p = subprocess.run([yosys, "-q", "-l", logf, "-p", scr], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    dt = time.time() - t0
    log = open(logf).read() if os.path.exists(logf) else ""
    return p.returncode, log + p.stdout, dt


def is_ff(t):
    return "DFF" in t or "LATCH" in t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--yosys", default="yosys")
    ap.add_argument("--workdir", default=os.path.join(os.getcwd(), "hw-synth"))
    ap.add_argument("--check", action="store_true", help="fail on errors/latches")
    ap.add_argument("--no-hier", action="store_true", help="skip the hierarchical runs")
    args = ap.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    errors = []
    flat, hier, times = {}, {}, {}
    for label, top, wide, srcs in DESIGNS:
        tag = top + ("" if wide is None else "_w%d" % wide)
        for flatten in ([True] if args.no_hier else [True, False]):
            name = tag + ("_flat" if flatten else "_hier")
            rc, log, dt = run(args.yosys, args.workdir, name, script(top, wide, srcs, flatten))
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
            else:
                csa = {m: s for m, s in mods.items() if "mul_csa" in m}
                own = mods.get(top, {"cells": 0, "types": {}})
                total = mods.get("design hierarchy", {"cells": 0})["cells"]
                insts = sum(n for t, n in own["types"].items() if "mul_csa" in t)
                hier[label] = (total, own["cells"] - insts, sum(s["cells"] for s in csa.values()))

    types = sorted({t for st in flat.values() for t in st["types"]})
    print("## Yosys %s, `synth -flatten; abc -g %s; opt_clean; stat`\n" % (
        subprocess.run([args.yosys, "-V"], stdout=subprocess.PIPE,
                       universal_newlines=True).stdout.split()[1], GATES))
    print("| module | cells | gates | flip-flops | " + " | ".join(t.strip("$_") for t in types) + " |")
    print("|---" * (4 + len(types)) + "|")
    for label, *_ in DESIGNS:
        st = flat.get(label)
        if not st:
            continue
        ff = sum(n for t, n in st["types"].items() if is_ff(t))
        print("| %s | %d | %d | %d | %s |" % (label, st["cells"], st["cells"] - ff, ff,
              " | ".join(str(st["types"].get(t, 0)) for t in types)))
    mul = flat.get(DESIGNS[2][0])
    if mul:
        mff = sum(n for t, n in mul["types"].items() if is_ff(t))
        print("\n| overhead = unit - mul24 | cells | gates | flip-flops | cells / mul24 |")
        print("|---|---|---|---|---|")
        for label, *_ in DESIGNS[:2]:
            st = flat.get(label)
            if not st:
                continue
            ff = sum(n for t, n in st["types"].items() if is_ff(t))
            print("| %s | %+d | %+d | %+d | %.2f |" % (label, st["cells"] - mul["cells"],
                  (st["cells"] - ff) - (mul["cells"] - mff), ff - mff, st["cells"] / mul["cells"]))
    if hier:
        print("\n## Hierarchical (`synth` without -flatten): the carry-save array on its own\n")
        print("| module | cells (hierarchy) | mul_csa cells | cells outside mul_csa (gates + flip-flops) |")
        print("|---|---|---|---|")
        for label, *_ in DESIGNS:
            if label in hier:
                total, own, csa = hier[label]
                print("| %s | %d | %d | %d |" % (label, total, csa, own))
    print("\nyosys time: " + ", ".join("%s %.1f s" % (k, v) for k, v in times.items()))
    for e in errors:
        print("ERROR: " + e)
    if args.check and errors:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
