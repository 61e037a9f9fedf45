"""``python -m dsvib.periodic.exact.warmup``: compile the exact kernel's numba code once, up
front (about 20 s; numba caches the machine code beside the sources, so every later process
loads it in well under a second). ``make book`` and ``make test`` run it after installing;
``app/serve.py`` runs it before starting Voila."""

from __future__ import annotations

from .fast import AVAILABLE, warm_up


def main() -> int:
    if not AVAILABLE:
        print("dsvib: numba is not importable; the exact kernel runs on its NumPy path")
        return 0
    print("dsvib: compiling the exact kernel (numba; once per checkout) ...", flush=True)
    print(f"dsvib: the exact kernel is ready ({warm_up():.1f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
