"""Shared fixtures: simulate a library model with rumoca, build FMUs once per test run."""

from __future__ import annotations

import fcntl
import hashlib
import os
import re
from pathlib import Path

import pytest

from landinggear.simulate import simulate as _simulate


@pytest.fixture(scope="session")
def sim():
    """sim(model, stop_time=None, params=None, dt=None) -> Trajectory (rumoca's simulator)."""

    def run(model, stop_time=None, params=None, dt=None, **kw):
        return _simulate(model, stop_time=stop_time, params=params, dt=dt, **kw)

    return run


@pytest.fixture(scope="session")
def references():
    """references(model, **params) -> Trajectory: rumoca's simulator at tight tolerances (rtol
    1e-9, atol 1e-10), the reference the FMU tests compare with; one run per model and values."""
    cache = {}

    def get(model, **params):
        key = (model, tuple(sorted(params.items())))
        if key not in cache:
            cache[key] = _simulate(model, params=params or None, rtol=1e-9, atol=1e-10)
        return cache[key]

    return get


def _fmu_store(tmp_path_factory) -> Path:
    """The folder FMUs are built in: one per test run, shared by the xdist workers of the run."""
    base = tmp_path_factory.getbasetemp()
    root = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "lg_fmus"
    root.mkdir(exist_ok=True)
    return root


@pytest.fixture(scope="session")
def fmu_of(tmp_path_factory):
    """fmu_of(model, file=None, opt="-O1", source=None, fmi=2) -> Path of the FMU of ``model`` (rumoca export).

    A library model, or with ``file`` a class of that Modelica file, or with ``source`` a class of
    that Modelica text (``fmu_of.write(name, source)`` gives the file it is written to). Each FMU is built once per
    test run, in its own folder, and shared by every test and test file that asks for the same
    model, file content and optimisation level (a lock per FMU lets the parallel workers wait for
    each other's builds instead of repeating them). Build errors propagate."""
    from landinggear.build import build_fmu

    root = _fmu_store(tmp_path_factory)

    def write(name: str, source: str) -> Path:
        """The Modelica file ``name``.mo holding ``source`` (one per content)."""
        d = root / "src" / hashlib.sha256(source.encode()).hexdigest()[:12]
        d.mkdir(parents=True, exist_ok=True)
        f = d / f"{name}.mo"
        if not f.exists() or f.read_text() != source:
            tmp = f.with_suffix(f".{os.getpid()}")
            tmp.write_text(source)
            tmp.replace(f)
        return f

    def get(model: str, file: str | Path | None = None, opt: str = "-O1", source: str | None = None,
            fmi: int = 2) -> Path:
        if source is not None:  # the class ``model`` of this Modelica text
            file = write(model.split(".")[0], source)
        h = hashlib.sha256(f"{model}\0{opt}\0{fmi}\0".encode())
        if file is not None:
            h.update(Path(file).read_bytes())
        key = re.sub(r"[^A-Za-z0-9_.]", "_", model) + "-" + h.hexdigest()[:12]
        out = root / key
        with open(root / f"{key}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            try:
                return build_fmu(model, out_dir=out, file=file, compiler="rumoca", opt=opt, fmi=fmi)
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    get.write = write
    return get
