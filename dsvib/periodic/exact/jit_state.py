"""Compiled (numba, float64) stop state of one cell of uniform segments at one frequency.

The same formulas as the NumPy path, one frequency at a time: the Rayleigh/Euler-Bernoulli
segment halves of :func:`.segments.beam_halves` (overflow-safe tanh forms), the entry-by-entry
lateral condensation of :func:`.chain.lateral_coefficients`, the rod condensation of
:func:`.problem.rod_face` (its Schur merge, :func:`dsvib.periodic.transfer._merge` with
d = 1) and the rod transfer-matrix trace of :meth:`.problem.Problem._rod_state`, and the
stop state and edge functions of :func:`.problem._stop_and_functions`.

A cell is given as ``props`` (n_segments, 5): lateral (L, EI, rho I, rho I_p, m), rods
(L, sqrt(rho / E), sqrt(EA rho A), 0, 0). This module imports numba; :mod:`.fast` decides
whether it is used.
"""

from __future__ import annotations

import cmath
import math

import numba as nb
import numpy as np

from .problem import BIG_ROOT

compiled = nb.njit(cache=True, error_model="numpy", nogil=True)
"""The decorator of every compiled function (cached on disk: compiled once per checkout)."""


@compiled
def _neg2(m11, m12, m22):
    det = m11 * m22 - m12 * m12
    return int(det < 0.0) + 2 * int(det > 0.0 and m11 + m22 < 0.0)


@compiled
def _halves(seg, w, spin, tension):
    """(S_11, S_12, S_22, A_11, A_12, A_22, J_0) of one lateral segment (beam_halves)."""
    length, ei, rho_i, rho_ip, mass = seg[0], seg[1], seg[2], seg[3], seg[4]
    q = tension - w * w * rho_i + spin * w * rho_ip
    mw2 = mass * w * w
    r = math.sqrt(q * q + 4.0 * ei * mw2)
    if q >= 0.0:
        a2 = (q + r) / (2.0 * ei)
        b2 = 2.0 * mw2 / (q + r)
    else:
        a2 = 2.0 * mw2 / (r - q)
        b2 = (r - q) / (2.0 * ei)
    a, b = math.sqrt(a2), math.sqrt(b2)
    h = length / 2
    tt = math.tanh(a * h)
    x = b * h
    s, c = math.sin(x), math.cos(x)
    ab = a * b
    sq = a * a + b * b
    fe = b * s + a * tt * c
    fo = tt * b * c - a * s
    re = -0.5 * ei / fe
    rab = re * ab
    e11 = rab * tt * s * sq
    e12 = rab * (b * tt * c - a * s)
    e22 = -re * c * sq
    ro = 0.5 * ei / fo
    rob = ro * ab
    o11 = -rob * c * sq
    o12 = rob * fe
    o22 = -ro * tt * s * sq
    n = int(np.rint(x / np.pi))
    j0 = 0
    if n >= 1:
        j0 = 2 * n - int(fe * c < 0.0) - int((s - b / a * tt * c) * c < 0.0)
    return e11 + o11, e12 + o12, e22 + o22, e11 - o11, e12 - o12, e22 - o22, j0


@compiled
def _functions2(c2, c1, c0):
    """(stop, g_0, g_1, g_2) from the Bloch quadratic (_stop_and_functions, d = 2)."""
    disc = c1 * c1 - 4.0 * c2 * c0
    sq = math.sqrt(abs(disc))
    real = disc >= 0.0
    qq = -0.5 * (c1 + math.copysign(sq, c1))
    if real:
        r1 = c0 / qq
        r2 = qq / c2
        im = 0.0
    else:
        r1 = -c1 / (2.0 * c2)
        r2 = r1
        im = sq / (2.0 * abs(c2))
    stop = not (real and (abs(r1) <= 2.0 or abs(r2) <= 2.0))
    big = math.sqrt(1.0 + r2 * r2 + im * im)
    if not abs(r2) < BIG_ROOT:
        h0, hp, c_im = 1.0, 1.0, 0.0
    else:
        h0, hp, c_im = (r2 - 2.0) / big, (r2 + 2.0) / big, im * im / big
    g0 = (r1 - 2.0) * h0 + c_im
    g1 = (r1 + 2.0) * hp + c_im
    g2 = disc / (c1 * c1 + 4.0 * abs(c2 * c0))
    return stop, g0, g1, g2


@compiled
def lateral_state(props, w, spin, tension):
    """(stop, g_0, g_1, g_2, count_0, count_pi) of a lateral cell at omega = w > 0."""
    c2, c1, c0, k0, kp = lateral_coefficients(props, w, spin, tension)
    stop, g0, g1, g2 = _functions2(c2, c1, c0)
    return stop, g0, g1, g2, k0, kp


