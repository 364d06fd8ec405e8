#!/usr/bin/env python3
"""Independent 80-digit reference data for blend() and mean() of n = 1..8 poses.

Run from the repository root (needs mpmath and numpy, like generate.py; about a minute):

    python3 tests/reference/generate_blend.py

It writes tests/reference/blend_cases.txt, which tests/test_blend.cpp reads through
tests/support/blend_cases.hpp. Deterministic: its own fixed seed, the arithmetic and the
rounding of generate.py (imported, not copied), so running it again reproduces the file byte
for byte. Nothing here calls or imports the C++ library.

Definitions (docs/math.md §8.1 and §8.3):
- blend: pivot k = the first index of the largest weight; s_i = sign(r_i . r_k) (+1 at 0);
  b = sum_i w_i s_i zeta_i divided by the dual number sqrt(b b*) (generate.dual_number_normalize,
  which checks itself against the closed projection).
- mean: the exponential barycenter, the m with sum_i w_i log(m* zeta_i') = 0 (zeta_i' on m's
  side), found by the fixed-point iteration of Kavan's DIB from the exact blend, at 80 digits
  until a step is below 1e-60; log by the screw route (K(11), generate.screw_params), exp by
  K(10) from the screw of the twist. Checked by a second route: the residual sum w_i log(...) with
  generate.ref_log (whose exp by Taylor series brings it back to its input) is below 1e-35, and
  for n = 2 the mean equals generate's ScLERP reference at t = w_b / (w_a + w_b).

Inputs with a unit precondition are projected at 80 digits before the reference is computed
(tests/reference/README.md, "Inputs that must be unit"); the C++ side gets the rounded values.
Sign decisions are kept away from their discontinuities in the rounded data: every
|r_i . r_k| (blend) and every |(m* zeta_i).w| (mean) is at least 5e-7 (f32) / 5e-10 (f64).

Format, one case per line:
    op prec category n  pose_1(8) ... pose_n(8)  w_1 ... w_n  :  result(8)
"""
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import generate as g  # noqa: E402  (the arithmetic, rounding and self-checks of generate.py)

mp = g.mp
SEED = 20261213
OUT = os.path.join(HERE, "blend_cases.txt")
g.rng = random.Random(SEED)  # generate's samplers draw from g.rng: our own stream
STEP_TOL = mp.mpf(10) ** -60
MAX_ITER = 2000


def margin(prec):
    return mp.mpf("5e-7") if prec == "f32" else mp.mpf("5e-10")


# ------------------------------------------------------------------ the two references
def pivot_of(ws):
    k = 0
    for i, w in enumerate(ws):
        if w > ws[k]:
            k = i
    return k


def ref_blend(Zs, ws):
    Zh = [g.project(z) for z in Zs]
    k = pivot_of(ws)
    acc = (g.QZERO, g.QZERO)
    for z, w in zip(Zh, ws):
        s = -1 if g.qdot(z[0], Zh[k][0]) < 0 else 1
        acc = g.dadd(acc, g.dscale(s * w, z))
    return g.dual_number_normalize(acc)


def twist_log(z):
    """log of a unit z with z.w >= 0 by its screw parameters (K(11)): (theta/2 l, (d l + theta m)/2)."""
    th, dist, l, m = g.screw_params(g.project(z))
    return (g.qpure(g.vscale(th / 2, l)), g.qpure(g.vscale(g.HALF, g.vadd(g.vscale(dist, l), g.vscale(th, m)))))


def twist_exp(x):
    """exp of a pure dual vector by K(10) from the screw theta = 2|omega|, d = 2 u.l, m = 2 u_perp / theta."""
    om, u = g.qvec(x[0]), g.qvec(x[1])
    ph = g.vnorm(om)
    if ph == 0:
        return (g.QONE, g.qpure(u))
    l = g.vscale(1 / ph, om)
    dist = 2 * g.vdot(u, l)
    m = g.vscale(1 / ph, g.vsub(u, g.vscale(g.vdot(u, l), l)))
    return g.screw_to_dq(2 * ph, dist, l, m)


def aligned_to(b, z):
    return g.dneg(z) if g.qdot(b[0], z[0]) < 0 else z


def log_sum(b, Zh, ws, log):
    W = sum(ws)
    x = (g.QZERO, g.QZERO)
    for z, w in zip(Zh, ws):
        x = g.dadd(x, g.dscale(w / W, log(g.dmul(g.dconj(b), aligned_to(b, z)))))
    return x


