#!/usr/bin/env python3
"""Independent high-precision reference data for the dualquat accuracy tests.

Run from the repository root (needs mpmath and numpy; about 20-30 seconds):

    python3 tests/reference/generate.py

It writes tests/reference/cases.txt, which tests/test_reference.cpp reads. The output is
deterministic (fixed seed, Python's Mersenne Twister used through random() only, mpmath at a
fixed precision): running it again reproduces the file byte for byte.

Nothing here calls, imports or copies the C++ library. Every reference value is computed at
DPS = 80 significant digits from the *exactly representable* (float32 or float64) input that
is written to the file, by a route chosen to differ from the library's formula wherever one
exists (screw parameters via K(11) instead of the axis-free forms, sandwiches instead of closed
forms, an 8x8 linear solve for the inverse, a power series for exp, Shoemake's SLERP, polar
decomposition for matrices, ...). Each reference is cross-checked against a second route at the
same precision (see `check`); the script aborts if any two routes disagree beyond 1e-35.

Conventions are those of /work/shared/math/MATH.md (Hamilton product, w first, x' = R x + t,
d = 1/2 t r, A*B applies B first, shortest path by the sign of r_A.r_B keeping B when it is
exactly 0, DLB with the dual norm, KenLERP t = (1 - beta) t_SEP + beta t_ScLERP, r = SLERP).
See README.md in this folder for the file format and the treatment of unit preconditions.
"""
import os
import random

import mpmath as mp
import numpy as np

DPS = 80
mp.mp.dps = DPS
SEED = 20240611
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "cases.txt")
CHECK_TOL = mp.mpf("1e-35")          # agreement required between two high-precision routes

rng = random.Random(SEED)
ZERO = mp.mpf(0)
ONE = mp.mpf(1)
HALF = ONE / 2
PI = +mp.pi
ZERO3 = (ZERO, ZERO, ZERO)
QONE = (ONE, ZERO, ZERO, ZERO)
QZERO = (ZERO, ZERO, ZERO, ZERO)

TAUS = ["-0.5", "0", "0.25", "0.5", "0.7", "1", "1.5", "2"]          # interpolation parameters
TAU_HALVES = (["-0.5", "0.25", "0.7", "1.5"], ["0", "0.5", "1", "2"])
BETAS = ["0", "0.5", "1", "2"]                                       # KenLERP blend
EXPONENTS = ["-0.5", "0", "0.25", "0.5", "0.7", "1", "1.5", "2", "-1", "3"]  # pow
# Half angles phi just below and above the series thresholds documented in MATH.md 7
# (1e-3, 0.02 for double; 0.03, 0.1 for float), also divided by 2 and 3 because pow and the
# interpolators switch at max(1, |tau|) phi: a formula switch that is not seamless shows here.
THRESHOLD_PHIS = [mp.mpf(T) * f / k for T in ("1e-3", "0.02", "0.03", "0.1")
                  for k in (1, 2, 3) for f in (mp.mpf("0.95"), mp.mpf("1.05"))]
# Complements delta = pi - phi of near-full turns around the same thresholds (pow of w < 0)
THRESHOLD_DELTAS = [mp.mpf(T) * f / k for T in ("0.02", "0.1") for k in (1, 2, 3)
                    for f in (mp.mpf("0.95"), mp.mpf("1.05"))]


# ------------------------------------------------------------------ random numbers (mp)
def U(a, b):
    a, b = mp.mpf(a), mp.mpf(b)
    return a + (b - a) * mp.mpf(rng.random())


def rand_quat():
    """Uniform on S^3 (Shoemake); both signs of w."""
    u1, u2, u3 = U(0, 1), U(0, 1), U(0, 1)
    a, b = mp.sqrt(1 - u1), mp.sqrt(u1)
    return (a * mp.sin(2 * PI * u2), a * mp.cos(2 * PI * u2), b * mp.sin(2 * PI * u3), b * mp.cos(2 * PI * u3))


def rand_dir():
    z = U(-1, 1)
    ph = U(0, 2 * PI)
    s = mp.sqrt(1 - z * z)
    return (s * mp.cos(ph), s * mp.sin(ph), z)


def rand_vec(lo, hi):
    """Random direction times 10^U(lo, hi)."""
    return vscale(mp.power(10, U(lo, hi)), rand_dir())


# ------------------------------------------------------------------ vectors, quaternions
def vadd(a, b): return tuple(x + y for x, y in zip(a, b))
def vsub(a, b): return tuple(x - y for x, y in zip(a, b))
def vscale(s, a): return tuple(s * x for x in a)
def vdot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def vcross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def vnorm(a): return mp.sqrt(vdot(a, a))


def qadd(a, b): return tuple(x + y for x, y in zip(a, b))
def qsub(a, b): return tuple(x - y for x, y in zip(a, b))
def qscale(s, a): return tuple(s * x for x in a)
def qconj(a): return (a[0], -a[1], -a[2], -a[3])
def qdot(a, b): return sum(x * y for x, y in zip(a, b))
def qnorm(a): return mp.sqrt(qdot(a, a))
def qvec(a): return (a[1], a[2], a[3])
def qpure(v): return (ZERO, v[0], v[1], v[2])


def qmul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def qleft_matrix(a):
    """4x4 matrix L(a) with L(a) b = a b (Hamilton), written out from i j = k etc."""
    w, x, y, z = a
    return [[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]]


def axis_angle(l, theta):
    return (mp.cos(theta / 2),) + vscale(mp.sin(theta / 2), l)


def rotate_sandwich(r, v):
    """R v as vec(r (0, v) r*) for a unit quaternion r (two quaternion products)."""
    return qvec(qmul(qmul(r, qpure(v)), qconj(r)))


