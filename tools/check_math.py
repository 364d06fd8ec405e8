#!/usr/bin/env python3
"""Numerical verification of docs/math.md and docs/errata.md.

Conventions (same as docs/math.md):
  * quaternion q = (w, x, y, z), Hamilton product (i*j = k);
  * dual quaternion zeta = r + eps*d, stored as (r, d), each (w, x, y, z);
  * rigid transform x' = R x + t  ("rotate then translate"), d = 0.5 * t * r;
  * composition: (A*B) applies B first, then A (like matrices).

The same generic code runs in float32, float64 (numpy scalars) and in
mpmath at 50 digits (reference).
Setup: python3 -m venv venv && venv/bin/pip install numpy mpmath sympy
Run:   venv/bin/python tools/check_math.py      (about 30 s)
"""
import math
import numpy as np
import mpmath as mp
import sympy as sp

mp.mp.dps = 50
np.seterr(all="ignore")
rng = np.random.default_rng(20240607)

RESULTS = []


def report(name, err, tol):
    ok = bool(err <= tol)
    RESULTS.append(ok)
    print(f"  [{'PASS' if ok else 'FAIL'}] {name}: max err {float(err):.3e} (tol {tol:.1e})")


def section(title):
    print("\n" + "=" * 78 + "\n" + title + "\n" + "=" * 78)


# ---------------------------------------------------------------- scalar backend
def is_mp(x):
    return isinstance(x, mp.mpf)


def SIN(x): return mp.sin(x) if is_mp(x) else np.sin(x)
def COS(x): return mp.cos(x) if is_mp(x) else np.cos(x)
def SQRT(x): return mp.sqrt(x) if is_mp(x) else np.sqrt(x)
def ACOS(x): return mp.acos(x) if is_mp(x) else np.arccos(x)
def ATAN2(y, x): return mp.atan2(y, x) if (is_mp(x) or is_mp(y)) else np.arctan2(y, x)


def kind(x):
    if is_mp(x):
        return "mp"
    return "f32" if isinstance(x, np.float32) else "f64"


# thresholds below which the small-angle series is used (see docs/math.md sec. 7)
T_SINC = {"mp": mp.mpf("1e-15"), "f64": 1e-3, "f32": 3e-2}   # sinc, phi/sin(phi), S
T_CANC = {"mp": mp.mpf("1e-8"), "f64": 0.02, "f32": 0.1}     # c, K, G (cancelling)


def tmap(f, z):
    return tuple(tmap(f, e) for e in z) if isinstance(z, tuple) else f(z)


def to_mp(z): return tmap(lambda x: mp.mpf(float(x)), z)
def to_f(z, dt): return tmap(lambda x: dt(float(x)), z)


# ---------------------------------------------------------------- vectors / quaternions
def vadd(a, b): return tuple(x + y for x, y in zip(a, b))
def vsub(a, b): return tuple(x - y for x, y in zip(a, b))
def vscale(s, a): return tuple(s * x for x in a)
def vdot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def vcross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def vnorm(a): return SQRT(vdot(a, a))


def qadd(a, b): return tuple(x + y for x, y in zip(a, b))
def qsub(a, b): return tuple(x - y for x, y in zip(a, b))
def qscale(s, a): return tuple(s * x for x in a)
def qconj(a): return (a[0], -a[1], -a[2], -a[3])
def qdot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
def qnorm(a): return SQRT(qdot(a, a))
def qvec(a): return (a[1], a[2], a[3])
def qpure(v): return (v[0] * 0, v[0], v[1], v[2])


def qmul(a, b):
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def rot_apply(r, x):
    """R x = x + 2 v x (v x x + w x)  (unit r)."""
    w, v = r[0], qvec(r)
    u = vadd(vcross(v, x), vscale(w, x))
    return vadd(x, vscale(2, vcross(v, u)))


def qaxis_angle(axis, ang):
    axis = vscale(1 / vnorm(axis), axis)
    return (COS(ang / 2),) + vscale(SIN(ang / 2), axis)


def rand_unit_quat():
    g = rng.normal(size=4)
    g /= np.linalg.norm(g)
    return tuple(float(x) for x in g)


def rand_vec(scale=10.0):
    return tuple(float(x) for x in rng.uniform(-scale, scale, size=3))


def rand_dir():
    g = rng.normal(size=3)
    return tuple(float(x) for x in g / np.linalg.norm(g))


# --------------------------------------------------- series helpers (docs/math.md 4, 7)
def sinc(x):                     # sin x / x
    if abs(x) < T_SINC[kind(x)]:
        x2 = x * x
        return 1 - x2 / 6 + x2 * x2 / 120
    return SIN(x) / x


def cfun(x):                     # (cos x - sinc x) / x^2
    if abs(x) < T_CANC[kind(x)]:
        x2 = x * x
        return -1 / 3 + x2 / 30 - x2 * x2 / 840 + x2 * x2 * x2 / 45360 if not is_mp(x) else \
            mp.mpf(-1) / 3 + x2 / 30 - x2 ** 2 / 840 + x2 ** 3 / 45360 - x2 ** 4 / 3991680
    return (COS(x) - SIN(x) / x) / (x * x)


# ---------------------------------------------------------------- dual quaternions
ONE_MP = ((mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)), (mp.mpf(0),) * 4)


def dq_from_rt(r, t):
    """Convention of docs/math.md: d = 0.5 t r  <=>  x' = R x + t."""
    return (r, qscale(0.5, qmul(qpure(t), r)))


def dq_from_rt_eq1(r, t):
    """Article eq (1) as extracted: q_d = 0.5 q_r q_t."""
    return (r, qscale(0.5, qmul(r, qpure(t))))


def dq_translation(z):           # t = 2 d r*  (vector part; r unit)
    r, d = z
    return qvec(qscale(2, qmul(d, qconj(r))))


def dq_translation_closed(z):    # t = 2 (w_r v_d - w_d v_r + v_r x v_d)
    (w, *v), (wd, *vd) = z
    return vscale(2, vadd(vsub(vscale(w, vd), vscale(wd, v)), vcross(v, vd)))


def dq_mul(a, b):
    return (qmul(a[0], b[0]), qadd(qmul(a[0], b[1]), qmul(a[1], b[0])))


def dq_add(a, b): return (qadd(a[0], b[0]), qadd(a[1], b[1]))
def dq_scale(s, a): return (qscale(s, a[0]), qscale(s, a[1]))
def dq_neg(a): return dq_scale(-1, a)
def dq_conj_quat(z): return (qconj(z[0]), qconj(z[1]))          # article conjugate 1
def dq_conj_dual(z): return (z[0], qscale(-1, z[1]))           # article conjugate 2
def dq_conj_both(z): return (qconj(z[0]), qscale(-1, qconj(z[1])))  # article conjugate 3


def dq_point(x):
    o = x[0] * 0
    return ((o + 1, o, o, o), qpure(x))


def dq_transform_point(z, x):    # closed form: R x + t
    return vadd(rot_apply(z[0], x), dq_translation_closed(z))


def dq_norm_dual(z):
    """||zeta|| = |r| + eps (r.d)/|r|  (dual number, returned as (a, b))."""
    nr = qnorm(z[0])
    return nr, qdot(z[0], z[1]) / nr


def dq_normalize(z):
    r, d = z
    n = qnorm(r)
    s = qdot(r, d)
    return (qscale(1 / n, r), qsub(qscale(1 / n, d), qscale(s / n ** 3, r)))


def dq_inverse(z):
    """General inverse: r^-1 - eps r^-1 d r^-1 (needs r != 0)."""
    r, d = z
    ri = qscale(1 / qdot(r, r), qconj(r))
    return (ri, qscale(-1, qmul(qmul(ri, d), ri)))


def dq_unit_defect(z):
    return max(abs(qdot(z[0], z[0]) - 1), abs(qdot(z[0], z[1])))


# ---------------------------------------------------------------- screw parameters
def screw_to_dq(theta, dd, l, m):                                  # article eq (10)
    c, s = COS(theta / 2), SIN(theta / 2)
    return ((c,) + vscale(s, l), (-dd / 2 * s,) + vadd(vscale(s, m), vscale(dd / 2 * c, l)))


def dq_to_screw(z, canonical=False):
    """Robust inverse of eq (10): theta = 2 atan2(|v|, w), d = t.l,
    m = 0.5 (t x l + cot(theta/2) (t - (t.l) l)).  Degenerate v = 0 handled."""
    if canonical and z[0][0] < 0:
        z = dq_neg(z)
    r = z[0]
    w, v = r[0], qvec(r)
    s = vnorm(v)
    theta = 2 * ATAN2(s, w)
    t = dq_translation(z)
    o = w * 0
    if s == 0:
        nt = vnorm(t)
        if nt == 0:
            return theta, o, (o, o, o + 1), (o, o, o)    # identity (or r = -1): any axis
        return theta, nt, vscale(1 / nt, t), (o, o, o)  # pure translation
    l = vscale(1 / s, v)
    dd = vdot(t, l)
    m = vscale(0.5, vadd(vcross(t, l), vscale(w / s, vsub(t, vscale(dd, l)))))
    return theta, dd, l, m


