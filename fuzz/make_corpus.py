#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets: fuzz/corpus/<target>/<category>.

The seeds are the hard categories of the input policy and of the property tests, encoded in the
byte layouts documented at the top of fuzz/fuzz_raw.cpp and fuzz/fuzz_properties.cpp. Python
standard library only; deterministic (the same files on every run).

    python3 fuzz/make_corpus.py            # (re)write the corpora
    python3 fuzz/make_corpus.py --check    # exit 1 if the committed files differ from these
"""

import math
import os
import struct
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
NAN = float("nan")
INF = float("inf")

# ---- small quaternion helpers (w first, Hamilton)


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def axis_angle(axis, angle):
    n = math.sqrt(sum(c * c for c in axis))
    s = math.sin(angle / 2)
    return (math.cos(angle / 2),) + tuple(s * c / n for c in axis)


def pose(r, t):
    """The dual quaternion (r, t r / 2) as 8 scalars."""
    d = qmul((0.0,) + tuple(t), r)
    return list(r) + [0.5 * c for c in d]


def matrix(r, t, scale=(1, 1, 1), shear=0.0):
    """Column-major 4x4 [R S | t], S = diag(scale) with one shear term."""
    w, x, y, z = r
    rot = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
           [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
           [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    s = [[scale[0], shear, 0], [0, scale[1], 0], [0, 0, scale[2]]]
    m = [[sum(rot[i][k] * s[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    out = []
    for col in range(3):
        out += [m[0][col], m[1][col], m[2][col], 0.0]
    return out + list(t) + [1.0]


# ---- fuzz_raw: byte 0 = precision, then raw scalars
# a (8), b (8), t, beta, e, p (3), m (16), screw (angle, distance, direction 3, moment 3),
# axis (3), angle, tolerance

R1 = axis_angle((0, 0.6, 0.8), 1.2)
R2 = axis_angle((1, -2, 0.5), 2.5)


def raw_inputs(**over):
    x = {
        "a": pose(R1, (1, -2, 3)),
        "b": pose(R2, (-4, 0, 1)),
        "t": 0.3, "beta": 2.0, "e": 0.5,
        "p": [1.0, 2.0, 3.0],
        "m": matrix(R1, (1, -2, 3)),
        "screw": [1.0, 0.5, 0.0, 0.6, 0.8, 1.0, 0.0, 0.0],
        "axis": [0.0, 0.6, 0.8], "angle": 0.7, "tolerance": 1e-3,
    }
    x.update(over)
    return x


def raw_bytes(precision, x):
    fmt = "<f" if precision == "f32" else "<d"
    values = (x["a"] + x["b"] + [x["t"], x["beta"], x["e"]] + x["p"] + x["m"] + x["screw"] +
              x["axis"] + [x["angle"], x["tolerance"]])
    assert len(values) == 51
    out = bytearray([0 if precision == "f32" else 1])
    for v in values:
        if isinstance(v, bytes):  # a raw bit pattern (signaling NaN, payloads)
            out += v if precision == "f64" else v[:4]
        else:
            out += struct.pack(fmt, v if precision == "f64" else _to_f32(v))
    return bytes(out)


def _to_f32(v):
    if math.isnan(v) or math.isinf(v):
        return v
    big = 3.4028234663852886e38
    return max(-big, min(big, v))


def with_component(z, i, v):
    z = list(z)
    z[i] = v
    return z


def raw_corpus():
    tiny = {"f32": 1.4e-45, "f64": 5e-324}  # smallest subnormals
    huge = {"f32": 3.4028234663852886e38, "f64": 1.7976931348623157e308}
    snan = {"f32": struct.pack("<I", 0x7FA00000), "f64": struct.pack("<Q", 0x7FF4000000000000)}
    neg_nan = {"f32": struct.pack("<I", 0xFFC00001), "f64": struct.pack("<Q", 0xFFF8000000000001)}
    seeds = {}
    for p in ("f32", "f64"):
        a = pose(R1, (1, -2, 3))
        cases = {
            "unit_poses": raw_inputs(),
            "identity": raw_inputs(a=pose((1, 0, 0, 0), (0, 0, 0)), b=pose((1, 0, 0, 0), (0, 0, 0))),
            "nan_in_real_w": raw_inputs(a=with_component(a, 0, NAN)),
            "nan_in_dual_w": raw_inputs(a=with_component(a, 4, NAN)),
            "nan_in_t_beta_e": raw_inputs(t=NAN, beta=NAN, e=NAN),
            "signaling_nan": raw_inputs(a=with_component(a, 1, snan[p]), t=snan[p]),
            "negative_nan_payload": raw_inputs(b=with_component(a, 6, neg_nan[p])),
            "inf_in_real": raw_inputs(a=with_component(a, 2, INF)),
            "inf_in_t_and_exponent": raw_inputs(t=-INF, e=INF, beta=INF),
            "zero_dual_quaternion": raw_inputs(a=[0.0] * 8),
            "zero_real_nonzero_dual": raw_inputs(a=[0.0] * 4 + [0.5, 1.0, -2.0, 3.0]),
            "subnormal_real": raw_inputs(a=[tiny[p], 0.0, 0.0, 0.0, 0.0, tiny[p], 0.0, 0.0]),
            "huge_components": raw_inputs(a=[huge[p]] * 8, b=pose(R2, (huge[p], 0, 0))),
            "full_turn_r_minus_one": raw_inputs(a=pose((-1, 0, 0, 0), (3, -1, 2)), e=0.5),
            "dual_mostly_along_r": raw_inputs(a=[x * 1e-30 for x in R1] +
                                              [x * 1e-10 for x in R1]),
            "translation_1e6": raw_inputs(a=pose(R1, (1e6, -1e6, 1e6)),
                                          b=pose(R2, (-1e6, 0, 1e6)), t=-1.0),
            "near_pi_relative": raw_inputs(b=pose(qmul(R1, axis_angle((0, 0, 1), math.pi - 1e-7)),
                                                  (0, 0, 0))),
            "matrix_scale_shear": raw_inputs(m=matrix(R2, (5, 6, 7), (0.1, 10, 3), 2.0)),
            "matrix_reflection": raw_inputs(m=matrix(R2, (0, 0, 0), (1, 1, -1))),
            "matrix_singular_rank1": raw_inputs(m=[1.0, 2.0, 3.0, 0.0] * 3 + [0.0, 0.0, 0.0, 1.0]),
            "matrix_rotation_pi": raw_inputs(m=matrix(axis_angle((1, 1, 0), math.pi), (0, 0, 0))),
            "matrix_nan_last_row": raw_inputs(m=with_component(matrix(R1, (1, 2, 3)), 3, NAN)),
            "screw_nonunit_direction": raw_inputs(screw=[2.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
                                                  axis=[0.0, 0.0, 0.0]),
            "negative_zero": raw_inputs(a=[-0.0] * 8, b=[-0.0] * 8, t=-0.0, p=[-0.0] * 3),
        }
        for name, x in cases.items():
            seeds[f"{p}_{name}"] = raw_bytes(p, x)
    return seeds


# ---- fuzz_properties: 16-bit words mapped to ranges (fuzz_support.hpp BoundedReader)


def word(v, lo, hi):
    w = round((v - lo) / (hi - lo) * 65535)
    return struct.pack("<H", max(0, min(65535, w)))


def prop_bytes(mode, signs=0, ra=(1, 0, 0, 0), a_scale=1, ta=(0.3, -0.2, 0.5), axis=(0.2, 0.3, 0.9),
               angle_code=20, u=0.4, x_scale=1, tx=(-0.5, 0.1, 0.7), rb=(0.5, 0.5, -0.5, 0.5),
               t=(7, 0.3), beta=(7, 2.0), e=(0.5, 1.5), p=(1, 2, 3), scales=(0, 0, 0),
               shears=(0, 0, 0)):
    out = bytearray([mode, signs])
    out += b"".join(word(c, -1, 1) for c in ra) + bytes([a_scale])
    out += b"".join(word(c, -1, 1) for c in ta)
    out += b"".join(word(c, -1, 1) for c in axis) + bytes([angle_code]) + word(u, 0, 1)
    out += bytes([x_scale]) + b"".join(word(c, -1, 1) for c in tx)
    out += b"".join(word(c, -1, 1) for c in rb)
    out += bytes([t[0]]) + word(t[1], -1, 2) + bytes([beta[0]]) + word(beta[1], -1, 3)
    out += word(e[0], -1, 3) + word(e[1], -1, 3)
    out += b"".join(word(c, -10, 10) for c in p)
    out += b"".join(word(c, -2, 2) for c in scales) + b"".join(word(c, -0.5, 0.5) for c in shears)
    return bytes(out)


def properties_corpus():
    modes = ["independent", "tiny_angle", "near_pi", "near_full_turn", "pure_translation",
             "same_pose", "uniform_angle", "exactly_pi"]
    r = (0.3, -0.5, 0.7, 0.4)
    seeds = {}
    for mode, name in enumerate(modes):
        seeds[f"{name}_unit_scale"] = prop_bytes(mode, ra=r, a_scale=1, x_scale=1)
        # |t| = 1e6, extrapolated to t = -1 (word 0) and beta = 3 (word max)
        seeds[f"{name}_translation_1e6_t_minus_one"] = prop_bytes(
            mode, signs=1, ra=r, a_scale=3, x_scale=3, t=(7, -1.0), beta=(7, 3.0))
        # the smallest relative angles (2^-63) with the other sign, endpoints t = 0 and 1
        seeds[f"{name}_angle_code_63_signs"] = prop_bytes(
            mode, signs=2, ra=r, angle_code=63, x_scale=2, t=(0, 0), beta=(1, 1))
        # scale and shear of the matrix at the ends of their ranges, t = 1/2, exponents -1 and 3
        seeds[f"{name}_matrix_scale_shear"] = prop_bytes(
            mode, signs=3, ra=(1, 0, 0, 0), a_scale=0, angle_code=1, t=(2, 0), e=(-1, 3),
            scales=(-2, 2, 0.5), shears=(0.5, -0.5, 0.25))
    return seeds


CORPORA = {"fuzz_raw": raw_corpus, "fuzz_properties": properties_corpus}


def write(root):
    for target, make in CORPORA.items():
        d = os.path.join(root, target)
        os.makedirs(d, exist_ok=True)
        for name, data in sorted(make().items()):
            with open(os.path.join(d, name), "wb") as f:
                f.write(data)


def main():
    committed = os.path.join(HERE, "corpus")
    if "--check" not in sys.argv[1:]:
        write(committed)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        write(tmp)
        bad = []
        for target in CORPORA:
            want = sorted(os.listdir(os.path.join(tmp, target)))
            have_dir = os.path.join(committed, target)
            have = sorted(os.listdir(have_dir)) if os.path.isdir(have_dir) else []
            if want != have:
                bad.append(f"{target}: file list differs")
                continue
            for name in want:
                with open(os.path.join(tmp, target, name), "rb") as f1, \
                        open(os.path.join(have_dir, name), "rb") as f2:
                    if f1.read() != f2.read():
                        bad.append(f"{target}/{name} differs")
        for line in bad:
            print("make_corpus.py --check:", line, file=sys.stderr)
        return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
