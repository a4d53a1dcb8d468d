#!/usr/bin/env python3
"""Differential fuzzer for the fastpow pass.

Generates modules of random functions: pow(base(x), s) over every call form
the pass handles (llvm.pow, powf, llvm.powi) with random base expressions
(clamps in every order and NaN flavour, selects on fcmp, fabs, fneg, 1 - x,
products, half and bfloat round trips), constant and run-time exponents and
random fast-math flags, each with a twin that returns base(x). Every module
runs through opt with the plugin under each configuration (the verifier
after each pass), then both the original and the transformed module run
under lli on crossed special and random inputs. The oracle, per input:

  - inside the domain the transformation promises (base in [0, 1], not NaN;
    exponent in range), the variant's bound: |fast - pow| <= 0.0197, or
    n ulps relative for a multiply chain;
  - outside it, the original's bits (guard, leave); under policy=total, the
    original's bits on IEEE special inputs (no bound is promised elsewhere
    outside [0, 1] yet);
  - (bases also come through phis, assumed bounds and nofpclass(nan));
  - inputs that make the original poison (nnan/ninf violated) are skipped;
  - under -O3 with 'fast' calls LLVM may rewrite the base first (see
    acceptable), where a result within the bound of the baseline's counts.

usage: fastpow_fuzz.py --bindir DIR --plugin LIB [--modules N] [--seed S]
                       [--lli-arg=ARG ...]
"""
import argparse
import math
import os
import random
import struct
import subprocess
import sys
import tempfile

BOUND = 0.0197

# name, the pipeline under test, the baseline it is compared with (None:
# the module as generated). The O3 run is compared with O3 without
# -fast-specular, so that LLVM's own afn rewrites are on both sides.
CONFIGS = [
    ("guard", "-passes=fastpow<no-cost-model>", None),
    ("guard-paper", "-passes=fastpow<variant=paper;no-cost-model>", None),
    ("leave", "-passes=fastpow<policy=leave>", None),
    ("o3", "-fast-specular -passes=default<O3>", "-passes=default<O3>"),
    ("total", "-passes=fastpow<policy=total;no-cost-model>", None),
    ("no-chain", "-passes=fastpow<max-chain=0;no-cost-model>", None),
    # An error budget: the cheapest rung within 1e-4 (poly5), every call in
    # scope (exponents below 1 too), held to that rung's bound.
    ("budget", "-passes=fastpow<max-abs-error=1e-4;no-cost-model>", None),
]
# The bound each configuration promises in the domain (default: BOUND).
CONFIG_BOUNDS = {"budget": 2.4e-5}

SPECIAL_BASES = [0.0, -0.0, 1e-45, 1.1754942e-38, 1.1754944e-38, 2.0 ** -133,
                 1 - 2.0 ** -24, 1 - 2.0 ** -12, 1.0, 1 + 2.0 ** -23, 0.5, 0.25,
                 0.75, 0.76067, -0.5, -1.0, 2.0, 1e30, math.inf, -math.inf,
                 math.nan, 0.999]
SPECIAL_EXPONENTS = [0.0, -0.0, 2.0 ** -16, 1e-40, 0.5, 1.0, 2.0, 3.0, 4.2, 6.35,
                     35.0, 60.0, 255.99998, 256.0, 1425.0, 65535.0, 1e6, -1.0,
                     -2.5, math.inf, math.nan]
CONST_EXPONENTS = [0.0, 0.5, 1.0, 2.0, 3.0, 0.004, 4.2, 6.35, 10.5, 35.0, 47.3,
                   60.0, 100.0, 255.99998, 256.0, 1000.0, 1425.0, -2.5, 1e6]
FLAG_NAMES = ["nnan", "ninf", "nsz", "arcp", "contract", "afn", "reassoc"]


def bits(f):
    return struct.unpack("<I", struct.pack("<f", f))[0]


def flt(b):
    return struct.unpack("<f", struct.pack("<I", b))[0]


def ir_float(f):
    """A float constant as LLVM IR writes it (the double of its bits)."""
    d = struct.unpack("<Q", struct.pack("<d", flt(bits(f))))[0]
    return "0x%016X" % d


