"""swarmtrack.plots: every plotting script is also a module of the package."""
import importlib
import pathlib

import pytest

PLOTS = sorted(p.stem for p in (pathlib.Path(__file__).resolve().parents[2] / "python" / "swarmtrack" / "plots").glob("plot_*.py"))


def test_there_are_plot_modules():
    assert "plot_run" in PLOTS and "plot_scenario" in PLOTS


@pytest.mark.parametrize("name", PLOTS)
def test_each_plot_module_imports_from_the_package(name):
    module = importlib.import_module(f"swarmtrack.plots.{name}")
    assert callable(getattr(module, "main", None))
