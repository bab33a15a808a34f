"""A custom power rule, written in Python, against the paper's jamfg over 20 seeds.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/custom_power.py [--seeds 20] [--scenario FILE]

The rule ("inverse"): each UAV aims at the SINR threshold over the predicted
mean interference, p = gamma_th * (g_U * P_U + g_J * P_J) / g, with a guess of
the interferers' power; a table (Y, N_c) for the slot, clipped by the engine
to [0, min(p_max, e/dt)].
"""
import argparse
import pathlib

import numpy as np

import swarmtrack

ROOT = pathlib.Path(__file__).resolve().parent.parent


def inverse(slot):
    gamma = 10 ** (3.0 / 10)  # the paper's 3 dB threshold
    guess_uav, guess_jam = 0.05 * max(slot.population - 1, 0), 1.0 * slot.jammers  # W
    interference = slot.mean_gain_uav * guess_uav + slot.mean_gain_jammer * guess_jam + 1e-13
    per_subslot = np.minimum(gamma * interference / np.maximum(slot.link_gain, 1e-30), slot.p_max)
    return np.repeat(per_subslot[:, None], slot.energies.shape[0], axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--scenario", default=str(ROOT / "scenarios" / "paper.yaml"))
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    swarmtrack.register_power_policy("inverse", inverse)
    paper = swarmtrack.load_scenario(args.scenario)
    mine = paper.with_overrides({"power.policy": "inverse", "name": "inverse"})
    frame = swarmtrack.sweep([paper, mine], seeds=range(1, args.seeds + 1), threads=args.threads)
    columns = ["mean_sinr_db", "mean_outage", "mean_interference_dbm", "completion_step"]
    table = frame.groupby("scenario", sort=False)[columns].mean()
    print(f"{args.seeds} seeds per rule, means:")
    print(table.to_string(float_format=lambda v: f"{v:.3f}"))


if __name__ == "__main__":
    main()