class Gen:
    def __init__(self, rng):
        self.rng = rng
        self.n = 0

    def tmp(self):
        self.n += 1
        return "%%t%d" % self.n

    def const(self):
        return ir_float(self.rng.choice([0.0, -0.0, 1.0, 0.5, 0.25, 2.0, -1.0, 1e-40, 0.9]))

    def base(self, lines, depth):
        """Emits a random base expression of %x; returns its value."""
        v = "%x"
        for _ in range(depth):
            op = self.rng.randrange(13)
            t = self.tmp()
            if op in (0, 1):  # minnum/maxnum clamp, either operand order
                f = self.rng.choice(["minnum", "maxnum", "minimum", "maximum"])
                a, b = (v, self.const()) if self.rng.random() < 0.5 else (self.const(), v)
                lines.append(f"  {t} = call float @llvm.{f}.f32(float {a}, float {b})")
            elif op == 2:  # the full clamp
                lo = self.tmp()
                lines.append(f"  {lo} = call float @llvm.maxnum.f32(float {v}, float 0.0)")
                lines.append(f"  {t} = call float @llvm.minnum.f32(float {lo}, float 1.0)")
            elif op == 3:  # select on a compare of the selected value
                c = self.tmp()
                pred = self.rng.choice(["ogt", "oge", "olt", "ole", "ugt", "ult", "one", "ueq"])
                k = self.const()
                lines.append(f"  {c} = fcmp {pred} float {v}, {k}")
                if self.rng.random() < 0.5:
                    lines.append(f"  {t} = select i1 {c}, float {v}, float {k}")
                else:
                    lines.append(f"  {t} = select i1 {c}, float {k}, float {v}")
            elif op == 4:
                lines.append(f"  {t} = call float @llvm.fabs.f32(float {v})")
            elif op == 5:
                lines.append(f"  {t} = fneg float {v}")
            elif op == 6:
                lines.append(f"  {t} = fsub float 1.0, {v}")
            elif op == 7:
                lines.append(f"  {t} = fmul float {v}, {self.const()}")
            elif op == 8:  # through half and back
                h = self.tmp()
                lines.append(f"  {h} = fptrunc float {v} to half")
                lines.append(f"  {t} = fpext half {h} to float")
            elif op == 9:  # through bfloat or double and back
                h = self.tmp()
                if self.rng.random() < 0.5:
                    lines.append(f"  {h} = fptrunc float {v} to bfloat")
                    lines.append(f"  {t} = fpext bfloat {h} to float")
                else:
                    lines.append(f"  {h} = fpext float {v} to double")
                    lines.append(f"  {t} = fptrunc double {h} to float")
            elif op == 10:
                if self.rng.random() < 0.5:
                    lines.append(f"  {t} = fmul float {v}, {v}")
                else:  # a vector lane, as SLP packs clamps
                    w = self.tmp()
                    lines.append(f"  {w} = insertelement <4 x float> splat (float 0.5), float {v}, i32 2")
                    lines.append(f"  {t} = extractelement <4 x float> {w}, i32 2")
            elif op == 12:  # a phi of two arms, the value on one of them
                self.n += 1
                k, c = self.n, self.tmp()
                pred = self.rng.choice(["olt", "ogt", "uge"])
                lines.append(f"  {c} = fcmp {pred} float {v}, {self.const()}")
                lines.append(f"  br i1 {c}, label %then{k}, label %else{k}")
                lines.append(f"then{k}:")
                lines.append(f"  br label %join{k}")
                lines.append(f"else{k}:")
                lines.append(f"  br label %join{k}")
                lines.append(f"join{k}:")
                lines.append(f"  {t} = phi float [ {v}, %then{k} ], [ {self.const()}, %else{k} ]")
            else:
                lines.append(f"  {t} = fadd float {v}, {self.const()}")
            v = t
        return v