def ref_mean(Zs, ws):
    """The exponential barycenter, or None if the iteration does not reach STEP_TOL."""
    Zh = [g.project(z) for z in Zs]
    b = ref_blend(Zs, ws)
    for _ in range(MAX_ITER):
        x = log_sum(b, Zh, ws, twist_log)
        b = g.project(g.dmul(b, twist_exp(x)))
        if max(abs(c) for c in g.flat(x)) < STEP_TOL:
            break
    else:
        return None
    sc = max([1] + [g.vnorm(g.translation_closed(z)) for z in Zh])
    g.check("mean: residual sum w log(m* z') with the series-checked log",
            g.flat(log_sum(b, Zh, ws, g.ref_log)), sc)
    if len(Zs) == 2:
        t = ws[1] / (ws[0] + ws[1])
        sc2 = g.ref_interp("sclerp", Zh[0], Zh[1], t)
        d = min(max(abs(p - q) for p, q in zip(g.flat(b), g.flat(sc2))),
                max(abs(p + q) for p, q in zip(g.flat(b), g.flat(sc2))))
        g.check("mean of two == sclerp(a, b, w_b / (w_a + w_b))", [d], sc)
    return b


# ------------------------------------------------------------------ samples
def rel_rotation(angle, tlo=-2, thi=4):
    """A relative motion: a rotation by `angle` about a random axis, then a random translation."""
    return g.pose(g.axis_angle(g.rand_dir(), angle), g.rand_vec(tlo, thi))


