"""MADDPG's update on a shipped entry's networks: the current kernels against the ones before, side by side.

The update of grid4x4's entry as docs/speed.md measured it (16 lights, neighbourhood critics with an
own-action head, which the default has since dropped, one shared actor, the exact expected gradient) and
of cologne8's (8 lights, separate actors) at batch 512, on a replay buffer filled by playing the
network. ``before`` is the same model with the faster paths turned off: critics that multiply the whole
joint input under a mask (instead of only what they read), stacked layers that copy a shared network's
weights once per agent and add their bias in a pass of its own (instead of a view of the weights and the
bias inside the matmul), and Adam without its fused kernel. Both start from the same weights and draw
the same batches; the script prints the milliseconds per update for each thread count, the speed-up, and
the largest difference between the two models' critic gradients in one update from the same weights and
batch, relative to the largest gradient (``tests/test_maddpg_update.py`` holds the updates to the
reference within 1e-5).

    python benchmarks/update_speedup.py [--scenarios grid4x4,cologne8] [--threads 1 2] [--updates 30] [--busy N]
"""

from __future__ import annotations

import argparse
import contextlib
import subprocess
import sys
import time
from collections.abc import Iterator

import numpy as np
import torch as th

from sb3_maddpg import make_env
from sb3_maddpg.common.torch_layers import StackedLinear
from sb3_maddpg.maddpg import MADDPG, critic_inputs

ENTRIES = {  # the entries' policy settings when docs/speed.md measured them (own-action heads, since dropped)
    "grid4x4": dict(critic_input="neighbours", share_actor=True, own_action_head=True),
    "cologne8": dict(critic_input="neighbours", own_action_head=True),
}


def _copied_per_row(self: StackedLinear, x: th.Tensor, index: th.Tensor | None = None) -> th.Tensor:
    if index is None:
        return th.matmul(x, self.weight) + self.bias
    return th.matmul(x, self.weight[index]) + self.bias[index]


@contextlib.contextmanager
def before() -> Iterator[None]:
    """The update as it was: dense masked critics and per-row copies of a shared layer (Adam unfused by the caller)."""
    sparse, forward = critic_inputs.SPARSE_READS, StackedLinear.forward
    critic_inputs.SPARSE_READS, StackedLinear.forward = 0.0, _copied_per_row
    try:
        yield
    finally:
        critic_inputs.SPARSE_READS, StackedLinear.forward = sparse, forward


def model(env, scenario: str, fused: bool) -> MADDPG:
    kwargs = dict(ENTRIES[scenario], optimizer_kwargs={} if fused else dict(fused=False))
    return MADDPG(env, learning_starts=400, seed=0, actor_update=dict(gradient="expected"), policy_kwargs=kwargs)


def timed_updates(m: MADDPG, updates: int, seed: int) -> float:
    """Milliseconds per update over ``updates`` updates, batches drawn from ``seed``."""
    np.random.seed(seed)
    th.manual_seed(seed)
    start = time.perf_counter()
    m.train(gradient_steps=updates, batch_size=512)
    return (time.perf_counter() - start) / updates * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenarios", default="grid4x4,cologne8")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--updates", type=int, default=30)
    parser.add_argument("--busy", type=int, default=0, help="busy processes beside the timing (a loaded machine)")
    args = parser.parse_args()
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.busy)]
    try:
        run(args)
    finally:
        for process in busy:
            process.kill()


def run(args: argparse.Namespace) -> None:
    print(f"{'scenario':<9} {'threads':>7} {'before ms':>10} {'now ms':>8} {'speed-up':>9} {'grad diff':>9}")
    for scenario in args.scenarios.split(","):
        env = make_env(scenario)
        now = model(env, scenario, fused=True)
        now.learn(400)  # fills the buffer by playing the network, no update yet
        env.close()
        with before():
            old = model(env, scenario, fused=False)
        old.replay_buffer = now.replay_buffer
        old.set_logger(now.logger)  # it never learned: no logger of its own
        start = {k: v.clone() for k, v in now.policy.state_dict().items()}
        for threads in args.threads:
            th.set_num_threads(threads)
            times = {}
            for name, m in (("now", now), ("before", old)):
                m.policy.load_state_dict(start)
                m.policy.actor.optimizer.state.clear()
                m.policy.critic.optimizer.state.clear()
                timed_updates(m, 3, seed=1)  # warm-up
                m.policy.load_state_dict(start)
                m.policy.actor.optimizer.state.clear()
                m.policy.critic.optimizer.state.clear()
                with before() if name == "before" else contextlib.nullcontext():
                    times[name] = timed_updates(m, args.updates, seed=2)
            for name, m in (("now", now), ("before", old)):  # one update from the same weights and batch
                m.policy.load_state_dict(start)
                m.policy.actor.optimizer.state.clear()
                m.policy.critic.optimizer.state.clear()
                with before() if name == "before" else contextlib.nullcontext():
                    timed_updates(m, 1, seed=3)
            # the critics' gradients of that update (taken at the same weights; Adam's first step moves every
            # weight by about its learning rate whatever the gradient's size, so the weights would not tell)
            grads = [(a.grad, b.grad) for a, b in zip(now.critic.parameters(), old.critic.parameters(), strict=True)]
            diff = max(((a - b).abs().max() / a.abs().max()).item() for a, b in grads)
            speedup = times["before"] / times["now"]
            print(f"{scenario:<9} {threads:>7} {times['before']:>10.1f} {times['now']:>8.1f} {speedup:>8.2f}x {diff:>9.1e}")


if __name__ == "__main__":
    main()