def make_function(gen, i):
    rng = gen.rng
    form = rng.choice(["llvm.pow", "powf", "powi"])
    runtime = rng.random() < 0.35
    # Any subset of the fast-math flags, or all of them as 'fast'.
    flags = "fast" if rng.random() < 0.1 else " ".join(
        f for f in FLAG_NAMES if rng.random() < 0.25)
    body = []
    b = gen.base(body, rng.randrange(0, 4))
    if form == "powi":
        exponent = "%n" if runtime else "%d" % rng.choice([0, 1, 2, 3, 5, 35, 100, 255, 1000, -2])
        call = f"call {flags} float @llvm.powi.f32.i32(float {b}, i32 {exponent})"
        sig = "float %x, i32 %n" if runtime else "float %x"
    else:
        s = "%s" if runtime else ir_float(rng.choice(CONST_EXPONENTS))
        callee = "@llvm.pow.f32" if form == "llvm.pow" else "@powf"
        call = f"call {flags} float {callee}(float {b}, float {s})"
        sig = "float %x, float %s" if runtime else "float %x"
    text = "\n".join(body)
    # Facts the pass may use that the twin does not state: an assumed bound
    # on the base (inputs breaking it are skipped), and nofpclass(nan) on x.
    assume = rng.choice([None, None, "oge 0.0", "ole 1.0"])
    facts = ""
    if assume:
        facts = (f"  %assumed = fcmp {assume.split()[0]} float {b}, {assume.split()[1]}\n"
                 f"  call void @llvm.assume(i1 %assumed)\n")
    nonan = rng.random() < 0.15
    psig = sig.replace("float %x", "float nofpclass(nan) %x") if nonan else sig
    fn = (f"define float @base{i}({sig}) {{\n{text}\n  ret float {b}\n}}\n"
          f"define float @pow{i}({psig}) {{\n{text}\n{facts}  %r = {call}\n  ret float %r\n}}\n")
    meta = {"form": form, "runtime": runtime, "flags": flags.split(), "exponent": None,
            "assume": assume, "nonan": nonan}
    if not runtime:
        meta["exponent"] = int(exponent) if form == "powi" else struct.unpack(
            "<d", struct.pack("<Q", int(s, 16)))[0]
    return fn, meta


# Odd shapes and declarations the pass must leave alone or handle without a
# crash or a verifier error; each is a module of its own (several redeclare
# pow functions). Run through every configuration, never executed.
ODD_MODULES = [
    # half, x86_fp80, scalable and fixed vectors, double vectors.
    """define half @h(half %x) {
  %r = call half @llvm.pow.f16(half %x, half 0xH4000)
  ret half %r
}
define x86_fp80 @l(x86_fp80 %x) {
  %r = call x86_fp80 @powl(x86_fp80 %x, x86_fp80 0xK40008000000000000000)
  ret x86_fp80 %r
}
declare x86_fp80 @powl(x86_fp80, x86_fp80)
define <vscale x 4 x float> @sv(<vscale x 4 x float> %x) {
  %r = call <vscale x 4 x float> @llvm.pow.nxv4f32(<vscale x 4 x float> %x, <vscale x 4 x float> splat (float 2.5))
  ret <vscale x 4 x float> %r
}
define <4 x float> @v(<4 x float> %x, <4 x float> %s) {
  %lo = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %x, <4 x float> zeroinitializer)
  %c = call <4 x float> @llvm.minnum.v4f32(<4 x float> %lo, <4 x float> splat (float 1.0))
  %a = call nnan <4 x float> @llvm.pow.v4f32(<4 x float> %c, <4 x float> %s)
  %b = call fast <4 x float> @llvm.pow.v4f32(<4 x float> %x, <4 x float> splat (float 6.5))
  %r = fadd <4 x float> %a, %b
  ret <4 x float> %r
}
define <2 x double> @vd(<2 x double> %x, <2 x double> %s) {
  %r = call afn <2 x double> @llvm.pow.v2f64(<2 x double> %x, <2 x double> %s)
  ret <2 x double> %r
}
""",
    # Wrong arity and wrong types for the library names.
    """declare float @powf(float)
define float @f(float %x) {
  %r = call float @powf(float %x)
  ret float %r
}
declare double @pow(float, float)
define double @g(float %x) {
  %r = call double @pow(float %x, float 2.5)
  ret double %r
}
""",
    # Indirect calls, musttail, an unreachable block, constant expressions.
    """declare float @powf(float, float)
define float @ind(ptr %fp, float %x) {
  %r = call float %fp(float %x, float 2.5)
  ret float %r
}
define float @mt(float %x, float %s) {
  %r = musttail call float @powf(float %x, float %s)
  ret float %r
}
define float @dead(float %x) {
entry:
  ret float %x
unreachable.bb:
  %r = call float @powf(float %r, float 2.5)
  br label %unreachable.bb
}
define float @ce(float %s) {
  %r = call float @powf(float bitcast (i32 1056964608 to float), float %s)
  %q = call float @powf(float %s, float bitcast (i32 1075838976 to float))
  %t = fadd float %r, %q
  ret float %t
}
""",
    # powi of every width, a vector exponent, strictfp, optnone, a phi base.
    """define float @pw(float %x, i16 %a, i64 %b, i128 %c, <4 x i32> %v) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %cl = call float @llvm.minnum.f32(float %lo, float 1.0)
  %p1 = call float @llvm.powi.f32.i16(float %cl, i16 %a)
  %p2 = call float @llvm.powi.f32.i64(float %cl, i64 %b)
  %p3 = call float @llvm.powi.f32.i128(float %cl, i128 %c)
  %p4 = call float @llvm.powi.f32.v4i32(float %cl, <4 x i32> %v)
  %p5 = call float @llvm.powi.f32.i128(float %cl, i128 340282366920938463463374607431768211455)
  %s1 = fadd float %p1, %p2
  %s2 = fadd float %p3, %p4
  %s3 = fadd float %s1, %s2
  %s4 = fadd float %s3, %p5
  ret float %s4
}
define float @sfp(float %x) strictfp {
  %r = call float @powf(float %x, float 2.5) strictfp
  ret float %r
}
define float @on(float %x) noinline optnone {
  %r = call float @powf(float %x, float 2.5)
  ret float %r
}
define float @loopy(i32 %n) {
entry:
  br label %loop
loop:
  %b = phi float [ 0.5, %entry ], [ %r, %loop ]
  %i = phi i32 [ 0, %entry ], [ %in, %loop ]
  %r = call float @powf(float %b, float 0x3FF4CCCCC0000000)
  %in = add i32 %i, 1
  %c = icmp slt i32 %in, %n
  br i1 %c, label %loop, label %exit
exit:
  ret float %r
}
declare float @powf(float, float)
""",
]