def dq_to_screw_article(z):
    """Article eq (11), literally: acos, divisions by sin(theta/2)."""
    (w, *v), (wd, *vd) = z
    one = w * 0 + 1
    w = max(min(w, one), -one)
    theta = 2 * ACOS(w)
    s = SIN(theta / 2)
    l = vscale(1 / s, tuple(v))
    dd = -wd * 2 / s
    m = vsub(vscale(1 / s, tuple(vd)), vscale(dd / 2 * COS(theta / 2) / s, l))
    return theta, dd, l, m


# ---------------------------------------------------------------- power, exp, log
def dq_pow_screw(z, tau, robust=True):
    if robust:
        th, dd, l, m = dq_to_screw(z)
    else:
        th, dd, l, m = dq_to_screw_article(z)
    return screw_to_dq(tau * th, tau * dd, l, m)


def S_G(phi, s, w, tau):
    """S = sin(tau phi)/sin(phi),  G = S'(phi)/sin(phi)  (s = sin phi, w = cos phi)."""
    k = kind(phi)
    x = max(abs(tau), 1) * phi
    p2 = phi * phi
    t2 = tau * tau
    if abs(x) < T_SINC[k]:
        S = tau * (1 - (t2 - 1) * p2 / 6 + (t2 - 1) * (3 * t2 - 7) * p2 * p2 / 360)
    else:
        S = SIN(tau * phi) / s
    if abs(x) < T_CANC[k]:
        G = tau * (t2 - 1) * (-1 / 3 + (t2 - 4) * p2 / 30 - (t2 - 4) * (3 * t2 - 20) * p2 * p2 / 2520) \
            if not is_mp(phi) else \
            tau * (t2 - 1) * (mp.mpf(-1) / 3 + (t2 - 4) * p2 / 30 - (t2 - 4) * (3 * t2 - 20) * p2 ** 2 / 2520)
    else:
        G = (tau * COS(tau * phi) * s - SIN(tau * phi) * w) / (s * s * s)
    return S, G


def dq_pow_closed(z, tau):
    """Axis-free power: zeta^tau = (cos tau phi, S v) + eps (tau S w_d, S v_d - G w_d v)."""
    (w, *v), (wd, *vd) = z
    v, vd = tuple(v), tuple(vd)
    s = vnorm(v)
    phi = ATAN2(s, w)
    S, G = S_G(phi, s, w, tau)
    return ((COS(tau * phi),) + vscale(S, v),
            (tau * S * wd,) + vsub(vscale(S, vd), vscale(G * wd, v)))


def dq_log(z):
    """Unit dual quaternion -> pure dual vector (omega, u) = (theta/2 l, (d l + theta m)/2).
    omega = a v, u = a v_d + K w_d v, a = phi/sin phi, K = (phi cos phi - sin phi)/sin^3 phi."""
    (w, *v), (wd, *vd) = z
    v, vd = tuple(v), tuple(vd)
    s = vnorm(v)
    phi = ATAN2(s, w)
    k = kind(phi)
    p2 = phi * phi
    if phi < T_SINC[k]:
        a = 1 + p2 / 6 + 7 * p2 * p2 / 360
    else:
        a = phi / s
    if phi < T_CANC[k]:
        if is_mp(phi):
            K = mp.mpf(-1) / 3 - 2 * p2 / 15 - 2 * p2 ** 2 / 63 - 4 * p2 ** 3 / 675 - 2 * p2 ** 4 / 2079
        else:
            K = -1 / 3 - 2 * p2 / 15 - 2 * p2 * p2 / 63 - 4 * p2 * p2 * p2 / 675
    else:
        K = (phi * w - s) / (s * s * s)
    return vscale(a, v), vadd(vscale(a, vd), vscale(K * wd, v))


def dq_exp(om, u):
    """exp(omega + eps u) = (cos phi, sinc(phi) omega) + eps(-sinc(phi) (omega.u),
    sinc(phi) u + c(phi) (omega.u) omega),  phi = |omega|."""
    phi = vnorm(om)
    sc = sinc(phi)
    c = cfun(phi)
    ou = vdot(om, u)
    return ((COS(phi),) + vscale(sc, om),
            (-sc * ou,) + vadd(vscale(sc, u), vscale(c * ou, om)))


def dq_pow_explog(z, tau):
    om, u = dq_log(z)
    return dq_exp(vscale(tau, om), vscale(tau, u))


# ---------------------------------------------------------------- interpolators
def qslerp(q0, q1, tau):
    if qdot(q0, q1) < 0:
        q1 = qscale(-1, q1)
    x = qmul(qconj(q0), q1)
    s = vnorm(qvec(x))
    phi = ATAN2(s, x[0])
    k = kind(phi)
    S = tau * (1 - (tau * tau - 1) * phi * phi / 6) if max(abs(tau), 1) * phi < T_SINC[k] else SIN(tau * phi) / s
    return qmul(q0, (COS(tau * phi),) + vscale(S, qvec(x)))


def sep(A, B, tau):
    r = qslerp(A[0], B[0], tau)
    tA, tB = dq_translation(A), dq_translation(B)
    return dq_from_rt(r, vadd(vscale(1 - tau, tA), vscale(tau, tB)))


def dlb(A, B, tau):
    if qdot(A[0], B[0]) < 0:
        B = dq_neg(B)
    return dq_normalize(dq_add(dq_scale(1 - tau, A), dq_scale(tau, B)))


def sclerp(A, B, tau, pow_fn=dq_pow_explog, flip=True):
    if flip and qdot(A[0], B[0]) < 0:
        B = dq_neg(B)
    X = dq_mul(dq_conj_quat(A), B)
    return dq_mul(A, pow_fn(X, tau))


def sclerp_eq5(A, B, tau):        # article eq (5) literally: A (B* B)^t
    return dq_mul(A, dq_pow_explog(dq_mul(dq_conj_quat(B), B), tau))


def kenlerp(A, B, tau, beta):
    """Corrected KenLERP: beta=0 -> SEP (decoupled), beta=1 -> ScLERP."""
    r = qslerp(A[0], B[0], tau)
    tl = dq_translation(sep(A, B, tau))
    ts = dq_translation(sclerp(A, B, tau))
    return dq_from_rt(r, vadd(vscale(1 - beta, tl), vscale(beta, ts)))


def kenlerp_eq6_literal(A, B, tau, beta):
    """Article eq (6) literally: [v0,q0]=ScLERP, [v1,q1]=SEP, LERP(v0,v1,beta), SLERP(q0,q1,beta)."""
    S, L = sclerp(A, B, tau), sep(A, B, tau)
    v0, v1 = dq_translation(S), dq_translation(L)
    r = qslerp(S[0], L[0], beta)
    return dq_from_rt(r, vadd(vscale(1 - beta, v0), vscale(beta, v1)))


def dqs_blend(zs, ws):
    """Kavan et al. 2007 DLB of N transforms, sign-aligned to the max-weight pivot."""
    piv = max(range(len(ws)), key=lambda i: ws[i])
    acc = dq_scale(0 * ws[0], zs[0])
    for z, wgt in zip(zs, ws):
        sgn = 1 if qdot(z[0], zs[piv][0]) >= 0 else -1
        acc = dq_add(acc, dq_scale(sgn * wgt, z))
    return acc


# ---------------------------------------------------------------- comparison helpers
def dq_dist(a, b):
    """Distance between transforms (up to the sign of the dual quaternion)."""
    e1 = max(abs(x - y) for x, y in zip(a[0] + a[1], b[0] + b[1]))
    e2 = max(abs(x + y) for x, y in zip(a[0] + a[1], b[0] + b[1]))
    return min(e1, e2)


def tf_err(a, ref):
    """(rotation error, translation error relative to max(1,|t_ref|))."""
    ra, rr = a[0], ref[0]
    er = min(max(abs(x - y) for x, y in zip(ra, rr)), max(abs(x + y) for x, y in zip(ra, rr)))
    ta, tr = dq_translation(a), dq_translation(ref)
    et = max(abs(x - y) for x, y in zip(ta, tr)) / max(1, vnorm(tr))
    return float(er), float(et)


def vdist(a, b): return max(abs(x - y) for x, y in zip(a, b))


def rand_uq_mp():
    q = to_mp(rand_unit_quat())
    return qscale(1 / qnorm(q), q)


def rand_dq_mp(tscale=10.0):
    return dq_from_rt(rand_uq_mp(), to_mp(rand_vec(tscale)))


