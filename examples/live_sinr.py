"""A step loop that plots the swarm's SINR live with matplotlib.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/live_sinr.py [--steps 600] [--out sinr.png]

With a display (an interactive backend) the figure updates every slot; with
the Agg backend (tests, no display) it is drawn and saved at the end.
"""
import argparse
import pathlib

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

import swarmtrack

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default=str(ROOT / "scenarios" / "paper.yaml"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--steps", type=int, default=600)
    parser.add_argument("--out", default="sinr.png")
    args = parser.parse_args()

    sim = swarmtrack.Simulation(swarmtrack.load_scenario(args.scenario), seed=args.seed)
    threshold_db = 10 * np.log10(sim.scenario._config.sinr_threshold)
    interactive = matplotlib.get_backend().lower() != "agg"
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.axhline(threshold_db, color="k", ls="--", lw=0.8, label="threshold")
    (mean_line,) = ax.plot([], [], label="mean SINR")
    (low_line,) = ax.plot([], [], label="10th percentile")
    ax.set_xlabel("time, s")
    ax.set_ylabel("SINR, dB")
    ax.legend(loc="lower right")
    t, mean_db, low_db = [], [], []
    while sim.step_index < args.steps and sim.step():
        sinr = np.asarray(sim.sinr)  # a view: read before the next step
        live = sinr[sinr > 0]
        if live.size:
            t.append(sim.step_index * sim.scenario.step_duration)
            db = 10 * np.log10(live)
            mean_db.append(db.mean())
            low_db.append(np.percentile(db, 10))
        if interactive and sim.step_index % sim.scenario.subslots == 0:
            mean_line.set_data(t, mean_db)
            low_line.set_data(t, low_db)
            ax.relim()
            ax.autoscale_view()
            plt.pause(0.001)
    mean_line.set_data(t, mean_db)
    low_line.set_data(t, low_db)
    ax.relim()
    ax.autoscale_view()
    fig.savefig(args.out, dpi=80)
    print(f"{sim.step_index} steps, mean SINR {np.mean(mean_db):.2f} dB; wrote {args.out}")


if __name__ == "__main__":
    main()
