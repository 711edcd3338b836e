"""Every method draws the pixels it drew before the methods became registered classes.

The reference is ``data/pixels_before_methods_refactor.npz``, written by
``benchmarks/pixels_snapshot.py --save`` on commit f6d086c (the code as it
was).  A change that means to alter a method's pixels regenerates it with
that command and says so; one that does not must leave these equal.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

REFERENCE = Path(__file__).parent / "data" / "pixels_before_methods_refactor.npz"
SCRIPT = Path(__file__).parents[2] / "benchmarks" / "pixels_snapshot.py"


def _snapshot_module():
    spec = importlib.util.spec_from_file_location("pixels_snapshot", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def images():
    return _snapshot_module().snapshot()


@pytest.mark.parametrize("name", sorted(np.load(REFERENCE).files))
def test_method_pixels_are_unchanged(name, images):
    old = np.load(REFERENCE)[name].astype(int)
    new = images[name].astype(int)
    assert new.std() > 10, f"{name}: a blank image"
    diff = np.abs(new - old).max(axis=-1)
    # Equal on this renderer; a hair of slack for another llvmpipe build.
    assert np.mean(diff > 2) <= 0.001, f"{name}: {np.count_nonzero(diff)} pixels differ"
