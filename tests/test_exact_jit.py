"""The compiled (numba, float64) path of the exact kernel (dsvib.periodic.exact.fast) gives
the bands of the NumPy path, refuses cells that need extended precision, and everything
still works on the NumPy path alone (numba is a dependency; the NumPy path is its
fall-back and its reference)."""

import numpy as np
import pytest
from test_exact_kernel import _fmax, _random_cell

from dsvib.dissertation.chapter3 import full_scale_cell, lab_cell
from dsvib.materials import STEEL
from dsvib.periodic import UnitCell, exact, stop_bands
from dsvib.periodic.exact import fast
from dsvib.periodic.exact.cells import cell_waves
from dsvib.periodic.exact.precision import DOUBLE_RTOL, waves_precision
from dsvib.sections import Section


def test_numba_is_installed():
    """numba is a dependency of dsvib: without it every cell would silently take the slower
    NumPy path, so a missing numba fails here instead of skipping the tests below."""
    assert fast.AVAILABLE


def _both(monkeypatch, cell, rpm, **kw):
    """(compiled, NumPy) edges of every family and whirl."""
    a = exact.all_band_edges_hz(cell, rpm, **kw)
    with monkeypatch.context() as m:
        m.setattr(fast, "AVAILABLE", False)
        b = exact.all_band_edges_hz(cell, rpm, **kw)
    return a, b


def _assert_same(a, b, rtol=1e-9):
    assert a.keys() == b.keys()
    for k in a:
        assert a[k].shape == b[k].shape, (k, a[k], b[k])
        np.testing.assert_allclose(a[k], b[k], rtol=rtol, atol=0.0, err_msg=str(k))


def test_random_double_safe_cells_same_bands(monkeypatch):
    """>= 30 random double-safe cells (every family, 0-3000 rpm, with and without tension):
    the same bands, edges within 1e-9 relative; at least one band found in each family."""
    rng = np.random.default_rng(2026)
    n, tensioned, spinning, found = 0, 0, 0, set()
    while n < 36:
        cell, rpm = _random_cell(rng)
        if waves_precision(cell_waves(cell)) != np.float64:
            continue
        a, b = _both(monkeypatch, cell, rpm, fmax_hz=_fmax(cell))
        _assert_same(a, b)
        found |= {k[0] for k, e in a.items() if e.size}
        n += 1
        tensioned += cell.tension > 0.0
        spinning += rpm > 0.0
    assert tensioned >= 5 and n - tensioned >= 5 and spinning >= 5
    assert found == {"lateral", "axial", "torsional"}


def test_full_scale_cell_same_bands_and_stop_bands(monkeypatch):
    """Table 3.3's full-scale cell at rest and at 120 rpm, bands up to 200 Hz; also through
    stop_bands(method="exact")."""
    cell = full_scale_cell()
    assert waves_precision(cell_waves(cell)) == np.float64
    for rpm in (0.0, 120.0):
        a, b = _both(monkeypatch, cell, rpm, fmax_hz=200.0)
        assert sum(e.shape[0] for e in a.values()) >= 2
        _assert_same(a, b)
    sa = stop_bands(cell, rpm=120.0, fmax_hz=200.0, method="exact")
    monkeypatch.setattr(fast, "AVAILABLE", False)
    sb = stop_bands(cell, rpm=120.0, fmax_hz=200.0, method="exact")
    assert len(sa.bands) == len(sb.bands) >= 2
    for x, y in zip(sa.bands, sb.bands, strict=True):
        assert (x.family, x.whirl) == (y.family, y.whirl)
        np.testing.assert_allclose([x.lower_hz, x.upper_hz], [y.lower_hz, y.upper_hz], rtol=1e-9)


def test_lab_cell_runs_compiled_in_double(monkeypatch):
    """The lab cell (stiffness-ratio estimate 2.4e-6) is past the NumPy single-cell
    threshold (1e-8) but within the batch one (1e-5), which the compiled path uses: it runs
    compiled, in double, and its edges lie within 1e-6 relative (measured 2.8e-7) of the
    NumPy path's, which computes it in extended precision."""
    cell = lab_cell()
    segs = cell_waves(cell)
    assert waves_precision(segs) != np.float64  # NumPy alone: extended
    assert fast.usable(segs, waves_precision(segs, "auto", DOUBLE_RTOL))
    calls = []
    real = fast.design_cell
    monkeypatch.setattr(fast, "design_cell", lambda *a, **k: calls.append(1) or real(*a, **k))
    for rpm in (0.0, 1920.0):
        a = exact.all_band_edges_hz(cell, rpm, fmax_hz=200.0)
        with monkeypatch.context() as m:
            m.setattr(fast, "AVAILABLE", False)
            b = exact.all_band_edges_hz(cell, rpm, fmax_hz=200.0)
        _assert_same(a, b, rtol=1e-6)
    assert calls