def se3_matrix(z):
    r = z[0]
    t = dq_translation(z)
    cols = [rot_apply(r, e) for e in ((1, 0, 0), (0, 1, 0), (0, 0, 1))]
    M = mp.matrix(4, 4)
    for j in range(3):
        for i in range(3):
            M[i, j] = cols[j][i]
        M[j, 3] = t[j]
    M[3, 3] = 1
    return M


def se3_hat(om, u):
    W, U = vscale(2, om), vscale(2, u)
    return mp.matrix([[0, -W[2], W[1], U[0]], [W[2], 0, -W[0], U[1]], [-W[1], W[0], 0, U[2]], [0, 0, 0, 0]])


def mat_dist(M, N):
    return max(abs(M[i, j] - N[i, j]) for i in range(4) for j in range(4))


# ============================================================================
section("1. Conventions and conversions")
N = 200
e_pt = e_cl = e_rt = e_eq12 = e_eq1_R = e_eq1_RxT = e_eq9 = e_eq9_eq1 = 0
e_conj = [0, 0, 0]
for _ in range(N):
    r = rand_uq_mp(); t = to_mp(rand_vec()); x = to_mp(rand_vec())
    z = dq_from_rt(r, t)
    want = vadd(rot_apply(r, x), t)
    # point transform with the three conjugates of the article's footnote
    for k, cj in enumerate((dq_conj_quat, dq_conj_dual, dq_conj_both)):
        p2 = dq_mul(dq_mul(z, dq_point(x)), cj(z))
        e_conj[k] = max(e_conj[k], vdist(qvec(p2[1]), want) + abs(p2[1][0]) + abs(p2[0][0] - 1) + vnorm(qvec(p2[0])))
    e_cl = max(e_cl, vdist(dq_transform_point(z, x), want))
    e_rt = max(e_rt, vdist(dq_translation(z), t), vdist(dq_translation_closed(z), t))
    # composition: (A*B) applies B first
    z2 = rand_dq_mp()
    e_pt = max(e_pt, vdist(dq_transform_point(dq_mul(z, z2), x), dq_transform_point(z, dq_transform_point(z2, x))))
    # article eq (1) then eq (2)
    z1 = dq_from_rt_eq1(r, t)
    e_eq12 = max(e_eq12, vdist(dq_translation(z1), t))
    e_eq1_R = max(e_eq1_R, vdist(dq_translation(z1), rot_apply(r, t)))
    e_eq1_RxT = max(e_eq1_RxT, vdist(dq_transform_point(z1, x), rot_apply(r, vadd(x, t))))
    # eq (9) middle expression vs d = 0.5 t r and d = 0.5 r t
    w, v = r[0], qvec(r)
    d9 = (-vdot(v, t) / 2,) + vscale(0.5, vadd(vscale(w, t), vcross(t, v)))
    e_eq9 = max(e_eq9, vdist(d9, z[1]))
    e_eq9_eq1 = max(e_eq9_eq1, vdist(d9, z1[1]))
report("d = 0.5 t r: t = 2 d r* recovers t (and closed form 2(w v_d - w_d v + v x v_d))", e_rt, 1e-40)
report("closed form R x + t == zeta p zeta^dagger (conj 3) result", e_cl, 1e-40)
report("composition: transform(A*B, x) == transform(A, transform(B, x))", e_pt, 1e-40)
print(f"  conj 1 (r*+eps d*), i.e. the true inverse: error {float(e_conj[0]):.3e}  -> translation lost")
print(f"  conj 2 (r - eps d)                       : error {float(e_conj[1]):.3e}  -> not a point")
print(f"  conj 3 (r* - eps d*)                     : error {float(e_conj[2]):.3e}")
report("eq (7): only conjugate 3 transforms points", e_conj[2], 1e-40)
report("eq (7) with true inverse (conj 1) is WRONG (error must be large)", -e_conj[0], -1e-3)
report("eq (7) with conj 2 (article's footnote choice) is WRONG", -e_conj[1], -1e-3)
print(f"  article eq(1) [d=0.5 r t] then eq(2) [t=2 d r*] returns t? err {float(e_eq12):.3e}")
report("eq(1)+eq(2) round trip returns R t instead of t", e_eq1_R, 1e-40)
report("eq(1) dual quaternion maps x -> R (x + t)", e_eq1_RxT, 1e-40)
report("eq (9) middle expression equals d = 0.5 t r", e_eq9, 1e-40)
print(f"  eq (9) vs eq (1)'s d = 0.5 r t: mismatch {float(e_eq9_eq1):.3e} (inconsistent)")
# inverse of unit dq = quaternion conjugate; inverse transform
e = 0
for _ in range(50):
    z = rand_dq_mp(); x = to_mp(rand_vec())
    zi = dq_conj_quat(z)
    e = max(e, vdist(dq_transform_point(zi, dq_transform_point(z, x)), x),
            vdist(dq_translation(zi), vscale(-1, rot_apply(qconj(z[0]), dq_translation(z)))))
report("unit inverse = conj 1; its translation is -R^T t", e, 1e-40)
e = 0
for _ in range(50):
    z = rand_dq_mp(); l = to_mp(rand_dir()); l = vscale(1 / vnorm(l), l); p = to_mp(rand_vec())
    L = (qpure(l), qpure(vcross(p, l)))
    L2 = dq_mul(dq_mul(z, L), dq_conj_quat(z))
    Rl = rot_apply(z[0], l); pp = dq_transform_point(z, p)
    e = max(e, vdist(qvec(L2[0]), Rl), vdist(qvec(L2[1]), vcross(pp, Rl)), abs(L2[0][0]), abs(L2[1][0]))
report("Pluecker line l + eps m maps by zeta L zeta* (true inverse): (R l, R m + t x R l)", e, 1e-40)

# ============================================================================
section("2. Algebra: norm, normalization, inverse")
e_norm = e_unit = e_same = e_inv = e_inv2 = 0
for _ in range(200):
    z = (to_mp(tuple(rng.normal(size=4) * 3)), to_mp(tuple(rng.normal(size=4) * 5)))   # general dq
    a, b = dq_norm_dual(z)
    zz = dq_mul(z, dq_conj_quat(z))
    # (a + eps b)^2 = a^2 + 2 eps a b  must equal zeta zeta*
    e_norm = max(e_norm, abs(zz[0][0] - a * a), abs(zz[1][0] - 2 * a * b),
                 vnorm(qvec(zz[0])), vnorm(qvec(zz[1])))
    zn = dq_normalize(z)
    e_unit = max(e_unit, dq_unit_defect(zn))
    # dividing by |r| only and reading t = vec(2 d r*) gives the same transform
    nr = qnorm(z[0])
    zr = dq_scale(1 / nr, z)
    e_same = max(e_same, vdist(dq_translation(zr), dq_translation(zn)))
    zi = dq_inverse(z)
    p = dq_mul(z, zi); p2 = dq_mul(zi, z)
    e_inv = max(e_inv, dq_dist(p, ONE_MP), dq_dist(p2, ONE_MP))
    # alternative form zeta^-1 = zeta* (zeta zeta*)^-1, dual scalar inverse
    A0, B0 = zz[0][0], zz[1][0]
    inv_ds = (1 / A0, -B0 / A0 ** 2)
    alt = dq_mul(dq_conj_quat(z), (((inv_ds[0],) + (0, 0, 0)), ((inv_ds[1],) + (0, 0, 0))))
    e_inv2 = max(e_inv2, dq_dist(alt, zi))
report("||zeta|| = |r| + eps (r.d)/|r| squares to zeta zeta* (a dual scalar)", e_norm, 1e-40)
report("normalize: r/|r|, d/|r| - r (r.d)/|r|^3 is unit", e_unit, 1e-40)
report("divide by |r| only + t = vec(2 d r*) gives same translation as full normalization", e_same, 1e-40)
report("general inverse r^-1 - eps r^-1 d r^-1 (left and right)", e_inv, 1e-40)
report("general inverse == zeta* (zeta zeta*)^-1", e_inv2, 1e-40)

# ============================================================================
section("3. Screw parameters")
e_rt = e_fw = e_axis = e_11 = e_dtl = 0
for _ in range(200):
    z = rand_dq_mp()
    th, dd, l, m = dq_to_screw(z)
    e_rt = max(e_rt, dq_dist(screw_to_dq(th, dd, l, m), z))
    # geometric meaning: points on the axis p = l x m move by d l; |l| = 1, l.m = 0
    p = vcross(l, m)
    e_axis = max(e_axis, vdist(dq_transform_point(z, p), vadd(p, vscale(dd, l))), abs(vdot(l, m)), abs(vnorm(l) - 1))
    th2, dd2, l2, m2 = dq_to_screw_article(z)
    e_11 = max(e_11, abs(th - th2), abs(dd - dd2), vdist(l, l2), vdist(m, m2))
    # d = t.l equals -2 w_d / sin(theta/2)
    e_dtl = max(e_dtl, abs(dd + 2 * z[1][0] / SIN(th / 2)))
    # forward: random screw -> dq -> screw
    th0 = mp.mpf(float(rng.uniform(0.01, 2 * math.pi - 0.01)))
    l0 = to_mp(rand_dir()); l0 = vscale(1 / vnorm(l0), l0); p0 = to_mp(rand_vec()); d0 = mp.mpf(float(rng.uniform(-5, 5)))
    m0 = vcross(p0, l0)
    th1, dd1, l1, m1 = dq_to_screw(screw_to_dq(th0, d0, l0, m0))
    e_fw = max(e_fw, abs(th1 - th0), abs(dd1 - d0), vdist(l1, l0), vdist(m1, m0))
