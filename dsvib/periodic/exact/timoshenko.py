"""Exact Timoshenko segments: shear deformation, rotary inertia, axial force and the
gyroscopic moment, in whirl coordinates (one bending plane, whirl sign s).

With the deflection v and the section rotation psi (the face DOFs are (v, psi), as in the
Timoshenko finite element of :mod:`dsvib.elements.timoshenko`), the energy of one whirl
direction at omega is

    int EI psi'^2 + k (v' - psi)^2 + P v'^2 - m omega^2 v^2 - J psi^2 dx,
    k = kappa G A,  J = omega^2 rho I - s |Omega| omega rho I_p,

(kappa Cowper's shear coefficient, :func:`dsvib.elements.timoshenko.cowper_shear_coefficient`;
P the tension; m = rho A plus any lateral added mass). k -> infinity forces psi = v' and gives
back the Rayleigh energy of :mod:`.segments` (Q = P - J). The Euler-Lagrange equations
(k + P) v'' - k psi' + m omega^2 v = 0 and EI psi'' + k (v' - psi) + J psi = 0 have solutions
e^{lambda x} with mu = lambda^2 a root of

    A mu^2 + B mu + C = 0,  A = (k + P) EI,  B = P (J - k) + k J + m omega^2 EI,
    C = m omega^2 (J - k).

Below the shear cut-off (J < k, i.e. C < 0) there is exactly one evanescent pair
(mu = a^2 > 0) and one propagating pair (mu = -b^2 < 0), as for the Rayleigh beam, and the
dynamic stiffness is built from the same symmetric and antisymmetric halves about the
centre (only tanh(a L / 2) enters: no overflow). Above the cut-off (a second propagating
pair, some 10 kHz for a 5" pipe, 600 kHz for the lab's 3.175 mm rod) the kernel refuses to
work (ValueError naming the frequency).

The clamped-clamped count J_0 is the Rayleigh one with a -> alpha_1 tanh(aL/2) / tanh and
b -> |alpha_2| (the rotation amplitudes of the two waves): the symmetric half has a root
where |alpha_2| tan(bL/2) + alpha_1 tanh(aL/2) = 0 and the antisymmetric one where
tan(bL/2) = (|alpha_2| / alpha_1) tanh(aL/2), one per branch n >= 1 of tan(bL/2) each. That
this is the number of negative eigenvalues is checked against the negative pivots of
converged Timoshenko finite-element meshes (tests), not proved here.
"""

from __future__ import annotations

import numpy as np

from .precision import dtype_of as _dt


def timoshenko_waves(seg, omega, spin, tension):
    """(a, b, alpha_1, alpha_2) of a Timoshenko segment below its shear cut-off: wavenumbers
    of the evanescent and the propagating pair and the rotation per unit deflection of each
    (psi = alpha_1 sinh(a x) for v = cosh(a x); psi = alpha_2 sin(b x) for v = cos(b x),
    alpha_2 < 0)."""
    dt = _dt(seg)
    w = np.asarray(omega, dtype=dt)
    ei = np.asarray(seg.bending_stiffness, dtype=dt)
    k = np.asarray(seg.shear_stiffness, dtype=dt)
    p = np.asarray(tension, dtype=dt)
    jj = w * w * np.asarray(seg.rotary_inertia, dtype=dt) - (
        np.asarray(spin, dtype=dt) * w * np.asarray(seg.polar_inertia, dtype=dt)
    )
    mw2 = np.asarray(seg.lateral_mass, dtype=dt) * w * w
    if np.any(jj >= k):
        i = np.unravel_index(np.argmax(jj / k), np.broadcast(jj, k).shape)
        f = float(np.broadcast_to(w, jj.shape)[i]) / (2 * np.pi)
        # the cut-off of that segment at that spin: rho I w^2 - s |Omega| rho I_p w = k
        b_ = -float(np.broadcast_to(np.asarray(spin, dtype=float) * seg.polar_inertia, jj.shape)[i])
        a_ = float(np.broadcast_to(np.asarray(seg.rotary_inertia, dtype=float), jj.shape)[i])
        k_ = float(np.broadcast_to(np.asarray(k, dtype=float), jj.shape)[i])
        cut = (-b_ + np.sqrt(b_ * b_ + 4.0 * a_ * k_)) / (2.0 * a_) / (2 * np.pi) if a_ > 0 else f
        raise ValueError(
            f"beam='timoshenko': {f:.6g} Hz is above the shear cut-off ({cut:.6g} Hz) of a "
            "segment (a second propagating wave); the exact kernel covers Timoshenko segments "
            "below it only: keep fmax_hz (and hz) below it, or use beam='rayleigh'"
        )
    aa = (k + p) * ei
    bb = p * (jj - k) + k * jj + mw2 * ei
    cc = mw2 * (jj - k)  # < 0: one positive and one negative root
    r = np.sqrt(bb * bb - 4.0 * aa * cc)
    # the root that would cancel comes from the product mu_1 mu_2 = C / A
    pos = bb >= 0.0
    mu1 = np.where(pos, 2.0 * (-cc) / np.where(pos, bb + r, 1.0), (r - bb) / (2.0 * aa))
    mu2 = np.where(pos, -(bb + r) / (2.0 * aa), 2.0 * cc / np.where(pos, 1.0, r - bb))
    a, b = np.sqrt(mu1), np.sqrt(-mu2)
    alpha1 = ((k + p) * mu1 + mw2) / (k * a)
    alpha2 = (mw2 + (k + p) * mu2) / (k * b)
    return a, b, alpha1, alpha2


