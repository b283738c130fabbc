"""Policies for MADDPG: decentralized per-agent actors and centralized critics, stacked across agents."""

from __future__ import annotations

from typing import Any

import torch as th
import torch.nn.functional as F
from gymnasium import spaces
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import PyTorchObs, Schedule
from torch import nn

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.torch_layers import StackedBatchNorm, StackedLinear, stacked_forward, stacked_mlp
from sb3_maddpg.maddpg.critics import MultiAgentCritic


def gumbel_noise(like: th.Tensor) -> th.Tensor:
    """Standard Gumbel noise of the shape of ``like``: argmax(logits + noise) samples softmax(logits).

    :param like: tensor whose shape, dtype and device the noise takes
    """
    u = th.rand_like(like).clamp_min(1e-20)
    return -th.log((-th.log(u)).clamp_min(1e-20))


def straight_through_gumbel_softmax(logits: th.Tensor, temperature: float = 1.0) -> th.Tensor:
    """One-hot sample of softmax(logits) whose gradient is that of the Gumbel-softmax relaxation.

    The forward value is the hard one-hot action the critic was trained on; the backward pass goes
    through the soft sample (Jang et al. 2017; used for discrete MADDPG by Lowe et al. and EPyMARL).

    :param logits: ``[..., n_actions]``, invalid actions at ``-inf``
    :param temperature: Gumbel-softmax temperature
    """
    soft = th.softmax((logits + gumbel_noise(logits)) / temperature, dim=-1)
    hard = F.one_hot(soft.argmax(dim=-1), soft.shape[-1]).to(soft.dtype)
    return hard - soft.detach() + soft


class MultiAgentActor(nn.Module):
    """The decentralized actors mu_i^k(o_i) of all agents and sub-policies, as stacked networks.

    Network structure (paper, "General Setups"): fully connected layers with leaky ReLU, a fully
    connected layer as wide as the agent's phases (the phase scores), a batch normalisation layer and
    a last fully connected layer that scales the normalised scores into a reasonable range. We read the
    paper's "fully connected layer with ReLU activation" as the scaling layer and keep it linear: its
    outputs are the logits of a softmax over phases, and a ReLU would zero the gradient of every
    phase whose score is negative. The paper's noise layer is applied at exploration time
    (:meth:`MADDPGPolicy.explore`), not here.

    Agent i's network reads only its own observation slice (decentralized execution). Agents with
    fewer observations or phases than the largest are zero-padded: padded inputs are zero, padded
    phase scores are zeroed after the batch normalisation and their logits are ``-inf``.
    In training mode the batch normalisation of every sub-policy uses the statistics of the whole
    minibatch.

    With ``share=True`` agents of the same observation size and phase count share their actors
    (parameter sharing, as RESCO's and our IDQN share one Q-network): sub-policy k of every agent in
    a group is one network, trained on all of the group's samples, and its batch normalisation takes
    its statistics over all of them. Execution stays decentralized: each agent's copy reads only its
    own observation. MADDPG sums the agents' actor losses, so a shared network follows the sum of
    its agents' gradients (clipped as one network's).

    :param agent_layout: the agents' observation slices and action counts
    :param n_sub_policies: K, the sub-policies per agent (policy ensembles, eq. (7))
    :param net_arch: hidden layer sizes
    :param activation_fn: activation of the hidden layers
    :param share: one network per group of same-shaped agents (and sub-policy) instead of one per agent
    """

    def __init__(
        self,
        agent_layout: AgentLayout,
        n_sub_policies: int,
        net_arch: list[int],
        activation_fn: type[nn.Module],
        share: bool = False,
    ) -> None:
        super().__init__()
        n_agents, k = agent_layout.n_agents, n_sub_policies
        self.n_agents, self.n_sub_policies = n_agents, k
        max_obs, max_actions = max(agent_layout.obs_sizes), max(agent_layout.n_actions)
        starts = th.tensor([s.start for s in agent_layout.obs_slices]).unsqueeze(1)
        offsets = th.arange(max_obs).unsqueeze(0)
        self.register_buffer("obs_index", (starts + offsets).clamp(max=agent_layout.obs_dim - 1), persistent=False)
        self.register_buffer("obs_mask", offsets < th.tensor(agent_layout.obs_sizes).unsqueeze(1), persistent=False)
        action_mask = th.arange(max_actions).unsqueeze(0) < th.tensor(agent_layout.n_actions).unsqueeze(1)
        self.register_buffer("action_mask", action_mask, persistent=False)

        shapes = list(zip(agent_layout.obs_sizes, agent_layout.n_actions, strict=True))
        groups = list(dict.fromkeys(shapes)) if share else shapes  # one network (per sub-policy) each
        self.share = share
        # the network of sub-policy k of agent i; None without sharing (network i * K + k)
        net_index = None
        if share:
            group_of_agent = th.tensor([groups.index(shape) for shape in shapes])
            net_index = (group_of_agent.unsqueeze(1) * k + th.arange(k)).flatten()
        self.register_buffer("net_index", net_index, persistent=False)
        n_nets = len(groups) * k
        per_net = [obs for obs, _ in groups for _ in range(k)]
        actions_per_net = [actions for _, actions in groups for _ in range(k)]
        self.hidden = stacked_mlp(n_nets, max_obs, net_arch, activation_fn, fan_in=per_net)
        self.scores = StackedLinear(n_nets, net_arch[-1] if net_arch else max_obs, max_actions)
        self.batch_norm = StackedBatchNorm(n_nets, max_actions)
        self.scale = StackedLinear(n_nets, max_actions, max_actions, fan_in=actions_per_net)

    def forward(self, obs: th.Tensor, sub_policies: th.Tensor) -> th.Tensor:
        """Logits of every agent's executing sub-policy.

        :param obs: joint observations ``[batch, obs_dim]``
        :param sub_policies: the sub-policy of every agent for every sample ``[batch, n_agents]`` (long)
        :return: ``[n_agents, batch, max_actions]``, ``-inf`` at each agent's invalid actions
        """
        batch = obs.shape[0]
        local = obs[:, self.obs_index] * self.obs_mask  # [batch, n_agents, max_obs]
        local = local.transpose(0, 1).repeat_interleave(self.n_sub_policies, dim=0)  # [n_nets, batch, max_obs]
        valid = self.action_mask.repeat_interleave(self.n_sub_policies, dim=0).unsqueeze(1)
        nets = self.net_index
        scores = self.batch_norm(self.scores(stacked_forward(self.hidden, local, nets), nets), nets) * valid
        logits = self.scale(scores, nets).view(self.n_agents, self.n_sub_policies, batch, -1)
        if self.n_sub_policies == 1:
            logits = logits[:, 0]
        else:
            index = sub_policies.T.reshape(self.n_agents, 1, batch, 1).expand(-1, -1, -1, logits.shape[-1])
            logits = logits.gather(1, index).squeeze(1)
        return logits.masked_fill(~self.action_mask.unsqueeze(1), float("-inf"))