def test_cell_past_the_double_threshold_is_refused(monkeypatch):
    """A cell whose estimate exceeds 1e-5 (a 1 mm rod carrying 100 mm discs: stiffness
    ratio ~1e13) is refused by the compiled path and computed in extended precision on the
    NumPy path, unchanged by numba being there or not."""
    rod = Section.solid_circle(0.001)
    disc = Section.solid_circle(0.1)
    cell = UnitCell.with_insert(0.3, rod, 0.005, disc, STEEL, shaft_elements=40)
    segs = cell_waves(cell)
    assert waves_precision(segs, "auto", DOUBLE_RTOL) != np.float64
    assert not fast.usable(segs, waves_precision(segs, "auto", DOUBLE_RTOL))
    a = exact.all_band_edges_hz(cell, 300.0, fmax_hz=200.0)
    monkeypatch.setattr(fast, "AVAILABLE", False)
    b = exact.all_band_edges_hz(cell, 300.0, fmax_hz=200.0)
    assert a.keys() == b.keys() and any(v.size for v in a.values())
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])


def test_design_evaluation_same_without_numba(monkeypatch):
    """One design evaluation (issue 10's case: three families, one speed) scores the same
    with the compiled edge search and without numba."""
    from dsvib.design import Design, loads
    from dsvib.design.evaluate import evaluate, evaluate_many

    spec = loads(
        "[pipe]\nouter_diameter = 0.127\ninner_diameter = 0.095\n[design]\n"
        'families = ["lateral", "axial", "torsional"]\nrpm = [120.0, 120.0]\n'
        "[[design.target]]\nlower_hz = 29.0\nupper_hz = 190.0\n[design.bounds]\n"
        "insert_outer_diameter = [0.13, 0.2159]\ninsert_length = [0.1, 1.5]\n"
        "cell_length = [2.5, 10.0]\n"
    )
    designs = [Design(0.2123, 0.095, 0.2435, 3.104, "steel"), Design(0.19, 0.095, 1.2, 9.0)]
    grid = np.array([120.0])
    for d in designs:
        a = evaluate_many(spec, [d], grid=grid)[0]
        full_a = evaluate(spec, d, grid=grid)
        with monkeypatch.context() as m:
            m.setattr(fast, "AVAILABLE", False)
            b = evaluate_many(spec, [d], grid=grid)[0]
            full_b = evaluate(spec, d, grid=grid)
        assert a.score == pytest.approx(b.score, rel=1e-9, abs=1e-12)
        assert a.feasible == b.feasible and a.limiting == b.limiting
        assert len(full_a.stop_bands) == len(full_b.stop_bands) >= 1
        for x, y in zip(full_a.stop_bands, full_b.stop_bands, strict=True):
            assert (x["family"], x["whirl"]) == (y["family"], y["whirl"])
            np.testing.assert_allclose(
                [x["lower_hz"], x["upper_hz"]], [y["lower_hz"], y["upper_hz"]], rtol=1e-9
            )


def test_refuses_without_numba(monkeypatch):
    """With numba missing nothing is routed to the compiled path."""
    monkeypatch.setattr(fast, "AVAILABLE", False)
    segs = cell_waves(full_scale_cell())
    assert not fast.usable(segs, np.float64)


def test_compiled_attenuation_equals_numpy(monkeypatch):
    """The compiled attenuation of the design batch equals exact.attenuation (NumPy) on
    random double-safe cells, every family and whirl, 0 to 1.2 fmax including omega = 0."""
    from dsvib.units import rpm_to_rad_s

    rng = np.random.default_rng(77)
    n, worst, stopped = 0, 0.0, 0
    while n < 12:
        cell, rpm = _random_cell(rng)
        segs = cell_waves(cell)
        if waves_precision(segs) != np.float64:
            continue
        n += 1
        hz = np.concatenate([[0.0], np.linspace(0.0, 1.2 * _fmax(cell), 301)[1:]])
        spin = abs(rpm_to_rad_s(rpm))
        cases = [("axial", None, 0.0), ("torsional", None, 0.0)]
        cases += (
            [("lateral", "forward", spin), ("lateral", "backward", -spin)]
            if rpm
            else [("lateral", None, 0.0)]
        )
        for fam, whirl, sp in cases:  # one family per call, as the design batch groups them
            which = np.zeros(hz.size, dtype=np.int64)
            mine = fast.attenuation(segs, [(fam, whirl)], [sp], cell.tension, which, 2 * np.pi * hz)
            ref = exact.attenuation(cell, hz, rpm, fam, whirl)
            np.testing.assert_allclose(mine, ref, rtol=1e-7, atol=1e-9, err_msg=f"{fam} {whirl}")
            worst = max(worst, float(np.max(np.abs(mine - ref))))
            stopped += int(np.sum(ref > 0.0))
    assert stopped > 100  # the comparison covers stop bands, not only pass bands


