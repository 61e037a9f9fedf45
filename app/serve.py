"""Start the dsvib explorer app in Voila: ``python app/serve.py [--port N] [voila options]``.

Voila is run from the repository root with the settings in ``voila.json`` (read from the
working directory) and this folder's ``share/jupyter`` on ``JUPYTER_PATH``, where the
``dsvib`` template lives (Voila's lab template without its CDN stylesheets). The kernel gets
the repository on ``PYTHONPATH`` so it imports this checkout of dsvib.

``voila.json`` sets:

* ``VoilaConfiguration.preheat_kernel`` / ``default_pool_size``: one kernel is kept with the
  notebook already executed, so a page gets its explorer without waiting for the kernel to
  start and dsvib to import (the pool kernel is never culled; it is refilled after a visit);
* ``MappingKernelManager.cull_idle_timeout`` / ``cull_interval``: a kernel whose page was
  closed (no connection) and that has been idle that long is shut down, so closed or
  reloaded tabs do not leave their kernels behind;
* ``Voila.tornado_settings.disable_check_xsrf``: Voila's page posts
  ``/voila/api/shutdown/<kernel>`` when it is closed, without an ``_xsrf`` argument; with the
  check on, that request is refused (403) and only the culler would end the kernel.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "notebooks" / "app.ipynb"
JUPYTER_PATH = Path(__file__).resolve().parent / "share" / "jupyter"


def environment(base: dict | None = None) -> dict:
    """The environment Voila runs in: template path, this checkout of dsvib, one BLAS thread."""
    env = dict(os.environ if base is None else base)
    env["JUPYTER_PATH"] = os.pathsep.join(
        p for p in (str(JUPYTER_PATH), env.get("JUPYTER_PATH", "")) if p
    )
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH", "")) if p)
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    return env


def command(port: int = 8866, extra=(), notebook: Path | str = NOTEBOOK) -> list[str]:
    """The voila command line for the app notebook (run it with ``cwd=ROOT``)."""
    return [
        sys.executable,
        "-m",
        "voila",
        str(notebook),
        "--no-browser",
        f"--port={port}",
        "--Voila.ip=127.0.0.1",
        *extra,
    ]


def main(argv=None) -> int:
    import subprocess

    args = list(sys.argv[1:] if argv is None else argv)
    port = 8866
    if args[:1] == ["--port"] and len(args) >= 2:
        port, args = int(args[1]), args[2:]
    # compile (or load) the exact kernel's numba code before the first page asks for it
    subprocess.call(
        [sys.executable, "-m", "dsvib.periodic.exact.warmup"], cwd=ROOT, env=environment()
    )
    return subprocess.call(command(port, args), cwd=ROOT, env=environment())


if __name__ == "__main__":
    sys.exit(main())