# Optimizers whose fused kernel (one pass over a parameter for the whole step) MADDPG uses unless its
# optimizer_kwargs choose: on the stacked critics of 16 agents a fused Adam step takes a third of the time.
# Torch has CPU kernels for them from 2.4 on.
FUSED_OPTIMIZERS = (th.optim.Adam, th.optim.AdamW)
FUSED_ON_CPU = tuple(int(part) for part in th.__version__.split("+")[0].split(".")[:2]) >= (2, 4)


class MADDPGPolicy(BasePolicy):
    """Policy of :class:`~sb3_maddpg.maddpg.MADDPG`: actors, centralized critics and their targets.

    :param observation_space: the joint (flat Box) observation space
    :param action_space: the joint MultiDiscrete action space, one entry per agent
    :param lr_schedule: learning rate schedule of actors and critics
    :param agent_layout: the agents' observation slices and action counts (set by MADDPG from the env)
    :param n_sub_policies: K, the sub-policies per agent (policy ensembles)
    :param net_arch: hidden layer sizes of actors and critics, or ``dict(pi=[...], qf=[...])``;
        ``[64, 64]`` by default (Table 1)
    :param activation_fn: activation of the hidden layers (leaky ReLU in the paper)
    :param share_actor: agents of the same observation size and phase count share one actor
        (parameter sharing); execution stays decentralized
    :param share_critic: one critic with an agent-id input for all agents instead of one per agent
    :param critic_input: what each critic reads (:data:`~sb3_maddpg.maddpg.critic_inputs.CRITIC_INPUTS`):
        ``"joint"`` (every agent's observation and action, the paper's), ``"neighbours"`` (its own and its
        neighbours', from the env's agent layout; with ``share_critic``, each neighbour in its slot, for
        traffic its compass direction) or ``"mean-field"`` (its own and its neighbours' mean)
    :param own_action_head: each critic gives one value per own phase, from x and the others' actions
        (:class:`~sb3_maddpg.maddpg.critics.OwnActionHead`) instead of reading its own action as an input
    :param optimizer_class: optimizer of actors and critics (one over all stacked agents,
        element-wise equivalent to one per agent for Adam)
    :param optimizer_kwargs: optimizer keyword arguments, e.g. ``dict(weight_decay=...)`` (Table 1: 0)
    """

    actor: MultiAgentActor
    actor_target: MultiAgentActor
    critic: MultiAgentCritic
    critic_target: MultiAgentCritic

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        lr_schedule: Schedule,
        agent_layout: AgentLayout,
        n_sub_policies: int = 1,
        net_arch: list[int] | dict[str, list[int]] | None = None,
        activation_fn: type[nn.Module] = nn.LeakyReLU,
        share_actor: bool = False,
        share_critic: bool = False,
        critic_input: str = "joint",
        own_action_head: bool = False,
        optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
        optimizer_kwargs: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            squash_output=False,
        )
        agent_layout.check_spaces(observation_space, action_space)
        if n_sub_policies < 1:
            raise ValueError(f"n_sub_policies must be at least 1, got {n_sub_policies}")
        for name, flag in (("share_actor", share_actor), ("share_critic", share_critic), ("own_action_head", own_action_head)):
            if not isinstance(flag, bool):
                raise ValueError(f"{name} must be True or False, got {flag!r}")
        self.agent_layout = agent_layout
        self.n_sub_policies = n_sub_policies
        self.net_arch = [64, 64] if net_arch is None else net_arch
        if isinstance(self.net_arch, dict):
            self.actor_arch, self.critic_arch = self.net_arch["pi"], self.net_arch["qf"]
        else:
            self.actor_arch = self.critic_arch = self.net_arch
        self.activation_fn = activation_fn
        self.share_actor = share_actor
        self.share_critic = share_critic
        self.critic_input = critic_input
        self.own_action_head = own_action_head
        # The sub-policy each agent executes in predict(); MADDPG's rollouts pass their own per episode
        self.sub_policies = th.zeros(agent_layout.n_agents, dtype=th.long)
        self._build(lr_schedule)

    def _build(self, lr_schedule: Schedule) -> None:
        self.actor = self.make_actor()
        self.actor_target = self.make_actor()
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic = self.make_critic()
        self.critic_target = self.make_critic()
        self.critic_target.load_state_dict(self.critic.state_dict())
        kwargs = dict(self.optimizer_kwargs)
        if FUSED_ON_CPU and self.optimizer_class in FUSED_OPTIMIZERS and not {"fused", "foreach"} & kwargs.keys():
            kwargs["fused"] = True
        self.actor.optimizer = self.optimizer_class(self.actor.parameters(), lr=lr_schedule(1), **kwargs)  # type: ignore[call-arg]
        self.critic.optimizer = self.optimizer_class(self.critic.parameters(), lr=lr_schedule(1), **kwargs)  # type: ignore[call-arg]
        # Target networks are never trained: batch normalisation always uses the running statistics
        self.actor_target.train(False)
        self.critic_target.train(False)

    def make_actor(self) -> MultiAgentActor:
        """Build the (stacked) actors of all agents and sub-policies."""
        return MultiAgentActor(
            self.agent_layout, self.n_sub_policies, self.actor_arch, self.activation_fn, self.share_actor
        ).to(self.device)

    def make_critic(self) -> MultiAgentCritic:
        """Build the (stacked or shared) centralized critics."""
        return MultiAgentCritic(
            self.agent_layout, self.critic_arch, self.activation_fn, self.share_critic, self.critic_input, self.own_action_head
        ).to(self.device)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return dict(
            observation_space=self.observation_space,
            action_space=self.action_space,
            lr_schedule=self._dummy_schedule,
            agent_layout=self.agent_layout,
            n_sub_policies=self.n_sub_policies,
            net_arch=self.net_arch,
            activation_fn=self.activation_fn,
            share_actor=self.share_actor,
            share_critic=self.share_critic,
            critic_input=self.critic_input,
            own_action_head=self.own_action_head,
            optimizer_class=self.optimizer_class,
            optimizer_kwargs=self.optimizer_kwargs,
        )

    def forward(self, observation: PyTorchObs, deterministic: bool = False) -> th.Tensor:
        return self._predict(observation, deterministic=deterministic)

    def _predict(self, observation: PyTorchObs, deterministic: bool = False) -> th.Tensor:
        obs = observation.float()  # type: ignore[union-attr]
        logits = self.actor(obs, self.sub_policies.to(obs.device).expand(obs.shape[0], -1))
        if not deterministic:
            logits = logits + gumbel_noise(logits)
        return logits.argmax(dim=-1).T

    def explore(self, observation: th.Tensor, sub_policies: th.Tensor, noise_std: float, sample: bool = True) -> th.Tensor:
        """Exploratory joint action: a softmax sample of each agent's sub-policy (or its argmax), with the paper's noise layer.

        Each agent's phase is ``argmax(logits + Gumbel noise + N(0, noise_std^2))`` (without the
        Gumbel noise for ``sample=False``): the Gumbel noise
        samples the softmax policy whose straight-through gradient trains the actor (Lowe et al.), the
        Gaussian noise is the paper's exploration layer (sigma = 0.01 in Table 1).

        :param observation: joint observations ``[n_envs, obs_dim]``
        :param sub_policies: the sub-policy each agent executes in each env ``[n_envs, n_agents]``
        :param noise_std: standard deviation sigma of the Gaussian noise layer
        :param sample: add the Gumbel noise (a softmax sample); without it, the argmax plus the noise layer
        :return: ``[n_envs, n_agents]`` actions
        """
        with th.no_grad():
            logits = self.actor(observation.float(), sub_policies)
            if sample:
                logits = logits + gumbel_noise(logits)
            noisy = logits + noise_std * th.randn_like(logits)
            return noisy.argmax(dim=-1).T

    def set_training_mode(self, mode: bool) -> None:
        # SB3's predict() calls this before every decision: setting every module's mode again took a fifth of a
        # cologne8 decision's predict (0.08 of 0.36 ms); reading them all takes 2 us
        if all(module.training == mode for module in self.modules()):
            return
        self.actor.train(mode)
        self.critic.train(mode)
        self.training = mode


MlpPolicy = MADDPGPolicy
