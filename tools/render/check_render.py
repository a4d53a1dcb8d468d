#!/usr/bin/python3
"""Checks a fastpow-render run (the ctest 'render-paper'): the paper's two
images come out with about its 12261 shaded pixels and within its
per-channel maximum errors (3 levels at S = 10, 2 at S = 60), Fastpow did
change some pixels, and every PNG was written; and that the deferred pass
(deferred.c) gives, with pow, the per-pixel render's image, and with
Fastpow where its loop vectorized (the errors nonzero), the per-pixel
render's errors and PSNR."""
import os
import re
import sys


def main():
    text, out = open(sys.argv[1]).read(), sys.argv[2]
    problems = []
    limits = {"ball-s10": 3, "ball-s60": 2, "materials": 8}
    for scene, limit in limits.items():
        row = re.search(r"^\| " + re.escape(scene) + r" \| (\d+) .*?\| (\d+), (\d+), (\d+) \|", text, re.M)
        if not row:
            problems.append(f"{scene}: no row")
            continue
        shaded, errs = int(row.group(1)), [int(row.group(i)) for i in (2, 3, 4)]
        if scene.startswith("ball") and abs(shaded - 12261) > 250:
            problems.append(f"{scene}: {shaded} shaded pixels, the paper's ball has 12261")
        if max(errs) > limit:
            problems.append(f"{scene}: max error {errs} above {limit}")
        if max(errs) == 0:
            problems.append(f"{scene}: no pixel differs: the fast build did not run Fastpow")
        per_pixel = re.search(r"^\| " + re.escape(scene) + r" \| \d+ .*?\| (\d+, \d+, \d+) \| ([^|]*dB) \|",
                              text, re.M)
        deferred = re.findall(r"^\| " + re.escape(scene) + r" \| (-O2[^|]*) \|[^|]*\|[^|]*\| (\d+, \d+, \d+) \| "
                              r"([^|]*dB) \| ([^|]*) \|", text, re.M)
        if len(deferred) != 2:
            problems.append(f"{scene}: {len(deferred)} deferred rows, not 2")
        for flags, errs_d, psnr_d, against in deferred:
            if against.strip() != "equal":
                problems.append(f"{scene} deferred {flags}: pow image not the per-pixel one ({against.strip()})")
            if errs_d != "0, 0, 0" and (errs_d, psnr_d.strip()) != (per_pixel.group(1), per_pixel.group(2).strip()):
                problems.append(f"{scene} deferred {flags}: errors {errs_d}, {psnr_d.strip()} against the "
                                f"per-pixel {per_pixel.group(1)}, {per_pixel.group(2).strip()}")
        for kind in ("pow", "fastpow", "diff"):
            png = os.path.join(out, f"{scene}-{kind}.png")
            if not os.path.exists(png) or os.path.getsize(png) < 200:
                problems.append(f"{png} missing")
    if "instructions" not in text:
        problems.append("no per-call-site remarks of the specialized fast build")
    for p in problems:
        print("FAIL:", p)
    print(f"render: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
