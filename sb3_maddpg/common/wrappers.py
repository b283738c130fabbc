"""Env wrappers the training puts around its envs."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

SEED_STATE = "episode_seeds_state"  # the attribute a VecEnv's get_attr reads the seed streams by


class EpisodeSeeds(gym.Wrapper):
    """Draws every episode's SUMO seed itself, as the traffic env does, so that a checkpoint can save the seed stream.

    ``reset(seed=s)`` seeds the stream with ``s`` and plays seed ``s``; a reset without a seed plays
    the next seed of the stream. After :meth:`restore_episode_seeds`, the next reset without a seed
    replays the saved episode from its start, and later episodes continue the saved stream.

    :param env: the joint traffic env (or a wrapper of it)
    :param sumo_seed: the env's fixed SUMO seed, if it has one: episodes reset without a seed keep it
    """

    def __init__(self, env: gym.Env, sumo_seed: int | None = None) -> None:
        super().__init__(env)
        self.sumo_seed = sumo_seed
        self._rng = np.random.default_rng(sumo_seed)
        self._episode_seed: int | None = None
        self._replay = False

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        elif self._replay:
            seed = self._episode_seed
        elif self.sumo_seed is None:
            seed = int(self._rng.integers(2**31 - 1))
        self._replay = False
        self._episode_seed = seed
        return self.env.reset(seed=seed, options=options)

    @property
    def episode_seeds_state(self) -> dict[str, Any]:
        """The running episode's seed and the stream's state."""
        return {"episode_seed": self._episode_seed, "rng": self._rng.bit_generator.state}

    def restore_episode_seeds(self, state: dict[str, Any]) -> None:
        """Replay the saved episode at the next reset, then continue the saved stream.

        :param state: an :attr:`episode_seeds_state`
        """
        self._episode_seed = state["episode_seed"]
        self._rng.bit_generator.state = state["rng"]
        self._replay = True
