"""Timing helpers shared by the benchmark scripts (wall time, best / median / max)."""

from __future__ import annotations

import time

import numpy as np


def timed(fn, repeat: int, warmup: int = 1) -> dict:
    """Best, median and largest wall time of ``fn()`` over ``repeat`` runs (s)."""
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return {"best": min(times), "median": float(np.median(times)), "max": max(times), "n": repeat}


def timed_per_call(fn, repeat: int, number: int, warmup: int = 1) -> dict:
    """``timed`` of a loop of ``number`` calls, divided by ``number``: the per-call time of a
    sub-millisecond ``fn`` in steady state (as ``timeit`` does), without one call's jitter."""
    out = timed(lambda: [fn() for _ in range(number)], repeat, warmup)
    return {k: (v / number if k != "n" else v) for k, v in out.items()} | {"number": number}


def timed_threads(fn, repeat: int, warmup: int = 1, number: int = 1) -> dict:
    """``timed`` with BLAS free (``default``) and pinned to one thread (``1``); with
    ``number`` > 1, per call of loops of ``number`` calls (:func:`timed_per_call`)."""
    from threadpoolctl import threadpool_limits

    def run():
        if number > 1:
            return timed_per_call(fn, repeat, number, warmup)
        return timed(fn, repeat, warmup)

    out = {"default": run()}
    with threadpool_limits(limits=1, user_api="blas"):
        out["1"] = run()
    out["faster"] = "1" if out["1"]["best"] <= out["default"]["best"] else "default"
    out["best"] = out[out["faster"]]["best"]
    return out


def seconds(x: float) -> str:
    """A duration for a table: ms below one second."""
    return f"{x * 1e3:.2f} ms" if x < 1.0 else f"{x:.3f} s"
