#!/usr/bin/env python3
"""Independent high-precision reference data for the trajectory tests (tests/test_trajectory.cpp).

Run from the repository root (needs mpmath and numpy):

    python3 tests/reference/generate_trajectory.py

It writes tests/reference/trajectory_cases.txt. Deterministic (fixed seed, mpmath at DPS digits).
It reuses the quaternion helpers and the rounding/printing of generate.py (same conventions,
docs/math.md §0) and never calls or copies the C++ library:

- values: ScLERP as the matrix curve M_A expm(t logm(M_A^-1 M_B)) (mpmath's expm/logm), SEP with
  Shoemake's SLERP, KenLERP from those two, DLB as the dual-number division; the B-spline as the
  product of matrix exponentials of Kim, Kim & Shin's cumulative form (logs of the matrices of
  consecutive control points); the interpolating spline likewise, its tangents and middle
  factors formed from matrix logs;
- derivatives: central differences of those values at step H (error ~ H^2 = 1e-40, rounding
  ~ 10^-DPS / H^2); each is checked against the same difference at step H / 10 (CHECK_TOL).

Format (one case a line, inputs exact in the precision, outputs 20 digits):

    <op> <prec> <category> <inputs...> : <outputs...>

    sclerp_velocity|seplerp_velocity|dlb_velocity|kenlerp_velocity:
        a(8) b(8) t beta : value(8) derivative(8)
    bspline_coupled|bspline_split:
        t0 dt n controls(8 n) t : value(8) first(8) second(8)     (derivatives in time)
    interpolating:
        n times(n) poses(8 n) t : value(8) first(8) second(8)

The reference dual quaternions are of either sign; the test aligns the sign to its value.
Inputs that are not unit after rounding are dual-normalized at DPS digits first (the
library's outputs then differ by about the rounding of the inputs).
"""
import os
import random
import sys

import mpmath as mp
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import generate as g  # noqa: E402  (helpers only; its main() does not run)

DPS = 80
mp.mp.dps = DPS
SEED = 20261223
OUT = os.path.join(HERE, "trajectory_cases.txt")
H = mp.mpf("1e-20")
CHECK_TOL = mp.mpf("1e-30")
rng = random.Random(SEED)
ONE, ZERO, HALF = mp.mpf(1), mp.mpf(0), mp.mpf(1) / 2


def U(a, b):
    a, b = mp.mpf(a), mp.mpf(b)
    return a + (b - a) * mp.mpf(rng.random())


def rand_quat():
    u1, u2, u3 = U(0, 1), U(0, 1), U(0, 1)
    a, b = mp.sqrt(1 - u1), mp.sqrt(u1)
    return (a * mp.sin(2 * mp.pi * u2), a * mp.cos(2 * mp.pi * u2), b * mp.sin(2 * mp.pi * u3),
            b * mp.cos(2 * mp.pi * u3))


def rand_dir():
    z = U(-1, 1)
    ph = U(0, 2 * mp.pi)
    s = mp.sqrt(1 - z * z)
    return (s * mp.cos(ph), s * mp.sin(ph), z)


def rand_vec(h):
    return tuple(U(-h, h) for _ in range(3))


def translation(z):
    return tuple(2 * x for x in g.qvec(g.qmul(z[1], g.qconj(z[0]))))