# ------------------------------------------------------------------ dual quaternions
def dmul(A, B): return (qmul(A[0], B[0]), qadd(qmul(A[0], B[1]), qmul(A[1], B[0])))
def dadd(A, B): return (qadd(A[0], B[0]), qadd(A[1], B[1]))
def dscale(s, A): return (qscale(s, A[0]), qscale(s, A[1]))
def dneg(A): return dscale(-ONE, A)
def dconj(A): return (qconj(A[0]), qconj(A[1]))                  # quaternion conjugate
def dconj_combined(A): return (qconj(A[0]), qscale(-ONE, qconj(A[1])))
def flat(A): return list(A[0]) + list(A[1])
def unflat(x): return (tuple(x[0:4]), tuple(x[4:8]))
DQ_ONE = (QONE, QZERO)


def pose(r, t):
    """x' = R x + t  <->  r + eps 1/2 t r (MATH.md 1)."""
    return (r, qscale(HALF, qmul(qpure(t), r)))


def project(z):
    """Full dual normalization (MATH.md 2): the unit dual quaternion nearest in the sense of
    the dual norm. Applied to every input whose operation has a unit precondition."""
    r, d = z
    n = qnorm(r)
    rd = qdot(r, d)
    return (qscale(1 / n, r), qsub(qscale(1 / n, d), qscale(rd / n ** 3, r)))


def point_sandwich(z, x):
    """z (1 + eps x) z^dagger = 1 + eps (R x + t) for unit z (MATH.md 1)."""
    P = (QONE, qpure(x))
    Q = dmul(dmul(z, P), dconj_combined(z))
    check("point sandwich is a point", [Q[0][0] - 1, Q[0][1], Q[0][2], Q[0][3], Q[1][0]], max(1, vnorm(x)))
    return qvec(Q[1])


def translation_of(z):
    return point_sandwich(z, ZERO3)


def translation_closed(z):
    """t = vec(2 d r*), only for cross-checks."""
    return qvec(qscale(2, qmul(z[1], qconj(z[0]))))


def screw_to_dq(theta, dist, l, m):
    """K(10)."""
    c, s = mp.cos(theta / 2), mp.sin(theta / 2)
    return ((c,) + vscale(s, l), (-dist / 2 * s,) + vadd(vscale(s, m), vscale(dist / 2 * c, l)))


def screw_params(z):
    """Screw parameters of an exactly unit z, by K(11) at high precision (atan2 for the angle):
    theta = 2 atan2(|v|, w), l = v/|v|, d = -2 w_d / sin(theta/2),
    m = v_d / sin(theta/2) - d/2 cot(theta/2) l.  The angle is that of this element, [0, 2pi].
    Degenerate v = 0 (library convention, MATH.md 3): pure translation l = t/|t|, d = |t|,
    m = 0; identity or r = -1 with t = 0: l = (0, 0, 1), d = 0, m = 0."""
    r, dd = z
    w, v = r[0], qvec(r)
    s = vnorm(v)
    theta = 2 * mp.atan2(s, w)
    if s == 0:
        t = translation_of(z)
        nt = vnorm(t)
        if nt == 0:
            return theta, ZERO, (ZERO, ZERO, ONE), ZERO3
        return theta, nt, vscale(1 / nt, t), ZERO3
    l = vscale(1 / s, v)
    dist = -2 * dd[0] / s
    m = vsub(vscale(1 / s, qvec(dd)), vscale(dist / 2 * (w / s), l))
    # second route: the robust formulas of MATH.md 3 (d = t.l, m from t)
    t = translation_closed(z)
    dist2 = vdot(t, l)
    m2 = vscale(HALF, vadd(vcross(t, l), vscale(w / s, vsub(t, vscale(dist2, l)))))
    sc = max(1, vnorm(t))
    check("screw d: K(11) vs t.l", [dist - dist2], sc)
    check("screw m: K(11) vs robust", vsub(m, m2), sc / min(1, s))
    return theta, dist, l, m


def dq_exp_series(z):
    """exp of any dual quaternion by its Taylor series sum z^n / n! (no closed form involved)."""
    with mp.workdps(DPS + 30):
        z = (tuple(+x for x in z[0]), tuple(+x for x in z[1]))
        total = DQ_ONE
        term = DQ_ONE
        n = 0
        while True:
            n += 1
            term = dscale(ONE / n, dmul(term, z))
            total = dadd(total, term)
            size = max(abs(x) for x in flat(term))
            ref = max(abs(x) for x in flat(total))
            if n > 8 and size < mp.mpf(10) ** (-(DPS + 25)) * max(1, ref):
                break
            if n > 2000:
                raise RuntimeError("exp series did not converge")
    return (tuple(+x for x in total[0]), tuple(+x for x in total[1]))


def slerp_shoemake(q0, q1, tau):
    """Shoemake's form sin((1-tau)O)/sin O q0 + sin(tau O)/sin O q1 (q0.q1 >= 0 assumed),
    with the 4-D angle O = 2 atan2(|q1 - q0|, |q1 + q0|) (accurate for every O)."""
    Om = 2 * mp.atan2(qnorm(qsub(q1, q0)), qnorm(qadd(q1, q0)))
    if Om == 0:
        return q0
    so = mp.sin(Om)
    res = qadd(qscale(mp.sin((1 - tau) * Om) / so, q0), qscale(mp.sin(tau * Om) / so, q1))
    # second route: q0 (q0* q1)^tau via the axis-angle of q0* q1
    x = qmul(qconj(q0), q1)
    s = vnorm(qvec(x))
    ph = mp.atan2(s, x[0])
    alt = qmul(q0, (mp.cos(tau * ph),) + vscale(mp.sin(tau * ph) / s, qvec(x))) if s > 0 else q0
    check("slerp: Shoemake vs q0 (q0* q1)^tau", qsub(res, alt), 1)
    return res


