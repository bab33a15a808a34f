"""The multi-agent environment: a random policy and a hand-written heuristic
against the engine's own jamfg powers, with the rewards each collects.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/env_loop.py [--steps 300] [--seeds 2]

Trains nothing: the point is the loop (swarmtrack.env.ParallelEnv, the
PettingZoo Parallel API; ArrayEnv for the same with stacked arrays).
"""
import argparse
import pathlib

import numpy as np

import swarmtrack
from swarmtrack.env import ArrayEnv, ParallelEnv

ROOT = pathlib.Path(__file__).resolve().parent.parent


def random_policy(env, obs):
    return {agent: env.action_space(agent).sample() for agent in env.agents}


def heuristic(env, obs):
    # Loud when the jamming is strong and the energy lasts, quiet otherwise.
    actions = {}
    for agent, o in obs.items():
        p_max = env.action_space(agent).high[0]
        jamming_dbm, energy = o[7], o[8]
        share = np.clip((jamming_dbm + 90.0) / 40.0, 0.1, 1.0) * min(1.0, energy / 0.2)
        actions[agent] = np.array([share * p_max])
    return actions


def run_parallel(scenario, seed, steps, policy):
    env = ParallelEnv(scenario)
    obs, _ = env.reset(seed=seed)
    total = 0.0
    for _ in range(steps):
        if not env.agents:
            break
        obs, rewards, *_ = env.step(policy(env, obs))
        total += sum(rewards.values())
    return total / len(env.possible_agents)


def run_engine_powers(scenario, seed, steps):
    # The same rewards with the scenario's own power policy (jamfg): step(None).
    env = ArrayEnv(scenario)
    env.reset(seed=seed)
    total = 0.0
    for _ in range(steps):
        if env.sim.done:
            break
        env.sim.step()
        dt = scenario.step_duration
        total += env._rewards(np.asarray(env.sim.powers).copy(), dt).sum()
    return total / scenario.uavs


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", default=str(ROOT / "scenarios" / "paper.yaml"))
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--seeds", type=int, default=2)
    args = parser.parse_args()
    scenario = swarmtrack.load_scenario(args.scenario)
    seeds = range(1, args.seeds + 1)
    results = {
        "random": [run_parallel(scenario, s, args.steps, random_policy) for s in seeds],
        "heuristic": [run_parallel(scenario, s, args.steps, heuristic) for s in seeds],
        scenario.power_policy: [run_engine_powers(scenario, s, args.steps) for s in seeds],
    }
    print(f"reward per UAV over {args.steps} steps, mean of {args.seeds} seeds:")
    for name, values in results.items():
        print(f"  {name:10s} {np.mean(values):9.3f}")


if __name__ == "__main__":
    main()
