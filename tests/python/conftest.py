"""Shared fixtures of the Python package's tests (run by ctest: Python.Pytest)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SMALL = ROOT / "tests" / "e2e" / "data" / "small.yaml"
PAPER = ROOT / "scenarios" / "paper.yaml"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SWARMTRACK_CLI", str(ROOT / "build" / "release" / "swarmtrack"))
    assert os.path.exists(path), f"no swarmtrack CLI at {path} (set SWARMTRACK_CLI)"
    return path


@pytest.fixture(scope="session")
def small():
    import swarmtrack

    return swarmtrack.load_scenario(SMALL)
