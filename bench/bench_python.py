#!/usr/bin/python3
"""The Python package's overheads (docs/model.md, the Python section).

  PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--repeats 5]

1. step: the paper scenario (N = 100) stepped from Python, one sim.step() per
   step, against the same run stepped in C++ (sim.run(): one call, the
   engine's own loop); same seed, same work. Best of --repeats each.
2. view: one state view (sim.positions, sim.powers) at N = 1e5
   (scenarios/large-1e5.yaml), per access.
3. policy: a Python power policy called from C++ as the engine calls it
   (planSlot, Y = 100, N = 100), minus the time spent inside the function.
Not a test: numbers depend on the machine and its load.
"""
import argparse
import pathlib
import time

import numpy as np

import swarmtrack

ROOT = pathlib.Path(__file__).resolve().parent.parent


def best(fn, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def bench_step(repeats, seed=1):
    scenario = swarmtrack.load_scenario(ROOT / "scenarios" / "paper.yaml")
    steps = {}

    def in_cpp():
        sim = swarmtrack.Simulation(scenario, seed=seed, record_trajectories=True)
        steps["cpp"] = sim.run()

    def in_python():
        sim = swarmtrack.Simulation(scenario, seed=seed, record_trajectories=True)
        count = 0
        while sim.step():
            count += 1
        steps["py"] = count

    cpp, py = [], []
    for _ in range(repeats):  # interleaved, so that a load change hits both
        cpp.append(best(in_cpp, 1))
        py.append(best(in_python, 1))
    assert steps["cpp"] == steps["py"]
    c, p = min(cpp), min(py)
    print(f"step   N=100: {steps['cpp']} steps; C++ loop {c * 1e3:.1f} ms ({c / steps['cpp'] * 1e6:.1f} us/step), "
          f"Python loop {p * 1e3:.1f} ms ({p / steps['py'] * 1e6:.1f} us/step): {100 * (p - c) / c:+.2f} %")


def bench_view(repeats, calls=100000):
    scenario = swarmtrack.load_scenario(ROOT / "scenarios" / "large-1e5.yaml", {"time.max_steps": 1})
    start = time.perf_counter()
    sim = swarmtrack.Simulation(scenario, seed=1, record_trajectories=False)
    built = time.perf_counter() - start
    for name in ("positions", "powers"):
        view = getattr(sim, name)
        assert view.shape[0] == scenario.uavs and not view.flags.owndata

        def access():
            for _ in range(calls):
                getattr(sim, name)

        t = best(access, repeats) / calls
        raw = best(lambda: [getattr(sim._sim, name) for _ in range(calls)], repeats) / calls
        print(f"view   N={scenario.uavs}: sim.{name} {t * 1e6:.2f} us per access "
              f"(the compiled object's property alone {raw * 1e6:.2f} us; simulation built in {built:.1f} s)")


def bench_policy(repeats, calls=2000, subslots=100, uavs=100):
    table = np.full((subslots, uavs), 0.05)
    inside = [0.0]

    def policy(slot):
        start = time.perf_counter()
        result = table
        inside[0] += time.perf_counter() - start
        return result

    variants = swarmtrack.Variants()
    variants.register_power_policy("bench", policy)
    config = swarmtrack.Scenario.default()._config
    totals = []
    for _ in range(repeats):
        inside[0] = 0.0
        total = swarmtrack._core.time_power_policy(variants._core, "bench", subslots, uavs, calls, config)
        totals.append((total - inside[0]) / calls)
    print(f"policy N={uavs}, Y={subslots}: {min(totals) * 1e6:.2f} us per call beyond the function's own work")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--skip-view", action="store_true", help="skip the N = 1e5 view (its set-up takes a while)")
    args = parser.parse_args()
    bench_step(args.repeats)
    if not args.skip_view:
        bench_view(args.repeats)
    bench_policy(args.repeats)


if __name__ == "__main__":
    main()
