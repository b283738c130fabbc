"""MADDPG's centralized critics: an input kind (what each critic reads) composed with a head (what it outputs)."""

from __future__ import annotations

from typing import ClassVar

import torch as th
from torch import nn

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.torch_layers import StackedLinear, stacked_mlp
from sb3_maddpg.maddpg.critic_inputs import make_critic_input


class CriticHead(nn.Sequential):
    """The critic's layers after the first: activation, hidden layers, output layer (stacked per network).

    Its methods get the critic, whose first layer (:meth:`MultiAgentCritic.pre_activation`,
    :meth:`MultiAgentCritic.own_action_rows`) they complete into Q-values.

    :param n_nets: stacked critics (1 when shared)
    :param net_arch: hidden layer sizes (the first is the first layer's, before the head)
    :param activation_fn: activation of the hidden layers
    :param max_actions: the largest agent's phase count
    """

    reads_own_action: ClassVar[bool]

    def __init__(self, n_nets: int, net_arch: list[int], activation_fn: type[nn.Module], max_actions: int) -> None:
        super().__init__(
            activation_fn(),
            *stacked_mlp(n_nets, net_arch[0], net_arch[1:], activation_fn),
            StackedLinear(n_nets, net_arch[-1], type(self).n_outputs(max_actions)),
        )

    @staticmethod
    def n_outputs(max_actions: int) -> int:
        """Outputs per critic.

        :param max_actions: the largest agent's phase count
        """
        raise NotImplementedError

    def q(self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        """Q_i(x, a) of every agent i, ``[n_agents, batch]`` (see :meth:`MultiAgentCritic.forward`)."""
        raise NotImplementedError

    def q_with_own_actions(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, own: th.Tensor
    ) -> th.Tensor:
        """Agent i's action replaced (see :meth:`MultiAgentCritic.q_with_own_actions`)."""
        raise NotImplementedError

    def q_of_every_own_action(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor
    ) -> th.Tensor:
        """Every own action of every agent (see :meth:`MultiAgentCritic.q_of_every_own_action`)."""
        raise NotImplementedError


class ValueHead(CriticHead):
    """One value: the own action is a first-layer input as every other (the paper's critic).

    :param n_nets: stacked critics (1 when shared)
    :param net_arch: hidden layer sizes
    :param activation_fn: activation of the hidden layers
    :param max_actions: the largest agent's phase count
    """

    reads_own_action = True

    @staticmethod
    def n_outputs(max_actions: int) -> int:
        return 1

    def q(self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        return self(critic.pre_activation(obs, joint_actions)).squeeze(-1)

    def q_with_own_actions(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, own: th.Tensor
    ) -> th.Tensor:
        # only agent i's block of the input changes: correct the pre-activation instead of recomputing it
        pre = critic.pre_activation(obs, joint_actions) + th.bmm(own - buffer_own, critic.own_action_rows())
        return self(pre).squeeze(-1)

    def q_of_every_own_action(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor
    ) -> th.Tensor:
        rows = critic.own_action_rows()  # [n_agents, max_actions, H]
        others = critic.pre_activation(obs, joint_actions) - th.bmm(buffer_own, rows)  # [n_agents, batch, H]
        pre = others.unsqueeze(2) + rows.unsqueeze(1)  # [n_agents, batch, max_actions, H]
        n_agents, batch, n_own, hidden = pre.shape
        return self(pre.reshape(n_agents, batch * n_own, hidden)).reshape(n_agents, batch, n_own)


class OwnActionHead(CriticHead):
    """One value per own phase, as a DQN head: Q_i(x, a) = h_i(x, a_-i)[a_i].

    The critic reads x and the other agents' actions only. Every function of a discrete own action
    has this form; what changes is that each own phase gets its own output instead of sharing the
    first layer with the other inputs. Q_i is linear in the own one-hot action: the straight-through
    gradient with respect to the Gumbel-softmax sample is the vector of the phases' values, and
    every phase's value takes one pass (``actor_update=dict(gradient="expected")``).

    :param n_nets: stacked critics (1 when shared)
    :param net_arch: hidden layer sizes
    :param activation_fn: activation of the hidden layers
    :param max_actions: the largest agent's phase count: the outputs per critic
    """

    reads_own_action = False

    @staticmethod
    def n_outputs(max_actions: int) -> int:
        return max_actions

    def q(self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        own = critic.own_actions(joint_actions)
        return (self.q_of_every_own_action(critic, obs, joint_actions, own) * own).sum(dim=-1)

    def q_with_own_actions(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, own: th.Tensor
    ) -> th.Tensor:
        return (self.q_of_every_own_action(critic, obs, joint_actions, buffer_own) * own).sum(dim=-1)

    def q_of_every_own_action(
        self, critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor
    ) -> th.Tensor:
        # separate critics hold no weights on their own action; a shared critic's are subtracted
        return self(critic.pre_activation(obs, joint_actions) - th.bmm(buffer_own, critic.own_action_rows()))


class MultiAgentCritic(nn.Module):
    """The centralized critics Q_i of all agents: an input kind composed with a head.

    The input kind (:mod:`sb3_maddpg.maddpg.critic_inputs`, ``inputs``) says what critic i reads of the
    joint input ``[x, a_1, ..., a_N]`` and how its first layer holds the weights; the head
    (:class:`ValueHead`, :class:`OwnActionHead`) turns the first layer's pre-activation into values.
    Fully connected layers with leaky ReLU and a linear output (paper, "General Setups").

    With ``shared=False`` each agent has its own critic (stacked); with ``shared=True`` one critic
    serves all agents and also reads the agent's one-hot id (as EPyMARL's MADDPG), which makes its
    first layer's pre-activation ``W [x, a] + W_id e_i``. Parameter names (``input_layer``,
    ``agent_id``, ``head``) are those of models saved before the inputs and heads were classes.

    :param agent_layout: the agents' observation slices and action counts (and neighbours)
    :param net_arch: hidden layer sizes (at least one)
    :param activation_fn: activation of the hidden layers
    :param shared: one critic for all agents, with an agent-id input
    :param inputs: a key of :data:`~sb3_maddpg.maddpg.critic_inputs.CRITIC_INPUTS`: ``"joint"`` (every agent's
        observation and action, the paper's), ``"neighbours"`` (with ``shared``: each neighbour in its slot)
        or ``"mean-field"``
    :param own_action_head: one output per own phase (:class:`OwnActionHead`) instead of the own action as an input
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
        head = OwnActionHead if own_action_head else ValueHead
        self.inputs = make_critic_input(inputs, agent_layout, shared, head.reads_own_action)
        self.n_agents, self.shared = agent_layout.n_agents, shared
        n_nets, fan_in = self.inputs.n_nets, self.inputs.fan_in
        self.input_layer = StackedLinear(n_nets, self.inputs.in_features, net_arch[0], fan_in=fan_in)
        self.inputs.init_weights(self.input_layer)
        if shared:
            self.agent_id = nn.Parameter(th.empty(1, self.n_agents, net_arch[0]).uniform_(-1, 1) / fan_in[0] ** 0.5)
        self.head = head(n_nets, net_arch, activation_fn, self.inputs.max_actions)

    def one_hot(self, actions: th.Tensor) -> th.Tensor:
        """Joint one-hot actions ``[batch, sum(n_actions)]`` of discrete actions ``[batch, n_agents]``.

        :param actions: each agent's action index
        """
        joint = th.zeros(actions.shape[0], self.inputs.n_joint_actions, device=actions.device)
        return joint.scatter_(1, actions + self.inputs.action_offsets, 1.0)

    def own_actions(self, joint_actions: th.Tensor) -> th.Tensor:
        """Each agent's own one-hot action ``[n_agents, batch, max_actions]`` (zero past its phases).

        :param joint_actions: joint one-hot actions ``[batch, sum(n_actions)]``
        """
        own = joint_actions[:, self.inputs.own_action_index - self.inputs.obs_dim].permute(1, 0, 2)
        return own * self.inputs.own_action_mask.unsqueeze(1)

    def pre_activation(self, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        """The first layer's pre-activation of every agent's critic ``[n_agents, batch, H]``.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot actions ``[batch, sum(n_actions)]``
        """
        pre = self.inputs.pre_activation(th.cat([obs, joint_actions], dim=1), self.input_layer)
        return pre + self.agent_id[0].unsqueeze(1) if self.shared else pre

    def own_action_rows(self) -> th.Tensor:
        """Each agent's first-layer weights on its own one-hot action ``[n_agents, max_actions, H]`` (0 past its phases)."""
        return self.inputs.own_action_rows(self.input_layer) * self.inputs.own_action_mask.unsqueeze(-1)

    def forward(self, obs: th.Tensor, joint_actions: th.Tensor) -> th.Tensor:
        """Q-values of every agent.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot actions ``[batch, sum(n_actions)]`` (see :meth:`one_hot`)
        :return: ``[n_agents, batch]``
        """
        return self.head.q(self, obs, joint_actions)

    def q_with_own_actions(self, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, own: th.Tensor) -> th.Tensor:
        """Q_i(x, a_1, ..., own_i, ..., a_N) for every agent i: agent i's action replaced, the others kept.

        Only agent i's block of the input changes, so the first layer's pre-activation is corrected
        instead of recomputed: ``W [x, a_buf] + W_{a_i} (own_i - a_buf_i)``; with a shared critic one
        update thus costs O(N) instead of O(N^2).

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot buffer actions ``[batch, sum(n_actions)]``
        :param buffer_own: each agent's buffer action, one-hot ``[n_agents, batch, max_actions]``
        :param own: each agent's replacement action ``[n_agents, batch, max_actions]`` (zero at invalid actions)
        :return: ``[n_agents, batch]``
        """
        return self.head.q_with_own_actions(self, obs, joint_actions, buffer_own, own)

    def q_of_every_own_action(self, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor) -> th.Tensor:
        """Q_i(x, a_1, ..., k, ..., a_N) for every agent i and each of its actions k, the others' kept.

        :param obs: joint observations ``[batch, obs_dim]``
        :param joint_actions: joint one-hot buffer actions ``[batch, sum(n_actions)]``
        :param buffer_own: each agent's buffer action, one-hot ``[n_agents, batch, max_actions]``
        :return: ``[n_agents, batch, max_actions]`` (meaningless at an agent's invalid actions)
        """
        return self.head.q_of_every_own_action(self, obs, joint_actions, buffer_own)