report("dq -> screw (atan2, d=t.l, m formula) -> dq round trip", e_rt, 1e-40)
report("screw -> dq -> screw (theta in (0, 2pi))", e_fw, 1e-35)
report("axis points l x m move by d l; |l|=1; l.m=0", e_axis, 1e-40)
report("robust formulas == article eq (11) in exact arithmetic", e_11, 1e-35)
report("d = t.l == -2 w_d / sin(theta/2)", e_dtl, 1e-35)
# degenerate cases
t = to_mp((3.0, -4.0, 12.0))
zt = dq_from_rt(ONE_MP[0], t)
th, dd, l, m = dq_to_screw(zt)
report("pure translation: theta=0, d=|t|, l=t/|t|, m=0", max(abs(th), abs(dd - 13), vdist(l, vscale(mp.mpf(1) / 13, t)), vnorm(m)), 1e-45)
th, dd, l, m = dq_to_screw(ONE_MP)
report("identity: theta=0, d=0, m=0, l = any unit (chosen (0,0,1))", max(abs(th), abs(dd), vnorm(m), abs(vnorm(l) - 1)), 0)
zneg = dq_neg(zt)          # r = -1: theta = 2 pi
th, dd, l, m = dq_to_screw(zneg)
report("r = -1 (theta = 2pi) pure translation: d=|t|, l=t/|t|; eq(10) reproduces it", dq_dist(screw_to_dq(th, dd, l, m), zneg) + abs(th - 2 * mp.pi), 1e-45)
e_sign = 0
for _ in range(50):
    z = rand_dq_mp()
    a = dq_to_screw(z); b = dq_to_screw(dq_neg(z))
    e_sign = max(e_sign, abs(b[0] - (2 * mp.pi - a[0])), abs(b[1] + a[1]), vdist(b[2], vscale(-1, a[2])), vdist(b[3], vscale(-1, a[3])))
report("-zeta <-> (2pi - theta, -d, -l, -m): same transform, same line", e_sign, 1e-40)
# the axis runs away as theta -> 0 with t_perp != 0: |m| ~ |t_perp|/theta
print("  conditioning of m near pure translation (t=(1,2,3), axis z):")
for th in ("1e-2", "1e-4", "1e-6"):
    zz = dq_from_rt(qaxis_angle(to_mp((0, 0, 1)), mp.mpf(th)), to_mp((1, 2, 3)))
    _, dd, l, m = dq_to_screw(zz)
    print(f"    theta={th}: d={float(dd):.6f} |m|={float(vnorm(m)):.4e}  theta*|m|={float(mp.mpf(th) * vnorm(m)):.6f} (-> |t_perp|={math.sqrt(5):.6f})")

# ============================================================================
section("4. Power, exp and log")
e_pw = e_pw2 = e_group = e_int = e_tw = e_el = e_le = e_mat = e_matx = 0
for _ in range(100):
    z = rand_dq_mp()
    if z[0][0] < 0:
        z = dq_neg(z)
    tau = mp.mpf(float(rng.uniform(-2, 3)))
    a = dq_pow_screw(z, tau); b = dq_pow_closed(z, tau); c = dq_pow_explog(z, tau)
    e_pw = max(e_pw, dq_dist(a, b), dq_dist(a, c))
    s1, s2 = mp.mpf(float(rng.uniform(-1, 2))), mp.mpf(float(rng.uniform(-1, 2)))
    e_group = max(e_group, dq_dist(dq_mul(dq_pow_closed(z, s1), dq_pow_closed(z, s2)), dq_pow_closed(z, s1 + s2)))
    e_int = max(e_int, dq_dist(dq_pow_closed(z, 2), dq_mul(z, z)), dq_dist(dq_pow_closed(z, -1), dq_conj_quat(z)),
                dq_dist(dq_pow_closed(z, 0), ONE_MP), dq_dist(dq_pow_closed(z, 1), z))
    th, dd, l, m = dq_to_screw(z)
    om, u = dq_log(z)
    e_tw = max(e_tw, vdist(om, vscale(th / 2, l)), vdist(u, vscale(0.5, vadd(vscale(dd, l), vscale(th, m)))))
    e_el = max(e_el, dq_dist(dq_exp(om, u), z))
    om2 = to_mp(rand_vec(1.5)); u2 = to_mp(rand_vec(5))
    o3, u3 = dq_log(dq_exp(om2, u2))
    if vnorm(om2) < mp.pi / 2:
        e_le = max(e_le, vdist(o3, om2), vdist(u3, u2))
    # matrix log: logm(M(zeta)) = hat(2 omega, 2 u)
    if _ >= 20:
        continue
    H = se3_hat(om, u)
    e_matx = max(e_matx, mat_dist(mp.expm(H), se3_matrix(z)))   # independent: expm of our twist
    if th < 3:   # mpmath's logm picks a non-principal branch very close to theta = pi
        e_mat = max(e_mat, mat_dist(mp.logm(se3_matrix(z)), H))
report("zeta^tau: screw form == axis-free closed form == exp(tau log zeta)", e_pw, 1e-35)
report("zeta^a zeta^b = zeta^(a+b)", e_group, 1e-35)
report("zeta^2 = zeta zeta, zeta^-1 = zeta*, zeta^0 = 1, zeta^1 = zeta", e_int, 1e-35)
report("log zeta = (theta/2 l, (d l + theta m)/2)", e_tw, 1e-35)
report("exp(log zeta) = zeta", e_el, 1e-40)
report("log(exp(xi)) = xi for |omega| < pi/2", e_le, 1e-40)
report("SE(3) matrix: expm([[2omega]x, 2u; 0, 0]) = M(zeta)", e_matx, 1e-40)
report("SE(3) matrix: mpmath logm(M(zeta)) = [[2omega]x, 2u; 0, 0] (theta < 3)", e_mat, 1e-30)
# degenerate inputs: exact pure translation, identity, tiny angles, tau outside [0,1]
zt = dq_from_rt(ONE_MP[0], to_mp((1, 2, 3)))
e = 0
for tau in (mp.mpf("0.3"), mp.mpf(-2), mp.mpf(7)):
    want = dq_from_rt(ONE_MP[0], vscale(tau, to_mp((1, 2, 3))))
    e = max(e, dq_dist(dq_pow_closed(zt, tau), want), dq_dist(dq_pow_explog(zt, tau), want), dq_dist(dq_pow_screw(zt, tau), want))
    e = max(e, dq_dist(dq_pow_closed(ONE_MP, tau), ONE_MP), dq_dist(dq_pow_explog(ONE_MP, tau), ONE_MP))
report("pure translation and identity: exact powers (all three forms)", e, 1e-45)
print("  series coefficients (sympy):")
p_, t_ = sp.symbols("phi tau")
print("    sinc          =", sp.series(sp.sin(p_) / p_, p_, 0, 8))
print("    phi/sin(phi)  =", sp.series(p_ / sp.sin(p_), p_, 0, 8))
print("    c=(cos-sinc)/phi^2 =", sp.series((sp.cos(p_) - sp.sin(p_) / p_) / p_ ** 2, p_, 0, 8))
print("    K=(phi cos-sin)/sin^3 =", sp.series((p_ * sp.cos(p_) - sp.sin(p_)) / sp.sin(p_) ** 3, p_, 0, 8))
Ssym = sp.sin(t_ * p_) / sp.sin(p_)
print("    S=sin(tau phi)/sin(phi): c0..c4 =", [sp.factor(sp.series(Ssym, p_, 0, 6).removeO().coeff(p_, k)) for k in (0, 2, 4)])
Gsym = sp.diff(Ssym, p_) / sp.sin(p_)
print("    G=S'/sin(phi):           c0..c4 =", [sp.factor(sp.series(Gsym, p_, 0, 6).removeO().coeff(p_, k)) for k in (0, 2, 4)])
# series vs reference
e = 0
for ph in ("1e-3", "1e-2", "0.09"):
    ph = mp.mpf(ph)
    for tau in (mp.mpf("0.3"), mp.mpf("1.7")):
        p2 = ph * ph; t2 = tau * tau
        S_ser = tau * (1 - (t2 - 1) * p2 / 6 + (t2 - 1) * (3 * t2 - 7) * p2 ** 2 / 360)
        G_ser = tau * (t2 - 1) * (mp.mpf(-1) / 3 + (t2 - 4) * p2 / 30 - (t2 - 4) * (3 * t2 - 20) * p2 ** 2 / 2520)
        S_ex = mp.sin(tau * ph) / mp.sin(ph)
        G_ex = (tau * mp.cos(tau * ph) * mp.sin(ph) - mp.sin(tau * ph) * mp.cos(ph)) / mp.sin(ph) ** 3
        e = max(e, abs(S_ser - S_ex) / abs(S_ex), abs(G_ser - G_ex) / abs(G_ex))
