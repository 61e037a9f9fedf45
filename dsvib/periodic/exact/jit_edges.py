"""Compiled (numba, float64) stop-band edge search of one cell: the algorithm of
:func:`.kernel.edges_flat`, one problem (family, whirl) at a time.

The grid by propagating phase (:data:`.kernel.POINTS_PER_PI`, shared by the problems of a
batch as there), the Wittrick-Williams count refinement (:data:`.kernel.MAX_REFINE` rounds
of 8-way subdivision), the march of a band open at the top, and the polish of each bracket
by Anderson-Bjorck regula falsi with the stop-state check and the k-section fall-back are
those of :mod:`.kernel`, with its constants (frozen at import, except the grid density).
"""

from __future__ import annotations

import math

import numpy as np

from . import kernel as _k
from .jit_state import compiled, least_attenuation, state

_FLOOR = float(_k.OMEGA_FLOOR)
_MAX_REFINE = int(_k.MAX_REFINE)
_MARCH = int(_k.MARCH_POINTS)
_STEPS = int(_k.ILLINOIS_STEPS)
_STEP_RTOL = float(_k.STEP_RTOL)
_EDGE_RTOL = float(_k.EDGE_RTOL)
_SECT = int(_k.BISECT_SECTIONS)


@compiled
def _phase(lateral, props, spins, tension, w):
    best = 0.0
    for p in range(props.shape[0]):
        tot = 0.0
        for i in range(props.shape[1]):
            seg = props[p, i]
            if lateral:
                q = tension - w * w * seg[2] + spins[p] * w * seg[3]
                mw2 = seg[4] * w * w
                r = math.sqrt(q * q + 4.0 * seg[1] * mw2)
                b2 = 2.0 * mw2 / (q + r) if q >= 0.0 else (r - q) / (2.0 * seg[1])
                tot += math.sqrt(b2) * seg[0]
            else:
                tot += seg[1] * seg[0] * w
        best = max(best, tot)
    return best


@compiled
def _eval(lateral, props, spin, tension, pts, counts):
    n = pts.size
    st = np.zeros(n, dtype=np.bool_)
    fn = np.empty((n, 3))
    cnt = np.zeros((n, 2), dtype=np.int64)
    for j in range(n):
        s, g0, g1, g2, k0, kp = state(lateral, props, pts[j], spin, tension, counts)
        st[j] = s
        fn[j, 0], fn[j, 1], fn[j, 2] = g0, g1, g2
        cnt[j, 0], cnt[j, 1] = k0, kp
    return st, fn, cnt


@compiled
def _refine(lateral, props, spin, tension, g, st, fn, cnt, floor):
    for _ in range(_MAX_REFINE):
        n = g.size
        bad = np.zeros(n - 1, dtype=np.bool_)
        nbad = 0
        for i in range(n - 1):
            ev = abs(cnt[i + 1, 0] - cnt[i, 0]) + abs(cnt[i + 1, 1] - cnt[i, 1])
            if ev >= 2 and g[i + 1] - g[i] > floor:
                bad[i] = True
                nbad += 1
        if nbad == 0:
            break
        m = n + 7 * nbad
        g2 = np.empty(m)
        k = 0
        for i in range(n):
            g2[k] = g[i]
            k += 1
            if i < n - 1 and bad[i]:
                for r in range(1, 8):
                    g2[k] = g[i] + (g[i + 1] - g[i]) * (r / 8.0)
                    k += 1
        st2 = np.zeros(m, dtype=np.bool_)
        fn2 = np.empty((m, 3))
        cnt2 = np.zeros((m, 2), dtype=np.int64)
        k = 0
        for i in range(n):
            st2[k], fn2[k], cnt2[k] = st[i], fn[i], cnt[i]
            k += 1
            if i < n - 1 and bad[i]:
                s, f, c = _eval(lateral, props, spin, tension, g2[k : k + 7], True)
                st2[k : k + 7], fn2[k : k + 7], cnt2[k : k + 7] = s, f, c
                k += 7
        g, st, fn, cnt = g2, st2, fn2, cnt2
    return g, st, fn, cnt


