"""Multi-Agent Deep Deterministic Policy Gradient (MADDPG) for discrete per-agent actions."""

from __future__ import annotations

import dataclasses
import io
import pathlib
import zipfile
from collections.abc import Mapping
from typing import Any, ClassVar, Literal, TypeVar

import numpy as np
import torch as th
import torch.nn.functional as F
from gymnasium import spaces
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.noise import ActionNoise
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, Schedule
from stable_baselines3.common.utils import LinearSchedule, get_parameters_by_name

from sb3_maddpg.common.agent_layout import AgentLayout, get_agent_layout
from sb3_maddpg.common.buffers import MultiAgentReplayBuffer, MultiAgentReplayBufferSamples
from sb3_maddpg.common.memory import reuse_freed_memory
from sb3_maddpg.common.torch_layers import clip_grad_norm_per_network, soft_update
from sb3_maddpg.maddpg.critic_inputs import critic_input_class
from sb3_maddpg.maddpg.model_file import check_saved_spaces, incomplete_model, saved_data
from sb3_maddpg.maddpg.objectives import ACTOR_OBJECTIVES, CRITIC_LOSSES, LOGIT_REGULARIZATION, OTHER_ACTIONS, logit_penalty
from sb3_maddpg.maddpg.policies import MADDPGPolicy, MlpPolicy
from sb3_maddpg.maddpg.settings import ActorUpdate, CriticUpdate, Exploration, settings_of, upgrade_flat_settings

SelfMADDPG = TypeVar("SelfMADDPG", bound="MADDPG")


# train_freq="auto": a gradient step trains every agent's critic and actor on a batch, so its cost grows with
# the agents; one step per LIGHTS_PER_STEP agents' worth of decisions keeps the learner's work per decision
# about constant, and at least one step every MAX_AUTO_TRAIN_FREQ decisions (fewer was not measured).
LIGHTS_PER_STEP, MAX_AUTO_TRAIN_FREQ = 2, 4