report("3-term series of S and G at phi <= 0.09, tau in {0.3,1.7}: relative error", e, 1e-7)

# ============================================================================
section("5. Interpolators")
e_end = e_rot = e_geo = e_geo2 = e_cv = e_sym = e_bil = e_bir = e_dlbinv = e_sepL = 0
sepR = 1e9
e_eq5 = 1e9
e_dlb_axis = e_dlb_tr = 0
dlb_speed = 0
e_ken = e_ken_end = e_ken_sag = e_ken_rot = 0
e_eq6_b0 = 0
for it in range(40):
    A, B, C, D = rand_dq_mp(), rand_dq_mp(), rand_dq_mp(), rand_dq_mp()
    tau = mp.mpf(float(rng.uniform(-0.5, 1.5)))
    h = mp.mpf("0.125")
    Sab = sclerp(A, B, tau)
    # endpoints
    e_end = max(e_end, dq_dist(sclerp(A, B, mp.mpf(0)), A), dq_dist(sclerp(A, B, mp.mpf(1)), B),
                dq_dist(dlb(A, B, mp.mpf(0)), A), dq_dist(dlb(A, B, mp.mpf(1)), B),
                dq_dist(sep(A, B, mp.mpf(0)), A), dq_dist(sep(A, B, mp.mpf(1)), B))
    # eq (5) as printed returns A for every t
    e_eq5 = min(e_eq5, dq_dist(sclerp_eq5(A, B, mp.mpf("0.5")), sclerp(A, B, mp.mpf("0.5"))))
    # rotation part of ScLERP = SLERP of rotations
    e_rot = max(e_rot, min(vdist(Sab[0], qslerp(A[0], B[0], tau)), vdist(Sab[0], qscale(-1, qslerp(A[0], B[0], tau)))))
    # geodesic / one-parameter subgroup: A expm(tau logm(A^-1 B))
    MA, MB = se3_matrix(A), se3_matrix(B)
    Xr = dq_mul(dq_conj_quat(A), B if qdot(A[0], B[0]) >= 0 else dq_neg(B))
    threl = 2 * mp.atan2(vnorm(qvec(Xr[0])), Xr[0][0])
    Hx = se3_hat(*dq_log(Xr))
    e_geo2 = max(e_geo2, mat_dist(mp.expm(Hx), mp.inverse(MA) * MB), mat_dist(MA * mp.expm(tau * Hx), se3_matrix(Sab)))
    if threl < 3:
        Mg = MA * mp.expm(tau * mp.logm(mp.inverse(MA) * MB))
        e_geo = max(e_geo, mat_dist(Mg, se3_matrix(Sab)))
    # constant velocity: S(tau)^-1 S(tau+h) independent of tau
    d1 = dq_mul(dq_conj_quat(sclerp(A, B, tau)), sclerp(A, B, tau + h))
    d2 = dq_mul(dq_conj_quat(sclerp(A, B, mp.mpf(0))), sclerp(A, B, h))
    e_cv = max(e_cv, dq_dist(d1, d2))
    # symmetry, and right form (B A*)^tau A
    e_sym = max(e_sym, dq_dist(sclerp(B, A, 1 - tau), Sab))
    Bf_ = B if qdot(A[0], B[0]) >= 0 else dq_neg(B)
    e_sym = max(e_sym, dq_dist(dq_mul(dq_pow_explog(dq_mul(Bf_, dq_conj_quat(A)), tau), A), Sab))
    # bi-invariance
    e_bil = max(e_bil, dq_dist(sclerp(dq_mul(C, A), dq_mul(C, B), tau), dq_mul(C, Sab)))
    e_bir = max(e_bir, dq_dist(sclerp(dq_mul(A, D), dq_mul(B, D), tau), dq_mul(Sab, D)))
    Dab = dlb(A, B, tau)
    e_dlbinv = max(e_dlbinv, dq_dist(dlb(dq_mul(C, A), dq_mul(C, B), tau), dq_mul(C, Dab)),
                   dq_dist(dlb(dq_mul(A, D), dq_mul(B, D), tau), dq_mul(Dab, D)))
    Lab = sep(A, B, tau)
    e_sepL = max(e_sepL, dq_dist(sep(dq_mul(C, A), dq_mul(C, B), tau), dq_mul(C, Lab)))
    sepR = min(sepR, dq_dist(sep(dq_mul(A, D), dq_mul(B, D), tau), dq_mul(Lab, D)))
    # DLB stays on the screw axis of A^-1 B (same l, m), with non-uniform parametrization
    Bf = B if qdot(A[0], B[0]) >= 0 else dq_neg(B)
    X = dq_mul(dq_conj_quat(A), Bf)
    _, _, lx, mx = dq_to_screw(X)
    Y = dq_mul(dq_conj_quat(A), Dab)
    _, _, ly, my = dq_to_screw(Y)
    if tau > 0.01 and tau < 0.99:
        e_dlb_axis = max(e_dlb_axis, min(vdist(lx, ly) + vdist(mx, my), vdist(lx, vscale(-1, ly)) + vdist(mx, vscale(-1, my))))
    # KenLERP
    beta = mp.mpf(float(rng.uniform(-1, 3)))
    K0 = kenlerp(A, B, tau, mp.mpf(0)); K1 = kenlerp(A, B, tau, mp.mpf(1))
    e_ken = max(e_ken, dq_dist(K0, Lab), dq_dist(K1, Sab))
    e_ken_end = max(e_ken_end, dq_dist(kenlerp(A, B, mp.mpf(0), beta), A), dq_dist(kenlerp(A, B, mp.mpf(1), beta), B))
    Kb = kenlerp(A, B, tau, beta)
    e_ken_rot = max(e_ken_rot, min(vdist(Kb[0], Sab[0]), vdist(Kb[0], qscale(-1, Sab[0]))))
    # literal eq (6) at beta = 0 equals ScLERP (the contradiction)
    e_eq6_b0 = max(e_eq6_b0, dq_dist(kenlerp_eq6_literal(A, B, tau, mp.mpf(0)), Sab))
    # sagitta: |t_Sc(1/2) - t_SEP(1/2)| = 2 |m_rel| sin^2(theta_rel/4)  (|m| = distance of axis from body origin)
    th, dd, lx2, mx2 = dq_to_screw(X)
    half = mp.mpf("0.5")
    dev = vnorm(vsub(dq_translation(sclerp(A, B, half)), dq_translation(sep(A, B, half))))
    e_ken_sag = max(e_ken_sag, abs(dev - 2 * vnorm(mx2) * mp.sin(th / 4) ** 2))
report("endpoints: SEP, DLB, ScLERP reproduce A at 0 and B at 1", e_end, 1e-40)
report("article eq (5) A (B* B)^t differs from ScLERP (min distance must be large)", -e_eq5, -1e-3)
report("rotation part of ScLERP == SLERP(r_A, r_B) (shortest path)", e_rot, 1e-40)
report("ScLERP(tau) == M_A expm(tau logm(M_A^-1 M_B)) (4x4, mpmath logm, theta_rel < 3)", e_geo, 1e-30)
report("expm(hat(2 log X)) == M_A^-1 M_B and ScLERP == M_A expm(tau hat(2 log X))", e_geo2, 1e-40)
report("constant velocity: S(tau)^-1 S(tau+h) independent of tau", e_cv, 1e-40)
report("symmetry ScLERP(A,B,tau) == ScLERP(B,A,1-tau) == (B A*)^tau A", e_sym, 1e-40)
report("ScLERP left invariance C*A, C*B", e_bil, 1e-40)
report("ScLERP right invariance A*D, B*D", e_bir, 1e-40)
report("DLB left and right invariance", e_dlbinv, 1e-40)
report("SEP left invariance (change of world frame)", e_sepL, 1e-40)
report("SEP NOT right invariant (body-frame origin matters): min over trials must be large", -sepR, -1e-2)
report("DLB relative to A stays on the screw axis (l, m) of A^-1 B", e_dlb_axis, 1e-35)
report("KenLERP(beta=0) == SEP, KenLERP(beta=1) == ScLERP", e_ken, 1e-40)
report("KenLERP endpoints exact for any beta", e_ken_end, 1e-40)
report("KenLERP rotation == ScLERP rotation == SLERP for any beta", e_ken_rot, 1e-40)
report("article eq (6) literal: beta = 0 gives ScLERP (contradicts its prose)", e_eq6_b0, 1e-40)
report("max ScLERP-SEP deviation at tau=1/2 = 2|m| sin^2(theta/4) (sagitta)", e_ken_sag, 1e-40)
# KenLERP: Delta(tau) = R_A[(1-tau)I - R_X(tau) + tau R_X(1)] p_perp, perpendicular to the axis; left invariance
e_delta = e_perp = e_kl = 0
for _ in range(20):
    A, B, C = rand_dq_mp(), rand_dq_mp(), rand_dq_mp()
    Bf = B if qdot(A[0], B[0]) >= 0 else dq_neg(B)
    X = dq_mul(dq_conj_quat(A), Bf)
    th, dd, l, m = dq_to_screw(X)
    pp = vcross(l, m)
    tau = mp.mpf(float(rng.uniform(-0.5, 1.5)))
    Xt = dq_pow_explog(X, tau)
    inner = vadd(vsub(vscale(1 - tau, pp), rot_apply(Xt[0], pp)), vscale(tau, rot_apply(X[0], pp)))
    pred = rot_apply(A[0], inner)
    delta = vsub(dq_translation(sclerp(A, B, tau)), dq_translation(sep(A, B, tau)))
    e_delta = max(e_delta, vdist(pred, delta))
    e_perp = max(e_perp, abs(vdot(delta, rot_apply(A[0], l))))
    beta = mp.mpf(float(rng.uniform(-1, 3)))
    e_kl = max(e_kl, dq_dist(kenlerp(dq_mul(C, A), dq_mul(C, B), tau, beta), dq_mul(C, kenlerp(A, B, tau, beta))))
