"""The three examples run (shortened), with matplotlib's Agg backend."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT, SMALL


@pytest.mark.parametrize("script,args,expect", [
    ("custom_power.py", ["--seeds", "3", "--scenario", str(SMALL)], "inverse"),
    ("live_sinr.py", ["--steps", "200"], "mean SINR"),
    ("env_loop.py", ["--steps", "40", "--seeds", "1", "--scenario", str(SMALL)], "heuristic"),
])
def test_example_runs(tmp_path, script, args, expect):
    import swarmtrack

    package_root = os.path.dirname(os.path.dirname(os.path.abspath(swarmtrack.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=package_root)
    if script == "live_sinr.py":
        args = args + ["--out", str(tmp_path / "sinr.png")]
    run = subprocess.run([sys.executable, str(ROOT / "examples" / script)] + args, env=env, cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert expect in run.stdout, run.stdout
    if script == "live_sinr.py":
        assert (tmp_path / "sinr.png").stat().st_size > 1000
