"""Time of one full MADDPG update against the number of agents N.

One update = every agent's critic and actor gradient step plus the soft target update, at batch 512,
on a synthetic game (20 observations and 4 actions per agent). Three implementations run side by
side in the same process:

- ``batched``: :class:`sb3_maddpg.maddpg.MADDPG`, N separate critics as stacked networks
- ``shared``: the same with ``policy_kwargs=dict(share_critic=True)`` (one critic with an agent id)
- ``loop``: :class:`LoopMADDPG` below, the straightforward implementation with one ``nn.Module`` per
  agent and a Python loop over agents (as most MADDPG codes); it is also the readable reference
  that ``tests/test_maddpg_update.py`` checks the batched update against.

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
from sb3_maddpg.maddpg.maddpg import LOGIT_REGULARIZATION
from sb3_maddpg.maddpg.policies import MADDPGPolicy, gumbel_noise


class LoopMADDPG:
    """MADDPG with one actor and one critic ``nn.Module`` per agent, updated one agent after the other.

    Same networks, losses and hyperparameters as :class:`~sb3_maddpg.maddpg.MADDPG` with K = 1.

    :param layout: the agents
    :param hidden: hidden layer sizes
    :param share_critic: one critic with an agent-id input for all agents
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
        lr: float = 1e-3,
        gamma: float = 0.95,
        tau: float = 0.01,
        max_grad_norm: float = 1.0,
        optimizer_kwargs: dict | None = None,
    ) -> None:
        self.layout, self.share_critic = layout, share_critic
        self.gamma, self.tau, self.max_grad_norm = gamma, tau, max_grad_norm
        n = layout.n_agents
        self.offsets = [sum(layout.n_actions[:i]) for i in range(n)]
        critic_in = layout.obs_dim + sum(layout.n_actions) + (n if share_critic else 0)
        self.actors = [self._mlp(o, hidden, a, batch_norm=True) for o, a in zip(layout.obs_sizes, layout.n_actions)]
        self.critics = [self._mlp(critic_in, hidden, 1, batch_norm=False) for _ in range(1 if share_critic else n)]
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

    @classmethod
    def from_policy(cls, policy: MADDPGPolicy, **kwargs) -> LoopMADDPG:
        """A loop implementation with the weights of a (K = 1) batched policy.

        :param policy: the batched policy to copy
        :param kwargs: the other :class:`LoopMADDPG` arguments
        """
        assert policy.n_sub_policies == 1
        kwargs.setdefault("optimizer_kwargs", policy.optimizer_kwargs)
        loop = cls(policy.agent_layout, tuple(policy.actor_arch), policy.share_critic, **kwargs)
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
                first = stacked.input_layer.weight[j].T
                if policy.share_critic:
                    first = th.cat([first, stacked.agent_id[0].T], dim=1)
                linears[0].weight.data.copy_(first)
                linears[0].bias.data.copy_(stacked.input_layer.bias[j, 0])
                rest = [m for m in stacked.head if hasattr(m, "weight")]
                for layer, src in zip(linears[1:], rest):
                    layer.weight.data.copy_(src.weight[j].T)
                    layer.bias.data.copy_(src.bias[j, 0])
        for m in loop.actors + loop.critics:
            m.train()
        return loop

    def _critic_input(self, obs: th.Tensor, actions: list[th.Tensor], agent: int) -> th.Tensor:
        parts = [obs, *actions]
        if self.share_critic:
            parts.append(F.one_hot(th.full((obs.shape[0],), agent), self.layout.n_agents).float())
        return th.cat(parts, dim=1)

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
        max_actions = max(layout.n_actions)
        noise = gumbel_noise(th.empty(n, data.observations.shape[0], max_actions))  # the batched update's one draw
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
                next_q = self.critic_targets[j](self._critic_input(data.next_observations, next_actions, i)).squeeze(1)
                y = data.rewards[:, i] + self.gamma * (1 - data.dones[:, 0]) * next_q
            q = self.critics[j](self._critic_input(data.observations, buffer_actions, i)).squeeze(1)
            critic_losses.append(F.mse_loss(q, y))
            if not self.share_critic:
                self._step(self.critics[i], self.critic_optims[i], critic_losses[i])
        if self.share_critic:
            self._step(self.critics[0], self.critic_optims[0], th.stack(critic_losses).mean())
        for i in range(n):
            logits = self.actors[i](local[i])
            soft = th.softmax(logits + noise[i, :, : layout.n_actions[i]], dim=1)
            own = F.one_hot(soft.argmax(1), layout.n_actions[i]).float() - soft.detach() + soft
            actions = [own if k == i else a for k, a in enumerate(buffer_actions)]
            critic = self.critics[0 if self.share_critic else i]
            loss = (
                -critic(self._critic_input(data.observations, actions, i)).mean() + LOGIT_REGULARIZATION * logits.pow(2).mean()
            )
            self._step(self.actors[i], self.actor_optims[i], loss)
        with th.no_grad():
            for m, t in zip(self.actors + self.critics, self.actor_targets + self.critic_targets):
                for p, tp in zip(m.parameters(), t.parameters()):
                    tp.lerp_(p, self.tau)
                for b, tb in zip(m.buffers(), t.buffers()):
                    tb.copy_(b)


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