def rotmat(r):
    w, x, y, z = r
    return mp.matrix([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                      [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                      [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def to_matrix(z):
    R = rotmat(z[0])
    t = translation(z)
    M = mp.eye(4)
    for i in range(3):
        for j in range(3):
            M[i, j] = R[i, j]
        M[i, 3] = t[i]
    return M


def quat_from_rotmat(R):
    """Shepperd's method (largest diagonal term first)."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    cands = [tr, R[0, 0], R[1, 1], R[2, 2]]
    k = max(range(4), key=lambda i: cands[i])
    if k == 0:
        s = 2 * mp.sqrt(1 + tr)
        return (s / 4, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s)
    if k == 1:
        s = 2 * mp.sqrt(1 + R[0, 0] - R[1, 1] - R[2, 2])
        return ((R[2, 1] - R[1, 2]) / s, s / 4, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s)
    if k == 2:
        s = 2 * mp.sqrt(1 + R[1, 1] - R[0, 0] - R[2, 2])
        return ((R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, s / 4, (R[1, 2] + R[2, 1]) / s)
    s = 2 * mp.sqrt(1 + R[2, 2] - R[0, 0] - R[1, 1])
    return ((R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, s / 4)


def from_matrix(M):
    R = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            R[i, j] = M[i, j]
    return g.pose(quat_from_rotmat(R), (M[0, 3], M[1, 3], M[2, 3]))


def se3_log(M):
    """The principal logarithm of a rigid-motion matrix [[R, t], [0, 1]] (rotation angle < pi):
    the rotation vector from the skew part of R (angle by atan2), u = V^-1 t with
    V = I + (1 - cos a) / a^2 K + (a - sin a) / a^3 K^2. (mpmath's logm picks a complex,
    non-principal branch for angles near pi.)"""
    R = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            R[i, j] = M[i, j]
    t = mp.matrix([M[0, 3], M[1, 3], M[2, 3]])
    sv = [(R[2, 1] - R[1, 2]) / 2, (R[0, 2] - R[2, 0]) / 2, (R[1, 0] - R[0, 1]) / 2]
    sn = mp.sqrt(sum(x * x for x in sv))
    a = mp.atan2(sn, (R[0, 0] + R[1, 1] + R[2, 2] - 1) / 2)
    w = [ZERO, ZERO, ZERO] if sn == 0 else [x * a / sn for x in sv]
    K = mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    V = mp.eye(3)
    if a != 0:
        V = V + (1 - mp.cos(a)) / a**2 * K + (a - mp.sin(a)) / a**3 * (K * K)
    u = mp.lu_solve(V, t)
    L = mp.zeros(4, 4)
    for i in range(3):
        for j in range(3):
            L[i, j] = K[i, j]
        L[i, 3] = u[i]
    return L


def align(z, ref):
    """z with the sign of ref (same pose)."""
    return g.dneg(z) if g.qdot(z[0], ref[0]) < 0 else z


def shoemake_slerp(q0, q1, u):
    c = g.qdot(q0, q1)
    if c < 0:
        q1, c = g.qscale(-ONE, q1), -c
    if c >= 1:
        return q0
    om = mp.acos(c)
    return g.qadd(g.qscale(mp.sin((1 - u) * om) / mp.sin(om), q0), g.qscale(mp.sin(u * om) / mp.sin(om), q1))


def sign_b(a, b):
    return g.dneg(b) if g.qdot(a[0], b[0]) < 0 else b


class Sclerp:
    def __init__(self, a, b):
        self.a, self.b = a, sign_b(a, b)
        self.MA = to_matrix(a)
        self.L = se3_log(mp.inverse(self.MA) * to_matrix(b))
        g.check("expm(log M) = M", list(mp.expm(self.L) - mp.inverse(self.MA) * to_matrix(b)), max(ONE, mp.mnorm(self.L, 1)))

    def __call__(self, u):
        z = from_matrix(self.MA * mp.expm(u * self.L))
        return align(z, (shoemake_slerp(self.a[0], self.b[0], u), None))


def sep(a, b, u):
    r = shoemake_slerp(a[0], b[0], u)
    ta, tb = translation(a), translation(b)
    return g.pose(r, tuple((1 - u) * x + u * y for x, y in zip(ta, tb)))


def kenlerp(sc, a, b, u, beta):
    r = shoemake_slerp(a[0], b[0], u)
    ta, tb = translation(a), translation(b)
    ts = translation(sc(u))
    return g.pose(r, tuple((1 - beta) * ((1 - u) * x + u * y) + beta * s for x, y, s in zip(ta, tb, ts)))


def dlb(a, b, u):
    b = sign_b(a, b)
    return g.project(g.dadd(g.dscale(1 - u, a), g.dscale(u, b)))


def derivatives(f, u, order):
    """Value and central differences (order 1 or 2) of a dual-quaternion curve, with the
    neighbours' sign aligned to the value; self-checked against step H / 10."""
    def at(h):
        z0 = g.flat(f(u))
        zp = g.flat(align(f(u + h), g.unflat(z0)))
        zm = g.flat(align(f(u - h), g.unflat(z0)))
        d1 = [(p - m) / (2 * h) for p, m in zip(zp, zm)]
        d2 = [(p - 2 * c + m) / (h * h) for p, c, m in zip(zp, z0, zm)]
        return z0, d1, d2
    z0, d1, d2 = at(H)
    _, e1, e2 = at(H / 10)
    scale = max(ONE, max(abs(x) for x in z0))
    g.check("first derivative (two steps)", [x - y for x, y in zip(d1, e1)], scale * max(ONE, max(abs(x) for x in d1)))
    out = [z0, d1]
    if order == 2:
        # the second difference has rounding 10^-DPS / H^2 = 1e-40 at H, 1e-38 at H / 10
        g.check("second derivative (two steps)", [x - y for x, y in zip(d2, e2)], scale * max(ONE, max(abs(x) for x in d2)) * 10**8)
        out.append(d2)
    return out


# ------------------------------------------------------------------ cases
def rounded_pose(inp, z):
    """Round a pose to the precision, keep the exact rounded value, normalized at DPS."""
    return g.project(g.unflat(inp.take(g.flat(z))))


def interpolator_cases(lines, prec):
    cats = []
    for _ in range(6):
        cats.append(("generic", rand_quat(), rand_vec(10), rand_dir(), U(0.1, 3), rand_vec(10)))
    for ang in ("0", "1e-12", "1e-6", "1e-3"):
        cats.append(("angle_" + ang, rand_quat(), rand_vec(10), rand_dir(), mp.mpf(ang), rand_vec(10)))
    cats.append(("near_pi", rand_quat(), rand_vec(10), rand_dir(), mp.pi - mp.mpf("1e-3"), rand_vec(10)))
    cats.append(("pure_rotation", rand_quat(), rand_vec(10), rand_dir(), mp.mpf("1.3"), (ZERO, ZERO, ZERO)))
    cats.append(("identical", rand_quat(), rand_vec(10), rand_dir(), ZERO, (ZERO, ZERO, ZERO)))
    cats.append(("translation_1e6", rand_quat(), rand_vec(1e6), rand_dir(), mp.mpf("0.7"), rand_vec(1e6)))
    ts = ["-0.5", "0", "0.3", "0.5", "1", "1.5"]
    for cat, ra, ta, axis, ang, dt in cats:
        a0 = g.pose(ra, ta)
        b0 = g.dmul(a0, g.pose(g.axis_angle(axis, ang), dt))
        if rng.random() < 0.5:
            b0 = g.dneg(b0)  # antipodal representative: the shortest-path rule must flip it
        pin = g.Inputs(prec)
        a = rounded_pose(pin, a0)
        b = rounded_pose(pin, b0)
        sc = Sclerp(a, b)
        for op in ("sclerp_velocity", "seplerp_velocity", "dlb_velocity", "kenlerp_velocity"):
            for tt in ts:
                if op == "dlb_velocity" and float(tt) not in (0.0, 0.3, 0.5, 1.0):
                    continue  # DLB saturates outside [0, 1]
                betas = ["0.5", "2"] if op == "kenlerp_velocity" else ["0"]
                for bs in betas:
                    tin = g.Inputs(prec)
                    u, beta = (mp.mpf(x) for x in tin.take([mp.mpf(tt), mp.mpf(bs)]))
                    if op == "sclerp_velocity":
                        f = sc
                    elif op == "seplerp_velocity":
                        f = lambda s, a=a, b=b: sep(a, b, s)  # noqa: E731
                    elif op == "dlb_velocity":
                        f = lambda s, a=a, b=b: dlb(a, b, s)  # noqa: E731
                    else:
                        f = lambda s, a=a, b=b, beta=beta: kenlerp(sc, a, b, s, beta)  # noqa: E731
                    z, d1 = derivatives(f, u, 1)
                    lines.append(" ".join([op, prec, cat] + pin.tokens + tin.tokens + [":"] + [g.tok_out(x) for x in z + d1]))


def cumulative_basis(u):
    return [(5 + 3 * u - 3 * u**2 + u**3) / 6, (1 + 3 * u + 3 * u**2 - 2 * u**3) / 6, u**3 / 6]


class BSpline:
    """Kim, Kim & Shin's cumulative form as a product of matrix exponentials:
    M(u) = M_i prod_j expm(B~_j(u) L_{i+j}), L_k = log(M_{k-1}^-1 M_k) (coupled), or the same
    product on the 3x3 rotations with the translation p_i + sum B~_j (p_{i+j} - p_{i+j-1})
    (split)."""

    def __init__(self, t0, dt, controls, split):
        self.t0, self.dt, self.split = t0, dt, split
        self.M = [to_matrix(z) for z in controls]
        self.L = []
        for k in range(1, len(self.M)):
            D = mp.inverse(self.M[k - 1]) * self.M[k]
            if split:
                for i in range(3):
                    D[i, 3] = 0
            L = se3_log(D)
            g.check("expm(log D) = D", list(mp.expm(L) - D), max(ONE, mp.mnorm(L, 1)))
            self.L.append(L)

    def __call__(self, t):
        x = (t - self.t0) / self.dt
        i = min(max(int(mp.floor(x)), 0), len(self.M) - 4)
        u = x - i
        B = cumulative_basis(u)
        M = self.M[i].copy()
        if self.split:
            for r in range(3):
                M[r, 3] = 0
        for j in range(3):
            M = M * mp.expm(B[j] * self.L[i + j])
        if self.split:
            for r in range(3):
                p = self.M[i][r, 3] + sum(B[j] * (self.M[i + j + 1][r, 3] - self.M[i + j][r, 3]) for j in range(3))
                M[r, 3] = p
        return from_matrix(M)


def bspline_cases(lines, prec):
    def chain(n, angles, h, flips=False):
        z = [g.pose(rand_quat(), rand_vec(h))]
        for k in range(1, n):
            ang = angles[k % len(angles)]
            z.append(g.dmul(z[-1], g.pose(g.axis_angle(rand_dir(), ang), rand_vec(h))))
        if flips:
            z = [g.dneg(x) if k % 2 else x for k, x in enumerate(z)]
        return z
    sets = [
        ("generic", chain(7, [U("0.1", "2.5") for _ in range(7)], 10)),
        ("generic", chain(6, [U("0.1", "2.5") for _ in range(6)], 10)),
        ("tiny_steps", chain(6, [mp.mpf("1e-12"), mp.mpf("1e-6"), mp.mpf("1e-3"), ZERO], 10)),
        ("near_pi_steps", chain(6, [mp.pi - mp.mpf("1e-3"), mp.mpf("1"), mp.pi - mp.mpf("1e-2")], 10)),
        ("antipodal_neighbours", chain(6, [mp.mpf("0.7"), mp.mpf("1.9")], 10, flips=True)),
        ("pure_translations", chain(6, [ZERO], 10)),
        ("translation_1e6", chain(6, [mp.mpf("0.4"), mp.mpf("1.2")], 1e6)),
    ]
    for form in ("coupled", "split"):
        for cat, controls in sets:
            pin = g.Inputs(prec)
            t0, dt = (mp.mpf(x) for x in pin.take([mp.mpf("-0.75"), mp.mpf("0.3")]))
            pin.tokens.append(str(len(controls)))
            cz = [rounded_pose(pin, z) for z in controls]
            spline = BSpline(t0, dt, cz, form == "split")
            nseg = len(controls) - 3
            for _ in range(5):
                seg = int(rng.random() * nseg)
                frac = U("0.05", "0.95")
                tin = g.Inputs(prec)
                (t,) = tin.take([t0 + (seg + frac) * dt])
                z, d1, d2 = derivatives(spline, t, 2)
                lines.append(" ".join(["bspline_" + form, prec, cat] + pin.tokens + tin.tokens + [":"] + [g.tok_out(x) for x in z + d1 + d2]))


def bernstein_cumulative(u):
    return [1 - (1 - u)**3, 3 * u**2 - 2 * u**3, u**3]


class Hermite:
    """The interpolating spline of docs/math.md 10.5 in matrices: rates L_k = log(M_k^-1 M_k+1) / h_k,
    key tangents W_i = (h_i L_i-1 + h_i-1 L_i) / (h_i-1 + h_i) (one-sided at the ends), and on
    interval i: M_i expm(b1 W1) expm(b2 W2) expm(b3 W3) with W1 = h W_i / 3, W3 = h W_i+1 / 3,
    W2 = log(expm(-W1) M_i^-1 M_i+1 expm(-W3))."""

    def __init__(self, times, controls):
        self.t = times
        self.M = [to_matrix(z) for z in controls]
        n = len(times)
        h = [times[k + 1] - times[k] for k in range(n - 1)]
        L = [se3_log(mp.inverse(self.M[k]) * self.M[k + 1]) / h[k] for k in range(n - 1)]
        W = [L[0]] + [(h[k] * L[k - 1] + h[k - 1] * L[k]) / (h[k - 1] + h[k]) for k in range(1, n - 1)] + [L[n - 2]]
        self.seg = []
        for k in range(n - 1):
            W1 = h[k] / 3 * W[k]
            W3 = h[k] / 3 * W[k + 1]
            mid = mp.expm(-W1) * mp.inverse(self.M[k]) * self.M[k + 1] * mp.expm(-W3)
            W2 = se3_log(mid)
            g.check("expm(log mid) = mid", list(mp.expm(W2) - mid), max(ONE, mp.mnorm(W2, 1)))
            self.seg.append((W1, W2, W3))

    def __call__(self, t):
        i = max(0, min(len(self.t) - 2, max(k for k in range(len(self.t) - 1) if self.t[k] <= t) if t >= self.t[0] else 0))
        u = (t - self.t[i]) / (self.t[i + 1] - self.t[i])
        b = bernstein_cumulative(u)
        M = self.M[i]
        for j in range(3):
            M = M * mp.expm(b[j] * self.seg[i][j])
        return from_matrix(M)


def interpolating_cases(lines, prec):
    def chain(n, angles, h, flips=False):
        z = [g.pose(rand_quat(), rand_vec(h))]
        for k in range(1, n):
            z.append(g.dmul(z[-1], g.pose(g.axis_angle(rand_dir(), angles[k % len(angles)]), rand_vec(h))))
        if flips:
            z = [g.dneg(x) if k % 2 else x for k, x in enumerate(z)]
        return z
    sets = [
        ("generic", chain(6, [U("0.1", "1.5") for _ in range(6)], 10), False),
        ("hard_steps", chain(7, [mp.mpf("1e-12"), ZERO, mp.mpf("1e-6"), mp.mpf("0.8"), mp.mpf("1e-3"), mp.mpf("2.5")], 10, flips=True), False),
        ("pure_translations", chain(5, [ZERO], 10), False),
        ("translation_1e6", chain(5, [mp.mpf("0.4"), mp.mpf("1.2")], 1e6), False),
    ]
    for cat, controls, _ in sets:
        n = len(controls)
        pin = g.Inputs(prec)
        pin.tokens.append(str(n))
        raw_t = [mp.mpf(0)]
        for _ in range(n - 1):
            raw_t.append(raw_t[-1] + U("0.1", "1.5"))
        times = pin.take(raw_t)
        cz = [rounded_pose(pin, z) for z in controls]
        spline = Hermite(times, cz)
        for _ in range(5):
            seg = int(rng.random() * (n - 1))
            frac = U("0.05", "0.95")
            tin = g.Inputs(prec)
            (t,) = tin.take([times[seg] + frac * (times[seg + 1] - times[seg])])
            z, d1, d2 = derivatives(spline, t, 2)
            lines.append(" ".join(["interpolating", prec, cat] + pin.tokens + tin.tokens + [":"] + [g.tok_out(x) for x in z + d1 + d2]))


def main():
    lines = ["# generated by tests/reference/generate_trajectory.py; do not edit"]
    for prec in ("f64", "f32"):
        interpolator_cases(lines, prec)
        bspline_cases(lines, prec)
        interpolating_cases(lines, prec)
    with open(OUT, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print(f"wrote {len(lines) - 1} cases to {OUT}")


if __name__ == "__main__":
    main()
