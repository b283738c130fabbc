"""What MADDPG's update minimises, as tables of choices: the critics' TD loss and the actors' objective (eq. (5)-(7))."""

from __future__ import annotations

from collections.abc import Callable

import torch as th
import torch.nn.functional as F

from sb3_maddpg.common.buffers import MultiAgentReplayBufferSamples
from sb3_maddpg.maddpg.critics import MultiAgentCritic
from sb3_maddpg.maddpg.policies import straight_through_gumbel_softmax

# Penalty on the squared actor logits, as openai/maddpg and EPyMARL: keeps the softmax from saturating
LOGIT_REGULARIZATION = 1e-3

# critic_update.loss: the paper's squared TD error, or SB3 DQN's smooth L1, which bounds the pull of huge TD errors
CRITIC_LOSSES: dict[str, Callable[..., th.Tensor]] = {"mse": F.mse_loss, "huber": F.smooth_l1_loss}


def gumbel_objective(
    critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, logits: th.Tensor
) -> th.Tensor:
    """Q_i with agent i's straight-through Gumbel-softmax sample in place of its own action (Lowe et al.'s relaxation).

    :param critic: the critics (not trained by this objective)
    :param obs: joint observations ``[batch, obs_dim]``
    :param joint_actions: the joint one-hot actions the others play ``[batch, sum(n_actions)]``
    :param buffer_own: each agent's action in ``joint_actions``, one-hot ``[n_agents, batch, max_actions]``
    :param logits: the actors' logits ``[n_agents, batch, max_actions]``, ``-inf`` at invalid actions
    :return: ``[n_agents, batch]``
    """
    critic.requires_grad_(False)  # the actor loss only trains the actors
    q = critic.q_with_own_actions(obs, joint_actions, buffer_own, straight_through_gumbel_softmax(logits))
    critic.requires_grad_(True)
    return q


def expected_objective(
    critic: MultiAgentCritic, obs: th.Tensor, joint_actions: th.Tensor, buffer_own: th.Tensor, logits: th.Tensor
) -> th.Tensor:
    """``sum_k softmax(logits_i)_k Q_i(x, ..., k, ...)`` over agent i's phases k: the critic scores every phase,
    no sampling noise and no relaxation bias (parameters as :func:`gumbel_objective`)."""
    with th.no_grad():
        q_own = critic.q_of_every_own_action(obs, joint_actions, buffer_own)
    return (th.softmax(logits, dim=-1) * q_own.masked_fill(th.isneginf(logits), 0.0)).sum(dim=-1)


# actor_update.gradient: how an actor's discrete action is differentiated
ACTOR_OBJECTIVES: dict[str, Callable[..., th.Tensor]] = {"gumbel": gumbel_objective, "expected": expected_objective}


def _buffer_actions(data: MultiAgentReplayBufferSamples, logits: th.Tensor) -> th.Tensor:
    return data.actions


def _policy_actions(data: MultiAgentReplayBufferSamples, logits: th.Tensor) -> th.Tensor:
    return logits.detach().argmax(dim=-1).T


# actor_update.other_actions: what the others play in agent i's actor loss, [batch, n_agents] from a minibatch and
# the actors' logits: their replay-buffer actions (Lowe et al.) or their current actors' greedy actions
OTHER_ACTIONS: dict[str, Callable[[MultiAgentReplayBufferSamples, th.Tensor], th.Tensor]] = {
    "buffer": _buffer_actions,
    "policy": _policy_actions,
}


def logit_penalty(logits: th.Tensor) -> th.Tensor:
    """Each agent's mean squared logit over its valid actions ``[n_agents]`` (see :data:`LOGIT_REGULARIZATION`).

    :param logits: ``[n_agents, batch, max_actions]``, ``-inf`` at invalid actions
    """
    valid = ~th.isneginf(logits)
    return th.where(valid, logits, 0).pow(2).sum(dim=(1, 2)) / valid.sum(dim=(1, 2))