report("KenLERP deviation Delta(tau) formula", e_delta, 1e-40)
# The form the library computes (5.4, "Computing the bulge"): in world axes, with the half angle
# phi = atan2(s, |w|) of r_B' r_A*, L its unit axis, Q = t_B - t_A,
#   Delta = alpha Q_perp + gamma L x Q, alpha = 1/2 (sin(n phi)/sin(phi) - n), n = 2 tau - 1,
#   gamma = sin(tau phi) sin((tau - 1) phi) / sin(phi);
# and alpha's series 2 (n phi)(tau phi)(tau - 1)(phi / s) F[u, v], F = divided difference of
# sinc(sqrt(x)) at u = (n phi)^2, v = phi^2, 13 (8) terms for u <= 9, v <= (pi/2)^2.
def bulge_F(u, v, terms):
    f, h, vj, c = 0, mp.mpf(1), mp.mpf(1), -mp.mpf(1) / 6
    for k in range(1, terms + 1):
        f += c * h
        vj *= v
        h = u * h + vj
        c = -c / ((2 * k + 2) * (2 * k + 3))
    return f
e_bulge = e_series = 0
for _ in range(20):
    A, B = rand_dq_mp(), rand_dq_mp()
    Bf = B if qdot(A[0], B[0]) >= 0 else dq_neg(B)
    rel = qmul(Bf[0], qconj(A[0]))
    s = vnorm(qvec(rel))
    phi = mp.atan2(s, rel[0])
    L = vscale(1 / s, qvec(rel))
    Q = vsub(dq_translation(Bf), dq_translation(A))
    for tau in (mp.mpf("-0.5"), mp.mpf("0.001"), mp.mpf("0.3"), mp.mpf("0.999"), mp.mpf("2.5"), mp.mpf(40)):
        n = 2 * tau - 1
        alpha = (mp.sin(n * phi) / s - n) / 2
        gamma = mp.sin(tau * phi) * mp.sin((tau - 1) * phi) / s
        Qp = vsub(Q, vscale(vdot(Q, L), L))
        pred = vadd(vscale(alpha, Qp), vscale(gamma, vcross(L, Q)))
        delta = vsub(dq_translation(sclerp(A, B, tau)), dq_translation(sep(A, B, tau)))
        e_bulge = max(e_bulge, vdist(pred, delta) / max(1, vnorm(Q)))
for ph in (mp.mpf("1e-9"), mp.mpf("0.01"), mp.mpf("0.5"), mp.pi / 2):
    for tau in (mp.mpf("0.001"), mp.mpf("0.3"), mp.mpf("0.999"), mp.mpf("2"), mp.mpf(3) / ph / 2):
        n = 2 * tau - 1
        if abs(n * ph) > 3:
            continue
        s = mp.sin(ph)
        alpha = (mp.sin(n * ph) / s - n) / 2
        for terms, eps in ((13, mp.mpf(2) ** -53), (8, mp.mpf(2) ** -24)):
            ser = 2 * (n * ph) * (tau * ph) * (tau - 1) * (ph / s) * bulge_F((n * ph) ** 2, ph ** 2, terms)
            e_series = max(e_series, abs(ser - alpha) / abs(alpha) / eps)
report("KenLERP bulge as the library forms it: alpha Q_perp + gamma L x Q", e_bulge, 1e-40)
report("KenLERP bulge alpha: its series' truncation (in eps of each precision) below 1/2", e_series, 0.5)
report("Delta(tau) is perpendicular to the (world) screw axis direction", e_perp, 1e-40)
report("KenLERP is left-invariant for any beta", e_kl, 1e-40)
# DLB saturates outside [0,1]: angle -> pi + Omega
A = rand_dq_mp()
X = dq_from_rt(qaxis_angle(to_mp((0, 0, 1)), mp.mpf(1)), to_mp((0, 0, 0)))
Y = dq_mul(dq_conj_quat(A), dlb(A, dq_mul(A, X), mp.mpf(10) ** 8))
ang = 2 * mp.atan2(vnorm(qvec(Y[0])), Y[0][0])
report("DLB(tau -> inf) rotation angle -> pi + theta_rel/2 (no extrapolation)", abs(ang - (mp.pi + mp.mpf(0.5))), 1e-7)
# DLB: exact for pure relative translation; non-constant angular speed otherwise
A = rand_dq_mp(); Tt = dq_from_rt(ONE_MP[0], to_mp((1.0, -2.0, 0.5)))
B = dq_mul(A, Tt)
e = max(dq_dist(dlb(A, B, mp.mpf(f)), sclerp(A, B, mp.mpf(f))) for f in ("0.2", "0.5", "0.8"))
report("DLB == ScLERP when A^-1 B is a pure translation", e, 1e-40)
X = dq_from_rt(qaxis_angle(to_mp((0, 0, 1)), 2 * mp.pi / 3), to_mp((0, 0, 0)))
B = dq_mul(A, X)
print("  DLB rotation angle vs tau for theta_rel = 120 deg (ScLERP is linear):")
for f in ("0.25", "0.5", "0.75"):
    Y = dq_mul(dq_conj_quat(A), dlb(A, B, mp.mpf(f)))
    ang = 2 * mp.atan2(vnorm(qvec(Y[0])), abs(Y[0][0]))
    Om = mp.pi / 3
    pred = 2 * mp.atan2(mp.mpf(f) * mp.sin(Om), 1 - mp.mpf(f) + mp.mpf(f) * mp.cos(Om))
    print(f"    tau={f}: DLB angle {float(ang * 180 / mp.pi):9.5f} deg, formula {float(pred * 180 / mp.pi):9.5f}, ScLERP {float(mp.mpf(f) * 120):9.5f}")
# DLB = A X^{psi-hat}: rotation 2 f(Omega), axial translation d f'(Omega), f = atan2(tau sin, 1-tau+tau cos)
e = 0
for _ in range(20):
    A = rand_dq_mp(); B = rand_dq_mp()
    Bf = B if qdot(A[0], B[0]) >= 0 else dq_neg(B)
    X = dq_mul(dq_conj_quat(A), Bf)
    th, dd, _, _ = dq_to_screw(X)
    tau = mp.mpf(float(rng.uniform(0.05, 0.95)))
    Y = dq_mul(dq_conj_quat(A), dlb(A, B, tau))
    th2, dd2, _, _ = dq_to_screw(Y)
    Om = th / 2
    f = mp.atan2(tau * mp.sin(Om), 1 - tau + tau * mp.cos(Om))
    fp = tau * (tau + (1 - tau) * mp.cos(Om)) / ((1 - tau) ** 2 + 2 * tau * (1 - tau) * mp.cos(Om) + tau ** 2)
    e = max(e, abs(th2 - 2 * f), abs(dd2 - dd * fp))