def dual_number_normalize(b):
    """b / ||b|| with the dual norm computed by definition: N = b b* (a dual scalar),
    ||b|| = sqrt(N) = n + eps N_d/(2n), 1/||b|| = 1/n - eps N_d/(2 n^3)."""
    N = dmul(b, dconj(b))
    sc = max(1, max(abs(x) for x in flat(b)) ** 2)
    check("b b* is a dual scalar", [N[0][1], N[0][2], N[0][3], N[1][1], N[1][2], N[1][3]], sc)
    n = mp.sqrt(N[0][0])
    nd = N[1][0] / (2 * n)
    inv = ((1 / n, ZERO, ZERO, ZERO), (-nd / n ** 2, ZERO, ZERO, ZERO))
    res = dmul(b, inv)
    check("dual-number division vs closed normalize", vsub(flat(res), flat(project(b))),
          max(1, max(abs(x) for x in b[1]) / qnorm(b[0])))
    return res


def dlb_core(Ah, Bh, tau):
    return dual_number_normalize(dadd(dscale(1 - tau, Ah), dscale(tau, Bh)))


# ------------------------------------------------------------------ self checks
def check(what, diffs, scale):
    err = max(abs(mp.mpf(x)) for x in diffs) / scale
    if not err <= CHECK_TOL:
        raise AssertionError(f"reference self-check failed: {what}: {mp.nstr(err, 5)}")


# ------------------------------------------------------------------ rounding and output
def rnd(x, prec):
    f = float(x)
    if prec == "f32":
        f = float(np.float32(f))
    return f


def tok_in(f, prec):
    """Shortest decimal that round-trips (read with strtod / strtof)."""
    return repr(f) if prec == "f64" else str(np.float32(f))


def tok_out(x):
    return "0" if x == 0 else mp.nstr(x, 20)


class Inputs:
    """Rounds high-precision input values to the precision under test, keeps the exact
    rounded values (as mpf) for the reference and their tokens for the file."""

    def __init__(self, prec):
        self.prec = prec
        self.tokens = []

    def take(self, values):
        out = []
        for x in values:
            f = rnd(x, self.prec)
            self.tokens.append(tok_in(f, self.prec))
            out.append(mp.mpf(f))
        return out

    def dq(self, z):
        return unflat(self.take(flat(z)))

    def scalar(self, text):
        return self.take([mp.mpf(text)])[0]


LINES = []
COUNTS = {}


def emit(op, prec, cat, inp, outs):
    LINES.append(" ".join([op, prec, cat] + inp.tokens + [":"] + [tok_out(x) for x in outs]))
    COUNTS[(op, prec)] = COUNTS.get((op, prec), 0) + 1


# ------------------------------------------------------------------ reference operations
def ref_from_rotation_translation(r, t):
    """Screw route: axis-angle of r, p from (I - R) p = t_perp, K(10). Second route: T * R."""
    rh = qscale(1 / qnorm(r), r)
    w, v = rh[0], qvec(rh)
    s = vnorm(v)
    if s == 0:
        nt = vnorm(t)
        l = vscale(1 / nt, t) if nt != 0 else (ZERO, ZERO, ONE)
        res = screw_to_dq(2 * mp.atan2(ZERO, w), nt, l, ZERO3)
    else:
        l = vscale(1 / s, v)
        theta = 2 * mp.atan2(s, w)
        dist = vdot(t, l)
        tp = vsub(t, vscale(dist, l))
        p0 = vscale(HALF, vadd(tp, vscale(w / s, vcross(l, tp))))      # MATH.md 3
        res = screw_to_dq(theta, dist, l, vcross(p0, l))
    alt = dmul((QONE, qpure(vscale(HALF, t))), (rh, QZERO))
    check("from_rt: screw route vs T R", vsub(flat(res), flat(alt)), max(1, vnorm(t)))
    return res


def ref_transform_point(z, p):
    zh = project(z)
    res = point_sandwich(zh, p)
    # second route: closed form R p + t (MATH.md 1)
    w, v = zh[0][0], qvec(zh[0])
    u = vadd(vcross(v, p), vscale(w, p))
    alt = vadd(vadd(p, vscale(2, vcross(v, u))), translation_closed(zh))
    check("transform_point", vsub(res, alt), max(1, vnorm(p), vnorm(alt)))
    return res


def ref_to_matrix(z):
    zh = project(z)
    cols = [rotate_sandwich(zh[0], e) for e in ((ONE, ZERO, ZERO), (ZERO, ONE, ZERO), (ZERO, ZERO, ONE))]
    t = translation_of(zh)
    m = [ZERO] * 16
    for j in range(3):
        for i in range(3):
            m[4 * j + i] = cols[j][i]
    m[12], m[13], m[14], m[15] = t[0], t[1], t[2], ONE
    w, x, y, zz = zh[0]
    alt = [1 - 2 * (y * y + zz * zz), 2 * (x * y + w * zz), 2 * (x * zz - w * y),
           2 * (x * y - w * zz), 1 - 2 * (x * x + zz * zz), 2 * (y * zz + w * x),
           2 * (x * zz + w * y), 2 * (y * zz - w * x), 1 - 2 * (x * x + y * y)]
    check("to_matrix", [m[4 * j + i] - alt[3 * j + i] for j in range(3) for i in range(3)], 1)
    return m


def nearest_rotation(B):
    """Orthogonal polar factor of a 3x3 mp.matrix by Newton's iteration X <- (X + X^-T)/2."""
    X = B.copy()
    for _ in range(100):
        Y = (X + mp.inverse(X).T) / 2
        ch = max(abs(Y[i, j] - X[i, j]) for i in range(3) for j in range(3))
        X = Y
        if ch < mp.mpf(10) ** (-(DPS - 3)):
            break
    else:
        raise RuntimeError("polar iteration did not converge")
    E = X.T * X - mp.eye(3)
    check("polar factor orthogonal", [E[i, j] for i in range(3) for j in range(3)], 1)
    check("polar factor proper", [mp.det(X) - 1], 1)
    return X


