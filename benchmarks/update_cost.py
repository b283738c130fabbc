"""Time of one full MADDPG update against the number of agents N.

One update = every agent's critic and actor gradient step plus the soft target update, at batch 512,
on a synthetic game (20 observations and 4 actions per agent). Three implementations run side by
side in the same process:

- ``batched``: :class:`sb3_maddpg.maddpg.MADDPG`, N separate critics as stacked networks
- ``shared``: the same with ``policy_kwargs=dict(share_critic=True)`` (one critic with an agent id)
- ``loop``: :class:`LoopMADDPG` below, the straightforward implementation with one ``nn.Module`` per
  agent and a Python loop over agents (as most MADDPG codes); it is also the readable reference
  that ``tests/test_maddpg_update.py`` checks the batched update against, for every critic variant
  (input kind x shared x head) and actor objective.

Run: ``python benchmarks/update_cost.py [--threads T] [--agents 1 4 8 16 32 64]``
"""

from __future__ import annotations

import argparse
import copy
import os
import time

import torch as th
import torch.nn.functional as F
from torch import nn

from sb3_maddpg.common.agent_layout import AgentLayout
from sb3_maddpg.common.buffers import MultiAgentReplayBufferSamples
from sb3_maddpg.common.envs import CueMatchingEnv
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.objectives import LOGIT_REGULARIZATION
from sb3_maddpg.maddpg.policies import MADDPGPolicy, gumbel_noise


