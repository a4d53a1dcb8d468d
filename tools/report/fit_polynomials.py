#!/usr/bin/python3
"""Fits the polynomial rungs' coefficients (include/fastpow/Datapath.h).

log2(m) for m in [sqrt(1/2), sqrt(2)) is t * P(t) with t = m - 1, fitted for
least maximum *relative* error (Lawson's iteratively reweighted least
squares), under the constraint that the two ends of the interval differ by
exactly log2 of their ratio (so the log is continuous, and stays monotone,
where the exponent steps). 2^-y for y in [0, 1) is 1 - y / 2 + sum c_i
(y^i - y), so that q(0) = 1 and q(1) = 1/2 exactly: continuous where the
integer part of the product steps. Coefficients are rounded to float and
the errors re-measured in float arithmetic, evaluated as the datapath does.

Run: /usr/bin/python3 tools/report/fit_polynomials.py   (needs python3-numpy)
"""
import numpy as np

f32 = np.float32


def bits_to_f32(b):
    return np.frombuffer(np.uint32(b).tobytes(), np.float32)[0]


LO_BITS = 0x3F3504F3  # sqrt(1/2), the log's reduction boundary
T_LO = f32(bits_to_f32(LO_BITS) - f32(1))
T_HI = f32(bits_to_f32(LO_BITS + (1 << 23) - 1) - f32(1))


def lawson(A, f, scale, iters=300):
    """Minimax of |A c - f| / scale by reweighted least squares."""
    w = np.ones(len(f)) / len(f)
    for _ in range(iters):
        W = np.sqrt(w) / scale
        c, *_ = np.linalg.lstsq(A * W[:, None], f * W, rcond=None)
        e = np.abs(A @ c - f) / scale
        w = w * e + 1e-300
        w /= w.sum()
    return c


def fit_log(deg):
    # t * (c0 + c1 t + ... + c_deg-1 t^(deg-1)); constraint on c via the ends.
    t = np.cos(np.linspace(0, np.pi, 6001)) * (T_HI - T_LO) / 2 + (T_HI + T_LO) / 2
    t = np.concatenate([t, [float(T_LO), float(T_HI)]])
    t = t[np.abs(t) > 1e-12]
    g = np.log2(1 + t)
    basis = np.vstack([t ** (i + 1) for i in range(deg)]).T
    ends = np.array([float(T_HI) ** (i + 1) - float(T_LO) ** (i + 1) for i in range(deg)])
    gap = np.log2((1 + float(T_HI)) / (1 + float(T_LO)))
    # Eliminate c0: c0 = (gap - sum_{i>0} c_i ends_i) / ends_0.
    A = basis[:, 1:] - np.outer(basis[:, 0], ends[1:] / ends[0])
    rhs = g - basis[:, 0] * gap / ends[0]
    c_rest = lawson(A, rhs, np.abs(g)) if deg > 1 else np.array([])
    c0 = (gap - np.dot(c_rest, ends[1:])) / ends[0]
    return np.concatenate([[c0], c_rest])


def fit_exp(deg):
    y = np.cos(np.linspace(0, np.pi, 6001)) * 0.5 + 0.5
    h = 2.0 ** -y
    A = np.vstack([y ** i - y for i in range(2, deg + 1)]).T
    rhs = h - (1 - y / 2)
    c_rest = lawson(A, rhs, h) if deg > 1 else np.array([])
    c1 = -0.5 - c_rest.sum()
    return np.concatenate([[f32(1), c1], c_rest])


def poly_f32(c, x):
    """As Datapath.h's polynomial(): Horner's rule in float."""
    x = x.astype(np.float32)
    acc = np.full_like(x, f32(c[-1]))
    for ci in reversed(c[:-1]):
        acc = ((acc * x).astype(np.float32) + f32(ci)).astype(np.float32)
    return acc


def main():
    for ld, ed in [(3, 2), (4, 3), (5, 4), (6, 4)]:
        cl = [f32(v) for v in fit_log(ld)]
        ce = [f32(v) for v in fit_exp(ed)]
        m = np.arange(LO_BITS, LO_BITS + (1 << 23), 97, dtype=np.uint32).view(np.float32)
        t = (m - f32(1)).astype(np.float32)
        approx = (poly_f32(cl, t) * t).astype(np.float32).astype(np.float64)
        true = np.log2(m.astype(np.float64))
        nz = true != 0
        rel_log = np.max(np.abs(approx[nz] - true[nz]) / np.abs(true[nz]))
        y = np.linspace(0, 1, 200001, endpoint=False).astype(np.float32)
        q = poly_f32(ce, y).astype(np.float64)
        rel_exp = np.max(np.abs(q - 2.0 ** -y.astype(np.float64)) / 2.0 ** -y.astype(np.float64))
        print(f"poly log degree {ld}, exp degree {ed}: log rel {rel_log:.3g}, exp rel {rel_exp:.3g}")
        print("  log:", ", ".join(f"{float(v)!r}f" for v in cl))
        print("  exp:", ", ".join(f"{float(v)!r}f" for v in ce))


if __name__ == "__main__":
    main()