def test_design_batch_is_one_cell_at_a_time():
    """On the compiled path a design's evaluation does not depend on the designs evaluated
    with it: a batch of three gives, bit for bit, what each gives alone."""
    from dsvib.design import Design, load_design
    from dsvib.design.evaluate import evaluate_many

    spec = load_design("full-scale-29-33hz")
    designs = [
        Design(0.2123, 0.095, 0.2435, 3.104, "steel"),
        Design(0.19, 0.095, 0.3, 3.5, "steel"),
        Design(0.2159, 0.095, 0.6, 2.5, "steel"),
    ]
    together = evaluate_many(spec, designs, rpm_points=5)
    for d, ev in zip(designs, together, strict=True):
        alone = evaluate_many(spec, [d], rpm_points=5)[0]
        assert alone.score == ev.score and alone.target_scores == ev.target_scores
        assert alone.stop_bands == ev.stop_bands


def test_optimisation_on_either_path(monkeypatch):
    """The default search of Chapter 7's 29-33 Hz question (seed 0) is feasible on both
    paths of the kernel and ends at nearly the same mass: the edges of the two paths differ
    by about 1e-10 relative, which steers differential evolution and the COBYLA polish
    (stopping on the non-smooth attenuation constraint) to slightly different points; here
    12.58 against 12.65 kg/m, 0.5 %. That is within the spread of the search itself: seeds
    0, 1 and 2 on the compiled path end at 12.58, 12.55 and 12.69 kg/m (Chapter 7 checks
    1 %). The chapter's numbers are those of the compiled path."""
    from dsvib.design import optimise

    a = optimise("full-scale-29-33hz")
    with monkeypatch.context() as m:
        m.setattr(fast, "AVAILABLE", False)
        b = optimise("full-scale-29-33hz")
    assert a.feasible and b.feasible
    assert a.added_mass_kg_per_m == pytest.approx(b.added_mass_kg_per_m, rel=1e-2)
    assert min(a.evaluation.score, b.evaluation.score) >= 0.5


@pytest.mark.parametrize("clip", [False, True])
def test_compiled_batch_equals_numpy_batch(monkeypatch, clip):
    """batch_band_edges_hz on 40 random pipe-with-insert designs at 0, 120 and 3000 rpm
    (tension on some): the compiled path (one design at a time) finds the same bands as
    the NumPy batch, edges within 1e-9 relative, and the same open flags."""
    from dsvib.materials import STEEL as steel

    rng = np.random.default_rng(11)
    n = 40
    designs = exact.SegmentArrays.pipe_with_insert(
        rng.uniform(2.5, 9.0, n),
        0.127,
        0.095,
        steel,
        rng.uniform(0.1, 1.5, n),
        rng.uniform(0.14, 0.216, n),
        0.095,
        steel,
        tension=np.where(rng.random(n) < 0.5, 0.0, rng.uniform(0.0, 4e5, n)),
    )
    rpm = [0.0, 120.0, 3000.0]
    a = exact.batch_band_edges_hz(designs, rpm, fmax_hz=150.0, clip=clip)
    with monkeypatch.context() as m:
        m.setattr(fast, "AVAILABLE", False)
        b = exact.batch_band_edges_hz(designs, rpm, fmax_hz=150.0, clip=clip)
    assert len(a) == len(b) > 10 * n
    for name in ("design", "rpm_index", "family", "whirl", "above_fmax"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    np.testing.assert_allclose(a.lower_hz, b.lower_hz, rtol=1e-9)
    np.testing.assert_allclose(a.upper_hz, b.upper_hz, rtol=1e-9)


def test_stop_bands_exact_same_with_compiled_edges(monkeypatch):
    """stop_bands(method="exact") takes its edges from the compiled path where the cell is
    clean in double (the full-scale cells) and keeps the NumPy edges where it is not (the
    lab cell: the kL at an edge is read from the edge functions 1e-6 beyond it, and double
    leaves the lab's lowest edge 5e-7 off, which would misread kL = pi as 0). Either way the
    bands, their kL and their attenuation equal the NumPy path's: edges within 1e-9."""
    for cell in (lab_cell(), full_scale_cell(), full_scale_cell(tension=2e5)):
        for rpm in (0.0, 1920.0):
            a = stop_bands(cell, rpm=rpm, fmax_hz=500.0, method="exact")
            with monkeypatch.context() as m:
                m.setattr(fast, "AVAILABLE", False)
                b = stop_bands(cell, rpm=rpm, fmax_hz=500.0, method="exact")
            assert len(a.bands) == len(b.bands) > 0
            for x, y in zip(a.bands, b.bands, strict=True):
                assert (x.family, x.whirl) == (y.family, y.whirl)
                np.testing.assert_allclose(
                    [x.lower_kl, x.upper_kl], [y.lower_kl, y.upper_kl], rtol=0, atol=1e-6
                )
                np.testing.assert_allclose(
                    [x.lower_hz, x.upper_hz, x.max_attenuation],
                    [y.lower_hz, y.upper_hz, y.max_attenuation],
                    rtol=1e-9,
                )


def test_warm_up_reaches_every_compiled_entry():
    """warm_up (run by `make` after installing and by app/serve.py) calls each compiled
    entry point; afterwards each dispatcher holds a compiled signature."""
    from dsvib.periodic.exact import jit_edges

    assert fast.warm_up() >= 0.0
    entries = (jit_edges.attenuation, jit_edges.cell_design)
    for fn in (*entries, jit_edges.batch_cells):
        assert fn.signatures, fn
