"""A multi-agent environment over the engine: every UAV is an agent.

:class:`ParallelEnv` follows the PettingZoo Parallel API (``reset``, ``step``,
``possible_agents``, ``agents``, ``observation_space``, ``action_space``,
``state``); :class:`ArrayEnv` is the same environment with stacked arrays
(N x k), for large swarms. Both step a :class:`swarmtrack.Simulation`: the
agents choose the transmit powers (and, with ``env.heading: true``, a heading
change); the rest (targets, fading, energies, association, and the planner
when ``heading`` is off) is the engine's.

Observation of UAV i (float64, ``10 + 3 K`` values, K = ``env.neighbours``):
  own position (3, m); offset to its target (3, m); measured inter-UAV
  interference and jamming (2, dBm, floored at -150); energy (1, J); last SINR
  (1, dB, clipped to [-50, 50]; -50 when silent); the offsets to its K nearest
  UAVs (3 K, m, nearest first; zeros when N - 1 < K).
Action of UAV i: transmit power in [0, p_max] W; with ``env.heading`` a second
  value, the heading change in [-max_turn, max_turn] rad: the UAV flies
  min(L, distance) towards its target turned by that angle about the vertical
  (the planner and the safety layer are then bypassed).
Reward of UAV i per step:
  ``reward_sinr * [SINR_i >= threshold and p_i > 0]
  - reward_energy * p_i dt / energy_max - reward_distance * d_i / d_max``,
  with d_i the distance to its target after the step; weights in the
  scenario's ``env`` section.
Termination: every UAV within d_max of its target (the run completes);
truncation: max_steps reached first. The episode ends for all agents at once.
"""

__all__ = ["ArrayEnv", "ParallelEnv"]
import numpy as np

from .scenario import Scenario, load_scenario
from .simulation import Simulation
from .spaces import Box

_FLOOR_DBM = -150.0


def _dbm(watts):
    with np.errstate(divide="ignore"):
        return np.maximum(10.0 * np.log10(np.maximum(watts, 0.0) * 1e3), _FLOOR_DBM)


class ArrayEnv:
    """The environment on stacked arrays: ``reset(seed) -> (obs, info)`` with
    obs (N, 10 + 3K); ``step(actions) -> (obs, rewards, terminated, truncated,
    info)`` with actions (N,) or (N, 1) powers ((N, 2) with ``env.heading``),
    rewards (N,) and one terminated / truncated flag for the swarm."""

    def __init__(self, scenario, seed=None, variants=None):
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        cfg = self.scenario._config
        self.config = cfg.env
        self.n = self.scenario.uavs
        self.k = int(self.config["neighbours"])
        self.heading = bool(self.config["heading"])
        self.observation_size = 10 + 3 * self.k
        self.action_size = 2 if self.heading else 1
        self.p_max = self.scenario.p_max
        self._seed = self.scenario.seed if seed is None else int(seed)
        self._variants = variants
        self._d_max = cfg.d_max
        self._step_length = cfg.step_length
        self._energy_max = cfg.energy_max
        self._threshold = cfg.sinr_threshold
        self.sim = None
        self._episodes = 0

    def action_bounds(self):
        """(low, high) of one agent's action."""
        if self.heading:
            turn = self.config["max_turn"]
            return np.array([0.0, -turn]), np.array([self.p_max, turn])
        return np.array([0.0]), np.array([self.p_max])

    def reset(self, seed=None, options=None):
        """A new run; ``seed`` None: the constructor's seed, then +1 per episode."""
        if seed is None:
            seed = self._seed + self._episodes
        self._episodes += 1
        self.sim = Simulation(self.scenario, seed=int(seed), record_trajectories=False, variants=self._variants)
        return self.observations(), {"step": 0, "seed": int(seed)}

    def observations(self):
        """The current observations, (N, 10 + 3K) float64 (a fresh array)."""
        sim = self.sim
        pos = np.asarray(sim.positions)
        goals = np.asarray(sim.targets)[np.asarray(sim.association)]
        obs = np.empty((self.n, self.observation_size))
        obs[:, 0:3] = pos
        obs[:, 3:6] = goals - pos
        obs[:, 6] = _dbm(sim.interference_uav)
        obs[:, 7] = _dbm(sim.jamming)
        obs[:, 8] = sim.energies
        with np.errstate(divide="ignore"):
            sinr_db = np.where(np.asarray(sim.sinr) > 0, 10.0 * np.log10(np.maximum(sim.sinr, 1e-300)), -50.0)
        obs[:, 9] = np.clip(sinr_db, -50.0, 50.0)
        obs[:, 10:] = self._neighbours(pos)
        return obs

    def _neighbours(self, pos):
        out = np.zeros((self.n, 3 * self.k))
        k = min(self.k, self.n - 1)
        if k <= 0:
            return out
        from scipy.spatial import cKDTree

        _, index = cKDTree(pos).query(pos, k=k + 1)
        offsets = pos[index[:, 1:]] - pos[:, None, :]  # (N, k, 3), nearest first (self is column 0)
        out[:, : 3 * k] = offsets.reshape(self.n, 3 * k)
        return out

    def _check(self, actions):
        a = np.asarray(actions, dtype=np.float64)
        if a.ndim == 1 and self.action_size == 1:
            a = a[:, None]
        if a.shape != (self.n, self.action_size):
            raise ValueError(f"actions: expected shape ({self.n}, {self.action_size}), got {np.asarray(actions).shape}")
        return a

    def _moves(self, turn):
        pos = np.asarray(self.sim.positions)
        goal = np.asarray(self.sim.targets)[np.asarray(self.sim.association)]
        delta = goal - pos
        distance = np.linalg.norm(delta, axis=1)
        unit = np.divide(delta, distance[:, None], out=np.zeros_like(delta), where=distance[:, None] > 0)
        c, s = np.cos(turn), np.sin(turn)
        turned = np.stack([c * unit[:, 0] - s * unit[:, 1], s * unit[:, 0] + c * unit[:, 1], unit[:, 2]], axis=1)
        return pos + turned * np.minimum(self._step_length, distance)[:, None]

    def step(self, actions):
        """One engine step with the agents' powers (and headings)."""
        if self.sim is None:
            raise RuntimeError("step() before reset()")
        if self.sim.done:
            raise RuntimeError("step() after the episode ended: call reset()")
        a = self._check(actions)
        dt = self.scenario.step_duration
        powers = np.clip(a[:, 0], 0.0, np.minimum(self.p_max, np.asarray(self.sim.energies) / dt))
        moves = None
        if self.heading:
            turn = self.config["max_turn"]
            moves = self._moves(np.clip(a[:, 1], -turn, turn))
        self.sim.step(powers=powers, moves=moves)
        rewards = self._rewards(powers, dt)
        summary_done = self.sim.done
        completed = summary_done and self._completed()
        info = {"step": self.sim.step_index, "completed": completed}
        return self.observations(), rewards, completed, summary_done and not completed, info

    def _completed(self):
        pos = np.asarray(self.sim.positions)
        goal = np.asarray(self.sim.targets)[np.asarray(self.sim.association)]
        return bool(np.all(np.linalg.norm(goal - pos, axis=1) <= self._d_max))

    def _rewards(self, powers, dt):
        sim = self.sim
        served = (np.asarray(sim.sinr) >= self._threshold) & (np.asarray(sim.powers) > 0)
        pos = np.asarray(sim.positions)
        goal = np.asarray(sim.targets)[np.asarray(sim.association)]
        distance = np.linalg.norm(goal - pos, axis=1)
        cfg = self.config
        return (cfg["reward_sinr"] * served - cfg["reward_energy"] * powers * dt / self._energy_max
                - cfg["reward_distance"] * distance / self._d_max)

    def state(self):
        """The global state: every UAV's position, target and jammer positions, flattened."""
        return np.concatenate([np.ravel(self.sim.positions), np.ravel(self.sim.targets), np.ravel(self.sim.jammers)])


