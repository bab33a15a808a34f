"""The plotting scripts of `swarmtrack repro` and `make demo` (matplotlib, Agg).

Each module is also a script: ``/usr/bin/python3 python/swarmtrack/plots/plot_run.py RUN_DIR``.
From Python, ``swarmtrack.plots.plot_run.main(RUN_DIR)`` does the same.
"""