report("DLB relative motion: angle 2 atan2(tau sin O, 1-tau+tau cos O), axial shift d f'(O)", e, 1e-35)
# sign flip matters
A = rand_dq_mp(); B = rand_dq_mp()
Bn = dq_neg(B)
report("ScLERP with sign flip: B and -B give the same path", dq_dist(sclerp(A, B, mp.mpf("0.4")), sclerp(A, Bn, mp.mpf("0.4"))), 1e-40)
e_noflip = dq_dist(sclerp(A, B, mp.mpf("0.4"), flip=False), sclerp(A, Bn, mp.mpf("0.4"), flip=False))
print(f"  without the flip, B and -B give different paths: distance {float(e_noflip):.3e}")
# tau outside [0,1]: extrapolation continues the screw
A, B = rand_dq_mp(), rand_dq_mp()
X = dq_mul(dq_conj_quat(A), B if qdot(A[0], B[0]) >= 0 else dq_neg(B))
e = dq_dist(sclerp(A, B, mp.mpf(2)), dq_mul(A, dq_mul(X, X)))
report("ScLERP(A,B,2) == A X^2 (extrapolation along the same screw)", e, 1e-40)

# ============================================================================
section("6. Dual quaternion skinning blend (N transforms)")
e_n2 = e_flip = e_inv = e_unit = e_norm = 0
for _ in range(30):
    n = 4
    zs = [rand_dq_mp(3) for _ in range(n)]
    ws = [mp.mpf(float(x)) for x in rng.dirichlet(np.ones(n))]
    b = dqs_blend(zs, ws)
    bn = dq_normalize(b)
    e_unit = max(e_unit, dq_unit_defect(bn))
    # flipping the sign of any input does not change the result
    zs2 = [dq_neg(z) if k % 2 else z for k, z in enumerate(zs)]
    e_flip = max(e_flip, dq_dist(dq_normalize(dqs_blend(zs2, ws)), bn))
    # left invariance
    C = rand_dq_mp()
    e_inv = max(e_inv, dq_dist(dq_normalize(dqs_blend([dq_mul(C, z) for z in zs], ws)), dq_mul(C, bn)),
                dq_dist(dq_normalize(dqs_blend([dq_mul(z, C) for z in zs], ws)), dq_mul(bn, C)))
    # N = 2 equals DLB
    tau = mp.mpf(float(rng.uniform(0, 1)))
    A, B = zs[0], zs[1]
    e_n2 = max(e_n2, dq_dist(dq_normalize(dqs_blend([A, B], [1 - tau, tau])), dlb(A, B, tau)))
    # Kavan's cheap normalization by |r| gives the same vertex position
    x = to_mp(rand_vec())
    nr = qnorm(b[0])
    c0 = qscale(1 / nr, b[0]); ce = qscale(1 / nr, b[1])
    e_norm = max(e_norm, vdist(dq_transform_point((c0, ce), x), dq_transform_point(bn, x)))
report("blend normalized is unit", e_unit, 1e-40)
report("blend independent of input signs (pivot alignment)", e_flip, 1e-40)
report("blend(C z_i) = C blend(z_i) and blend(z_i C) = blend(z_i) C", e_inv, 1e-40)
report("N = 2 blend with weights (1-t, t) == DLB", e_n2, 1e-40)
report("|r|-only normalization + closed-form transform == full normalization", e_norm, 1e-40)

# ============================================================================
section("7. Floating point accuracy (errors vs 50-digit reference from the same rounded inputs)")
EPS = {"f32": float(np.finfo(np.float32).eps), "f64": float(np.finfo(np.float64).eps)}
print("  eps: float32 %.3e, float64 %.3e" % (EPS["f32"], EPS["f64"]))

print("\n  7a. angle extraction from r = (cos(theta/2), sin(theta/2) l), relative error of theta:")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    for th in (1e-1, 1e-3, 1e-5, 1e-7):
        r = to_f(tuple([math.cos(th / 2)] + [math.sin(th / 2) * x for x in (0.6, 0.0, 0.8)]), dt)
        rm = to_mp(r)
        ref = 2 * mp.atan2(vnorm(qvec(rm)), rm[0])
        a1 = 2 * np.arccos(min(r[0], dt(1)))
        a2 = 2 * np.arctan2(vnorm(qvec(r)), r[0])
        print(f"    {name} theta={th:7.0e}: acos rel.err {float(abs(a1 - ref) / ref):9.2e}   atan2 rel.err {float(abs(a2 - ref) / ref):9.2e}")


def make_pair(theta_rel, tscale, dt, axis_off=3.0):
    A = dq_from_rt(rand_unit_quat(), rand_vec(tscale))
    l = rand_dir()
    p = rand_vec(axis_off)
    d = float(rng.uniform(-tscale, tscale))
    X = screw_to_dq(theta_rel, d, l, vcross(p, l)) if theta_rel > 0 else dq_from_rt((1.0, 0.0, 0.0, 0.0), rand_vec(tscale))
    Am, Xm = to_mp(A), to_mp(X)
    B = dq_mul(Am, Xm)
    Af, Bf = to_f(A, dt), to_f(B, dt)
    return Af, Bf, dq_normalize(to_mp(Af)), dq_normalize(to_mp(Bf))


ALGS = {
    "exp/log (axis-free)": lambda A, B, t: sclerp(A, B, t, dq_pow_explog),
    "closed form S,G    ": lambda A, B, t: sclerp(A, B, t, dq_pow_closed),
    "screw, robust      ": lambda A, B, t: sclerp(A, B, t, lambda z, tt: dq_pow_screw(z, tt, True)),
    "screw, eq(11) acos ": lambda A, B, t: sclerp(A, B, t, lambda z, tt: dq_pow_screw(z, tt, False)),
}
CASES = [("generic", None), ("theta=1e-1", 1e-1), ("theta=1e-3", 1e-3), ("theta=1e-5", 1e-5),
         ("theta=1e-7", 1e-7), ("pure transl.", 0.0), ("theta=pi-1e-3", math.pi - 1e-3)]
TAUS = (0.1, 0.37, 0.5, 0.9, -0.5, 1.5)
WORST = {}
print("\n  7b. ScLERP errors: rotation (abs, quaternion comps) / translation (abs / max(1,|t|)), |t| ~ 10")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    print(f"   {name}:")
    for cname, th in CASES:
        row = {a: [0.0, 0.0] for a in ALGS}
        for _ in range(12):
            thr = float(rng.uniform(0.2, 3.0)) if th is None else th
            Af, Bf, Am, Bm = make_pair(thr, 10.0, dt)
            for tau in TAUS:
                ref = sclerp(Am, Bm, mp.mpf(tau))
                for an, fn in ALGS.items():
                    try:
                        out = fn(Af, Bf, dt(tau))
                        er, et = tf_err(to_mp(out), ref)
                    except (ZeroDivisionError, ValueError):
                        er = et = float("inf")
                    if not (er == er) or not (et == et):
                        er = et = float("inf")
                    row[an][0] = max(row[an][0], er)
                    row[an][1] = max(row[an][1], et)
        for an in ALGS:
            er, et = row[an]
            WORST[(name, an)] = max(WORST.get((name, an), 0), er, et)
            print(f"     {cname:14s} {an}: rot {er / EPS[name]:10.1f} eps   transl {et / EPS[name]:12.1f} eps")

print("\n  7c. other operations, worst error in units of eps (random inputs, |t| ~ 10, incl. degenerate):")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    w_conv = w_pt = w_dlb = w_sep = w_log = w_exp = w_norm = w_ken = 0.0
    for k in range(300):
        thr = [None, 1e-4, 1e-7, 0.0][k % 4]
        Af, Bf, Am, Bm = make_pair(float(rng.uniform(0.2, 3.0)) if thr is None else thr, 10.0, dt)
        # conversion round trip
        r = to_f(rand_unit_quat(), dt); t = to_f(rand_vec(), dt)
        z = dq_from_rt(r, t)
        w_conv = max(w_conv, float(vdist(dq_translation(z), t)) / 10)
        x = to_f(rand_vec(), dt)
        zm = dq_normalize(to_mp(z))
        w_pt = max(w_pt, float(vdist(to_mp(dq_transform_point(z, x)), dq_transform_point(zm, to_mp(x)))) / 20)
        tau = dt(float(rng.uniform(0, 1)))
        w_dlb = max(w_dlb, *tf_err(to_mp(dlb(Af, Bf, tau)), dlb(Am, Bm, mp.mpf(float(tau)))))
        w_sep = max(w_sep, *tf_err(to_mp(sep(Af, Bf, tau)), sep(Am, Bm, mp.mpf(float(tau)))))
        w_ken = max(w_ken, *tf_err(to_mp(kenlerp(Af, Bf, tau, dt(2.0))), kenlerp(Am, Bm, mp.mpf(float(tau)), mp.mpf(2))))
        X = dq_mul(dq_conj_quat(Af), Bf if qdot(Af[0], Bf[0]) >= 0 else dq_neg(Bf))
        Xm = dq_normalize(to_mp(X))
        om, u = dq_log(X)
        om_r, u_r = dq_log(Xm)
        w_log = max(w_log, float(vdist(to_mp(om), om_r)), float(vdist(to_mp(u), u_r)) / max(1, float(vnorm(u_r))))
        w_exp = max(w_exp, *tf_err(to_mp(dq_exp(om, u)), dq_exp(to_mp(om), to_mp(u))))
        zz = (to_f(tuple(rng.normal(size=4)), dt), to_f(tuple(rng.normal(size=4) * 5), dt))
        w_norm = max(w_norm, float(dq_unit_defect(to_mp(dq_normalize(zz)))))
    e = EPS[name]
    print(f"   {name}: from_rt/to_t {w_conv / e:6.1f}  point {w_pt / e:6.1f}  normalize(unit defect) {w_norm / e:6.1f}  "
          f"log {w_log / e:6.1f}  exp {w_exp / e:6.1f}  DLB {w_dlb / e:6.1f}  SEP {w_sep / e:6.1f}  KenLERP(b=2) {w_ken / e:6.1f}")