class ParallelEnv:
    """The PettingZoo Parallel API over :class:`ArrayEnv` (agents ``uav_0`` ...)."""

    metadata = {"name": "swarmtrack_v0", "render_modes": []}
    render_mode = None

    def __init__(self, scenario, seed=None, variants=None):
        self._env = ArrayEnv(scenario, seed=seed, variants=variants)
        self.possible_agents = [f"uav_{i}" for i in range(self._env.n)]
        self._index = {agent: i for i, agent in enumerate(self.possible_agents)}
        self.agents = []
        low, high = self._env.action_bounds()
        self._observation_space = Box(-np.inf, np.inf, shape=(self._env.observation_size,), dtype=np.float64)
        self._action_space = Box(low, high, dtype=np.float64)
        self._observation_spaces = {}
        self._action_spaces = {}
        n_state = 3 * (self._env.n + 2 * self._env.scenario.targets)
        self.state_space = Box(-np.inf, np.inf, shape=(n_state,), dtype=np.float64)

    @property
    def num_agents(self):
        """The live agents' count (0 before reset and after the episode)."""
        return len(self.agents)

    @property
    def max_num_agents(self):
        """N, every possible agent."""
        return len(self.possible_agents)

    def observation_space(self, agent):
        """The same Box object for every call with the same agent."""
        if agent not in self._observation_spaces:
            self._observation_spaces[agent] = Box(-np.inf, np.inf, shape=self._observation_space.shape,
                                                  dtype=np.float64)
        return self._observation_spaces[agent]

    def action_space(self, agent):
        """The same Box object for every call with the same agent."""
        if agent not in self._action_spaces:
            self._action_spaces[agent] = Box(self._action_space.low, self._action_space.high, dtype=np.float64)
        return self._action_spaces[agent]

    def reset(self, seed=None, options=None):
        """A new episode: ``(observations, infos)``, dicts by agent (every agent live)."""
        obs, info = self._env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        return self._split(obs), {agent: dict(info) for agent in self.agents}

    def step(self, actions):
        """``actions``: a dict agent -> action for the live agents (a missing one transmits nothing)."""
        stacked = np.zeros((self._env.n, self._env.action_size))
        for agent, action in actions.items():
            stacked[self._index[agent]] = np.asarray(action, dtype=np.float64).reshape(-1)[: self._env.action_size]
        obs, rewards, terminated, truncated, info = self._env.step(stacked)
        live = self.agents
        out = (self._split(obs), {a: float(rewards[self._index[a]]) for a in live},
               {a: bool(terminated) for a in live}, {a: bool(truncated) for a in live},
               {a: dict(info) for a in live})
        if terminated or truncated:
            self.agents = []
        return out

    def _split(self, obs):
        return {agent: obs[self._index[agent]] for agent in self.agents}

    def state(self):
        """The global state (see :meth:`ArrayEnv.state`), shape ``state_space.shape``."""
        return self._env.state()

    def render(self):
        """Nothing to render (``render_mode`` None); the viewer replays run folders."""
        return None

    def close(self):
        """Nothing to release."""
