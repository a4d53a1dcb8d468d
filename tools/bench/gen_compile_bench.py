#!/usr/bin/env python3
"""Compile-time benchmark: a generated C file of many small shading functions,
each with two pow calls in a loop, compiled at -O2 plainly, with
-fno-math-errno -fveclib=libmvec (which vectorizes with glibc's vector powf)
and with -fast-specular. Prints the compile-time and .text-size ratios.
--shape reduction sums the shading in C's order instead: a float reduction
without reassociation, which no build vectorizes.

usage: gen_compile_bench.py --clang CLANG --plugin-flags="FLAGS" [--functions N]
                            [--repeat N] [--flags="-O2 ..."] [--shape vector|reduction]
"""
import argparse
import os
import shlex
import subprocess
import sys
import tempfile
import time

# Each function mixes the forms a shader writes: a clamped base, one bounded
# below only, constant and per-material exponents.
TEMPLATE = """
void shade_{i}(float *restrict out, const float *restrict nh, const float *restrict nl,
               const struct material *m, int n) {{
  for (int i = 0; i < n; ++i) {{
    float spec = powf(fmaxf(nh[i], 0.f), {s1}f);
    float rim = powf(fminf(fmaxf(nl[i], 0.f), 1.f), m->shininess);
    out[i] = m->kd * fmaxf(nl[i], 0.f) + m->ks * spec + rim;
  }}
}}
"""

# The same shading summed into one float, in order.
REDUCTION = """
float shade_{i}(const float *restrict nh, const float *restrict nl,
                const struct material *m, int n) {{
  float sum = 0.f;
  for (int i = 0; i < n; ++i) {{
    float spec = powf(fmaxf(nh[i], 0.f), {s1}f);
    float rim = powf(fminf(fmaxf(nl[i], 0.f), 1.f), m->shininess);
    sum += m->kd * fmaxf(nl[i], 0.f) + m->ks * spec + rim;
  }}
  return sum;
}}
"""


def generate(path, count, shape):
    template = TEMPLATE if shape == "vector" else REDUCTION
    with open(path, "w") as f:
        f.write("#include <math.h>\nstruct material { float kd, ks, shininess; };\n")
        for i in range(count):
            f.write(template.format(i=i, s1=6.35 + (i % 50) * 1.7))


def compile_once(clang, flags, src, obj):
    start = time.perf_counter()
    subprocess.run([clang, "-c", src, "-o", obj] + flags, check=True)
    return time.perf_counter() - start


def text_size(obj):
    out = subprocess.run(["size", "-A", obj], check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if parts and parts[0] == ".text":
            return int(parts[1])
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clang", required=True)
    ap.add_argument("--plugin-flags", required=True,
                    help="how clang loads the plugin, e.g. -fpass-plugin=libFastpow.so")
    ap.add_argument("--functions", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3, help="best of N compiles")
    ap.add_argument("--flags", default="-O2", help="the build's own flags (default -O2)")
    ap.add_argument("--shape", choices=["vector", "reduction"], default="vector")
    args = ap.parse_args()
    plugin = shlex.split(args.plugin_flags)
    base = shlex.split(args.flags)
    builds = {"plain": base, "loaded": base + plugin,
              "libmvec": base + ["-fno-math-errno", "-fveclib=libmvec"],
              "fast": base + plugin + ["-mllvm", "-fast-specular"]}
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "gen.c")
        generate(src, args.functions, args.shape)
        runs = {name: [] for name in builds}
        text = {}
        for _ in range(args.repeat):  # Interleaved, so that load hits all alike.
            for name, flags in builds.items():
                obj = os.path.join(tmp, name + ".o")
                runs[name].append(compile_once(args.clang, flags, src, obj))
                text[name] = text_size(obj)
        best = {name: min(times) for name, times in runs.items()}
    print(f"{args.functions} functions ({args.shape} loops), 2 pow calls each, {args.flags}, "
          f"best of {args.repeat}:")
    print(f"  plain {best['plain']:.2f} s; plugin loaded, off {best['loaded']:.2f} s; "
          f"libmvec {best['libmvec']:.2f} s; -fast-specular {best['fast']:.2f} s")
    print(f"  compile time: {best['fast'] / best['libmvec']:.2f}x the libmvec build, "
          f"{best['fast'] / best['plain']:.2f}x the plain build")
    print(f"  .text: plain {text['plain']}, libmvec {text['libmvec']}, -fast-specular "
          f"{text['fast']} bytes ({text['fast'] / text['libmvec']:.2f}x libmvec, "
          f"{text['fast'] / text['plain']:.2f}x plain)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
