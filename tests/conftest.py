"""Shared fixtures: simulate a library model with rumoca and read its values."""

from __future__ import annotations

import pytest

from landinggear import library
from landinggear.simulate import simulate as _simulate


@pytest.fixture(scope="session")
def sim():
    """sim(model, stop_time=None, params=None, dt=None) -> Trajectory (rumoca's simulator)."""

    def run(model, stop_time=None, params=None, dt=None, **kw):
        return _simulate(model, stop_time=stop_time, params=params, dt=dt, **kw)

    return run


@pytest.fixture(scope="session")
def lib():
    return library