class LoopMADDPG:
    """MADDPG with one actor and one critic ``nn.Module`` per agent, updated one agent after the other.

    Same networks, losses and hyperparameters as :class:`~sb3_maddpg.maddpg.MADDPG` with K = 1, for
    every critic variant and actor objective; each critic builds the input it reads explicitly (no
    masks, blocks or pre-activation corrections): ``joint``, its own and neighbours' observations and
    actions in agent order (``neighbours``), its own block and one block per neighbour slot
    (``neighbours`` shared), its own block and the neighbours' mean block (``mean-field``); a shared
    critic also reads the agent's one-hot id. An own-action head reads the own action as zero and
    gives one value per own phase.

    :param layout: the agents (and their neighbours)
    :param hidden: hidden layer sizes
    :param share_critic: one critic with an agent-id input for all agents
    :param critic_input: ``"joint"``, ``"neighbours"`` or ``"mean-field"``
    :param own_action_head: each critic gives one value per own phase
    :param gradient: the actor objective, ``"gumbel"`` or ``"expected"``
    :param other_actions: what the others play in the actor loss, ``"buffer"`` or ``"policy"``
    :param lr: Adam learning rate
    :param gamma: discount factor
    :param tau: soft update coefficient
    :param max_grad_norm: per-agent gradient clipping value
    :param optimizer_kwargs: Adam keyword arguments
    """

    def __init__(
        self,
        layout: AgentLayout,
        hidden: tuple[int, ...] = (64, 64),
        share_critic: bool = False,
        critic_input: str = "joint",
        own_action_head: bool = False,
        gradient: str = "gumbel",
        other_actions: str = "buffer",
        lr: float = 1e-3,
        gamma: float = 0.95,
        tau: float = 0.01,
        max_grad_norm: float = 1.0,
        optimizer_kwargs: dict | None = None,
    ) -> None:
        self.layout, self.share_critic, self.critic_input, self.own_action_head = (
            layout,
            share_critic,
            critic_input,
            own_action_head,
        )
        self.gradient, self.other_actions = gradient, other_actions
        self.gamma, self.tau, self.max_grad_norm = gamma, tau, max_grad_norm
        n = layout.n_agents
        self.max_obs, self.max_actions = max(layout.obs_sizes), max(layout.n_actions)
        self.offsets = [sum(layout.n_actions[:i]) for i in range(n)]
        n_out = self.max_actions if own_action_head else 1
        self.actors = [self._mlp(o, hidden, a, batch_norm=True) for o, a in zip(layout.obs_sizes, layout.n_actions)]
        sizes = [self._critic_size(i) for i in range(1 if share_critic else n)]
        self.critics = [self._mlp(size, hidden, n_out, batch_norm=False) for size in sizes]
        self.actor_targets = [copy.deepcopy(m).eval() for m in self.actors]
        self.critic_targets = [copy.deepcopy(m).eval() for m in self.critics]
        self.actor_optims = [th.optim.Adam(m.parameters(), lr=lr, **(optimizer_kwargs or {})) for m in self.actors]
        self.critic_optims = [th.optim.Adam(m.parameters(), lr=lr, **(optimizer_kwargs or {})) for m in self.critics]

    @staticmethod
    def _mlp(n_in: int, hidden: tuple[int, ...], n_out: int, batch_norm: bool) -> nn.Sequential:
        layers: list[nn.Module] = []
        for d_in, d_out in zip((n_in, *hidden[:-1]), hidden):
            layers += [nn.Linear(d_in, d_out), nn.LeakyReLU()]
        layers.append(nn.Linear(hidden[-1], n_out))
        if batch_norm:  # phase scores -> batch norm -> output scaling
            layers += [nn.BatchNorm1d(n_out), nn.Linear(n_out, n_out)]
        return nn.Sequential(*layers)

    def _members(self, i: int) -> list[int]:
        """The agents whose observations and actions critic i reads under ``neighbours``, in agent order."""
        return sorted((i, *self.layout.neighbours[i]))

    def _n_blocks(self) -> int:
        if self.critic_input == "mean-field":
            return 2
        return 1 + max((1 + s for i in range(self.layout.n_agents) for s in self.layout.slots_of(i)), default=0)

    def _critic_size(self, i: int) -> int:
        layout = self.layout
        if self.critic_input == "joint":
            size = layout.obs_dim + sum(layout.n_actions)
        elif self.critic_input == "neighbours" and not self.share_critic:
            size = sum(layout.obs_sizes[j] + layout.n_actions[j] for j in self._members(i))
        else:  # blocks
            size = self._n_blocks() * (self.max_obs + self.max_actions)
        return size + (layout.n_agents if self.share_critic else 0)

    def _first_layer_rows(self, i: int) -> th.Tensor | None:
        """The rows of the batched first layer that critic i's input meets (None: all of them, in order)."""
        if self.critic_input != "neighbours" or self.share_critic:
            return None
        layout = self.layout
        obs = [th.arange(layout.obs_slices[j].start, layout.obs_slices[j].stop) for j in self._members(i)]
        actions = [layout.obs_dim + self.offsets[j] + th.arange(layout.n_actions[j]) for j in self._members(i)]
        return th.cat(obs + actions)

    @classmethod
    def from_policy(cls, policy: MADDPGPolicy, **kwargs) -> LoopMADDPG:
        """A loop implementation with the weights of a (K = 1) batched policy.

        :param policy: the batched policy to copy
        :param kwargs: the other :class:`LoopMADDPG` arguments
        """
        assert policy.n_sub_policies == 1
        kwargs.setdefault("optimizer_kwargs", policy.optimizer_kwargs)
        critic = dict(
            share_critic=policy.share_critic, critic_input=policy.critic_input, own_action_head=policy.own_action_head
        )
        loop = cls(policy.agent_layout, tuple(policy.actor_arch), **critic, **kwargs)
        for i, (o, a) in enumerate(zip(policy.agent_layout.obs_sizes, policy.agent_layout.n_actions)):
            for module, stacked in ((loop.actors[i], policy.actor), (loop.actor_targets[i], policy.actor_target)):
                linears = [m for m in stacked.hidden if hasattr(m, "weight")] + [stacked.scores]
                for layer, src, d_in in zip(
                    [m for m in module if isinstance(m, nn.Linear)][:-1], linears, [o, *policy.actor_arch]
                ):
                    layer.weight.data.copy_(src.weight[i, :d_in, : layer.out_features].T)
                    layer.bias.data.copy_(src.bias[i, 0, : layer.out_features])
                bn, scale = module[-2], module[-1]
                for name in ("weight", "bias", "running_mean", "running_var"):
                    getattr(bn, name).data.copy_(getattr(stacked.batch_norm, name)[i, 0, :a])
                scale.weight.data.copy_(stacked.scale.weight[i, :a, :a].T)
                scale.bias.data.copy_(stacked.scale.bias[i, 0, :a])
        for j in range(len(loop.critics)):
            for module, stacked in ((loop.critics[j], policy.critic), (loop.critic_targets[j], policy.critic_target)):
                linears = [m for m in module if isinstance(m, nn.Linear)]
                rows = loop._first_layer_rows(j)
                first = stacked.input_layer.weight[j] if rows is None else stacked.input_layer.weight[j, rows]
                if policy.share_critic:
                    first = th.cat([first, stacked.agent_id[0]])
                linears[0].weight.data.copy_(first.T)
                linears[0].bias.data.copy_(stacked.input_layer.bias[j, 0])
                rest = [m for m in stacked.head if hasattr(m, "weight")]
                for layer, src in zip(linears[1:], rest):
                    layer.weight.data.copy_(src.weight[j].T)
                    layer.bias.data.copy_(src.bias[j, 0])
        for m in loop.actors + loop.critics:
            m.train()
        return loop

    def _pad(self, x: th.Tensor, size: int) -> th.Tensor:
        return F.pad(x, (0, size - x.shape[1]))

    def _critic_input(self, obs: th.Tensor, actions: list[th.Tensor], agent: int) -> th.Tensor:
        """What critic ``agent`` reads, with every agent's (one-hot or relaxed) action ``actions``."""
        layout = self.layout
        if self.own_action_head:  # the own action selects an output instead
            actions = [th.zeros_like(a) if j == agent else a for j, a in enumerate(actions)]
        local = [obs[:, s] for s in layout.obs_slices]
        near = layout.neighbours[agent] if layout.neighbours is not None else ()
        if self.critic_input == "joint":
            parts = [obs, *actions]
        elif self.critic_input == "neighbours" and not self.share_critic:
            members = self._members(agent)
            parts = [local[j] for j in members] + [actions[j] for j in members]
        else:
            block = [self._pad(local[agent], self.max_obs), self._pad(actions[agent], self.max_actions)]
            if self.critic_input == "mean-field":
                mean_obs = th.stack([self._pad(local[j], self.max_obs) for j in near]).mean(0)
                parts = [*block, mean_obs, th.stack([self._pad(actions[j], self.max_actions) for j in near]).mean(0)]
            else:  # one block per neighbour slot, zero where the agent has none
                slots = [[th.zeros_like(block[0]), th.zeros_like(block[1])] for _ in range(self._n_blocks() - 1)]
                for j, slot in zip(near, layout.slots_of(agent)):
                    slots[slot] = [self._pad(local[j], self.max_obs), self._pad(actions[j], self.max_actions)]
                parts = block + [x for pair in slots for x in pair]
        if self.share_critic:
            parts.append(F.one_hot(th.full((obs.shape[0],), agent), layout.n_agents).float())
        return th.cat(parts, dim=1)

    def _q(self, critic: nn.Module, obs: th.Tensor, actions: list[th.Tensor], agent: int) -> th.Tensor:
        """Q of agent ``agent`` under ``actions`` ``[batch]``."""
        out = critic(self._critic_input(obs, actions, agent))
        if self.own_action_head:
            return (out[:, : self.layout.n_actions[agent]] * actions[agent]).sum(1)
        return out.squeeze(1)

    def _step(self, module: nn.Module, optim: th.optim.Optimizer, loss: th.Tensor) -> None:
        optim.zero_grad()
        loss.backward()
        nn.utils.clip_grad_norm_(module.parameters(), self.max_grad_norm)
        optim.step()

    def update(self, data: MultiAgentReplayBufferSamples) -> None:
        """One gradient step of every critic and actor, then the soft target update.

        :param data: a minibatch (every agent uses the same one, as the batched update)
        """
        layout, n = self.layout, self.layout.n_agents
        local = [data.observations[:, s] for s in layout.obs_slices]
        next_local = [data.next_observations[:, s] for s in layout.obs_slices]
        buffer_actions = [F.one_hot(data.actions[:, i], a).float() for i, a in enumerate(layout.n_actions)]
        with th.no_grad():
            next_actions = [
                F.one_hot(m(o).argmax(1), a).float() for m, o, a in zip(self.actor_targets, next_local, layout.n_actions)
            ]
        critic_losses = []
        for i in range(n):
            j = 0 if self.share_critic else i
            with th.no_grad():
                next_q = self._q(self.critic_targets[j], data.next_observations, next_actions, i)
                y = data.rewards[:, i] + self.gamma * (1 - data.dones[:, 0]) * next_q
            q = self._q(self.critics[j], data.observations, buffer_actions, i)
            critic_losses.append(F.mse_loss(q, y))
            if not self.share_critic:
                self._step(self.critics[i], self.critic_optims[i], critic_losses[i])
        if self.share_critic:
            self._step(self.critics[0], self.critic_optims[0], th.stack(critic_losses).mean())
        logits = [actor(o) for actor, o in zip(self.actors, local)]
        played = buffer_actions
        if self.other_actions == "policy":
            played = [F.one_hot(x.detach().argmax(1), a).float() for x, a in zip(logits, layout.n_actions)]
        if self.gradient == "gumbel":  # the batched update's one draw
            noise = gumbel_noise(th.empty(n, data.observations.shape[0], self.max_actions))
        for i in range(n):
            critic = self.critics[0 if self.share_critic else i]
            if self.gradient == "gumbel":
                soft = th.softmax(logits[i] + noise[i, :, : layout.n_actions[i]], dim=1)
                own = F.one_hot(soft.argmax(1), layout.n_actions[i]).float() - soft.detach() + soft
                q = self._q(critic, data.observations, _replaced(played, i, own), i)
            else:  # the expected Q over agent i's phases, the critic's values of each held fixed
                with th.no_grad():
                    phases = th.eye(layout.n_actions[i]).unsqueeze(1).expand(-1, data.observations.shape[0], -1)
                    values = [
                        self._q(critic, data.observations, [p if k == i else a for k, a in enumerate(played)], i)
                        for p in phases
                    ]
                q = (th.softmax(logits[i], dim=1) * th.stack(values, dim=1)).sum(1)
            loss = -q.mean() + LOGIT_REGULARIZATION * logits[i].pow(2).mean()
            self._step(self.actors[i], self.actor_optims[i], loss)
        with th.no_grad():
            for m, t in zip(self.actors + self.critics, self.actor_targets + self.critic_targets):
                for p, tp in zip(m.parameters(), t.parameters()):
                    tp.lerp_(p, self.tau)
                for b, tb in zip(m.buffers(), t.buffers()):
                    tb.copy_(b)