def driver(metas, xs, ss, ns):
    """main(): prints 'i x s base result' (bits) for every function and input."""
    out = ["declare i32 @printf(ptr, ...)",
           '@fmt = private constant [24 x i8] c"%d %08x %08x %08x %08x\\0A\\00"',
           f"@xs = private constant [{len(xs)} x i32] [{', '.join('i32 %d' % bits(x) for x in xs)}]",
           f"@ss = private constant [{len(ss)} x i32] [{', '.join('i32 %d' % bits(s) for s in ss)}]",
           f"@ns = private constant [{len(ns)} x i32] [{', '.join('i32 %d' % n for n in ns)}]",
           "define i32 @main() {", "entry:"]
    for i, m in enumerate(metas):
        out += [f"  br label %loop{i}", f"loop{i}:",
                f"  %j{i} = phi i64 [ 0, %{'entry' if i == 0 else 'done%d' % (i - 1)} ], [ %jn{i}, %loop{i} ]",
                f"  %px{i} = getelementptr [{len(xs)} x i32], ptr @xs, i64 0, i64 %j{i}",
                f"  %xb{i} = load i32, ptr %px{i}", f"  %x{i} = bitcast i32 %xb{i} to float",
                f"  %k{i} = urem i64 %j{i}, {len(ss)}"]
        if m["runtime"] and m["form"] == "powi":
            out += [f"  %kn{i} = urem i64 %j{i}, {len(ns)}",
                    f"  %pn{i} = getelementptr [{len(ns)} x i32], ptr @ns, i64 0, i64 %kn{i}",
                    f"  %n{i} = load i32, ptr %pn{i}", f"  %sb{i} = add i32 %n{i}, 0"]
            args = f"float %x{i}, i32 %n{i}"
        elif m["runtime"]:
            out += [f"  %ps{i} = getelementptr [{len(ss)} x i32], ptr @ss, i64 0, i64 %k{i}",
                    f"  %sb{i} = load i32, ptr %ps{i}", f"  %s{i} = bitcast i32 %sb{i} to float"]
            args = f"float %x{i}, float %s{i}"
        else:
            out += [f"  %sb{i} = add i32 0, 0"]
            args = f"float %x{i}"
        # The pow function is called only where its facts hold (an assume
        # broken, or a NaN for nofpclass(nan), would be undefined).
        ok = "true"
        out += [f"  %b{i} = call float @base{i}({args})"]
        if m["assume"]:
            pred, bound = m["assume"].split()
            out += [f"  %ok{i}a = fcmp {pred} float %b{i}, {bound}"]
            ok = f"%ok{i}a"
        if m["nonan"]:
            out += [f"  %ok{i}n = fcmp ord float %x{i}, 0.0", f"  %ok{i}b = and i1 {ok}, %ok{i}n"]
            ok = f"%ok{i}b"
        out += [f"  br i1 {ok}, label %call{i}, label %join{i}", f"call{i}:",
                f"  %rc{i} = call float @pow{i}({args})", f"  br label %join{i}", f"join{i}:",
                f"  %r{i} = phi float [ %rc{i}, %call{i} ], [ 0x7FF8000000000000, %loop{i} ]",
                f"  %bb{i} = bitcast float %b{i} to i32", f"  %rb{i} = bitcast float %r{i} to i32",
                f"  call i32 (ptr, ...) @printf(ptr @fmt, i32 {i}, i32 %xb{i}, i32 %sb{i}, i32 %bb{i}, i32 %rb{i})",
                f"  %jn{i} = add i64 %j{i}, 1", f"  %c{i} = icmp eq i64 %jn{i}, {len(xs)}",
                f"  br i1 %c{i}, label %done{i}, label %loop{i}", f"done{i}:"]
        out[out.index(f"loop{i}:") + 1] = out[out.index(f"loop{i}:") + 1].replace(
            f"[ %jn{i}, %loop{i} ]", f"[ %jn{i}, %join{i} ]")
    out += ["  ret i32 0", "}"]
    return "\n".join(out) + "\n"


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def results(lli, path):
    r = run(lli + [path])
    if r.returncode != 0:
        raise RuntimeError(f"lli failed on {path}: {r.stderr[:500]}")
    out = {}
    for line in r.stdout.splitlines():
        i, x, s, b, v = line.split()
        out[(int(i), x, s)] = (int(b, 16), int(v, 16))
    return out


