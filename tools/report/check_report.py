#!/usr/bin/python3
"""Checks a fastpow-report run (the ctest 'report-quick'): every rung is in
the report, passes the whole stiff and extreme suite, makes every exact case
exact, stays within its own bound, every method is timed at equal facts
(the front is drawn there), the main peers (SLEEF's two at this CPU's own
width among them, the runtime's vector variant with the fmul rung's errors,
and the C++ peers --expect names) are there, and the plots exist."""
import argparse
import json
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--isa", help="the vector ISA the header must name")
    ap.add_argument("--expect", default="", help="more peers that must be there (comma-separated)")
    args = ap.parse_args()
    out = args.out
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    problems = []
    rungs = [m for m in report["methods"] if m["kind"] == "rung"]
    if len(rungs) < 6:
        problems.append(f"only {len(rungs)} rungs in the report")
    for m in rungs:
        if m["stiff_passed"] != m["stiff_total"] or m["stiff_total"] < 100:
            problems.append(f"{m['name']}: stiff suite {m['stiff_passed']}/{m['stiff_total']}: "
                            f"{m.get('stiff_failed')}")
        if m["special_failures"]:
            problems.append(f"{m['name']}: {m['special_failures']} exact cases wrong")
        if m["max_abs"] > m["bound_abs"]:
            problems.append(f"{m['name']}: max abs {m['max_abs']} above its bound {m['bound_abs']}")
        if "worst_search" in m and m["worst_search"]["error"] > m["bound_abs"]:
            problems.append(f"{m['name']}: the search found {m['worst_search']} above the bound")
    for m in report["methods"]:
        if not m["ns"].get("vec_facts", 0) > 0:
            problems.append(f"{m['name']}: no time at equal facts")
    if report.get("time_key") != "vec_facts" or not report.get("pareto_front"):
        problems.append("the Pareto front is not drawn at equal facts")
    names = {m["name"] for m in report["methods"]}
    for peer in ["sleef_u10", "sleef_fast_u3500", "libmvec", "powf", "runtime_simd"] + \
            [e for e in args.expect.split(",") if e]:
        if peer not in names:
            problems.append(f"peer {peer} missing")
    # The runtime's vector variant computes the fmul rung's bits: its errors
    # and stiff suite are the rung's.
    by_name = {m["name"]: m for m in report["methods"]}
    simd, fmul = by_name.get("runtime_simd"), by_name.get("fmul")
    if simd and fmul and (simd["max_abs"] != fmul["max_abs"] or simd["rms"] != fmul["rms"] or
                          simd["stiff_passed"] != simd["stiff_total"]):
        problems.append(f"runtime_simd: max abs {simd['max_abs']}, rms {simd['rms']}, stiff "
                        f"{simd['stiff_passed']}/{simd['stiff_total']}: not the fmul rung's "
                        f"{fmul['max_abs']}, {fmul['rms']}")
    if not report.get("vector_isa"):
        problems.append("the header does not name the vector ISA")
    elif args.isa and report["vector_isa"] != args.isa:
        problems.append(f"vector ISA {report['vector_isa']!r}, not {args.isa!r}")
    sleef = [m for m in report["methods"] if m["name"].startswith("sleef")]
    if any(report.get("vector_isa", "?").split(" ")[0] not in m["note"] for m in sleef):
        problems.append("a SLEEF row does not name the ISA it ran")
    if len(report["methods"]) - len(rungs) < 10:
        problems.append("fewer than 10 peers")
    for png in ("error_vs_time.png", "heatmap.png"):
        path = os.path.join(out, png)
        if not os.path.exists(path) or os.path.getsize(path) < 10000:
            problems.append(f"{png} missing or empty")
    for p in problems:
        print("FAIL:", p)
    print(f"report: {len(rungs)} rungs, {len(report['methods']) - len(rungs)} peers, "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