@compiled
def _bisect(lateral, props, spin, tension, lo, hi, lo_state):
    while hi - lo > _EDGE_RTOL * hi:
        step = hi - lo
        first = _SECT - 1
        for r in range(1, _SECT):
            x = lo + step * (r / _SECT)
            if state(lateral, props, x, spin, tension, False)[0] != lo_state:
                first = r - 1
                break
        if first > 0:
            lo_n = lo + step * (first / _SECT)
        else:
            lo_n = lo
        if first < _SECT - 1:
            hi = lo + step * ((first + 1) / _SECT)
        lo = lo_n
    return 0.5 * (lo + hi)


@compiled
def _solve(lateral, props, spin, tension, lo, hi, f_lo, f_hi, lo_state):
    """One edge in [lo, hi] (_solve of the NumPy path for one bracket)."""
    col = -1
    for j in range(3):
        if np.sign(f_lo[j]) * np.sign(f_hi[j]) < 0.0:
            col = j
            break
    ok = col >= 0
    a = f_lo[col] if ok else -1.0
    b = f_hi[col] if ok else 1.0
    x = (lo * b - hi * a) / (b - a)
    if not (np.isfinite(x) and lo < x < hi):
        x = 0.5 * (lo + hi)
    root = x
    active = ok
    wrong = False
    for it in range(_STEPS):
        if not active:
            break
        xi = root
        st_x, g0, g1, g2, _, _ = state(lateral, props, xi, spin, tension, False)
        fx = g0 if col == 0 else (g1 if col == 1 else g2)
        to_hi = np.sign(fx) == np.sign(b)
        if fx != 0.0 and ((st_x == lo_state) == to_hi):
            wrong = True
        m = 1.0 - fx / (b if to_hi else a)
        if not m > 0.0:
            m = 0.5
        if to_hi:
            a, b, hi = a * m, fx, xi
        else:
            a, b, lo = fx, b * m, xi
        xn = (lo * b - hi * a) / (b - a)
        if not (np.isfinite(xn) and lo <= xn <= hi):
            xn = 0.5 * (lo + hi)
        done = (it > 0 and abs(xn - xi) < _STEP_RTOL * xi) or fx == 0.0
        root = xi if fx == 0.0 else xn
        if done:
            active = False
    if (not ok) or active or wrong:
        root = _bisect(lateral, props, spin, tension, lo, hi, lo_state)
    return root


@compiled
def _one(lateral, props, spin, tension, grid, om_max, min_width, clip):
    """(edges (m, 2) rad/s, open (m,), status) of one problem; status 1: a band does not
    close below 100 om_max (the NumPy path's ValueError)."""
    n0 = grid.size + 1
    g = np.empty(n0)
    g[0] = 0.0
    g[1:] = grid
    st = np.zeros(n0, dtype=np.bool_)
    fn = np.full((n0, 3), np.nan)
    cnt = np.zeros((n0, 2), dtype=np.int64)
    s, f, c = _eval(lateral, props, spin, tension, grid, True)
    st[1:], fn[1:], cnt[1:] = s, f, c
    floor = max(0.25 * min_width, 1e-8 * om_max)
    g, st, fn, cnt = _refine(lateral, props, spin, tension, g, st, fn, cnt, floor)
    status = 0
    while not clip:
        closed = False
        for i in range(g.size):
            if g[i] > om_max and not st[i]:
                closed = True
                break
        if closed:
            break
        top = g[-1]
        if top > 100.0 * om_max:
            status = 1
            break
        ext = top * 8.0 ** (np.arange(1, _MARCH + 1) / _MARCH)
        s, f, c = _eval(lateral, props, spin, tension, ext, True)
        g = np.concatenate((g, ext))
        st = np.concatenate((st, s))
        fn = np.concatenate((fn, f))
        cnt = np.concatenate((cnt, c))
        g, st, fn, cnt = _refine(lateral, props, spin, tension, g, st, fn, cnt, floor)
    n = g.size
    for i in range(g.size):  # up to the first pass point above om_max
        if g[i] > om_max and not st[i]:
            n = i + 1
            break
    roots = []
    for i in range(n - 1):
        if st[i] != st[i + 1]:
            roots.append(
                _solve(lateral, props, spin, tension, g[i], g[i + 1], fn[i], fn[i + 1], st[i])
            )
    if st[n - 1]:
        roots.append(np.inf)
    m = len(roots) // 2
    e = np.empty((m, 2))
    is_open = np.zeros(m, dtype=np.bool_)
    k = 0
    for j in range(m):
        lo, hi = roots[2 * j], roots[2 * j + 1]
        op = not np.isfinite(hi)
        if op:
            hi = om_max
        if lo < om_max and (op or hi - lo > min_width):
            e[k, 0], e[k, 1], is_open[k] = lo, hi, op
            k += 1
    return e[:k], is_open[:k], status