def quat_of_rotation_axis_angle(Q):
    """Unit quaternion of a rotation matrix from its axis and angle: sin(theta) l = vex of the
    skew part, cos(theta) = (trace - 1)/2; at theta = pi the axis is the dominant column of
    (Q + I)/2 = l l^T (its sign, like the quaternion's, is arbitrary)."""
    vex = ((Q[2, 1] - Q[1, 2]) / 2, (Q[0, 2] - Q[2, 0]) / 2, (Q[1, 0] - Q[0, 1]) / 2)
    sn = vnorm(vex)
    cs = (Q[0, 0] + Q[1, 1] + Q[2, 2] - 1) / 2
    if sn > mp.mpf(10) ** (-(DPS // 2)):
        theta = mp.atan2(sn, cs)
        l = vscale(1 / sn, vex)
    elif cs > 0:
        return QONE
    else:
        theta = PI
        S = (Q + mp.eye(3)) / 2
        j = max(range(3), key=lambda k: S[k, k])
        col = (S[0, j], S[1, j], S[2, j])
        l = vscale(1 / vnorm(col), col)
    q = axis_angle(l, theta)
    # second route: the matrix of q equals Q
    w, x, y, z = q
    R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    check("from_matrix: quaternion reproduces the polar factor",
          [R[i][j] - Q[i, j] for i in range(3) for j in range(3)], 1)
    return q


def ref_from_matrix(m):
    B = mp.matrix(3, 3)
    for j in range(3):
        for i in range(3):
            B[i, j] = m[4 * j + i]
    q = quat_of_rotation_axis_angle(nearest_rotation(B))
    return pose(q, (m[12], m[13], m[14]))


def ref_from_screw(theta, dist, l, m):
    """Chasles, geometrically: rotate by theta about the line through p0 = l x m with direction
    l, then shift by dist along l: t = p0 - R p0 + dist l. (l projected to unit length and m to
    l-perpendicular first.) Second route: K(10)."""
    lh = vscale(1 / vnorm(l), l)
    mh = vsub(m, vscale(vdot(m, lh), lh))
    r = axis_angle(lh, theta)
    p0 = vcross(lh, mh)
    t = vadd(vsub(p0, rotate_sandwich(r, p0)), vscale(dist, lh))
    res = pose(r, t)
    check("from_screw: geometric vs K(10)", vsub(flat(res), flat(screw_to_dq(theta, dist, lh, mh))),
          max(1, vnorm(t), abs(dist), vnorm(mh)))
    return res


def ref_pow(z, e):
    """Screw route: (theta, d, l, m) by K(11), then K(13)/K(10): (e theta, e d, l, m)."""
    zh = project(z)
    th, dist, l, m = screw_params(zh)
    res = screw_to_dq(e * th, e * dist, l, m)
    sc = max(1, vnorm(translation_closed(zh)), vnorm(translation_closed(res)))
    # second route: the axis-free form of MATH.md 4.2, evaluated directly (no series needed at
    # this precision; the cancellation in G costs < 30 of the 80 digits for |v| > 1e-14)
    (w, *v), (wd, *vd) = zh
    s = vnorm(v)
    if s > mp.mpf("1e-14"):
        ph = mp.atan2(s, w)
        S = mp.sin(e * ph) / s
        G = (e * mp.cos(e * ph) * s - mp.sin(e * ph) * w) / s ** 3
        alt = ((mp.cos(e * ph),) + vscale(S, v), (e * S * wd,) + vsub(vscale(S, vd), vscale(G * wd, v)))
        check("pow: screw vs axis-free", vsub(flat(res), flat(alt)), sc)
    # third route for integer exponents: products
    if e == int(e):
        k = int(e)
        alt = DQ_ONE
        for _ in range(abs(k)):
            alt = dmul(alt, zh if k > 0 else dconj(zh))
        check("pow: integer power vs products", vsub(flat(res), flat(alt)), sc)
    return res


def ref_log(z):
    """Screw route: log = (theta/2 l, (d l + theta m)/2) (MATH.md 4.3). Second route:
    the Taylor series of exp brings it back to the input."""
    zh = project(z)
    th, dist, l, m = screw_params(zh)
    om = vscale(th / 2, l)
    u = vscale(HALF, vadd(vscale(dist, l), vscale(th, m)))
    res = (qpure(om), qpure(u))
    back = dq_exp_series(res)
    check("exp(log z) == z", vsub(flat(back), flat(zh)), max(1, vnorm(translation_closed(zh))))
    return res


def ref_exp(z):
    """Taylor series of the dual-quaternion exponential. Second route (pure input): screw
    parameters theta = 2|omega|, l = omega/|omega|, d = 2 u.l, m = 2 u_perp/theta, K(10)."""
    res = dq_exp_series(z)
    if z[0][0] == 0 and z[1][0] == 0:
        om, u = qvec(z[0]), qvec(z[1])
        ph = vnorm(om)
        if ph == 0:
            alt = (QONE, qpure(u))
        else:
            l = vscale(1 / ph, om)
            dist = 2 * vdot(u, l)
            m = vscale(2 / (2 * ph), vsub(u, vscale(vdot(u, l), l)))
            alt = screw_to_dq(2 * ph, dist, l, m)
        check("exp: series vs screw", vsub(flat(res), flat(alt)), max(1, 2 * vnorm(u)))
    return res


def aligned(Ah, Bh):
    """Shortest-path sign rule of every interpolator: B' = -B if r_A . r_B < 0 (keep B at 0)."""
    return dneg(Bh) if qdot(Ah[0], Bh[0]) < 0 else Bh


def ref_sclerp_core(Ah, Bp, tau):
    """A (A* B')^tau with the power by the screw route."""
    X = project(dmul(dconj(Ah), Bp))
    th, dist, l, m = screw_params(X)
    res = dmul(Ah, screw_to_dq(tau * th, tau * dist, l, m))
    sc = max(1, vnorm(translation_closed(Ah)), vnorm(translation_closed(Bp)), vnorm(translation_closed(res)))
    # second route: axis-free power (MATH.md 4.2) where |v| is not tiny
    (w, *v), (wd, *vd) = X
    s = vnorm(v)
    if s > mp.mpf("1e-14"):
        ph = mp.atan2(s, w)
        S = mp.sin(tau * ph) / s
        G = (tau * mp.cos(tau * ph) * s - mp.sin(tau * ph) * w) / s ** 3
        Xt = ((mp.cos(tau * ph),) + vscale(S, v), (tau * S * wd,) + vsub(vscale(S, vd), vscale(G * wd, v)))
        check("sclerp: screw vs axis-free", vsub(flat(res), flat(dmul(Ah, Xt))), sc)
    if tau == 0:
        check("sclerp endpoint 0", vsub(flat(res), flat(Ah)), sc)
    if tau == 1:
        check("sclerp endpoint 1", vsub(flat(res), flat(Bp)), sc)
    return res


def ref_interp(op, A, B, tau, beta=None):
    Ah, Bh = project(A), project(B)
    Bp = aligned(Ah, Bh)
    if op == "dlb":
        return dlb_core(Ah, Bp, tau)
    if op == "sclerp":
        return ref_sclerp_core(Ah, Bp, tau)
    r = slerp_shoemake(Ah[0], Bp[0], tau)
    t_sep = vadd(vscale(1 - tau, translation_of(Ah)), vscale(tau, translation_of(Bp)))
    if op == "seplerp":
        return pose(r, t_sep)
    assert op == "kenlerp"
    sc = ref_sclerp_core(Ah, Bp, tau)
    check("rotation of ScLERP == SLERP (MATH.md 5.4 lemma)", qsub(sc[0], r), 1)
    t = vadd(vscale(1 - beta, t_sep), vscale(beta, translation_of(sc)))
    return pose(r, t)


def ref_product(A, B):
    """8x8 left-multiplication matrix [[L(r_A), 0], [L(d_A), L(r_A)]] times B."""
    La, Ld = qleft_matrix(A[0]), qleft_matrix(A[1])
    M = mp.matrix(8, 8)
    for i in range(4):
        for j in range(4):
            M[i, j] = La[i][j]
            M[4 + i, 4 + j] = La[i][j]
            M[4 + i, j] = Ld[i][j]
    res = unflat(list(M * mp.matrix(flat(B))))
    check("product: matrix vs Hamilton", vsub(flat(res), flat(dmul(A, B))),
          max(1, max(abs(x) for x in flat(A))) * max(1, max(abs(x) for x in flat(B))))
    return res, M


def ref_inverse(z):
    """Solves z x = 1 (8x8 linear system, LU at 80 digits)."""
    _, M = ref_product(z, DQ_ONE)
    x = mp.lu_solve(M, mp.matrix(flat(DQ_ONE)))
    res = unflat(list(x))
    ri = qscale(1 / qdot(z[0], z[0]), qconj(z[0]))
    alt = (ri, qscale(-ONE, qmul(qmul(ri, z[1]), ri)))
    sc = max(1, max(abs(v) for v in flat(res)))
    check("inverse: solve vs formula", vsub(flat(res), flat(alt)), sc)
    check("inverse: x z == 1", vsub(flat(dmul(res, z)), flat(DQ_ONE)), sc)
    return res


def ref_norm(z):
    N = dmul(z, dconj(z))
    n = mp.sqrt(N[0][0])
    res = (n, N[1][0] / (2 * n))
    check("norm", [res[0] - qnorm(z[0]), res[1] - qdot(z[0], z[1]) / qnorm(z[0])],
          max(qnorm(z[0]), max(abs(x) for x in z[1])))
    return res


# ------------------------------------------------------------------ input categories
def single_pose_samples(n_random):
    """(category, r, t) with exactly unit r, at high precision."""
    S = []
    for _ in range(n_random):
        S.append(("random", rand_quat(), rand_vec(-2, 6)))
    S.append(("identity", QONE, ZERO3))
    for k in range(4):
        S.append(("pure_rotation", rand_quat(), ZERO3))
    for k in range(4):
        S.append(("pure_translation", QONE, rand_vec(-2, 6)))
    S.append(("full_turn", qscale(-ONE, QONE), ZERO3))                 # r = -1
    for k in range(3):
        S.append(("full_turn", qscale(-ONE, QONE), rand_vec(-2, 6)))
    for k in range(4):
        S.append(("large_t", rand_quat(), rand_vec(5, 6)))
    for e in range(12, 0, -1):
        for k in range(2):
            S.append((f"angle1e-{e}", axis_angle(rand_dir(), mp.mpf(10) ** -e), rand_vec(-1, 6)))
    for ph in THRESHOLD_PHIS:
        S.append(("angle_threshold", axis_angle(rand_dir(), 2 * ph), rand_vec(-1, 6)))
    for dth in ("-1e-3", "1e-3", "-1e-6", "1e-6", "0", "0"):
        S.append(("near_pi", axis_angle(rand_dir(), PI + mp.mpf(dth)), rand_vec(-1, 6)))
    for e in (1, 2, 3, 6, 9, 12):
        for k in range(2):
            S.append(("near_2pi", axis_angle(rand_dir(), 2 * PI - mp.mpf(10) ** -e), rand_vec(-1, 6)))
    for de in THRESHOLD_DELTAS:
        S.append(("near_2pi", axis_angle(rand_dir(), 2 * PI - 2 * de), rand_vec(-1, 6)))
    for k in range(4):
        S.append(("w_negative", axis_angle(rand_dir(), U(PI, 2 * PI)), rand_vec(-2, 6)))
    return S


def aligned_quat():
    """One of +-1, +-i, +-j, +-k: exactly representable, and a tiny rotation composed with it
    stays representable (components 0 +- tiny), so tiny relative angles survive rounding."""
    q = [ZERO] * 4
    q[rng.randrange(4)] = ONE if rng.random() < 0.5 else -ONE
    return tuple(q)


def pair_samples(prec, n_random):
    """(category, A, B) at high precision; A, B unit. B = A X for a relative screw X."""
    P = []

    def rel_screw(theta, tlo=-1, thi=4):
        l = rand_dir()
        p = rand_vec(tlo, thi)
        dist = U(-1, 1) * mp.power(10, U(tlo, thi))
        return screw_to_dq(theta, dist, l, vcross(p, l))

    while len(P) < n_random:
        A, B = pose(rand_quat(), rand_vec(-2, 6)), pose(rand_quat(), rand_vec(-2, 6))
        if abs(qdot(A[0], B[0])) >= mp.mpf("2e-3"):      # sign rule unambiguous (MATH.md 7.5)
            P.append(("random", A, B))
    for k in range(2):
        A = pose(rand_quat(), rand_vec(-2, 6))
        P.append(("equal", A, A))
    for k in range(2):
        A = pose(rand_quat(), rand_vec(-2, 6))
        P.append(("rel_translation", A, dmul(A, pose(QONE, rand_vec(-2, 5)))))
    for e in range(12, 0, -1):
        for k in range(2):
            rA = aligned_quat() if k == 0 else rand_quat()
            A = pose(rA, rand_vec(-2, 5))
            P.append((f"rel1e-{e}", A, dmul(A, rel_screw(mp.mpf(10) ** -e))))
    for ph in THRESHOLD_PHIS:
        A = pose(rand_quat(), rand_vec(-2, 5))
        P.append(("rel_threshold", A, dmul(A, rel_screw(2 * ph))))
    ks = (3, 6) if prec == "f32" else (3, 6, 9)
    for sign, cat in ((-1, "near_pi_pos"), (1, "near_pi_neg")):
        for e in ks:
            for k in range(2):
                A = pose(rand_quat(), rand_vec(-2, 5))
                # dot = cos(theta_rel / 2) = -+ sin(10^-e): sign well away from 0 after rounding
                P.append((cat, A, dmul(A, rel_screw(PI + sign * 2 * mp.mpf(10) ** -e))))
    for e in (3, 6, 9, 12):
        for k in range(2):
            rA = aligned_quat() if k == 0 else rand_quat()
            A = pose(rA, rand_vec(-2, 5))
            P.append(("near_2pi", A, dmul(A, rel_screw(2 * PI - mp.mpf(10) ** -e))))
    for k in range(2):
        A = pose(rand_quat(), rand_vec(-2, 6))
        P.append(("antipodal", A, dneg(A)))                                    # B = -A
        A = pose(rand_quat(), rand_vec(-2, 6))
        P.append(("antipodal", A, dneg(dmul(A, pose(QONE, rand_vec(-2, 4))))))  # -A T
    for k in range(2):
        # r_A . r_B == 0 exactly in any precision: keep B (relative angle exactly pi)
        rA = aligned_quat()
        i = [j for j in range(4) if rA[j] != 0][0]
        q = list(rand_quat())
        q[i] = ZERO
        rB = qscale(1 / qnorm(q), tuple(q))
        P.append(("dot_zero", pose(rA, rand_vec(-2, 5)), pose(rB, rand_vec(-2, 5))))
    for k in range(2):
        P.append(("pure_rotation", pose(rand_quat(), ZERO3), pose(rand_quat(), ZERO3)))
    for k in range(2):
        P.append(("pure_translation", pose(QONE, rand_vec(-2, 6)), pose(QONE, rand_vec(-2, 6))))
    P.append(("identity", DQ_ONE, DQ_ONE))
    P.append(("identity", DQ_ONE, dneg(DQ_ONE)))
    for k in range(2):
        P.append(("large_t", pose(rand_quat(), rand_vec(5, 6)), pose(rand_quat(), rand_vec(5, 6))))
    return P


def round_pair_ok(cat, Ar, Br, prec):
    """Keep the shortest-path decision unambiguous in the rounded data (MATH.md 7.5)."""
    c = qdot(project(Ar)[0], project(Br)[0])
    if cat == "dot_zero":
        return c == 0
    if cat in ("near_pi_pos", "near_pi_neg"):
        # the library computes the dot in the precision under test (error ~1e-7 in float)
        lim = mp.mpf("5e-7") if prec == "f32" else mp.mpf("5e-10")
        return abs(c) >= lim and (c > 0) == (cat == "near_pi_pos")
    if cat == "random":
        return abs(c) >= mp.mpf("1e-3")
    return c != 0


def nonunit_samples(n):
    """(category, z) for normalize/norm/inverse: any r != 0, any d."""
    S = []
    for _ in range(n):
        S.append(("unit", pose(rand_quat(), rand_vec(-2, 6))))
    for _ in range(n):
        c = mp.power(10, U(-3, 3))
        S.append(("scaled", dscale(c, pose(rand_quat(), rand_vec(-2, 6)))))
    for _ in range(n):
        z = pose(rand_quat(), rand_vec(-2, 6))
        alpha = U(-1, 1) * max(1, vnorm(translation_closed(z)))
        c = U("0.5", 2)
        S.append(("dual_defect", dscale(c, (z[0], qadd(z[1], qscale(alpha, z[0]))))))
    for _ in range(n):
        r = tuple(U(-1, 1) for _ in range(4))
        dsc = mp.power(10, U(-2, 6))
        S.append(("generic", (r, tuple(U(-1, 1) * dsc for _ in range(4)))))
    for _ in range(3):
        S.append(("large_t", dscale(U("0.5", 2), pose(rand_quat(), rand_vec(5, 6)))))
        S.append(("pure_translation", dscale(U("0.5", 2), pose(QONE, rand_vec(-2, 6)))))
    S.append(("identity", dscale(mp.mpf(3), DQ_ONE)))
    S.append(("identity", DQ_ONE))
    return S


# ------------------------------------------------------------------ generators per op
def gen_single(prec, n_random):
    samples = single_pose_samples(n_random)
    for cat, r, t in samples:
        # from_rotation_translation(r, t)
        inp = Inputs(prec)
        rr = inp.take(r)
        tt = inp.take(t)
        emit("from_rotation_translation", prec, cat, inp, flat(ref_from_rotation_translation(tuple(rr), tuple(tt))))
        z = pose(r, t)
        # rotation / translation
        inp = Inputs(prec)
        zr = inp.dq(z)
        zh = project(zr)
        emit("rotation", prec, cat, inp, list(zh[0]))
        emit("translation", prec, cat, inp, list(translation_of(zh)))
        emit("to_matrix", prec, cat, inp, ref_to_matrix(zr))
        th, dist, l, m = screw_params(zh)
        emit("to_screw", prec, cat, inp, [th, dist] + list(l) + list(m))
        emit("log", prec, cat, inp, flat(ref_log(zr)))
        emit("inverse", prec, cat, inp, flat(ref_inverse(zr)))
        # transform_point / transform_vector
        inp = Inputs(prec)
        zr = inp.dq(z)
        p = inp.take(rand_vec(-2, 6))
        emit("transform_point", prec, cat, inp, list(ref_transform_point(zr, tuple(p))))
        inp = Inputs(prec)
        zr = inp.dq(z)
        v = inp.take(rand_vec(-2, 3))
        emit("transform_vector", prec, cat, inp, list(rotate_sandwich(project(zr)[0], tuple(v))))
        # from_matrix: the rounded matrix of the pose
        inp = Inputs(prec)
        mr = inp.take(ref_to_matrix(z))
        emit("from_matrix", prec, cat, inp, flat(ref_from_matrix(mr)))
    # pow: every exponent on every category sample; one exponent per random sample
    for i, (cat, r, t) in enumerate(samples):
        es = [EXPONENTS[i % len(EXPONENTS)]] if cat == "random" else EXPONENTS
        for e in es:
            inp = Inputs(prec)
            zr = inp.dq(pose(r, t))
            ee = inp.scalar(e)
            emit("pow", prec, cat, inp, flat(ref_pow(zr, ee)))


def gen_from_matrix_extra(prec):
    # exactly pi about coordinate axes (diag(+-1)), and about a generic axis
    for ax in ((ONE, ZERO, ZERO), (ZERO, ONE, ZERO), (ZERO, ZERO, ONE), rand_dir(), rand_dir()):
        inp = Inputs(prec)
        mr = inp.take(ref_to_matrix(pose(axis_angle(ax, PI), rand_vec(-2, 6))))
        emit("from_matrix", prec, "exact_pi", inp, flat(ref_from_matrix(mr)))
    # scaled / sheared blocks M = R S, S symmetric positive definite (singular values 0.5..2):
    # the documented result is the nearest rotation, the polar factor R
    for k in range(12):
        z = pose(rand_quat(), rand_vec(-2, 6))
        M = ref_to_matrix(z)
        Q = mp.matrix(3, 3)
        qq = rand_quat()
        for j, e in enumerate(((ONE, ZERO, ZERO), (ZERO, ONE, ZERO), (ZERO, ZERO, ONE))):
            c = rotate_sandwich(qq, e)
            for i in range(3):
                Q[i, j] = c[i]
        sv = [U("0.5", 2) for _ in range(3)] if k % 2 else [U("0.5", 2)] * 3
        S = Q * mp.diag(sv) * Q.T
        R = mp.matrix(3, 3)
        for j in range(3):
            for i in range(3):
                R[i, j] = M[4 * j + i]
        RS = R * S
        for j in range(3):
            for i in range(3):
                M[4 * j + i] = RS[i, j]
        inp = Inputs(prec)
        mr = inp.take(M)
        emit("from_matrix", prec, "scaled", inp, flat(ref_from_matrix(mr)))


def gen_from_screw(prec, n_random):
    S = []

    def screw(theta, plo=-2, phi=6):
        l = rand_dir()
        p = rand_vec(plo, phi)
        return (theta, U(-1, 1) * mp.power(10, U(plo, phi)), l, vcross(p, l))

    for _ in range(n_random):
        S.append(("random", screw(U(0, 2 * PI))))
    for e in range(12, 0, -1):
        for k in range(2):
            S.append((f"angle1e-{e}", screw(mp.mpf(10) ** -e)))
    for dth in ("-1e-3", "1e-3", "-1e-6", "1e-6", "0"):
        S.append(("near_pi", screw(PI + mp.mpf(dth))))
    for e in (3, 6, 9, 12):
        for k in range(2):
            S.append(("near_2pi", screw(2 * PI - mp.mpf(10) ** -e)))
    for k in range(3):
        S.append(("full_turn", screw(2 * PI)))
    for k in range(3):
        th, dist, l, m = screw(ZERO)
        S.append(("pure_translation", (ZERO, dist, l, m if k else ZERO3)))
    S.append(("identity", (ZERO, ZERO, (ZERO, ZERO, ONE), ZERO3)))
    for k in range(4):
        th, dist, l, m = screw(U(0, 2 * PI))
        S.append(("pure_rotation", (th, ZERO, l, ZERO3)))
    for th in ("-1", "-4", "7", "20"):
        S.append(("angle_outside", screw(mp.mpf(th))))
    for k in range(4):
        S.append(("large_t", screw(U(0, 2 * PI), 5, 6)))
    for cat, (th, dist, l, m) in S:
        inp = Inputs(prec)
        v = inp.take([th, dist] + list(l) + list(m))
        emit("from_screw", prec, cat, inp, flat(ref_from_screw(v[0], v[1], tuple(v[2:5]), tuple(v[5:8]))))


def gen_exp(prec, n_random):
    S = []

    def twist(phi, ulo=-2, uhi=6, kind="random"):
        om = vscale(phi, rand_dir())
        if kind == "parallel" and phi != 0:
            u = vscale(U(-1, 1) * mp.power(10, U(ulo, uhi)) / phi, om)
        else:
            u = rand_vec(ulo, uhi)
            if kind == "perp" and phi != 0:
                l = vscale(1 / phi, om)
                u = vsub(u, vscale(vdot(u, l), l))
        return (qpure(om), qpure(u))

    for _ in range(n_random):
        S.append(("random", twist(U(0, PI))))
    S.append(("identity", (QZERO, QZERO)))
    for k in range(3):
        S.append(("pure_translation", twist(ZERO)))
    for k in range(3):
        S.append(("pure_rotation", (qpure(vscale(U(0, PI), rand_dir())), QZERO)))
    for e in range(12, 0, -1):
        for k, kind in enumerate(("random", "parallel")):
            S.append((f"angle1e-{e}", twist(mp.mpf(10) ** -e / 2, kind=kind)))
    for ph in THRESHOLD_PHIS[::2] + THRESHOLD_PHIS[1::2]:
        S.append(("angle_threshold", twist(ph)))
    for dth in ("-1e-3", "1e-3", "-1e-6", "1e-6", "0"):
        S.append(("near_pi", twist((PI + mp.mpf(dth)) / 2, kind="perp")))
    for e in (1, 2, 3, 6, 9, 12):
        for kind in ("random", "parallel"):
            S.append(("near_2pi", twist(PI - mp.mpf(10) ** -e / 2, kind=kind)))
    for k in range(4):
        S.append(("beyond_2pi", twist(U(PI, 3 * PI))))
    for k in range(4):
        S.append(("large_t", twist(U(0, PI), 5, 6)))
    for k in range(4):
        om, u = twist(U(0, PI), -2, 3)
        S.append(("nonpure", ((U(-2, 2),) + om[1:], (U(-10, 10),) + u[1:])))
    for cat, z in S:
        inp = Inputs(prec)
        zr = inp.dq(z)
        emit("exp", prec, cat, inp, flat(ref_exp(zr)))


def gen_nonunit(prec, n):
    for cat, z in nonunit_samples(n):
        inp = Inputs(prec)
        zr = inp.dq(z)
        emit("normalize", prec, cat, inp, flat(dual_number_normalize(zr)))
        emit("norm", prec, cat, inp, list(ref_norm(zr)))
        if cat != "unit":   # unit poses are covered by the pose categories
            emit("inverse", prec, cat, inp, flat(ref_inverse(zr)))


def rounded(z, prec):
    return unflat([mp.mpf(rnd(x, prec)) for x in flat(z)])


def gen_pairs(prec, n_random):
    pairs = []
    for cat, A, B in pair_samples(prec, n_random):
        while not round_pair_ok(cat, rounded(A, prec), rounded(B, prec), prec):
            # rounding moved r_A . r_B too close to 0 (or across it): draw another pair
            cat, A, B = pair_samples_one(prec, cat)
        pairs.append((cat, A, B))
    # product: every pair, plus A * A^-1 (cancellation) and identity factors
    extra = []
    for k in range(3):
        A = pose(rand_quat(), rand_vec(-2, 6))
        extra.append(("inverse_pair", A, dconj(A)))
        extra.append(("identity_factor", A, DQ_ONE))
        extra.append(("identity_factor", DQ_ONE, A))
    for cat, A, B in pairs + extra:
        inp = Inputs(prec)
        Ar, Br = inp.dq(A), inp.dq(B)
        emit("product", prec, cat, inp, flat(ref_product(Ar, Br)[0]))
    for op in ("seplerp", "dlb", "sclerp", "kenlerp"):
        for i, (cat, A, B) in enumerate(pairs):
            taus = [TAUS[i % len(TAUS)]] if cat == "random" else TAU_HALVES[i % 2]
            for j, tau in enumerate(taus):
                inp = Inputs(prec)
                Ar, Br = inp.dq(A), inp.dq(B)
                tt = inp.scalar(tau)
                if op == "kenlerp":
                    bb = inp.scalar(BETAS[(i + j) % len(BETAS)])
                    out = ref_interp(op, Ar, Br, tt, bb)
                else:
                    out = ref_interp(op, Ar, Br, tt)
                emit(op, prec, cat, inp, flat(out))


# KenLERP far from [0, 1] in beta: the result is t_SEP + beta (t_ScLERP - t_SEP), so an error in the
# difference is multiplied by beta (MATH.md 5.4, the bulge). Generated after every other case
# (the earlier cases keep their random numbers).
LARGE_BETAS = ["-1e6", "-1000", "-30", "3", "30", "1000", "1e6"]
LARGE_BETA_TAUS = ["-0.5", "0.001", "0.25", "0.5", "0.7", "0.999", "1.5", "3"]


def gen_large_beta(prec, n_random):
    pairs = pair_samples(prec, n_random)
    for i, (cat, A, B) in enumerate(pairs):
        for j in range(2):
            tau = LARGE_BETA_TAUS[(2 * i + j) % len(LARGE_BETA_TAUS)]
            beta = LARGE_BETAS[(i + 3 * j) % len(LARGE_BETAS)]
            inp = Inputs(prec)
            Ar, Br = inp.dq(A), inp.dq(B)
            tt = inp.scalar(tau)
            bb = inp.scalar(beta)
            emit("kenlerp", prec, "large_beta_" + cat, inp, flat(ref_interp("kenlerp", Ar, Br, tt, bb)))


def pair_samples_one(prec, cat):
    """A fresh pair of the same category (used only when rounding spoiled a pair)."""
    for p in pair_samples(prec, 1 if cat == "random" else 0):
        if p[0] == cat:
            return p
    raise ValueError(cat)


def main():
    for prec in ("f64", "f32"):
        gen_single(prec, 180)
        gen_from_matrix_extra(prec)
        gen_from_screw(prec, 200)
        gen_exp(prec, 200)
        gen_nonunit(prec, 50)
        gen_pairs(prec, 140)
    for prec in ("f64", "f32"):
        gen_large_beta(prec, 60)
    header = [
        "# dualquat reference cases, generated by tests/reference/generate.py (do not edit;",
        f"# regenerate with: python3 tests/reference/generate.py). mpmath {mp.__version__}, {DPS} digits, seed {SEED}.",
        "# Format (README.md): op prec category inputs... : expected...",
    ]
    with open(OUT, "w") as f:
        f.write("\n".join(header + LINES) + "\n")
    total = 0
    for (op, prec), n in sorted(COUNTS.items()):
        print(f"{op:26s} {prec}: {n:5d} cases")
        total += n
    print(f"total {total} cases, {os.path.getsize(OUT)} bytes -> {OUT}")


if __name__ == "__main__":
    main()
