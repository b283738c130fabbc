"""What each centralized critic reads of the joint input, and how its first layer holds those weights.

Every critic's input is the joint input ``[x, a_1, ..., a_N]``: the joint observation, then every
agent's one-hot action (D values in all). An input kind says which of them critic i reads and in
which weight form its first layer keeps them; each kind gives the critic the same three things, so
that the critic composes with any of them without branching on the kind:

- :meth:`CriticInput.pre_activation`: the first layer's pre-activation ``W_i [x, a] + b_i`` of every agent
- :meth:`CriticInput.own_action_rows`: each agent's first-layer weights on its own one-hot action (for
  the actor loss, which replaces the own action: ``W_i [x, a] + W_{a_i} (mu_i - a_i)``, O(N) instead of
  O(N^2) with a shared critic)
- ``in_features`` and ``fan_in``: the stacked first layer's shape and initialisation

Two weight forms serve the four kinds. Dense: weights on the whole joint input, ``[n_nets, D, H]``,
with a fixed mask where critic i reads only part of it (:class:`JointInput`, :class:`NeighbourInput`).
Blocks: weights on an agent's own inputs and on one block per neighbour slot or for the neighbours'
mean, gathered into each agent's weights on the joint input (:class:`SlotInput`, :class:`MeanFieldInput`).
"""

from __future__ import annotations

from typing import ClassVar

import torch as th
from torch import nn

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.torch_layers import StackedLinear, gather_rows

# A critic that reads at most this share of the joint input multiplies only what it reads (a gather and a
# batched matmul) instead of the whole input under a mask: the gather costs more than the skipped products above it.
SPARSE_READS = 0.5


class CriticInput(nn.Module):
    """Base of the input kinds: the joint input's geometry, and one network per agent or one shared by all.

    Its index tensors are non-persistent buffers: they follow the critic's device and stay out of
    its state dict (a model rebuilds them from its agent layout when it loads).

    :param layout: the agents' observation slices and action counts (and neighbours)
    :param shared: one critic for all agents (it also reads the agent's id) instead of one per agent
    :param reads_own_action: whether the critic's head reads the own action as an input (an own-action
        head does not: it gives one value per own phase)
    """

    reads_neighbours: ClassVar[bool] = False
    in_features: int
    fan_in: list[int]

    def __init__(self, layout: AgentLayout, shared: bool, reads_own_action: bool) -> None:
        super().__init__()
        n_actions = th.tensor(layout.n_actions)
        self.n_agents, self.shared = layout.n_agents, shared
        self.n_nets = 1 if shared else layout.n_agents
        self.obs_dim, self.n_joint_actions = layout.obs_dim, int(n_actions.sum())
        self.max_obs, self.max_actions = max(layout.obs_sizes), int(n_actions.max())
        self.register_buffer("action_offsets", th.cumsum(n_actions, 0) - n_actions, persistent=False)
        own = layout.obs_dim + self.action_offsets.unsqueeze(1) + th.arange(self.max_actions).unsqueeze(0)
        # the joint-input index of each agent's k-th own action (clamped past its phases, see own_action_mask)
        self.register_buffer("own_action_index", own.clamp(max=self.joint_features - 1), persistent=False)
        own_mask = th.arange(self.max_actions).unsqueeze(0) < n_actions.unsqueeze(1)
        self.register_buffer("own_action_mask", own_mask, persistent=False)
        net_of_agent = th.zeros(layout.n_agents, dtype=th.long) if shared else th.arange(layout.n_agents)
        self.register_buffer("net_of_agent", net_of_agent, persistent=False)

    @property
    def joint_features(self) -> int:
        """D, the size of the joint input ``[x, a_1, ..., a_N]``."""
        return self.obs_dim + self.n_joint_actions

    def weight(self, layer: StackedLinear) -> th.Tensor:
        """The first layer's weights on the joint input: ``[n_nets, D, H]`` (dense) or ``[n_agents, D, H]``.

        :param layer: the critic's first layer
        """
        raise NotImplementedError

    def own_action_rows(self, layer: StackedLinear) -> th.Tensor:
        """Each agent's first-layer weights on its own one-hot action ``[n_agents, max_actions, H]`` (garbage past its phases).

        :param layer: the critic's first layer
        """
        raise NotImplementedError

    def pre_activation(self, x: th.Tensor, layer: StackedLinear) -> th.Tensor:
        """``W_i [x, a] + b_i`` of every agent's critic, ``[n_agents, batch, H]`` (without a shared critic's agent id).

        A critic that reads a small part of the joint input (:meth:`index_reads`) multiplies only
        that part: a neighbourhood critic of grid4x4 reads about a fifth of it.

        :param x: the joint inputs ``[batch, D]``
        :param layer: the critic's first layer
        """
        if self.read_index is None:
            return th.einsum("bd,ndh->nbh", x, self.weight(layer)) + layer.bias
        # the read inputs gathered along the rows of x (contiguous), then each critic's [batch, K] as a strided view
        read = x.index_select(1, self.read_index.flatten()).view(x.shape[0], *self.read_index.shape).transpose(0, 1)
        return th.baddbmm(layer.bias, read, self.read_weight(layer))

    def index_reads(self, reads: th.Tensor | None) -> None:
        """Keep the indices of the joint inputs each critic reads when they are few (at most
        :data:`SPARSE_READS` of them), for :meth:`pre_activation`: ``read_index`` ``[n_agents, K]``,
        padded with input 0 where ``read_valid`` ``[n_agents, K, 1]`` is 0.

        :param reads: which joint inputs each agent's critic reads ``[n_agents, D]`` (None: all of them)
        """
        index = valid = None
        if reads is not None and int(reads.sum(1).max()) <= SPARSE_READS * self.joint_features:
            width = int(reads.sum(1).max())
            index = th.zeros(self.n_agents, width, dtype=th.long)
            valid = th.zeros(self.n_agents, width, 1)
            for i, columns in enumerate(reads):
                read = columns.nonzero().squeeze(1)
                index[i, : len(read)], valid[i, : len(read)] = read, 1.0
        self.register_buffer("read_index", index, persistent=False)
        self.register_buffer("read_valid", valid, persistent=False)

    def read_weight(self, layer: StackedLinear) -> th.Tensor:
        """Each agent's first-layer weights on the inputs it reads ``[n_agents, K, H]`` (0 at the padding).

        :param layer: the critic's first layer
        """
        raise NotImplementedError

    def init_weights(self, layer: StackedLinear) -> None:
        """Adjust the freshly initialised first layer (nothing to do unless a kind says so).

        :param layer: the critic's first layer
        """