def timoshenko_halves(seg, omega, spin, tension):
    """(S_11, S_12, S_22, A_11, A_12, A_22, J_0) as :func:`.segments.beam_halves`, for a
    Timoshenko segment (DOFs v, psi)."""
    a, b, al1, al2 = timoshenko_waves(seg, omega, spin, tension)
    dt = _dt(seg)
    h = np.asarray(seg.length, dtype=dt) / 2
    ei = np.asarray(seg.bending_stiffness, dtype=dt)
    mw2 = np.asarray(seg.lateral_mass, dtype=dt) * np.asarray(omega, dtype=dt) ** 2
    tt = np.tanh(a * h)
    x = b * h
    s, c = np.sin(x), np.cos(x)
    g2 = -al2  # > 0
    fa, fb = mw2 / a, mw2 / b
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # symmetric half at x = h: (v, psi) = U C, (F, M) = W C, D_e = W U^-1
        # U = [[1, c], [al1 T, al2 s]], W = [[-T fa, -s fb], [EI al1 a, EI al2 b c]]
        det_e = al2 * s - c * al1 * tt
        u11, u12, u21, u22 = al2 * s, -c, -al1 * tt, 1.0  # adj(U)
        w11, w12, w21, w22 = -tt * fa, -s * fb, ei * al1 * a, ei * al2 * b * c
        e11 = (w11 * u11 + w12 * u21) / det_e
        e12 = (w11 * u12 + w12 * u22) / det_e
        e22 = (w21 * u12 + w22 * u22) / det_e
        # antisymmetric half: U = [[T, s], [al1, -al2 c]], W = [[-fa, c fb],
        # [EI al1 a T, EI al2 b s]]
        det_o = -tt * al2 * c - s * al1
        v11, v12, v21, v22 = -al2 * c, -s, -al1, tt
        z11, z12, z21, z22 = -fa, c * fb, ei * al1 * a * tt, ei * al2 * b * s
        o11 = (z11 * v11 + z12 * v21) / det_o
        o12 = (z11 * v12 + z12 * v22) / det_o
        o22 = (z21 * v12 + z22 * v22) / det_o
        n = np.rint(x / np.pi).astype(np.int64)
        fe = g2 * s + al1 * tt * c  # symmetric clamped function (times cos)
        neg_e = fe * c < 0.0
        neg_o = (s - g2 / al1 * tt * c) * c < 0.0
    j0 = np.where(n >= 1, 2 * n - neg_e - neg_o, 0)
    half = 0.5
    return (
        half * (e11 + o11),
        half * (e12 + o12),
        half * (e22 + o22),
        half * (e11 - o11),
        half * (e12 - o12),
        half * (e22 - o22),
        j0,
    )