def auto_train_freq(n_agents: int) -> int:
    """The decisions between gradient steps that ``train_freq="auto"`` takes for ``n_agents`` agents:
    1 for 1-2 agents, 2 for 3-4, 3 for 5-6, 4 from 7 on.

    :param n_agents: the agents (traffic lights) the model controls
    """
    return min(MAX_AUTO_TRAIN_FREQ, -(-n_agents // LIGHTS_PER_STEP))


class MADDPG(OffPolicyAlgorithm):
    """Multi-Agent DDPG with policy ensembles (Lowe et al. 2017; Li, Xu and Zhang, Algorithm 1 and eq. (5)-(7)).

    One actor per agent reads only the agent's observation slice (decentralized execution); one
    centralized critic per agent reads the joint observation and every agent's one-hot action.
    Discrete actions are trained with the straight-through Gumbel-softmax estimator (or, with
    ``actor_update=dict(gradient="expected")``, the exact gradient over every phase); rollouts sample
    each agent's softmax policy plus the paper's Gaussian noise layer (see ``MADDPGPolicy.explore``);
    critic targets use the target actors' greedy actions. All agents are updated at once by stacked
    networks: no Python loop over agents.

    Policy ensembles (eq. (7)): with ``n_sub_policies`` K > 1 every agent has K sub-policies and runs
    one, drawn uniformly, per episode (per env). The replay buffer tags each transition with the
    sub-policy every agent ran, which makes it the union of the ensemble buffers D_i^k. A minibatch is
    drawn from the union; sub-policy k of agent i is trained on the samples of D_i^k in it, i.e. its
    loss is ``(1/B) sum_j 1[k_ij = k] (-Q_i)``, an unbiased estimate of eq. (7) including its 1/K
    factor (each D_i^k holds a 1/K share of the data). Each agent keeps one critic Q_i shared by its
    sub-policies (Q^{mu_i} in eq. (7)); target actions use the sub-policies that ran in the episode.

    Defaults are the paper's Table 1. The environment must follow the joint-env contract: a flat Box
    observation, a MultiDiscrete action (one entry per agent), ``info["agent_rewards"]`` and an
    ``agent_layout`` (see :mod:`sb3_maddpg.common.agent_layout`). What the critics read and output
    (``critic_input``, ``share_critic``, ``own_action_head``) are ``policy_kwargs``, see
    :class:`~sb3_maddpg.maddpg.policies.MADDPGPolicy`.

    ``learn()`` sets glibc's mmap and trim thresholds for the whole process, so that the updates' large
    temporaries keep their pages (:mod:`sb3_maddpg.common.memory`; ``SB3_MADDPG_KEEP_ALLOCATOR=1`` leaves
    the allocator alone).

    :param policy: the policy model ("MlpPolicy" or a policy class); ``MADDPG(env)`` also works
    :param env: the joint environment (a gym env, a VecEnv or a registered env id)
    :param learning_rate: learning rate of actors and critics (Table 1: 1e-3 both); can be a schedule
    :param buffer_size: replay buffer size M
    :param learning_starts: steps of uniformly random joint actions before learning starts
        (the default collects about two minibatches first)
    :param batch_size: minibatch size B
    :param tau: soft update coefficient of the target networks
    :param gamma: discount factor
    :param train_freq: update the model every ``train_freq`` steps (Table 1: every step), or ``(n, "episode")``,
        or ``"auto"``: every :func:`auto_train_freq` steps, from the number of agents (a step counts every
        env of a VecEnv: with ``n_envs`` simulations, one update per ``train_freq`` x ``n_envs`` decisions)
    :param gradient_steps: gradient steps per update (-1: as many as env steps collected)
    :param n_sub_policies: K, the sub-policies per agent (1: plain MADDPG)
    :param max_grad_norm: per-agent gradient-norm clipping value g_v (``None``: no clipping)
    :param exploration: how rollouts explore: an :class:`~sb3_maddpg.maddpg.settings.Exploration` or a
        dict of its fields (``rollout_actions``, ``noise_std``, ``fraction``, ``initial_eps``, ``final_eps``)
    :param actor_update: what the actors ascend: an :class:`~sb3_maddpg.maddpg.settings.ActorUpdate` or a
        dict of its fields (``gradient``, ``other_actions``, ``delay``)
    :param critic_update: what the critics fit: a :class:`~sb3_maddpg.maddpg.settings.CriticUpdate` or a
        dict of its fields (``loss``, ``reward_scale``, ``shared_reward``)
    :param replay_buffer_class: a :class:`~sb3_maddpg.common.buffers.MultiAgentReplayBuffer` subclass
    :param replay_buffer_kwargs: keyword arguments of the replay buffer
    :param policy_kwargs: keyword arguments of the policy (``net_arch``, ``activation_fn``, ``share_actor``,
        ``share_critic``, ``critic_input``, ``own_action_head``, ``optimizer_kwargs``), see
        :class:`~sb3_maddpg.maddpg.policies.MADDPGPolicy`
    :param stats_window_size: episodes averaged in the rollout logs
    :param tensorboard_log: the log location for TensorBoard (None: no logging)
    :param verbose: 0 none, 1 info, 2 debug
    :param seed: seed of the pseudo random generators
    :param device: device of the networks ("auto": cuda if available)
    :param _init_setup_model: whether to build the networks on creation
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": MlpPolicy}
    accepts_auto_train_freq: ClassVar[bool] = True  # train_freq="auto" (the config check reads this)
    policy: MADDPGPolicy
    replay_buffer: MultiAgentReplayBuffer

    def __init__(
        self,
        policy: str | type[MADDPGPolicy] | GymEnv = "MlpPolicy",
        env: GymEnv | str | None = None,
        learning_rate: float | Schedule = 1e-3,
        buffer_size: int = 100_000,
        learning_starts: int = 1000,
        batch_size: int = 512,
        tau: float = 0.01,
        gamma: float = 0.95,
        train_freq: int | tuple[int, str] | Literal["auto"] = 1,
        gradient_steps: int = 1,
        n_sub_policies: int = 1,
        max_grad_norm: float | None = 1.0,
        exploration: Exploration | Mapping[str, Any] | None = None,
        actor_update: ActorUpdate | Mapping[str, Any] | None = None,
        critic_update: CriticUpdate | Mapping[str, Any] | None = None,
        replay_buffer_class: type[MultiAgentReplayBuffer] | None = None,
        replay_buffer_kwargs: dict[str, Any] | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "auto",
        _init_setup_model: bool = True,
    ) -> None:
        if env is None and not self._is_policy(policy):  # MADDPG(env)
            policy, env = "MlpPolicy", policy
        if env is None and _init_setup_model:
            raise ValueError("MADDPG needs an environment: MADDPG(env) or MADDPG('MlpPolicy', env)")
        if not isinstance(n_sub_policies, int) or n_sub_policies < 1:
            raise ValueError(f"n_sub_policies must be an integer >= 1, got {n_sub_policies!r}")
        self.exploration = settings_of(Exploration, exploration)
        self.actor_update = settings_of(ActorUpdate, actor_update)
        self.critic_update = settings_of(CriticUpdate, critic_update)
        super().__init__(
            policy,  # type: ignore[arg-type]
            env,  # type: ignore[arg-type]
            learning_rate,
            buffer_size,
            learning_starts,
            batch_size,
            tau,
            gamma,
            train_freq,
            gradient_steps,
            action_noise=None,
            replay_buffer_class=replay_buffer_class,
            replay_buffer_kwargs=dict(replay_buffer_kwargs or {}),
            policy_kwargs=dict(policy_kwargs or {}),
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            device=device,
            support_multi_env=True,
            seed=seed,
            sde_support=False,
        )
        self.n_sub_policies = n_sub_policies
        self.max_grad_norm = max_grad_norm
        self.exploration_rate = self.exploration.initial_eps
        self.agent_layout: AgentLayout | None = self._check_env(self.env) if self.env is not None else None
        # The sub-policy every agent runs in every env's current episode, [n_envs, n_agents]
        self._sub_policies: np.ndarray | None = None
        if _init_setup_model:
            self._setup_model()

    @classmethod
    def _is_policy(cls, policy: Any) -> bool:
        return (isinstance(policy, str) and policy in cls.policy_aliases) or (
            isinstance(policy, type) and issubclass(policy, BasePolicy)
        )

    @staticmethod
    def _check_env(env: Any) -> AgentLayout:
        if not isinstance(env.action_space, spaces.MultiDiscrete):
            raise ValueError(
                f"MADDPG needs a MultiDiscrete action space (one discrete action, e.g. a phase, per agent), got "
                f"{env.action_space}: wrap the env so that each agent picks one of its discrete actions"
            )
        layout = get_agent_layout(env)
        layout.check_spaces(env.observation_space, env.action_space)
        return layout

    def _setup_model(self) -> None:
        upgrade_flat_settings(self.__dict__)  # a model saved by 0.1.0, or load()'s keyword arguments
        if self.env is not None:
            self.agent_layout = self._env_layout()
        if self.replay_buffer_class is None:
            self.replay_buffer_class = MultiAgentReplayBuffer
        elif not issubclass(self.replay_buffer_class, MultiAgentReplayBuffer):
            raise ValueError(f"replay_buffer_class must subclass MultiAgentReplayBuffer, got {self.replay_buffer_class}")
        self.replay_buffer_kwargs.setdefault("shared_reward", self.critic_update.shared_reward)
        self.policy_kwargs.update(agent_layout=self.agent_layout, n_sub_policies=self.n_sub_policies)
        super()._setup_model()
        self.exploration_schedule = LinearSchedule(
            self.exploration.initial_eps, self.exploration.final_eps, self.exploration.fraction
        )
        self._create_aliases()
        self.actor_batch_norm_stats = get_parameters_by_name(self.actor, ["running_"])
        self.actor_batch_norm_stats_target = get_parameters_by_name(self.actor_target, ["running_"])
        # Each update reads these lists several times; walking the modules for them took a tenth of a small update.
        nets = (self.actor, self.critic, self.actor_target, self.critic_target)
        self._parameters: dict[th.nn.Module, list[th.Tensor]] = {net: list(net.parameters()) for net in nets}

    def _convert_train_freq(self) -> None:
        if self.train_freq == "auto":
            if self.agent_layout is None:
                raise ValueError("train_freq='auto' counts the env's agents: give MADDPG an env")
            self.train_freq = auto_train_freq(self.agent_layout.n_agents)  # type: ignore[assignment]
        super()._convert_train_freq()

    def _env_layout(self) -> AgentLayout:
        """The env's agent layout, checked against a loaded model's (whose critics may read its saved neighbours)."""
        env_layout = self._check_env(self.env)
        saved = self.agent_layout
        if saved is not None and env_layout != saved:
            raise ValueError(
                f"the model's agents {saved} do not match the env's {env_layout}: "
                "use the env (network) the model was trained on"
            )
        if saved is None or saved.neighbours is None:
            return env_layout
        # Neighbourhood critics were trained on the saved neighbours (and slots): they must stay.
        inputs = critic_input_class(
            self.policy_kwargs.get("critic_input", "joint"), self.policy_kwargs.get("share_critic", False)
        )
        if inputs.reads_neighbours and env_layout.neighbours not in (None, saved.neighbours):
            raise ValueError(
                f"the model's critics read the neighbours {saved.neighbours}, the env lists {env_layout.neighbours}: "
                "use the env (network and SUMO version) the model was trained on"
            )
        return dataclasses.replace(env_layout, neighbours=saved.neighbours, neighbour_slots=saved.neighbour_slots)

    def _create_aliases(self) -> None:
        self.actor = self.policy.actor
        self.actor_target = self.policy.actor_target
        self.critic = self.policy.critic
        self.critic_target = self.policy.critic_target

    def get_sub_policies(self) -> np.ndarray | None:
        """The sub-policy every agent runs in every env's current episode, ``[n_envs, n_agents]`` (a copy);
        None before training started (no episode runs)."""
        return None if self._sub_policies is None else self._sub_policies.copy()

    def set_sub_policies(self, indices: np.ndarray | None) -> None:
        """Set the sub-policy every agent runs in every env's current episode (e.g. a checkpoint's, when training resumes).

        :param indices: ``[n_envs, n_agents]`` sub-policy indices in ``[0, n_sub_policies)``; None: every
            agent draws new ones when next needed (at the next training start or rollout step)
        """
        if indices is None:
            self._sub_policies = None
            return
        indices = np.asarray(indices)
        assert self.agent_layout is not None
        shape = (self.n_envs, self.agent_layout.n_agents)
        if indices.shape != shape or not np.issubdtype(indices.dtype, np.integer):
            raise ValueError(
                f"sub-policies must be integers of shape {shape} (envs, agents), got {indices.dtype} of {indices.shape}"
            )
        if ((indices < 0) | (indices >= self.n_sub_policies)).any():
            raise ValueError(f"sub-policies must be in [0, {self.n_sub_policies}), got {indices.tolist()}")
        self._sub_policies = indices.copy()

    def _draw_sub_policies(self, n_envs: int) -> np.ndarray:
        assert self.agent_layout is not None
        return np.random.randint(self.n_sub_policies, size=(n_envs, self.agent_layout.n_agents))

    def _setup_learn(
        self,
        total_timesteps: int,
        callback: MaybeCallback = None,
        reset_num_timesteps: bool = True,
        tb_log_name: str = "run",
        progress_bar: bool = False,
    ) -> tuple[int, Any]:
        reuse_freed_memory()  # the updates' large temporaries keep their pages (sb3_maddpg.common.memory)
        new_episodes = reset_num_timesteps or self._last_obs is None
        result = super()._setup_learn(total_timesteps, callback, reset_num_timesteps, tb_log_name, progress_bar)
        if new_episodes or self._sub_policies is None or len(self._sub_policies) != self.n_envs:
            self._sub_policies = self._draw_sub_policies(self.n_envs)
        return result

    def _sample_action(
        self, learning_starts: int, action_noise: ActionNoise | None = None, n_envs: int = 1
    ) -> tuple[np.ndarray, np.ndarray]:
        """The joint actions to execute, twice: SB3's executed and buffer actions (MADDPG stores what it executes)."""
        if self._sub_policies is None:  # set_sub_policies(None) during training
            self._sub_policies = self._draw_sub_policies(n_envs)
        assert self._last_obs is not None
        if self.num_timesteps < learning_starts:
            action = np.array([self.action_space.sample() for _ in range(n_envs)])
        else:
            obs = th.as_tensor(self._last_obs, device=self.device)  # type: ignore[arg-type]
            sub_policies = th.as_tensor(self._sub_policies, device=self.device)
            sample = self.exploration.rollout_actions == "sample"
            action = self.policy.explore(obs, sub_policies, self.exploration.noise_std, sample).cpu().numpy()
            if self.exploration_rate > 0:  # no draws otherwise: runs without it stay as they were
                assert self.agent_layout is not None
                n_actions = np.array(self.agent_layout.n_actions)
                random = (np.random.random_sample(action.shape) * n_actions).astype(action.dtype)
                action = np.where(np.random.random_sample(action.shape) < self.exploration_rate, random, action)
        return action, action

    def _on_step(self) -> None:
        """Update the random-action probability after every rollout step (as SB3's DQN)."""
        self.exploration_rate = self.exploration_schedule(self._current_progress_remaining)
        self.logger.record("rollout/exploration_rate", self.exploration_rate)

    def _store_transition(
        self,
        replay_buffer: ReplayBuffer,
        buffer_action: np.ndarray,
        new_obs: np.ndarray | dict[str, np.ndarray],
        reward: np.ndarray,
        dones: np.ndarray,
        infos: list[dict[str, Any]],
    ) -> None:
        """Store the step (SB3's), tagged with the sub-policy every agent ran; each new episode draws new sub-policies."""
        assert isinstance(replay_buffer, MultiAgentReplayBuffer) and self._sub_policies is not None
        super()._store_transition(replay_buffer, buffer_action, new_obs, reward, dones, infos)
        replay_buffer.tag_sub_policies(self._sub_policies)
        done = np.flatnonzero(dones)
        if len(done) > 0:  # a new episode starts: each agent draws a sub-policy for it
            self._sub_policies[done] = self._draw_sub_policies(len(done))

    def train(self, gradient_steps: int, batch_size: int = 512) -> None:
        self.policy.set_training_mode(True)
        self._update_learning_rate([self.actor.optimizer, self.critic.optimizer])
        critic_losses, actor_losses = [], []
        for _ in range(gradient_steps):
            self._n_updates += 1
            data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)
            critic_loss, actor_loss = self._update(data)  # type: ignore[arg-type]
            critic_losses.append(critic_loss)
            if actor_loss is not None:
                actor_losses.append(actor_loss)
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/critic_loss", float(np.mean(critic_losses)))
        if actor_losses:
            self.logger.record("train/actor_loss", float(np.mean(actor_losses)))

    def _update(self, data: MultiAgentReplayBufferSamples) -> tuple[float, float | None]:
        """Gradient step ``_n_updates`` of all critics (eq. (6)) and, every ``actor_update.delay`` steps, of all actors
        (eq. (5), (7)) followed by the soft target update; returns the critics' and the actors' loss (None: no actor step)."""
        critic_loss = self._update_critics(data)
        if self._n_updates % self.actor_update.delay != 0:  # TD3's policy delay
            return critic_loss, None
        actor_loss = self._update_actors(data)
        self._update_targets()
        return critic_loss, actor_loss

    def _update_critics(self, data: MultiAgentReplayBufferSamples) -> float:
        """One gradient step of all critics on their TD errors (eq. (6)); returns the loss."""
        # Critics: y_i = r_c r_i + gamma Q'_i(x', mu'_1(o'_1), ..., mu'_N(o'_N))  (eq. (6))
        with th.no_grad():
            next_actions = self.actor_target(data.next_observations, data.sub_policies).argmax(dim=-1).T
            next_q = self.critic_target(data.next_observations, self.critic.one_hot(next_actions))
            target_q = self.critic_update.reward_scale * data.rewards.T + self.gamma * (1 - data.dones.T) * next_q
        q = self.critic(data.observations, self.critic.one_hot(data.actions))
        per_agent = CRITIC_LOSSES[self.critic_update.loss](q, target_q, reduction="none").mean(dim=1)
        # separate critics: the sum gives each its own loss; a shared critic averages over agents
        critic_loss = per_agent.mean() if self.critic.shared else per_agent.sum()
        self._step(self.critic, critic_loss)
        return critic_loss.item()

    def _update_actors(self, data: MultiAgentReplayBufferSamples) -> float:
        """One gradient step of all actors on their critics (eq. (5), (7)); returns the loss."""
        # Actors: ascend Q_i(x, a_1, ..., mu_i(o_i), ..., a_N)  (eq. (5), (7)), each agent's own action replaced
        logits = self.actor(data.observations, data.sub_policies)
        played = OTHER_ACTIONS[self.actor_update.other_actions](data, logits)
        buffer_own = F.one_hot(played.T, logits.shape[-1]).float()
        objective = ACTOR_OBJECTIVES[self.actor_update.gradient]
        q = objective(self.critic, data.observations, self.critic.one_hot(played), buffer_own, logits)
        actor_loss = (-q.mean(dim=1) + LOGIT_REGULARIZATION * logit_penalty(logits)).sum()
        self._step(self.actor, actor_loss)
        return actor_loss.item()

    def _update_targets(self) -> None:
        """The soft update of the target critics and actors."""
        parameters = self._parameters
        soft_update(parameters[self.critic], parameters[self.critic_target], self.tau)
        soft_update(parameters[self.actor], parameters[self.actor_target], self.tau)
        soft_update(self.actor_batch_norm_stats, self.actor_batch_norm_stats_target, 1.0)

    def _step(self, net: th.nn.Module, loss: th.Tensor) -> None:
        net.optimizer.zero_grad()
        loss.backward()
        if self.max_grad_norm is not None:
            clip_grad_norm_per_network(self._parameters[net], self.max_grad_norm)
        net.optimizer.step()

    def learn(
        self: SelfMADDPG,
        total_timesteps: int,
        callback: MaybeCallback = None,
        log_interval: int = 4,
        tb_log_name: str = "MADDPG",
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> SelfMADDPG:
        return super().learn(total_timesteps, callback, log_interval, tb_log_name, reset_num_timesteps, progress_bar)

    @classmethod
    def load(  # type: ignore[override]
        cls: type[SelfMADDPG],
        path: str | pathlib.Path | io.BufferedIOBase,
        env: GymEnv | None = None,
        device: th.device | str = "auto",
        custom_objects: dict[str, Any] | None = None,
        print_system_info: bool = False,
        force_reset: bool = True,
        **kwargs: Any,
    ) -> SelfMADDPG:
        """Load a model saved by :meth:`save` (also by sb3-maddpg 0.1.0); see SB3's ``BaseAlgorithm.load``.

        A file that is no model, or an env other than the model's, is a one-line ValueError.

        :param path: the saved zip file (or file-like)
        :param env: the env to run the model on; it must have the agents the model was trained on
        :param device: device of the networks
        :param custom_objects: objects to replace when unpickling
        :param print_system_info: print the saved and current system info
        :param force_reset: reset the env before training
        :param kwargs: attributes to change on the loaded model; a dict for a settings group
            (``exploration=dict(noise_std=0.1)``) changes those fields of the saved group, the others stay
        """
        data = saved_data(path, custom_objects)
        if env is not None:
            check_saved_spaces(data, env, path)
        for group in (Exploration, ActorUpdate, CriticUpdate):
            saved, given = data.get(group.group), kwargs.get(group.group)
            if isinstance(saved, group) and isinstance(given, Mapping):
                settings_of(group, given)  # its keys and values checked: a one-line error names a wrong one
                kwargs[group.group] = dataclasses.replace(saved, **given)
        try:
            return super().load(path, env, device, custom_objects, print_system_info, force_reset, **kwargs)
        except (KeyError, AssertionError, zipfile.BadZipFile, EOFError) as e:
            raise incomplete_model(path, e) from e

    def _excluded_save_params(self) -> list[str]:
        excluded = [
            "actor",
            "critic",
            "actor_target",
            "critic_target",
            "actor_batch_norm_stats",
            "actor_batch_norm_stats_target",
            "_parameters",
        ]
        return [*super()._excluded_save_params(), *excluded]

    def _get_torch_save_params(self) -> tuple[list[str], list[str]]:
        return ["policy", "actor.optimizer", "critic.optimizer"], []