class JointInput(CriticInput):
    """Every agent's observation and action (the paper's critic): dense weights on the whole joint input.

    Separate critics under an own-action head read all but their own action, through a fixed mask
    (its weights are zero and get no gradient); a shared critic subtracts the own action instead.
    """

    def __init__(self, layout: AgentLayout, shared: bool, reads_own_action: bool) -> None:
        super().__init__(layout, shared, reads_own_action)
        mask = self.reads(layout)
        if mask is None and not (reads_own_action or shared):
            mask = th.ones(layout.n_agents, self.joint_features, dtype=th.bool)
        if mask is not None and not reads_own_action:
            for i, start in enumerate((self.obs_dim + self.action_offsets).tolist()):
                mask[i, start : start + layout.n_actions[i]] = False
        self.in_features = self.joint_features
        if mask is None:
            self.fan_in = [self.joint_features + (self.n_agents if shared else 0)] * self.n_nets
        else:
            self.fan_in = mask.sum(1).tolist()
        # [n_agents, D, 1] or None (reads everything)
        self.register_buffer("mask", None if mask is None else mask.unsqueeze(-1).float(), persistent=False)
        self.index_reads(mask)

    def reads(self, layout: AgentLayout) -> th.Tensor | None:
        """Which joint inputs each agent's critic reads, ``[n_agents, D]`` (bool); None: all of them.

        :param layout: the agents (and their neighbours)
        """
        return None

    def weight(self, layer: StackedLinear) -> th.Tensor:
        return layer.weight if self.mask is None else layer.weight * self.mask

    def read_weight(self, layer: StackedLinear) -> th.Tensor:
        return gather_rows(layer.weight, self.net_of_agent.unsqueeze(1), self.read_index) * self.read_valid

    def own_action_rows(self, layer: StackedLinear) -> th.Tensor:
        rows = gather_rows(layer.weight, self.net_of_agent.unsqueeze(1), self.own_action_index)
        if self.mask is None:
            return rows
        return rows * self.mask[self.net_of_agent.unsqueeze(1), self.own_action_index]  # as the first layer reads them

    def init_weights(self, layer: StackedLinear) -> None:
        if self.mask is not None:
            with th.no_grad():  # weights the critics never read are zero in the saved state, not random
                layer.weight.mul_(self.mask)