def random_weights(n, kind):
    if kind == "unequal":           # one dominant weight, the others 1e-6 .. 1e-1 of it
        ws = [mp.power(10, g.U(-6, -1)) for _ in range(n)]
        ws[g.rng.randrange(n)] = g.ONE
        return ws
    if kind == "zeros" and n > 1:   # some weights exactly 0 (allowed: w >= 0)
        ws = [g.U("0.1", 1) for _ in range(n)]
        for i in g.rng.sample(range(n), n // 2):
            ws[i] = g.ZERO
        if all(w == 0 for w in ws):
            ws[0] = g.ONE
        return ws
    if kind == "unnormalized":      # the ratios matter, not the sum
        s = mp.power(10, g.U(-3, 3))
        return [s * g.U("0.05", 1) for _ in range(n)]
    return [g.U("0.05", 1) for _ in range(n)]


def pose_set(cat, n):
    """(poses, weight kind) at high precision, unit, random signs."""
    A = g.pose(g.rand_quat(), g.rand_vec(-2, 5))
    if cat == "random":
        Xs = [rel_rotation(g.U(0, 2)) for _ in range(n)]               # within ~115 degrees
    elif cat.startswith("rel1e-"):
        e = int(cat[len("rel1e-"):])
        A = g.pose(g.aligned_quat(), g.rand_vec(-2, 5))                 # tiny angles survive f32
        Xs = [rel_rotation(mp.mpf(10) ** -e * g.U("0.5", 1)) for _ in range(n)]
    elif cat == "near_pi":
        # half of the poses nearly a half turn from the others about one axis: the blend and the
        # mean sit between, every relative rotation to them well below pi
        ax = g.rand_dir()
        Xs = [g.pose(g.axis_angle(ax, (g.PI - mp.mpf(10) ** -g.rng.choice((3, 6))) * (i % 2)),
                     g.rand_vec(-2, 4)) for i in range(n)]
    elif cat == "antipodal":
        Xs = [rel_rotation(g.U(0, "0.5")) for _ in range(n)]
        Xs[0] = g.DQ_ONE
        if n > 1:
            Xs[1] = g.dneg(g.DQ_ONE)                                    # B = -A exactly
    elif cat == "large_t":
        A = g.pose(g.rand_quat(), g.rand_vec(5, 6))
        Xs = [rel_rotation(g.U(0, 2), 4, 6) for _ in range(n)]
    elif cat == "pure_translation":
        A = g.pose(g.QONE, g.rand_vec(-2, 5))
        Xs = [g.pose(g.QONE, g.rand_vec(-2, 5)) for _ in range(n)]
    elif cat == "identity":
        A = g.DQ_ONE
        Xs = [g.DQ_ONE for _ in range(n)]
    else:
        raise ValueError(cat)
    Zs = []
    for X in Xs:
        z = g.dmul(A, X)
        Zs.append(g.dneg(z) if g.rng.random() < 0.5 else z)
    return Zs


def pivot_trap(n):
    """The case that breaks a first-element pivot and a running-sum pivot (docs/math.md §8.1):
    element 0 has a small weight and lies about a quarter turn from two heavy poses that are
    close to each other but on opposite sides of element 0's hemisphere boundary."""
    a = mp.mpf("0.05")
    q0 = (g.ZERO, g.ONE, g.ZERO, g.ZERO)
    q1 = (mp.cos(a), mp.sin(a), g.ZERO, g.ZERO)
    q2 = (mp.cos(a), -mp.sin(a), g.ZERO, g.ZERO)
    A = g.pose(g.rand_quat(), g.rand_vec(-1, 1))
    rs = [q0, q2, q1] + [q1] * (n - 3)
    ws = [mp.mpf("0.05"), mp.mpf("0.45"), mp.mpf("0.5")] + [mp.mpf("0.01")] * (n - 3)
    Zs = [g.dmul(A, g.pose(r, g.rand_vec(-1, 0))) for r in rs]
    return Zs, ws


CATEGORIES = ["random", "rel1e-12", "rel1e-9", "rel1e-6", "rel1e-3", "near_pi", "antipodal",
              "large_t", "pure_translation", "identity"]
WEIGHT_KINDS = ["uniform", "unequal", "zeros", "unnormalized"]


def rounded_ok(Zr, wr, prec, result=None):
    """The rounded inputs keep every sign decision away from its discontinuity."""
    if all(w == 0 for w in wr):
        return False
    Zh = [g.project(z) for z in Zr]
    k = pivot_of(wr)
    m = margin(prec)
    if any(abs(g.qdot(z[0], Zh[k][0])) < m for z in Zh):
        return False
    if result is not None:
        if any(abs(g.qdot(result[0], z[0])) < m for z in Zh):
            return False
    return True


LINES = []
COUNTS = {}


def emit(op, prec, cat, inp, n, out):
    LINES.append(" ".join([op, prec, cat, str(n)] + inp.tokens + [":"] + [g.tok_out(x) for x in g.flat(out)]))
    COUNTS[(op, prec)] = COUNTS.get((op, prec), 0) + 1


def one_case(op, prec, cat, n, Zs, ws):
    """Rounds and emits; False if the rounded case must be redrawn."""
    inp = g.Inputs(prec)
    Zr = [inp.dq(z) for z in Zs]
    wr = inp.take(ws)
    if not rounded_ok(Zr, wr, prec):
        return False
    if op == "blend":
        out = ref_blend(Zr, wr)
    else:
        out = ref_mean(Zr, wr)
        if out is None or not rounded_ok(Zr, wr, prec, out):
            return False
    emit(op, prec, cat, inp, n, out)
    return True


def main():
    for prec in ("f64", "f32"):
        for op in ("blend", "mean"):
            for cat in CATEGORIES:
                for n in range(1, 9):
                    for rep in range(2):
                        kind = WEIGHT_KINDS[(n + rep) % len(WEIGHT_KINDS)]
                        while True:
                            Zs = pose_set(cat, n)
                            ws = random_weights(n, kind)
                            if one_case(op, prec, cat, n, Zs, ws):
                                break
            for n in range(3, 9):
                while True:
                    Zs, ws = pivot_trap(n)
                    if one_case(op, prec, "pivot_trap", n, Zs, ws):
                        break
    header = [
        "# dualquat blend/mean reference cases, generated by tests/reference/generate_blend.py (do not",
        f"# edit; regenerate with: python3 tests/reference/generate_blend.py). mpmath {mp.__version__}, {g.DPS} digits, seed {SEED}.",
        "# Format: op prec category n pose_1(8) ... pose_n(8) w_1 ... w_n : result(8)",
    ]
    with open(OUT, "w") as f:
        f.write("\n".join(header + LINES) + "\n")
    total = 0
    for (op, prec), c in sorted(COUNTS.items()):
        print(f"{op:6s} {prec}: {c:5d} cases")
        total += c
    print(f"total {total} cases, {os.path.getsize(OUT)} bytes -> {OUT}")


if __name__ == "__main__":
    main()
