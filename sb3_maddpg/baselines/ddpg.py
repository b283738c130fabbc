"""DDPG on phase scores: SB3's DDPG with MADDPG's network architecture and a YAML-friendly exploration noise."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3 import DDPG
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.noise import ActionNoise, NormalActionNoise
from stable_baselines3.common.type_aliases import GymEnv, Schedule
from stable_baselines3.td3.policies import TD3Policy


class PhaseDDPG(DDPG):
    """SB3's DDPG for continuous phase scores (one per phase; the argmax is the phase), as the paper's DDPG baseline.

    It differs from :class:`~stable_baselines3.DDPG` only in its defaults: the actor and critic are
    MADDPG's (two hidden layers of 64 with leaky ReLU) and exploration adds Gaussian noise of std
    ``noise_std`` to the scores (rl-zoo's ``noise_std``, as a constructor argument so that the YAML
    files can set it). See :class:`~stable_baselines3.DDPG` for the other parameters.

    :param policy: the policy model ("MlpPolicy" or a TD3Policy class)
    :param env: the environment (for the baseline, the SuperSuit vec env of phase scores)
    :param learning_rate: learning rate of actor and critic; can be a schedule
    :param buffer_size: replay buffer size
    :param learning_starts: steps of uniformly random actions before learning starts
    :param batch_size: minibatch size
    :param tau: soft update coefficient of the target networks
    :param gamma: discount factor
    :param train_freq: update the model every ``train_freq`` steps (or ``(n, "episode")``)
    :param gradient_steps: gradient steps after each rollout (-1: as many as steps collected)
    :param noise_std: std of the Gaussian noise added to every score while training (0: none)
    :param action_noise: an explicit action noise instead of ``noise_std``
    :param replay_buffer_class: replay buffer class
    :param replay_buffer_kwargs: its keyword arguments
    :param optimize_memory_usage: SB3's memory-efficient replay buffer
    :param n_steps: n-step returns
    :param tensorboard_log: TensorBoard log folder
    :param policy_kwargs: policy arguments (default: ``net_arch=[64, 64], activation_fn=nn.LeakyReLU``)
    :param verbose: verbosity
    :param seed: random seed
    :param device: torch device
    :param _init_setup_model: build the networks now
    """

    def __init__(
        self,
        policy: str | type[TD3Policy],
        env: GymEnv | str,
        learning_rate: float | Schedule = 1e-3,
        buffer_size: int = 1_000_000,
        learning_starts: int = 100,
        batch_size: int = 256,
        tau: float = 0.005,
        gamma: float = 0.99,
        train_freq: int | tuple[int, str] = 1,
        gradient_steps: int = 1,
        noise_std: float = 0.1,
        action_noise: ActionNoise | None = None,
        replay_buffer_class: type[ReplayBuffer] | None = None,
        replay_buffer_kwargs: dict[str, Any] | None = None,
        optimize_memory_usage: bool = False,
        n_steps: int = 1,
        tensorboard_log: str | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "auto",
        _init_setup_model: bool = True,
    ) -> None:
        if noise_std < 0:
            raise ValueError(f"noise_std must be >= 0, got {noise_std}")
        self.noise_std = noise_std
        super().__init__(
            policy,
            env,
            learning_rate=learning_rate,
            buffer_size=buffer_size,
            learning_starts=learning_starts,
            batch_size=batch_size,
            tau=tau,
            gamma=gamma,
            train_freq=train_freq,
            gradient_steps=gradient_steps,
            action_noise=action_noise,
            replay_buffer_class=replay_buffer_class,
            replay_buffer_kwargs=replay_buffer_kwargs,
            optimize_memory_usage=optimize_memory_usage,
            n_steps=n_steps,
            tensorboard_log=tensorboard_log,
            policy_kwargs={"net_arch": [64, 64], "activation_fn": th.nn.LeakyReLU} if policy_kwargs is None else policy_kwargs,
            verbose=verbose,
            seed=seed,
            device=device,
            _init_setup_model=_init_setup_model,
        )

    def _setup_model(self) -> None:
        super()._setup_model()
        # The action space is known only now; a loaded model already has its saved noise.
        if self.action_noise is None and self.noise_std > 0:
            shape = self.action_space.shape
            self.action_noise = NormalActionNoise(np.zeros(shape), np.full(shape, self.noise_std))
