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

CRITIC_INPUTS = ("joint", "neighbours", "mean-field")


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


class MultiAgentCritic(nn.Module):
    """The centralized critics Q_i(x, a_1, ..., a_N) of all agents.

    The input is the joint observation x followed by every agent's one-hot action; fully connected
    layers with leaky ReLU and a linear output (paper, "General Setups"). With ``shared=False`` each
    agent has its own critic (stacked); with ``shared=True`` one critic serves all agents and also
    reads the agent's one-hot id (as EPyMARL's MADDPG), which makes its first layer's pre-activation
    ``W [x, a] + W_id e_i``: the ``W [x, a]`` term is computed once per sample for all agents.

    For the actor loss, agent i's buffer action is replaced by its actor's action. Only agent i's
    block of the input changes, so the pre-activation is corrected instead of recomputed:
    ``W [x, a_buf] + W_{a_i} (mu_i - a_buf_i)``. With a shared critic one update thus costs O(N)
    instead of O(N^2) (the N separate critics still read N-agent inputs each).

    With ``inputs="neighbours"`` critic i reads only its own and its neighbours' observations and
    actions (``agent_layout.neighbours``; for traffic, the lights it feeds or is fed by): its first
    layer's weights on the other inputs are held at zero by a fixed mask, which keeps the stacked
    batched layout and the correction above. With ``shared=True`` as well, the one critic reads
    blocks: its agent's observation and action, then one block per neighbour slot
    (``agent_layout.neighbour_slots``, for traffic the compass direction: the light to the north
    always in the same inputs), zero where an agent has no neighbour in a slot. It learns from every
    agent's samples and still tells its neighbours apart.

    With ``inputs="mean-field"`` critic i reads its own observation and action and the mean of its
    neighbours' observations and (one-hot) actions, Q_i(o_i, a_i, mean_j o_j, mean_j a_j) (the mean
    action of Yang et al. 2018, "Mean Field Multi-Agent Reinforcement Learning"): its input no longer
    grows with the neighbourhood and no longer depends on its order, so one critic (``shared=True``,
    with the agent id) can serve every light. Its first layer holds weights for the four blocks only;
    agent i's weights on the joint input are gathered from them (zero on what it does not read, its
    neighbours' blocks divided by their number), so the stacked layout and the correction above stay.
    Neighbours of different shapes are averaged position by position (zero-padded): the mean is
    meaningful where lights are alike (grid4x4), less so on heterogeneous networks.

    With ``own_action_head=True`` critic i reads x and the other agents' actions only, and its
    output layer gives one value per own phase, as a DQN head: Q_i(x, a) = h_i(x, a_-i)[a_i]. Every
    function of a discrete own action has this form; what changes is that each own phase gets its
    own output instead of sharing the first layer with the other inputs. Q_i is then linear in the
    own one-hot action: the straight-through gradient with respect to the Gumbel-softmax sample is
    the vector of the phases' values, and every phase's value takes one pass (``actor_gradient="expected"``).

    :param agent_layout: the agents' observation slices and action counts (and neighbours)
    :param net_arch: hidden layer sizes (at least one)
    :param activation_fn: activation of the hidden layers
    :param shared: one critic for all agents, with an agent-id input
    :param inputs: ``"joint"`` (every agent's observation and action, the paper's), ``"neighbours"``
        (with ``shared``: each neighbour in its slot) or ``"mean-field"``
    :param own_action_head: one output per own phase instead of the own action as an input
    """

    def __init__(
        self,
        agent_layout: AgentLayout,
        net_arch: list[int],
        activation_fn: type[nn.Module],
        shared: bool,
        inputs: str = "joint",
        own_action_head: bool = False,
    ) -> None:
        super().__init__()
        if not net_arch:
            raise ValueError("the critic needs at least one hidden layer (net_arch)")
        if inputs not in CRITIC_INPUTS:
            raise ValueError(f"critic_input={inputs!r} is unknown: use one of {', '.join(CRITIC_INPUTS)}")
        if inputs != "joint" and agent_layout.neighbours is None:
            raise ValueError(
                f"critic_input={inputs!r} needs an env whose agent layout lists each agent's neighbours "
                "(sb3_maddpg.make_env's do): use critic_input='joint' on this env"
            )
        n_agents = agent_layout.n_agents
        self.n_agents, self.shared, self.own_action_head = n_agents, shared, own_action_head
        self.obs_dim = agent_layout.obs_dim
        n_actions = th.tensor(agent_layout.n_actions)
        self.n_joint_actions = int(n_actions.sum())
        self.register_buffer("action_offsets", th.cumsum(n_actions, 0) - n_actions, persistent=False)
        max_actions = int(n_actions.max())
        own = agent_layout.obs_dim + self.action_offsets.unsqueeze(1) + th.arange(max_actions).unsqueeze(0)
        self.register_buffer(
            "own_action_rows", own.clamp(max=agent_layout.obs_dim + self.n_joint_actions - 1), persistent=False
        )
        self.register_buffer("own_action_mask", th.arange(max_actions).unsqueeze(0) < n_actions.unsqueeze(1), persistent=False)

        n_nets = 1 if shared else n_agents
        in_features = agent_layout.obs_dim + self.n_joint_actions
        self.register_buffer(
            "net_of_agent", th.zeros(n_agents, dtype=th.long) if shared else th.arange(n_agents), persistent=False
        )
        fan_in = [in_features + (n_agents if shared else 0)] * n_nets
        mask = None
        if inputs == "neighbours" and not shared:
            mask = th.zeros(n_agents, in_features, dtype=th.bool)
            ends = th.cumsum(n_actions, 0)
            for i, near in enumerate(agent_layout.neighbours or ()):
                for j in (i, *near):
                    mask[i, agent_layout.obs_slices[j]] = True
                    mask[i, agent_layout.obs_dim + int(self.action_offsets[j]) : agent_layout.obs_dim + int(ends[j])] = True
        elif own_action_head and not shared and inputs == "joint":
            mask = th.ones(n_agents, in_features, dtype=th.bool)
        if mask is not None:
            if own_action_head:  # masked critics never read their own action (shared and mean-field ones subtract it)
                for i, start in enumerate((agent_layout.obs_dim + self.action_offsets).tolist()):
                    mask[i, start : start + agent_layout.n_actions[i]] = False
            fan_in = mask.sum(1).tolist()
        # [n_agents, in_features, 1] or None; rebuilt from the layout when a model loads
        self.register_buffer("input_mask", None if mask is None else mask.unsqueeze(-1).float(), persistent=False)
        # block-wise first-layer rows (mean-field, shared neighbours): a block is an observation
        # (max_obs rows) and an action (max_actions rows); block 0 is the agent's own, so its own
        # action starts at own_action_start
        self.own_action_start = max(agent_layout.obs_sizes)
        blocks = self._blocks(agent_layout, inputs, shared)
        rows, scale = (None, None) if blocks is None else self._block_rows(agent_layout, blocks)
        self.register_buffer("row_index", rows, persistent=False)  # [n_agents, in_features] or None
        self.register_buffer("row_scale", scale, persistent=False)  # [n_agents, in_features, 1] or None
        if blocks is not None:
            n_blocks = 1 + max((b for agent in blocks for _, b, _ in agent), default=1)
            in_features = n_blocks * (self.own_action_start + max_actions)
            fan_in = [in_features + (n_agents if shared else 0)] * n_nets
        self.input_layer = StackedLinear(n_nets, in_features, net_arch[0], fan_in=fan_in)
        if self.input_mask is not None:
            with th.no_grad():  # weights the critics never read are zero in the saved state, not random
                self.input_layer.weight.mul_(self.input_mask)
        if shared:
            self.agent_id = nn.Parameter(th.empty(1, n_agents, net_arch[0]).uniform_(-1, 1) / fan_in[0] ** 0.5)
        self.head = nn.Sequential(
            activation_fn(),
            *stacked_mlp(n_nets, net_arch[0], net_arch[1:], activation_fn),
            StackedLinear(n_nets, net_arch[-1], max_actions if own_action_head else 1),
        )

    @staticmethod
    def _blocks(layout: AgentLayout, inputs: str, shared: bool) -> list[list[tuple[int, int, float]]] | None:
        """Per agent, which agents' inputs go to which first-layer block, with which factor; None: no blocks.

        Block 0 is the agent's own. Mean-field: its n neighbours' means in block 1 (factor 1/n).
        Shared neighbours: the neighbour in slot s in block 1 + s (factor 1).

        :param layout: the agents' neighbours and their slots
        :param inputs: the critic input
        :param shared: one critic for all agents
        """
        if inputs == "mean-field":
            return [[(i, 0, 1.0), *((j, 1, 1.0 / len(near)) for j in near)] for i, near in enumerate(layout.neighbours or ())]
        if inputs == "neighbours" and shared:
            return [
                [(i, 0, 1.0), *((j, 1 + slot, 1.0) for j, slot in zip(near, layout.slots_of(i)))]
                for i, near in enumerate(layout.neighbours or ())
            ]
        return None

    def _block_rows(self, layout: AgentLayout, blocks: list[list[tuple[int, int, float]]]) -> tuple[th.Tensor, th.Tensor]:
        """Which first-layer row each joint input of each agent's critic uses, and its factor.

        Block b holds the rows ``b * (max_obs + max_actions)`` on: an observation, then an action
        (zero-padded to the largest); inputs an agent's critic does not read get factor 0.

        :param layout: the agents' observation slices and action counts
        :param blocks: per agent, ``(agent j, block, factor)`` triples (:meth:`_blocks`)
        :return: row indices ``[n_agents, D]`` and factors ``[n_agents, D, 1]`` over the joint input
        """
        max_obs, max_actions = self.own_action_start, int(self.own_action_mask.shape[1])
        in_features = layout.obs_dim + self.n_joint_actions
        rows = th.zeros(layout.n_agents, in_features, dtype=th.long)
        scale = th.zeros(layout.n_agents, in_features)
        for i, agent in enumerate(blocks):
            for j, block, factor in agent:
                obs_row = block * (max_obs + max_actions)
                obs, start = layout.obs_slices[j], layout.obs_dim + int(self.action_offsets[j])
                actions = slice(start, start + layout.n_actions[j])
                rows[i, obs] = obs_row + th.arange(obs.stop - obs.start)
                rows[i, actions] = obs_row + max_obs + th.arange(layout.n_actions[j])
                scale[i, obs] = scale[i, actions] = factor
        return rows, scale.unsqueeze(-1)

    def _input_weight(self) -> th.Tensor:
        """The first layer's weights on the joint input: ``[n_nets, D, H]``, or ``[n_agents, D, H]`` (blocks)."""
        weight = self.input_layer.weight
        if self.row_index is not None:
            return weight[self.net_of_agent.unsqueeze(1), self.row_index] * self.row_scale
        return weight if self.input_mask is None else weight * self.input_mask

    def one_hot(self, actions: th.Tensor) -> th.Tensor:
        """Joint one-hot actions ``[batch, sum(n_actions)]`` of discrete actions ``[batch, n_agents]``.

        :param actions: each agent's action index
        """
        joint = th.zeros(actions.shape[0], self.n_joint_actions, device=actions.device)
        return joint.scatter_(1, actions + self.action_offsets, 1.0)

    def _pre_activation(self, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        x = th.cat([obs, joint_actions], dim=1)
        if self.shared and self.row_index is None:
            return (x @ self.input_layer.weight[0] + self.input_layer.bias[0]).unsqueeze(0) + self.agent_id[0].unsqueeze(1)
        pre = th.einsum("bd,ndh->nbh", x, self._input_weight()) + self.input_layer.bias
        return pre + self.agent_id[0].unsqueeze(1) if self.shared else pre

    def forward(self, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        """Q-values of every agent.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot actions ``[batch, sum(n_actions)]`` (see :meth:`one_hot`)
        :return: ``[n_agents, batch]``
        """
        if self.own_action_head:
            own = self.own_actions(joint_actions)
            return (self.q_of_every_own_action(obs, joint_actions, own) * own).sum(dim=-1)
        return self.head(self._pre_activation(obs, joint_actions)).squeeze(-1)

    def own_actions(self, joint_actions: th.Tensor) -> th.Tensor:
        """Each agent's own one-hot action ``[n_agents, batch, max_actions]`` (zero past its phases).

        :param joint_actions: joint one-hot actions ``[batch, sum(n_actions)]``
        """
        return joint_actions[:, self.own_action_rows - self.obs_dim].permute(1, 0, 2) * self.own_action_mask.unsqueeze(1)

    def q_with_own_actions(self, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, own: th.Tensor) -> th.Tensor:
        """Q_i(x, a_1, ..., own_i, ..., a_N) for every agent i: agent i's action replaced, the others kept.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot buffer actions ``[batch, sum(n_actions)]``
        :param buffer_own: each agent's buffer action, one-hot ``[n_agents, batch, max_actions]``
        :param own: each agent's replacement action ``[n_agents, batch, max_actions]`` (zero at invalid actions)
        :return: ``[n_agents, batch]``
        """
        if self.own_action_head:  # linear in the own action
            return (self.q_of_every_own_action(obs, joint_actions, buffer_own) * own).sum(dim=-1)
        pre = self._pre_activation(obs, joint_actions) + th.bmm(own - buffer_own, self._own_action_rows())
        return self.head(pre).squeeze(-1)

    def q_of_every_own_action(self, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor) -> th.Tensor:
        """Q_i(x, a_1, ..., k, ..., a_N) for every agent i and each of its actions k, the others' kept.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot buffer actions ``[batch, sum(n_actions)]``
        :param buffer_own: each agent's buffer action, one-hot ``[n_agents, batch, max_actions]``
        :return: ``[n_agents, batch, max_actions]`` (meaningless at an agent's invalid actions)
        """
        rows = self._own_action_rows()  # [n_agents, max_actions, H]
        others = self._pre_activation(obs, joint_actions) - th.bmm(buffer_own, rows)  # [n_agents, batch, H]
        if self.own_action_head:
            return self.head(others)
        pre = others.unsqueeze(2) + rows.unsqueeze(1)  # [n_agents, batch, max_actions, H]
        n_agents, batch, n_own, hidden = pre.shape
        return self.head(pre.reshape(n_agents, batch * n_own, hidden)).reshape(n_agents, batch, n_own)

    def _own_action_rows(self) -> th.Tensor:
        """Each agent's first-layer weights on its own one-hot action ``[n_agents, max_actions, H]`` (0 past its phases)."""
        if self.row_index is None:
            rows = self.input_layer.weight[self.net_of_agent.unsqueeze(1), self.own_action_rows]
            if self.input_mask is not None:  # as the first layer reads them (an own-action head reads none)
                rows = rows * self.input_mask[self.net_of_agent.unsqueeze(1), self.own_action_rows]
        else:  # blocks: every agent's own-action block
            start = self.own_action_start
            rows = self.input_layer.weight[self.net_of_agent, start : start + self.own_action_mask.shape[1]]
        return rows * self.own_action_mask.unsqueeze(-1)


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
    :param critic_input: what each critic reads: ``"joint"`` (every agent's observation and action,
        the paper's), ``"neighbours"`` (its own and its neighbours', from the env's agent layout; with
        ``share_critic``, each neighbour in its slot, for traffic its compass direction) or
        ``"mean-field"`` (its own and its neighbours' mean, see :class:`MultiAgentCritic`)
    :param own_action_head: each critic gives one value per own phase, from x and the others' actions
        (a DQN head; see :class:`MultiAgentCritic`) instead of reading its own action as an input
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
        self.actor.optimizer = self.optimizer_class(self.actor.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)  # type: ignore[call-arg]
        self.critic.optimizer = self.optimizer_class(self.critic.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)  # type: ignore[call-arg]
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
        self.actor.train(mode)
        self.critic.train(mode)
        self.training = mode


MlpPolicy = MADDPGPolicy