def _replaced(actions: list[th.Tensor], agent: int, own: th.Tensor) -> list[th.Tensor]:
    """The actions with agent ``agent``'s replaced by ``own``."""
    return [own if k == agent else a for k, a in enumerate(actions)]


def time_call(fn, repeats: int) -> float:
    """Best wall time of ``fn()`` in milliseconds over ``repeats`` calls, after one warm-up call (the least disturbed)."""
    fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times) * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--agents", type=int, nargs="+", default=[1, 4, 8, 16, 32, 64])
    parser.add_argument("--threads", type=int, default=os.cpu_count())
    parser.add_argument("--batch-size", type=int, default=512)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    th.set_num_threads(args.threads)
    print(f"torch {th.__version__}, {th.get_num_threads()} threads, batch {args.batch_size}, 20 obs and 4 actions per agent")
    print(f"{'N':>3} | {'loop ms':>9} | {'batched ms':>10} | {'shared ms':>9} | loop/batched | loop/shared")
    shared_times = {}
    for n in args.agents:
        env = CueMatchingEnv(n_agents=n, n_actions=4, n_distractors=16)
        models = {
            share: MADDPG(env, learning_starts=1000, seed=0, policy_kwargs=dict(share_critic=share)).learn(1000)
            for share in (False, True)
        }
        buffer = models[False].replay_buffer
        loop = LoopMADDPG(env.agent_layout)
        loop_ms = time_call(lambda loop=loop, buffer=buffer: loop.update(buffer.sample(args.batch_size)), args.repeats)
        batched_ms, shared_ms = (
            time_call(lambda m=m: m.train(gradient_steps=1, batch_size=args.batch_size), args.repeats) for m in models.values()
        )
        shared_times[n] = shared_ms
        ratios = f"{loop_ms / batched_ms:>11.1f}x | {loop_ms / shared_ms:>10.1f}x"
        print(f"{n:>3} | {loop_ms:>9.1f} | {batched_ms:>10.1f} | {shared_ms:>9.1f} | {ratios}")
    if 16 in shared_times and 64 in shared_times:
        print(f"shared critic, N=64 vs N=16: {shared_times[64] / shared_times[16]:.1f}x the time for 4x the agents")


if __name__ == "__main__":
    main()