class SharedJointInput(JointInput):
    """:class:`JointInput` of one critic for all agents: ``W [x, a]`` is computed once per sample, not once per agent."""

    def pre_activation(self, x: th.Tensor, layer: StackedLinear) -> th.Tensor:
        return (x @ layer.weight[0] + layer.bias[0]).unsqueeze(0)


class NeighbourInput(JointInput):
    """Its own and its neighbours' observations and actions (``layout.neighbours``; for traffic, the
    lights it feeds or is fed by): the joint input's dense weights under a fixed mask, so that the
    stacked layout and the own-action correction stay those of :class:`JointInput`."""

    reads_neighbours = True

    def reads(self, layout: AgentLayout) -> th.Tensor:
        mask = th.zeros(layout.n_agents, self.joint_features, dtype=th.bool)
        starts = (self.obs_dim + self.action_offsets).tolist()
        for i, near in enumerate(layout.neighbours or ()):
            for j in (i, *near):
                mask[i, layout.obs_slices[j]] = True
                mask[i, starts[j] : starts[j] + layout.n_actions[j]] = True
        return mask


class BlockInput(CriticInput):
    """Weights per block of an agent's inputs, gathered into each agent's weights on the joint input.

    A block is an observation (``max_obs`` rows), then an action (``max_actions`` rows), zero-padded
    to the largest agent's; block 0 is the agent's own. Agent i's weight on a joint input is its
    block's row times the block's factor, zero on what it does not read: the stacked layout and
    the own-action correction stay those of a dense input.
    """

    reads_neighbours = True

    def __init__(self, layout: AgentLayout, shared: bool, reads_own_action: bool) -> None:
        super().__init__(layout, shared, reads_own_action)
        blocks = self.blocks(layout)
        rows, scale = self._block_rows(layout, blocks)
        self.register_buffer("row_index", rows, persistent=False)  # [n_agents, D]
        self.register_buffer("row_scale", scale, persistent=False)  # [n_agents, D, 1]
        self.index_reads(scale.squeeze(-1) != 0)
        if self.read_index is not None:  # the rows and factors of the inputs read
            self.register_buffer("read_rows", rows.gather(1, self.read_index), persistent=False)
            read_scale = scale.gather(1, self.read_index.unsqueeze(-1)) * self.read_valid
            self.register_buffer("read_scale", read_scale, persistent=False)
        own_rows = self.max_obs + th.arange(self.max_actions)  # block 0's action
        self.register_buffer("own_rows", own_rows, persistent=False)
        n_blocks = 1 + max((b for agent in blocks for _, b, _ in agent), default=1)
        self.in_features = n_blocks * (self.max_obs + self.max_actions)
        self.fan_in = [self.in_features + (self.n_agents if shared else 0)] * self.n_nets

    def blocks(self, layout: AgentLayout) -> list[list[tuple[int, int, float]]]:
        """Per agent, which agents' inputs go to which block, with which factor: ``(agent j, block, factor)``.

        :param layout: the agents' neighbours (and their slots)
        """
        raise NotImplementedError

    def _block_rows(self, layout: AgentLayout, blocks: list[list[tuple[int, int, float]]]) -> tuple[th.Tensor, th.Tensor]:
        """Which first-layer row each joint input of each agent's critic uses, and its factor.

        :param layout: the agents' observation slices and action counts
        :param blocks: per agent, ``(agent j, block, factor)`` triples (:meth:`blocks`)
        :return: row indices ``[n_agents, D]`` and factors ``[n_agents, D, 1]`` over the joint input
        """
        rows = th.zeros(layout.n_agents, self.joint_features, dtype=th.long)
        scale = th.zeros(layout.n_agents, self.joint_features)
        for i, agent in enumerate(blocks):
            for j, block, factor in agent:
                obs_row = block * (self.max_obs + self.max_actions)
                obs, start = layout.obs_slices[j], self.obs_dim + int(self.action_offsets[j])
                actions = slice(start, start + layout.n_actions[j])
                rows[i, obs] = obs_row + th.arange(obs.stop - obs.start)
                rows[i, actions] = obs_row + self.max_obs + th.arange(layout.n_actions[j])
                scale[i, obs] = scale[i, actions] = factor
        return rows, scale.unsqueeze(-1)

    def weight(self, layer: StackedLinear) -> th.Tensor:
        return gather_rows(layer.weight, self.net_of_agent.unsqueeze(1), self.row_index) * self.row_scale

    def read_weight(self, layer: StackedLinear) -> th.Tensor:
        return gather_rows(layer.weight, self.net_of_agent.unsqueeze(1), self.read_rows) * self.read_scale

    def own_action_rows(self, layer: StackedLinear) -> th.Tensor:
        return gather_rows(layer.weight, self.net_of_agent.unsqueeze(1), self.own_rows)