print("\n  7d. small-angle coefficient functions: max relative error (direct formula | series) on phi grid")
grid = [10.0 ** (-k / 4) for k in range(0, 33)]
FUN = {
    "c=(cos-sinc)/x^2": (lambda x: (np.cos(x) - np.sin(x) / x) / (x * x),
                         lambda x: -1 / 3 + x * x / 30 - x ** 4 / 840 + x ** 6 / 45360,
                         lambda x: (mp.cos(x) - mp.sin(x) / x) / x ** 2),
    "K=(x cos-sin)/sin^3": (lambda x: (x * np.cos(x) - np.sin(x)) / np.sin(x) ** 3,
                            lambda x: -1 / 3 - 2 * x * x / 15 - 2 * x ** 4 / 63 - 4 * x ** 6 / 675,
                            lambda x: (x * mp.cos(x) - mp.sin(x)) / mp.sin(x) ** 3),
}
for fname, (fd, fs, fr) in FUN.items():
    for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
        line = []
        for x in grid:
            xf = dt(x)
            ref = fr(mp.mpf(float(xf)))
            ed = float(abs(fd(xf) - ref) / abs(ref))
            es = float(abs(fs(xf) - ref) / abs(ref))
            line.append((x, ed, es))
        sel = [(x, ed, es) for x, ed, es in line if any(abs(x - y) / y < 1e-9 for y in (1.0, 10 ** -0.25, 10 ** -0.5, 0.1, 0.01, 1e-3, 1e-4))]
        print(f"   {fname:20s} {name}: " + "  ".join(f"x={x:.2g}:{ed:.1e}|{es:.1e}" for x, ed, es in sel))

em_abs = {}
print("\n  7e. screw parameters themselves near theta -> 0 (|t| ~ 10): abs error of d and relative error of m")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    for th in (1e-1, 1e-2, 1e-3, 1e-4):
        ed_r = ed_a = em_r = em_a = 0.0
        nan_a = 0
        for _ in range(20):
            l = rand_dir(); p = rand_vec(3.0); d = float(rng.uniform(-10, 10))
            X = screw_to_dq(th, d, l, vcross(p, l))
            Xf = to_f(X, dt)
            Xm = dq_normalize(to_mp(Xf))
            ref = dq_to_screw(Xm)
            rob = dq_to_screw(Xf)
            art = dq_to_screw_article(Xf)
            ed_r = max(ed_r, abs(float(rob[1]) - float(ref[1])))
            em_r = max(em_r, float(vdist(to_mp(rob[3]), ref[3]) / vnorm(ref[3])))
            tn = max(1.0, float(vnorm(dq_translation(Xm))))
            em_abs[name] = max(em_abs.get(name, 0.0), float(vdist(to_mp(rob[3]), ref[3])) * th / tn / EPS[name])
            if not all(np.isfinite([float(art[1])] + [float(x) for x in art[3]])):
                nan_a += 1
                continue
            ed_a = max(ed_a, abs(float(art[1]) - float(ref[1])))
            em_a = max(em_a, float(vdist(to_mp(art[3]), ref[3]) / vnorm(ref[3])))
        print(f"   {name} theta={th:6.0e}: d err robust(t.l) {ed_r / EPS[name]:8.1f} eps, eq(11) {ed_a / EPS[name]:10.1f} eps;"
              f"  m rel.err robust {em_r / EPS[name]:8.1f} eps, eq(11) {em_a / EPS[name]:10.1f} eps; eq(11) non-finite {nan_a}/20")

print("   robust m: worst absolute error * theta / max(1,|t|) in eps: " + ", ".join(f"{k} {v:.1f}" for k, v in em_abs.items()))

print("\n  7f. residuals of the property tests (max over random + near-degenerate inputs),"
      " translation parts divided by max(1,|t|); units of eps")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    res = {k: 0.0 for k in ("endpoints", "symmetry", "left-inv", "right-inv", "const-vel", "exp(log)",
                            "screw round trip", "rot==slerp", "unit after sclerp", "DLB bi-inv", "blend N=4")}
    for k in range(120):
        thr = [None, 1e-3, 1e-6, 0.0, math.pi - 1e-3][k % 5]
        A, B, _, _ = make_pair(float(rng.uniform(0.2, 3.0)) if thr is None else thr, 10.0, dt)
        C = to_f(dq_from_rt(rand_unit_quat(), rand_vec(10.0)), dt)
        tau = dt(float(rng.uniform(0, 1)))
        h = dt(0.125)
        def E(a, b):
            er, et = tf_err(to_mp(a), to_mp(b))
            return max(er, et)
        S = sclerp(A, B, tau)
        res["endpoints"] = max(res["endpoints"], E(sclerp(A, B, dt(0)), A), E(sclerp(A, B, dt(1)), B))
        res["symmetry"] = max(res["symmetry"], E(sclerp(B, A, 1 - tau), S))
        res["left-inv"] = max(res["left-inv"], E(sclerp(dq_mul(C, A), dq_mul(C, B), tau), dq_mul(C, S)))
        res["right-inv"] = max(res["right-inv"], E(sclerp(dq_mul(A, C), dq_mul(B, C), tau), dq_mul(S, C)))
        d1 = dq_mul(dq_conj_quat(sclerp(A, B, tau)), sclerp(A, B, tau + h))
        d2 = dq_mul(dq_conj_quat(A), sclerp(A, B, h))
        res["const-vel"] = max(res["const-vel"], E(d1, d2))
        res["exp(log)"] = max(res["exp(log)"], E(dq_exp(*dq_log(A if A[0][0] >= 0 else dq_neg(A))), A))
        res["screw round trip"] = max(res["screw round trip"], E(screw_to_dq(*dq_to_screw(A)), A))
        res["rot==slerp"] = max(res["rot==slerp"], E((S[0], (0 * tau,) * 4), (qslerp(A[0], B[0], tau), (0 * tau,) * 4)))
        res["unit after sclerp"] = max(res["unit after sclerp"], float(abs(qdot(S[0], S[0]) - 1)),
                                       float(abs(qdot(S[0], S[1]))) / max(1, float(vnorm(dq_translation(S)))))
        D = dlb(A, B, tau)
        res["DLB bi-inv"] = max(res["DLB bi-inv"], E(dlb(dq_mul(C, A), dq_mul(C, B), tau), dq_mul(C, D)),
                                E(dlb(dq_mul(A, C), dq_mul(B, C), tau), dq_mul(D, C)))
        zs = [to_f(dq_from_rt(rand_unit_quat(), rand_vec(10.0)), dt) for _ in range(4)]
        ws = [dt(x) for x in rng.dirichlet(np.ones(4))]
        bl = dq_normalize(dqs_blend(zs, ws))
        blm = dq_normalize(dqs_blend([dq_normalize(to_mp(z)) for z in zs], [mp.mpf(float(x)) for x in ws]))
        res["blend N=4"] = max(res["blend N=4"], max(tf_err(to_mp(bl), blm)))
    print(f"   {name}: " + ", ".join(f"{k} {v / EPS[name]:.1f}" for k, v in res.items()))

print("\n  7g. large translations |t| ~ 1e4 (relative errors, units of eps):")
for dt, name in ((np.float32, "f32"), (np.float64, "f64")):
    w = 0.0
    for k in range(30):
        thr = [None, 1e-4, 0.0][k % 3]
        Af, Bf, Am, Bm = make_pair(float(rng.uniform(0.2, 3.0)) if thr is None else thr, 1e4, dt, axis_off=1e4)
        tau = float(rng.uniform(-0.5, 1.5))
        w = max(w, *tf_err(to_mp(sclerp(Af, Bf, dt(tau))), sclerp(Am, Bm, mp.mpf(tau))))
    print(f"   {name}: ScLERP exp/log worst {w / EPS[name]:.1f} eps (relative to |t|)")

print("\n  worst ScLERP error per algorithm over all 7b cases (units of eps):")
for name in ("f32", "f64"):
    for an in ALGS:
        print(f"   {name} {an}: {WORST[(name, an)] / EPS[name]:.3g}")

section("SUMMARY")
print(f"  {sum(RESULTS)} passed, {len(RESULTS) - sum(RESULTS)} failed")
