#!/usr/bin/env python3
"""Scale of the pass: its own time (opt -time-passes) on generated modules
with 10, 1,000 and 100,000 pow calls, one clamped and one guarded call per
function, and the time per call, which must stay flat.

usage: scale.py --bindir /usr/lib/llvm-22/bin --plugin build/lib/libFastpow.so
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

FUNCTION = """define float @f{i}(float %x, float %s) {{
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %a = call float @powf(float %c, float 0x4019666660000000)
  %b = call float @powf(float %lo, float %s)
  %r = fadd float %a, %b
  ret float %r
}}
"""


def pass_seconds(opt, plugin, path):
    r = subprocess.run([opt, f"-load-pass-plugin={plugin}", "-passes=fastpow<no-cost-model>",
                        "-time-passes", "-disable-output", path],
                       capture_output=True, text=True, check=True)
    for line in r.stderr.splitlines():
        if "FastpowPass" in line:
            # The wall time is the last number before the name.
            numbers = re.findall(r"([0-9]+\.[0-9]+) \(", line)
            return float(numbers[-1])
    raise RuntimeError("no FastpowPass line in -time-passes output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--calls", default="10,1000,100000")
    args = ap.parse_args()
    opt = os.path.join(args.bindir, "opt")
    print("| pow calls | pass time | per call |")
    print("|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for calls in [int(c) for c in args.calls.split(",")]:
            path = os.path.join(tmp, f"m{calls}.ll")
            with open(path, "w") as f:
                f.write("declare float @powf(float, float)\n")
                for i in range(max(1, calls // 2)):
                    f.write(FUNCTION.format(i=i))
            seconds = pass_seconds(opt, args.plugin, path)
            print(f"| {calls} | {seconds * 1e3:.2f} ms | {seconds / calls * 1e6:.2f} us |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