def ulps_apart(a, b):
    def key(u):
        return u if u < 0x80000000 else 0x80000000 - u
    return abs(key(a) - key(b))


def special(v):
    return v == 0 or abs(v) == 1 or math.isinf(v) or math.isnan(v)


def acceptable(meta, x_bits, s_bits, base_bits, orig_bits, new_bits, reassociated, total=False,
               bound=BOUND):
    """None if the transformed result is allowed, else why not. With
    \p reassociated, LLVM itself may have rewritten the base before the pass
    saw it (powi(x * x, n) to powi(x, 2n) under reassoc, the sign of an even
    power dropped), so the twin's base no longer tells the domain: a result
    of at most 1 within the bound of the baseline's is allowed too."""
    if orig_bits == new_bits:
        return None
    b, o, n = flt(base_bits), flt(orig_bits), flt(new_bits)
    if meta["nonan"] and math.isnan(flt(x_bits)):
        return None  # x is poison.
    if meta["assume"] == "oge 0.0" and not b >= 0:
        return None  # The assumption does not hold: undefined.
    if meta["assume"] == "ole 1.0" and not b <= 1:
        return None
    if math.isnan(o) and math.isnan(n):
        return None
    flags = set(meta["flags"])
    if meta["form"] == "powi" and meta["runtime"]:
        s = float(struct.unpack("<i", struct.pack("<I", s_bits))[0])
    elif meta["runtime"]:
        s = flt(s_bits)
    else:
        s = float(meta["exponent"])
    fast = "fast" in flags
    if (fast or "nnan" in flags) and (math.isnan(b) or math.isnan(s) or math.isnan(o)):
        return None  # The original is poison.
    if (fast or "ninf" in flags) and (math.isinf(b) or math.isinf(s) or math.isinf(o)):
        return None
    if o == 0 and n == 0:
        return None  # -0 versus +0 (documented: a base of -0 gives +0).
    integer = math.isfinite(s) and s == math.floor(s) and 1 <= s < 2 ** 32
    if integer:  # A multiply chain: within n ulps, any base.
        if math.isinf(o) or abs(o) > 1e38 or abs(o) < 1e-37:
            return None  # Overflow and underflow edges round differently.
        if ulps_apart(orig_bits, new_bits) <= int(s) + 1:
            return None
    if integer and int(s) % 2 == 0:
        b = abs(b)  # An even power drops the sign (InstCombine: powi(-x, 2k)).
    in_domain = (not math.isnan(b)) and 0 <= b <= 1 and not math.isnan(s) and s >= 0
    if reassociated and (fast or "reassoc" in flags) and abs(o) <= 1 and abs(n - o) <= bound:
        return None
    if in_domain:
        err = abs(n - o) if not (math.isinf(o) or math.isnan(n)) else math.inf
        if err <= bound:
            return None
        return f"error {err:.6g} above {bound}"
    if total:
        # Exact on IEEE special inputs (but for signaling NaNs, which LLVM
        # treats as quiet: pow(1, sNaN) = pow(sNaN, 0) = 1, documented);
        # elsewhere outside [0, 1] no bound is promised yet (issue 7).
        if special(b) or (special(s) and s != 1 and s != -1):
            if n == 1 and (b == 1 or s == 0):
                return None
            return "a special case, not the original's bits"
        return None
    return "outside the domain, not the original's bits"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bindir", required=True)
    ap.add_argument("--plugin", required=True)
    ap.add_argument("--modules", type=int, default=40)
    ap.add_argument("--functions", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--random-inputs", type=int, default=150)
    ap.add_argument("--only", type=int, help="run only this module (to reproduce one)")
    ap.add_argument("--keep", help="write the modules into this folder")
    ap.add_argument("--lli-helpers", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                          "..", "support", "lli_helpers.ll"),
                    help="conversions lli's process may lack (default: test/support/lli_helpers.ll)")
    ap.add_argument("--lli-arg", action="append", default=[],
                    help="an argument for every lli run (-mattr=-avx512f, say)")
    args = ap.parse_args()
    opt = os.path.join(args.bindir, "opt")
    # The same JIT on every CPU: the conversion helpers a CPU without the
    # instruction calls (bfloat without AVX512-BF16), and any pinning given.
    lli = [os.path.join(args.bindir, "lli"), f"-extra-module={args.lli_helpers}"] + args.lli_arg
    rng = random.Random(args.seed)
    xs = SPECIAL_BASES + [rng.random() for _ in range(args.random_inputs)]
    xs += [flt(rng.getrandbits(32)) for _ in range(args.random_inputs // 3)]
    ss = SPECIAL_EXPONENTS + [rng.uniform(0, 300) for _ in range(10)]
    ns = [0, 1, 2, 3, 7, 35, 100, 255, 256, 1000, -1, -7]
    failures, inputs, functions = [], 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for m in range(args.modules):
            gen = Gen(rng)
            fns, metas = [], []
            for i in range(args.functions):
                fn, meta = make_function(gen, i)
                fns.append(fn)
                metas.append(meta)
            if args.only is not None and m != args.only:
                continue
            functions += len(fns)
            src = os.path.join(args.keep or tmp, f"m{m}.ll")
            with open(src, "w") as f:
                f.write("declare float @powf(float, float)\n" + "".join(fns) + driver(metas, xs, ss, ns))
            unoptimized = results(lli, src)
            for name, passes, baseline in CONFIGS:
                outputs = []
                for tag, p in (("fast", passes), ("base", baseline)):
                    if p is None:
                        continue
                    out = os.path.join(args.keep or tmp, f"m{m}.{name}.{tag}.ll")
                    r = run([opt, f"-load-pass-plugin={args.plugin}", "-verify-each", "-S", src,
                             "-o", out] + p.split())
                    if r.returncode != 0:
                        failures.append(f"module {m} ({name}): opt failed: {r.stderr.strip()[:300]}")
                        break
                    outputs.append(results(lli, out))
                if len(outputs) != (1 if baseline is None else 2):
                    continue
                transformed = outputs[0]
                original = unoptimized if baseline is None else outputs[1]
                for key, (base_bits, orig_bits) in original.items():
                    i, _, s_hex = key
                    inputs += 1
                    why = acceptable(metas[i], int(key[1], 16), int(s_hex, 16), base_bits, orig_bits,
                                     transformed[key][1], reassociated=baseline is not None,
                                     total=name == "total",
                                     bound=CONFIG_BOUNDS.get(name, BOUND))
                    if why:
                        failures.append(f"module {m} fn {i} ({name}, {metas[i]['form']}, "
                                        f"flags '{' '.join(metas[i]['flags'])}'): x={key[1]} "
                                        f"s={s_hex}: {why} (pow {flt(orig_bits)!r}, "
                                        f"fast {flt(transformed[key][1])!r})")
            if m % 10 == 9:
                print(f"  {m + 1}/{args.modules} modules, {len(failures)} failures", flush=True)
        for k, text in enumerate(ODD_MODULES):
            src = os.path.join(args.keep or tmp, f"odd{k}.ll")
            with open(src, "w") as f:
                f.write(text)
            for name, passes, _ in CONFIGS + [("total-double", "-passes=fastpow<policy=total;double>", None)]:
                r = run([opt, f"-load-pass-plugin={args.plugin}", "-verify-each", "-disable-output",
                         src] + passes.split())
                if r.returncode != 0:
                    failures.append(f"odd module {k} ({name}): opt failed: {r.stderr.strip()[:300]}")
    for f in failures[:30]:
        print("FAIL", f)
    print(f"fuzz: {args.modules} modules, {functions} functions, {len(CONFIGS)} configurations, "
          f"{inputs} checked results, seed {args.seed}; {len(ODD_MODULES)} odd-shape modules")
    print(f"{inputs - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