@compiled
def cell_edges(lateral, props, spins, tension, om_max, min_width, clip, ppp, min_points):
    """Edges of every problem of one batch (``props`` (n_problems, n_segments, 5)):
    (list of (m, 2) rad/s, list of open flags, status). ``ppp`` and ``min_points`` are
    :data:`.kernel.POINTS_PER_PI` and :data:`.kernel.MIN_POINTS` (read at each call)."""
    om_top = 1.02 * om_max
    phase = _phase(lateral, props, spins, tension, om_top)
    n = int(min(max(math.ceil(ppp * phase / np.pi), min_points), 200000))
    u = np.linspace(0.0, 1.0, n + 1)[1:]
    grid = om_top * (u * u if lateral else u)
    grid = np.maximum(grid, _FLOOR * om_top)
    out = []
    opens = []
    status = 0
    for p in range(props.shape[0]):
        e, op, s = _one(lateral, props[p], spins[p], tension, grid, om_max, min_width, clip)
        out.append(e)
        opens.append(op)
        status = max(status, s)
    return out, opens, status


@compiled
def attenuation(lateral, props, spins, tension, which, omega, floor):
    """alpha (nepers per cell) of the least attenuated wave of problem ``which[j]`` at
    ``omega[j]`` (0 at omega = 0, the static limit; ``floor`` stands in for it as in the
    NumPy path)."""
    out = np.zeros(omega.size)
    for j in range(omega.size):
        if omega[j] == 0.0:
            continue
        w = omega[j] if omega[j] > 0.0 else floor
        p = which[j]
        out[j] = least_attenuation(lateral, props[p], w, spins[p], tension)
    return out


@compiled
def cell_problems(
    lateral, props, spins, tension, om_max, min_width, clip, ppp, min_points, sizes, omega, floor
):
    """:func:`cell_edges` and :func:`attenuation` of one batch in one call (the design
    kernel's inner loop), in Hz: ``omega`` the attenuation frequencies (rad/s) of every
    problem in turn, ``sizes[p]`` of them problem p's. Returns (edges (m, 2) Hz, alpha
    (nepers/cell)) lists, one entry per problem, and the status of :func:`cell_edges`."""
    e, _op, status = cell_edges(
        lateral, props, spins, tension, om_max, min_width, clip, ppp, min_points
    )
    which = np.empty(omega.size, dtype=np.int64)
    start = 0
    for p in range(sizes.size):
        which[start : start + sizes[p]] = p
        start += sizes[p]
    alpha = attenuation(lateral, props, spins, tension, which, omega, floor)
    two_pi = 2.0 * np.pi
    edges_hz = []
    alphas = []
    start = 0
    for p in range(sizes.size):
        edges_hz.append(e[p] / two_pi)
        alphas.append(alpha[start : start + sizes[p]].copy())
        start += sizes[p]
    return edges_hz, alphas, status