class SlotInput(BlockInput):
    """One critic for all agents reading each neighbour in its slot (``layout.neighbour_slots``; for
    traffic, its compass direction: the light to the north always in the same inputs), zero where an
    agent has no neighbour in a slot: it learns from every agent's samples and still tells its
    neighbours apart."""

    def blocks(self, layout: AgentLayout) -> list[list[tuple[int, int, float]]]:
        return [
            [(i, 0, 1.0), *((j, 1 + slot, 1.0) for j, slot in zip(near, layout.slots_of(i)))]
            for i, near in enumerate(layout.neighbours or ())
        ]


class MeanFieldInput(BlockInput):
    """Its own observation and action and the mean of its neighbours', Q_i(o_i, a_i, mean_j o_j, mean_j a_j)
    (the mean action of Yang et al. 2018, "Mean Field Multi-Agent Reinforcement Learning").

    The input no longer grows with the neighbourhood nor depends on its order, so that one critic
    can serve every light. Neighbours of different shapes are averaged position by position
    (zero-padded): the mean is meaningful where lights are alike (grid4x4), less so on heterogeneous networks.
    """

    def blocks(self, layout: AgentLayout) -> list[list[tuple[int, int, float]]]:
        return [[(i, 0, 1.0), *((j, 1, 1.0 / len(near)) for j in near)] for i, near in enumerate(layout.neighbours or ())]


# critic_input -> (its input for separate critics, for one critic shared by all agents)
CRITIC_INPUTS: dict[str, tuple[type[CriticInput], type[CriticInput]]] = {
    "joint": (JointInput, SharedJointInput),
    "neighbours": (NeighbourInput, SlotInput),
    "mean-field": (MeanFieldInput, MeanFieldInput),
}


def critic_input_class(kind: str, shared: bool) -> type[CriticInput]:
    """The input class of ``critic_input=kind``.

    :param kind: a key of :data:`CRITIC_INPUTS`
    :param shared: one critic for all agents
    """
    if kind not in CRITIC_INPUTS:
        raise ValueError(f"critic_input={kind!r} is unknown: use one of {', '.join(CRITIC_INPUTS)}")
    return CRITIC_INPUTS[kind][int(shared)]


def make_critic_input(kind: str, layout: AgentLayout, shared: bool, reads_own_action: bool) -> CriticInput:
    """The critic input of ``critic_input=kind``, checked against the env's layout.

    :param kind: a key of :data:`CRITIC_INPUTS`
    :param layout: the agents (and their neighbours)
    :param shared: one critic for all agents
    :param reads_own_action: whether the critic's head reads the own action as an input
    """
    cls = critic_input_class(kind, shared)
    if cls.reads_neighbours and layout.neighbours is None:
        raise ValueError(
            f"critic_input={kind!r} needs an env whose agent layout lists each agent's neighbours "
            "(sb3_maddpg.make_env's do): use critic_input='joint' on this env"
        )
    return cls(layout, shared, reads_own_action)
