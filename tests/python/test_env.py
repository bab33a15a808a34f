"""The multi-agent environment: the checks of pettingzoo's parallel_api_test,
in the repo (pettingzoo cannot be installed here), and the array form."""
import numpy as np
import pytest

import swarmtrack
from swarmtrack.env import ArrayEnv, ParallelEnv
from conftest import SMALL


def parallel_api_check(env, num_cycles=100):
    """What pettingzoo.test.parallel_api_test asserts, for this env."""
    assert isinstance(env.possible_agents, list) and env.possible_agents
    assert len(set(env.possible_agents)) == len(env.possible_agents)
    obs, infos = env.reset(seed=7)
    assert isinstance(obs, dict) and isinstance(infos, dict)
    assert set(obs) == set(env.agents) == set(infos)
    assert set(env.agents) <= set(env.possible_agents)
    for agent in env.possible_agents:
        assert env.observation_space(agent) is env.observation_space(agent)
        assert env.action_space(agent) is env.action_space(agent)
    for agent in env.agents:
        assert env.observation_space(agent).contains(obs[agent]), agent
    live = set(env.agents)
    for _ in range(num_cycles):
        actions = {agent: env.action_space(agent).sample() for agent in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)
        for result in (obs, rewards, terminations, truncations, infos):
            assert isinstance(result, dict) and set(result) == live
        for agent in live:
            assert env.observation_space(agent).contains(obs[agent]), agent
            assert isinstance(rewards[agent], float) and np.isfinite(rewards[agent])
            assert isinstance(terminations[agent], bool) and isinstance(truncations[agent], bool)
            assert isinstance(infos[agent], dict)
        finished = {a for a in live if terminations[a] or truncations[a]}
        assert set(env.agents) == live - finished  # finished agents leave; none comes back
        assert set(env.agents) <= live
        live = set(env.agents)
        state = env.state()
        assert env.state_space.contains(state)
        assert env.num_agents == len(env.agents) and env.max_num_agents == len(env.possible_agents)
        if not env.agents:
            break
    obs, infos = env.reset(seed=8)
    assert set(obs) == set(env.possible_agents)


def test_parallel_api_conformance():
    env = ParallelEnv(swarmtrack.load_scenario(SMALL, {"time.max_steps": 150}))
    parallel_api_check(env, num_cycles=200)
    assert env.agents == env.possible_agents  # after the final reset


def test_parallel_api_conformance_with_headings():
    scenario = swarmtrack.load_scenario(SMALL, {"time.max_steps": 60, "env.heading": True, "env.neighbours": 20})
    env = ParallelEnv(scenario)
    assert env.action_space("uav_0").shape == (2,)
    assert env.observation_space("uav_0").shape == (10 + 3 * 20,)
    parallel_api_check(env, num_cycles=80)


def test_array_env_matches_the_parallel_env():
    scenario = swarmtrack.load_scenario(SMALL, {"time.max_steps": 40})
    arrays, agents = ArrayEnv(scenario), ParallelEnv(scenario)
    obs_a, _ = arrays.reset(seed=3)
    obs_p, _ = agents.reset(seed=3)
    np.testing.assert_array_equal(obs_a, np.stack([obs_p[a] for a in agents.possible_agents]))
    actions = np.linspace(0.0, scenario.p_max, scenario.uavs)
    cap = np.minimum(scenario.p_max, np.array(arrays.sim.energies) / scenario.step_duration)
    obs_a, rewards, terminated, truncated, _ = arrays.step(actions)
    obs_p, rewards_p, *_ = agents.step({a: [actions[i]] for i, a in enumerate(agents.possible_agents)})
    np.testing.assert_array_equal(rewards, [rewards_p[a] for a in agents.possible_agents])
    np.testing.assert_array_equal(arrays.sim.powers, np.minimum(actions, cap))  # applied as chosen, capped
    with pytest.raises(ValueError, match=r"expected shape \(12, 1\)"):
        arrays.step(np.zeros((12, 3)))
    assert rewards.shape == (12,) and not terminated and not truncated


def test_truncation_at_max_steps():
    env = ArrayEnv(swarmtrack.load_scenario(SMALL, {"time.max_steps": 5}))
    env.reset(seed=1)
    flags = [env.step(np.zeros(12))[2:4] for _ in range(5)]
    assert flags[-1] == (False, True) and all(f == (False, False) for f in flags[:-1])
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(12))