@compiled
def lateral_coefficients(props, w, spin, tension):
    """(c_2, c_1, c_0, count_0, count_pi): the Bloch quadratic and the counts."""
    s11, s12, s22, a11, a12, a22, j0 = _halves(props[0], w, spin, tension)
    u11, u12, u22 = s11, -s12, s22
    l11, l12, l22 = s11, s12, s22
    x11, x12, x21, x22 = a11, a12, -a12, -a22
    neg = j0
    for i in range(1, props.shape[0]):
        s11, s12, s22, a11, a12, a22, j0 = _halves(props[i], w, spin, tension)
        b11, b12, b21, b22 = a11, a12, -a12, -a22
        m11, m12, m22 = l11 + s11, l12 - s12, l22 + s22
        det = m11 * m22 - m12 * m12
        neg = neg + j0 + int(det < 0.0) + 2 * int(det > 0.0 and m11 + m22 < 0.0)
        r = 1.0 / det
        i11, i12, i22 = m22 * r, -m12 * r, m11 * r
        p11, p12 = x11 * i11 + x12 * i12, x11 * i12 + x12 * i22
        p21, p22 = x21 * i11 + x22 * i12, x21 * i12 + x22 * i22
        u11 = u11 - (p11 * x11 + p12 * x12)
        u12 = u12 - (p11 * x21 + p12 * x22)
        u22 = u22 - (p21 * x21 + p22 * x22)
        x11, x12, x21, x22 = (
            -(p11 * b11 + p12 * b21),
            -(p11 * b12 + p12 * b22),
            -(p21 * b11 + p22 * b21),
            -(p21 * b12 + p22 * b22),
        )
        q11, q12 = i11 * b11 + i12 * b21, i11 * b12 + i12 * b22
        q21, q22 = i12 * b11 + i22 * b21, i12 * b12 + i22 * b22
        l11 = s11 - (b11 * q11 + b21 * q21)
        l12 = s12 - (b11 * q12 + b21 * q22)
        l22 = s22 - (b12 * q12 + b22 * q22)
    t11, t12, t22 = u11 + l11, u12 + l12, u22 + l22
    c2 = x11 * x22 - x12 * x21
    c1 = x11 * t22 + x22 * t11 - t12 * (x12 + x21)
    xs = x12 - x21
    c0 = t11 * t22 - t12 * t12 - xs * xs
    xo = x12 + x21
    k0 = neg + _neg2(t11 + 2 * x11, t12 + xo, t22 + 2 * x22)
    kp = neg + _neg2(t11 - 2 * x11, t12 - xo, t22 - 2 * x22)
    return c2, c1, c0, k0, kp


@compiled
def _alpha(t):
    """Attenuation (nepers) of the wave with t = lambda + 1/lambda (mu_of_t's alpha)."""
    if t.imag == 0.0 and abs(t.real) <= 2.0:
        return 0.0
    a = abs(cmath.acosh(t / 2.0).real)
    return np.inf if math.isnan(a) else a


@compiled
def least_attenuation(lateral, props, w, spin, tension):
    """alpha of the least attenuated wave at omega = w > 0 (the t values of
    :meth:`dsvib.periodic.transfer.FaceStiffness.t_values`)."""
    if not lateral:
        t = rod_state_counts(props, w)[1] + 2.0
        return _alpha(complex(t, 0.0))
    c2, c1, c0, _, _ = lateral_coefficients(props, w, spin, tension)
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc >= 0.0:
        sgn = 1.0 if c1 >= 0.0 else -1.0
        q = -0.5 * (c1 + sgn * math.sqrt(disc))
        t1, t2 = complex(q / c2, 0.0), complex(c0 / q, 0.0)
    else:
        sq = complex(0.0, math.sqrt(-disc))
        t1, t2 = (-c1 + sq) / (2.0 * c2), (-c1 - sq) / (2.0 * c2)
    return min(_alpha(t1), _alpha(t2))


@compiled
def rod_state_counts(props, w):
    """(stop, g_0, g_1, g_2, count_0, count_pi) of a rod cell from its condensed face
    stiffness (rod_face and _state of the NumPy path)."""
    neg = 0
    uu = ul = lu = ll = 0.0
    for i in range(props.shape[0]):
        x = w * (props[i, 1] * props[i, 0])
        r = w * props[i, 2] / math.sin(x)
        d11 = r * math.cos(x)
        d12 = -r
        j = int(math.floor(x / np.pi))
        if i == 0:
            uu, ul, lu, ll, neg = d11, d12, d12, d11, j
        else:
            s = ll + d11
            rr = 1.0 / s
            uu, ul, lu, ll = uu - ul * lu * rr, -ul * d12 * rr, -d12 * lu * rr, d11 - d12 * d12 * rr
            neg = neg + j + int(s < 0.0)
    s = uu + ll
    t = -s / ul
    k0 = neg + int(s + ul + lu < 0.0)
    kp = neg + int(s - ul - lu < 0.0)
    return abs(t) > 2.0, t - 2.0, t + 2.0, 1.0, k0, kp


@compiled
def rod_state_trace(props, w):
    """(stop, g_0, g_1, g_2) of a rod cell from the trace of its transfer matrix."""
    t11 = t12 = t21 = t22 = 0.0
    for i in range(props.shape[0]):
        x = w * (props[i, 1] * props[i, 0])
        c, s = math.cos(x), math.sin(x)
        z = w * props[i, 2]
        sz, zs = s / z, -z * s
        if i == 0:
            t11, t12, t21, t22 = c, sz, zs, c
        else:
            t11, t12, t21, t22 = (
                c * t11 + sz * t21,
                c * t12 + sz * t22,
                zs * t11 + c * t21,
                zs * t12 + c * t22,
            )
    t = t11 + t22
    return abs(t) > 2.0, t - 2.0, t + 2.0, 1.0


@compiled
def state(lateral, props, w, spin, tension, counts):
    """(stop, g_0, g_1, g_2, count_0, count_pi) of either family; the counts are 0 for a rod
    without ``counts`` (the NumPy path's choice of face or trace, kept)."""
    if lateral:
        return lateral_state(props, w, spin, tension)
    if counts:
        return rod_state_counts(props, w)
    st, g0, g1, g2 = rod_state_trace(props, w)
    return st, g0, g1, g2, 0, 0
