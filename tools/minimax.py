#!/usr/bin/env python3
"""Minimax coefficients of the polynomials in include/dualquat/detail/fast_math.hpp.

Each kernel is a short polynomial in u = x^2 on a reduced range, written so that the leading
terms are exact and the polynomial only carries a small correction:

  atan(y) = y + y u P(u),            |y| <= tan(pi/16),  P ~ (atan(y)/y - 1)/u
  sin(r)  = r + r u P(u),            |r| <= pi/4,        P ~ (sin(r)/r - 1)/u
  cos(r)  = 1 - u/2 + u^2 P(u),      |r| <= pi/4,        P ~ (cos(r) - 1 + u/2)/u^2

The Remez exchange below minimizes the error of the *result* relative to the function
(weights y u / atan(y), r u / sin(r), u^2 / cos(r)) on a dense grid, at 60 digits; then the
coefficients are rounded to the target type and the error of the rounded polynomial is
measured again (that is the number the header quotes). Run: python3 tools/minimax.py
"""
import mpmath as mp
import numpy as np

mp.mp.dps = 60


def remez(f, w, lo, hi, degree, grid=6000, iterations=30):
    """Coefficients c[0..degree] minimizing max |w(u) (f(u) - sum c_k u^k)| on [lo, hi]."""
    xs = [lo + (hi - lo) * (1 - mp.cos(mp.pi * i / (grid - 1))) / 2 for i in range(grid)]
    fx = [f(x) for x in xs]
    wx = [w(x) for x in xs]
    n = degree + 2
    ref = [xs[int(round((grid - 1) * (1 - mp.cos(mp.pi * k / (n - 1))) / 2))] for k in range(n)]
    coeffs = None
    for _ in range(iterations):
        # Solve sum c_k x_i^k + (-1)^i E / w(x_i) = f(x_i).
        a = mp.matrix(n, n)
        b = mp.matrix(n, 1)
        for i, x in enumerate(ref):
            for k in range(degree + 1):
                a[i, k] = x ** k
            a[i, degree + 1] = (-1) ** i / w(x)
            b[i] = f(x)
        sol = mp.lu_solve(a, b)
        coeffs = [sol[k] for k in range(degree + 1)]
        err = [wx[i] * (fx[i] - mp.polyval(coeffs[::-1], xs[i])) for i in range(grid)]
        # New reference: the extremum of each sign run.
        runs = []
        start = 0
        for i in range(1, grid + 1):
            if i == grid or mp.sign(err[i]) != mp.sign(err[start]):
                j = max(range(start, i), key=lambda q: abs(err[q]))
                runs.append(j)
                start = i
        while len(runs) > n:  # drop the smallest ends
            if abs(err[runs[0]]) < abs(err[runs[-1]]):
                runs.pop(0)
            else:
                runs.pop()
        if len(runs) < n:
            break
        ref = [xs[j] for j in runs]
    return coeffs


def measure(coeffs, g, lo, hi, to_type, samples=20000):
    """Max relative error of the rounded polynomial kernel g(x, c) evaluated exactly."""
    c = [mp.mpf(float(to_type(float(x)))) for x in coeffs]
    worst = mp.mpf(0)
    for i in range(samples + 1):
        x = lo + (hi - lo) * i / samples
        if x == 0:
            continue
        exact, approx = g(x, c)
        worst = max(worst, abs(approx - exact) / abs(exact))
    return worst


def atan_kernel(y, c):
    u = y * y
    return mp.atan(y), y + y * u * mp.polyval(c[::-1], u)


def sin_kernel(r, c):
    u = r * r
    return mp.sin(r), r + r * u * mp.polyval(c[::-1], u)


def cos_kernel(r, c):
    u = r * r
    return mp.cos(r), 1 - u / 2 + u * u * mp.polyval(c[::-1], u)


def series_guard(fun, u):
    return fun(u)


def main():
    a = mp.tan(mp.pi / 16)  # the half width of atan2_first_quadrant's sectors
    q = mp.pi / 4
    specs = [
        ("atan", lambda u: (mp.atan(mp.sqrt(u)) / mp.sqrt(u) - 1) / u,
         lambda u: u / (mp.atan(mp.sqrt(u)) / mp.sqrt(u)), a * a, atan_kernel, a),
        ("sin", lambda u: (mp.sin(mp.sqrt(u)) / mp.sqrt(u) - 1) / u,
         lambda u: u / (mp.sin(mp.sqrt(u)) / mp.sqrt(u)), q * q, sin_kernel, q),
        ("cos", lambda u: (mp.cos(mp.sqrt(u)) - 1 + u / 2) / (u * u),
         lambda u: u * u / mp.cos(mp.sqrt(u)), q * q, cos_kernel, q),
    ]
    for name, f, w, hi_u, kernel, hi_x in specs:
        lo_u = mp.mpf("1e-30")
        for type_name, to_type, degrees in (("float", np.float32, range(2, 6)),
                                             ("double", np.float64, range(4, 12))):
            for deg in degrees:
                c = remez(f, w, lo_u, hi_u, deg, grid=3000 if type_name == "float" else 6000)
                err = measure(c, kernel, mp.mpf(0), hi_x, to_type)
                print(f"{name} {type_name} degree {deg} ({deg + 1} terms): max rel err {mp.nstr(err, 3)}")
                if err < (3e-8 if type_name == "float" else 1.2e-16):
                    suffix = "f" if type_name == "float" else ""
                    print("   coefficients: " + ", ".join(
                        float(to_type(float(x))).hex() + suffix for x in c))
                    break


if __name__ == "__main__":
    main()
