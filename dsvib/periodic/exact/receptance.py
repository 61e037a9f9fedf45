"""Exact receptance of a chain of uniform segments, with structural damping.

A finite string of uniform segments needs no mesh for its forced response either: each
segment's dynamic stiffness is the closed form of :mod:`.segments` with a complex modulus
E (1 + i eta) (and the tension's geometric stiffness P (1 + i eta), as the finite-element
receptance :func:`dsvib.frequency_response` damps its whole stiffness matrix K). The string
is cut at a few *nodes* (supports, force, response); each *section* between two nodes is a
list of runs (a group of segments repeated ``count`` times) whose two-face stiffness is
condensed by repeated doubling, so a run of N identical cells costs O(log N) small merges per
frequency, batched over frequencies. The nodes' system (a few DOFs) is then solved directly.

Lateral (one bending plane, DOFs (v, v')): with spin the string is solved in both whirl
directions, R and S of :func:`dsvib.analysis.frf._lateral_circular`, and the in-plane
receptance is their mean (the force and the response in the same plane). Axial (u) and
torsional (theta_x) are rods with one DOF per node.
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence

import numpy as np

from ... import checks
from ...units import rpm_to_rad_s
from .segments import SegmentWaves, rod_constants
from .spin import check_segments_spin

__all__ = ["chain_receptance", "segment_dynamic_stiffness"]

FAMILIES = ("lateral", "axial", "torsional")


def _beam(seg: SegmentWaves, omega, spin, tension, eta) -> np.ndarray:
    """Damped dynamic stiffness (n, 4, 4) of a lateral segment, DOFs (v_1, v_1', v_2, v_2'),
    the same halves as :func:`.segments.beam_halves` in complex arithmetic."""
    w = np.asarray(omega, dtype=float)
    damp = 1.0 + 1j * eta
    ei = seg.bending_stiffness * damp
    q = tension * damp - w * w * seg.rotary_inertia + spin * w * seg.polar_inertia + 0j
    mw2 = seg.lateral_mass * w * w
    r = np.sqrt(q * q + 4.0 * ei * mw2)
    pos = q.real >= 0.0
    # the root that would cancel is taken from the product a^2 b^2 = m omega^2 / EI
    big_a = (q + r) / (2.0 * ei)
    big_b = (r - q) / (2.0 * ei)
    with np.errstate(divide="ignore", invalid="ignore"):
        a2 = np.where(pos, big_a, mw2 / (ei * big_b))
        b2 = np.where(pos, mw2 / (ei * big_a), big_b)
    a, b = np.sqrt(a2), np.sqrt(b2)
    h = seg.length / 2
    tt = np.tanh(a * h)
    s, c = np.sin(b * h), np.cos(b * h)
    ab, sq = a * b, a * a + b * b
    fe = b * s + a * tt * c
    fo = tt * b * c - a * s
    re = -0.5 * ei / fe
    rab = re * ab
    e11, e12, e22 = rab * tt * s * sq, rab * (b * tt * c - a * s), -re * c * sq
    ro = 0.5 * ei / fo
    rob = ro * ab
    o11, o12, o22 = -rob * c * sq, rob * fe, -ro * tt * s * sq
    s11, s12, s22 = e11 + o11, e12 + o12, e22 + o22
    a11, a12, a22 = e11 - o11, e12 - o12, e22 - o22
    out = np.empty((w.size, 4, 4), dtype=complex)
    out[:, 0, 0] = out[:, 2, 2] = s11
    out[:, 1, 1] = out[:, 3, 3] = s22
    out[:, 0, 1] = out[:, 1, 0] = -s12
    out[:, 2, 3] = out[:, 3, 2] = s12
    out[:, 0, 2] = out[:, 2, 0] = a11
    out[:, 0, 3] = out[:, 3, 0] = a12
    out[:, 1, 2] = out[:, 2, 1] = -a12
    out[:, 1, 3] = out[:, 3, 1] = -a22
    return out


def _rod(seg: SegmentWaves, family: str, omega, eta) -> np.ndarray:
    """Damped dynamic stiffness (n, 2, 2) of a rod segment:
    Z / sin(kL) [[cos kL, -1], [-1, cos kL]], k = omega sqrt(rho / (E (1 + i eta)))."""
    slow, imp = rod_constants(seg, family)
    w = np.asarray(omega, dtype=float)
    root = np.sqrt(1.0 + 1j * eta)
    x = w * seg.length * slow / root
    r = w * imp * root / np.sin(x)
    out = np.empty((w.size, 2, 2), dtype=complex)
    out[:, 0, 0] = out[:, 1, 1] = r * np.cos(x)
    out[:, 0, 1] = out[:, 1, 0] = -r
    return out


def segment_dynamic_stiffness(
    seg: SegmentWaves, family: str, omega, spin=0.0, tension=0.0, loss_factor=0.0
) -> np.ndarray:
    """Damped exact dynamic stiffness of one uniform segment at omega > 0 (rad/s):
    (n, 4, 4) lateral (whirl spin s |Omega| in rad/s, tension P in N), (n, 2, 2) rods."""
    if not isinstance(seg, SegmentWaves):
        raise TypeError(f"seg must be a SegmentWaves, got {type(seg).__name__}")
    checks.choice("family", family, FAMILIES)
    omega = checks.finite_array("omega", np.atleast_1d(omega), ndim=1)
    if np.any(omega <= 0.0):
        raise ValueError(f"omega must be > 0 rad/s, got a minimum of {omega.min():g}")
    if seg.shear_stiffness > 0.0:
        raise ValueError(
            "seg.shear_stiffness must be 0: the exact receptance takes Rayleigh or "
            f"Euler-Bernoulli segments, got {seg.shear_stiffness:g} N (Timoshenko)"
        )
    if family == "lateral":
        return _beam(seg, omega, spin, tension, loss_factor)
    return _rod(seg, family, omega, loss_factor)


def _join(a: np.ndarray, b: np.ndarray, d: int) -> np.ndarray:
    """Two-face stiffnesses A (faces 1, 2) and B (faces 2, 3) joined; face 2 eliminated."""
    m = a[:, d:, d:] + b[:, :d, :d]
    x = np.linalg.solve(m, np.concatenate([a[:, d:, :d], b[:, :d, d:]], axis=2))
    out = np.empty_like(a)
    out[:, :d, :d] = a[:, :d, :d] - a[:, :d, d:] @ x[:, :, :d]
    out[:, :d, d:] = -(a[:, :d, d:] @ x[:, :, d:])
    out[:, d:, :d] = -(b[:, d:, :d] @ x[:, :, :d])
    out[:, d:, d:] = b[:, d:, d:] - b[:, d:, :d] @ x[:, :, d:]
    return out


def _repeat(e: np.ndarray, count: int, d: int) -> np.ndarray:
    """``count`` >= 1 copies of ``e`` in a row, by repeated doubling."""
    result: np.ndarray | None = None
    while True:
        if count & 1:
            result = e if result is None else _join(result, e, d)
        count >>= 1
        if not count:
            assert result is not None  # count >= 1 sets it on the first set bit
            return result
        e = _join(e, e, d)


def _node(name: str, node, n_nodes: int) -> int:
    if isinstance(node, bool) or not isinstance(node, numbers.Integral):
        raise TypeError(f"{name} must be an integer node index, got {type(node).__name__} {node!r}")
    index = int(node)
    if not 0 <= index < n_nodes:
        raise ValueError(f"{name} must be in 0..{n_nodes - 1}, got {node}")
    return index


def _checked_sections(sections) -> list:
    """The sections as lists of (tuple of SegmentWaves, count >= 1) runs, or an error naming
    the run."""
    if isinstance(sections, str) or not isinstance(sections, Sequence) or not sections:
        raise ValueError("sections must be a non-empty sequence of sections (lists of runs)")
    out = []
    for i, section in enumerate(sections):
        if isinstance(section, str) or not isinstance(section, Sequence) or not section:
            raise ValueError(
                f"sections[{i}] must be a non-empty sequence of (segments, count) runs"
            )
        runs = []
        for j, run in enumerate(section):
            where = f"sections[{i}][{j}]"
            try:
                segs, count = run
            except (TypeError, ValueError):
                raise TypeError(f"{where} must be a (segments, count) pair") from None
            segs = tuple(segs)
            if not segs:
                raise ValueError(f"{where} needs at least one segment")
            for k, seg in enumerate(segs):
                if not isinstance(seg, SegmentWaves):
                    raise TypeError(
                        f"{where} segment {k} must be a SegmentWaves, got {type(seg).__name__}"
                    )
            if isinstance(count, bool) or not isinstance(count, numbers.Integral) or count < 1:
                bad_type = isinstance(count, bool) or not isinstance(count, numbers.Integral)
                raise (TypeError if bad_type else ValueError)(
                    f"{where} needs an integer count >= 1, got {count!r}"
                )
            runs.append((segs, int(count)))
        out.append(runs)
    return out


def _checked_fixed(fixed, n_nodes: int, d: int) -> dict[int, tuple[int, ...]]:
    if fixed is None:
        return {}
    if not isinstance(fixed, dict):
        raise TypeError(f"fixed must be a dict node -> DOFs, got {type(fixed).__name__}")
    out = {}
    for node, dofs in fixed.items():
        n = _node("fixed node", node, n_nodes)
        dofs = tuple(dofs)
        for k in dofs:
            if isinstance(k, bool) or not isinstance(k, numbers.Integral) or not 0 <= int(k) < d:
                raise ValueError(f"fixed[{node}] DOFs must be in 0..{d - 1}, got {k!r}")
        out[n] = dofs
    return out


def chain_receptance(
    sections: Sequence[Sequence[tuple[Sequence[SegmentWaves], int]]],
    family: str,
    hz,
    force_node: int,
    response_node: int,
    fixed: dict[int, Sequence[int]] | None = None,
    rpm: float = 0.0,
    tension: float = 0.0,
    loss_factor: float = 0.0,
) -> np.ndarray:
    """Receptance (n_freq,) of a chain of uniform segments between two of its nodes.

    Parameters
    ----------
    sections : sequence of sections
        Section i joins node i (upper) to node i + 1; a section is a sequence of runs
        ``(segments, count)``: the segments (top down) repeated ``count`` >= 1 times.
    family : {"lateral", "axial", "torsional"}
    hz : array_like
        Frequencies in Hz, all > 0.
    force_node, response_node : int
        Nodes of the unit force and of the response (the first DOF: v, u or theta_x).
    fixed : dict, optional
        Node -> fixed local DOFs (lateral 0 = v, 1 = v'; rods 0). Without any, the chain must
        still be restrained, else it has a rigid-body mode.
    rpm : float
        Spin speed (lateral gyroscopic coupling).
    tension : float
        Uniform axial force in N (>= 0, lateral geometric stiffness).
    loss_factor : float
        Structural loss factor eta (>= 0): E (1 + i eta) and P (1 + i eta).

    Returns
    -------
    ndarray complex (n_freq,)
    """
    checks.choice("family", family, FAMILIES)
    hz = np.atleast_1d(checks.finite_array("hz", hz)).astype(float)
    if hz.ndim != 1 or np.any(hz <= 0.0):
        raise ValueError("hz must be a one-dimensional array of frequencies > 0")
    eta = checks.non_negative("loss_factor", loss_factor)
    tension = checks.non_negative("tension", tension)
    d = 2 if family == "lateral" else 1
    sections = _checked_sections(sections)
    n_nodes = len(sections) + 1
    for name, node in (("force_node", force_node), ("response_node", response_node)):
        _node(name, node, n_nodes)
    fixed_dofs = _checked_fixed(fixed, n_nodes, d)
    omega = 2 * np.pi * hz
    rpm = checks.real("rpm", rpm)
    if family == "lateral":
        runs = (run for section in sections for run, _ in section)
        check_segments_spin([seg for run in runs for seg in run], rpm, what="chain")
    spin = abs(rpm_to_rad_s(rpm)) if family == "lateral" else 0.0
    whirls = (1.0, -1.0) if spin > 0.0 else (1.0,)
    total = np.zeros(hz.size, dtype=complex)
    for sign in whirls:
        big = np.zeros((hz.size, n_nodes * d, n_nodes * d), dtype=complex)
        cache: dict[int, np.ndarray] = {}
        for i, section in enumerate(sections):
            face = None
            for segs, count in section:
                run: np.ndarray | None = None
                for seg in segs:
                    key = id(seg)
                    if key not in cache:
                        cache[key] = segment_dynamic_stiffness(
                            seg, family, omega, sign * spin, tension, eta
                        )
                    run = cache[key] if run is None else _join(run, cache[key], d)
                assert run is not None  # segs is not empty (checked above)
                run = _repeat(run, int(count), d)
                face = run if face is None else _join(face, run, d)
            big[:, i * d : (i + 2) * d, i * d : (i + 2) * d] += face
        keep = [
            n * d + k for n in range(n_nodes) for k in range(d) if k not in fixed_dofs.get(n, ())
        ]
        where = {g: j for j, g in enumerate(keep)}
        f_at, r_at = force_node * d, response_node * d
        if f_at not in where:
            raise ValueError("the force acts on a fixed DOF")
        if r_at not in where:
            continue  # a fixed response: exactly zero
        rhs = np.zeros((hz.size, len(keep), 1), dtype=complex)
        rhs[:, where[f_at], 0] = 1.0
        x = np.linalg.solve(big[:, keep][:, :, keep], rhs)
        total += x[:, where[r_at], 0]
    return total / len(whirls)