@compiled
def cell_design(
    lat,
    rods,
    lat_spins,
    tension,
    om_max,
    min_width,
    clip,
    ppp,
    min_points,
    lat_sizes,
    lat_omega,
    rod_sizes,
    rod_omega,
    floor,
):
    """:func:`cell_problems` of one cell's lateral problems (``lat`` (n_segments, 5), one
    problem per entry of ``lat_spins``) and of its rod problems (``rods`` (n_rods,
    n_segments, 5)) in one call: (lateral edges Hz, lateral alpha, rod edges Hz, rod alpha,
    status), the lists one entry per problem."""
    props = np.empty((lat_spins.size, lat.shape[0], 5))
    for p in range(lat_spins.size):
        props[p] = lat
    le, la, s1 = cell_problems(
        True, props, lat_spins, tension, om_max, min_width, clip, ppp, min_points,
        lat_sizes, lat_omega, floor,
    )  # fmt: skip
    re, ra, s2 = cell_problems(
        False, rods, np.zeros(rods.shape[0]), tension, om_max, min_width, clip, ppp,
        min_points, rod_sizes, rod_omega, floor,
    )  # fmt: skip
    return le, la, re, ra, max(s1, s2)


@compiled
def _grow(d, p, lo, hi, op):
    n = 2 * d.size
    d2, p2 = np.empty(n, np.int64), np.empty(n, np.int64)
    lo2, hi2, op2 = np.empty(n), np.empty(n), np.empty(n, np.bool_)
    d2[: d.size], p2[: d.size], lo2[: d.size], hi2[: d.size], op2[: d.size] = d, p, lo, hi, op
    return d2, p2, lo2, hi2, op2


@compiled
def batch_cells(lat, rods, spins, tensions, om_max, min_width, clip, ppp, min_points, do_lat):
    """:func:`cell_edges` of many cells, one cell at a time (so a cell's bands do not depend
    on the others): ``lat`` (N, n_segments, 5) with the lateral problems ``spins`` of every
    cell (if ``do_lat``), ``rods`` (N, n_rods, n_segments, 5). Returns flat arrays, one entry
    per band: cell, problem (lateral 0..len(spins)-1, then the rods), lower, upper (rad/s),
    open, and the status of :func:`cell_edges`."""
    cap = 256
    d_out, p_out = np.empty(cap, np.int64), np.empty(cap, np.int64)
    lo_out, hi_out, op_out = np.empty(cap), np.empty(cap), np.empty(cap, np.bool_)
    m = 0
    status = 0
    nk = spins.size if do_lat else 0
    nr = rods.shape[1]
    for c in range(lat.shape[0]):
        for kind in range(2):
            if kind == 0:
                if nk == 0:
                    continue
                props = np.empty((nk, lat.shape[1], 5))
                for q in range(nk):
                    props[q] = lat[c]
                e, op, s = cell_edges(
                    True, props, spins, tensions[c], om_max, min_width, clip, ppp, min_points
                )
                first = 0
            else:
                if nr == 0:
                    continue
                e, op, s = cell_edges(
                    False, rods[c], np.zeros(nr), 0.0, om_max, min_width, clip, ppp, min_points
                )
                first = nk
            status = max(status, s)
            for q in range(len(e)):
                for k in range(e[q].shape[0]):
                    if m == d_out.size:
                        d_out, p_out, lo_out, hi_out, op_out = _grow(
                            d_out, p_out, lo_out, hi_out, op_out
                        )
                    d_out[m], p_out[m] = c, first + q
                    lo_out[m], hi_out[m], op_out[m] = e[q][k, 0], e[q][k, 1], op[q][k]
                    m += 1
    return d_out[:m], p_out[:m], lo_out[:m], hi_out[:m], op_out[:m], status
