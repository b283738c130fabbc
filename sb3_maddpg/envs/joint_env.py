"""JointTrafficEnv: the centralized gymnasium view of a TrafficSignalEnv, and ``make_env``."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import preset_settings, read_sumocfg
from sb3_maddpg.envs.traffic_env import DELTA_TIME, TrafficSignalEnv, episode_decisions_in, episode_window


class JointTrafficEnv(gym.Env):
    """All intersections as one gymnasium env: what MADDPG and the SB3 baselines train on.

    The observation is every agent's observation concatenated in agent order (a Box), the action
    one green-phase index per agent (MultiDiscrete), the reward the team sum; ``info`` holds the
    per-agent rewards as ``info["agent_rewards"]`` (agent order), the simulation time
    (``sim_time``), the episode's teleports so far (``teleports``) and, when the episode was cut off,
    ``gridlock`` or ``sim_error`` (see :class:`TrafficSignalEnv`'s ``gridlock_cutoff`` and
    ``on_sim_error``). ``agent_layout`` tells which slice of the observation and how many phases
    belong to each agent.

    :param parallel_env: the per-intersection env to wrap
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 4}  # a frame per decision, 4 decisions a second

    def __init__(self, parallel_env: TrafficSignalEnv) -> None:
        self.parallel_env = parallel_env
        agents = parallel_env.possible_agents
        obs_spaces = [parallel_env.observation_space(a) for a in agents]
        self.agent_layout = AgentLayout.from_sizes(
            agents,
            [s.shape[0] for s in obs_spaces],
            [parallel_env.action_space(a).n for a in agents],
            parallel_env.neighbours,
            parallel_env.neighbour_slots,
        )
        self.observation_space = gym.spaces.Box(
            np.concatenate([s.low for s in obs_spaces]), np.concatenate([s.high for s in obs_spaces]), dtype=np.float32
        )
        self.action_space = gym.spaces.MultiDiscrete(list(self.agent_layout.n_actions))
        self.render_mode = parallel_env.render_mode

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        obs = self.parallel_env.reset_joint(seed=seed, options=options)
        return obs, {"sim_time": self.parallel_env.sim_time}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        obs, agent_rewards, done, step_info = self.parallel_env.step_joint(action)
        return obs, float(agent_rewards.sum()), False, done, {"agent_rewards": agent_rewards, **step_info}

    def render(self) -> np.ndarray | None:
        """The network's current frame (``render_mode="rgb_array"``); see :meth:`TrafficSignalEnv.render`."""
        return self.parallel_env.render()

    @property
    def sim_errors(self) -> int:
        """SUMO failures that ended an episode and were restarted (``on_sim_error="restart"``), over the env's lifetime."""
        return self.parallel_env.sim_errors

    def close(self) -> None:
        self.parallel_env.close()


def make_parallel_env(
    scenario: str | Network | None = None,
    *,
    net_file: str | Path | None = None,
    route_file: str | Path | list[str | Path] | None = None,
    sumocfg: str | Path | None = None,
    tls_ids: str | list[str] | None = None,
    preset: str | None = None,
    **kwargs: Any,
) -> TrafficSignalEnv:
    """Build the per-intersection PettingZoo env of a catalogue scenario or of your own files.

    :param scenario: a catalogue name (``sb3-maddpg scenarios`` lists them) or a
        :class:`~sb3_maddpg.envs.network.Network`; None with your files
    :param net_file: your network, instead of a scenario
    :param route_file: your demand, with ``net_file``; with a scenario or ``sumocfg``, other demand
        for it (the scenario's preset, window and detection range are kept)
    :param sumocfg: your .sumocfg, instead of net_file/route_file
    :param tls_ids: only these traffic lights are agents; the others run their own programs (default: all)
    :param preset: ``"paper"`` (1 s decisions, 4 s yellow) or ``"resco"`` (10 s / 3 s); default: the
        scenario's own, or ``"paper"`` for your files
    :param kwargs: further TrafficSignalEnv arguments; they override the scenario and preset
    """
    network = Network.of(scenario, net_file=net_file, route_file=route_file, sumocfg=sumocfg, tls_ids=tls_ids)
    return TrafficSignalEnv(**_env_arguments(network, preset, kwargs))


def _env_arguments(network: Network, preset: str | None, kwargs: Mapping[str, Any]) -> dict[str, Any]:
    """TrafficSignalEnv's arguments for a network: its scenario's settings under the preset (your files:
    the preset's), its files, then ``kwargs``."""
    if network.entry is not None:
        base = network.entry.env_kwargs(preset)
    else:
        base = {**preset_settings(preset or "paper"), "name": network.label}
    return {**base, **network.env_kwargs(), **kwargs}


def episode_decisions(scenario: str | Network | None = None, *, preset: str | None = None, **kwargs: Any) -> int:
    """The decisions in one full episode of the env that :func:`make_parallel_env` builds from these
    arguments: (end - begin) / delta_time, rounded up (a gridlocked episode ends sooner). What a
    budget given in episodes (``[30, episode]``) counts; no simulation starts.

    :param scenario: a catalogue name or a :class:`~sb3_maddpg.envs.network.Network`; None with your files
    :param preset: the preset (default: the scenario's own, or ``"paper"`` for your files)
    :param kwargs: ``net_file``, ``route_file``, ``sumocfg``, ``tls_ids`` and TrafficSignalEnv arguments
    """
    files = {key: kwargs.pop(key, None) for key in ("net_file", "route_file", "sumocfg", "tls_ids")}
    arguments = _env_arguments(Network.of(scenario, **files), preset, kwargs)
    in_config = (None, None)
    if arguments.get("sumocfg") is not None:
        in_config = read_sumocfg(Path(arguments["sumocfg"]))[2:]
    begin, end = episode_window(arguments.get("begin"), arguments.get("end"), *in_config)
    return episode_decisions_in(begin, end, arguments.get("delta_time", DELTA_TIME))


def make_env(scenario: str | Network | None = None, **kwargs: Any) -> JointTrafficEnv:
    """Build the centralized gymnasium env of a scenario (see :func:`make_parallel_env` for the arguments).

    :param scenario: a catalogue name or a :class:`~sb3_maddpg.envs.network.Network`; None with
        ``net_file``/``route_file`` or ``sumocfg``
    :param kwargs: ``net_file``, ``route_file``, ``sumocfg``, ``tls_ids``, ``preset`` and TrafficSignalEnv arguments
    """
    return JointTrafficEnv(make_parallel_env(scenario, **kwargs))
