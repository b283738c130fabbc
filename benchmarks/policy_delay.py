"""The cost of MADDPG's gradient step with a policy delay (``actor_update.delay``), side by side.

With a delay of d the critics step every gradient step, the actors and the target networks every d-th
(TD3's ``policy_delay``). This builds the YAML default's model on a network (its critics, shared actors
and exact expected gradient; random phases fill the replay buffer), then times the same gradient steps
from the same weights with each delay in turn, the delays interleaved over rounds, and prints each
delay's milliseconds per step (the median of the rounds) and its ratio to a delay of 1.

    python benchmarks/policy_delay.py [--scenario grid4x4] [--delays 1 2 3] [--steps 40] [--rounds 3] [--threads 1]
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import statistics
import time

import torch as th

from sb3_maddpg import make_env
from sb3_maddpg.algos import default_config_file
from sb3_maddpg.common.memory import reuse_freed_memory
from sb3_maddpg.config import load_file, resolve
from sb3_maddpg.maddpg import MADDPG


def default_model(scenario: str) -> MADDPG:
    """The YAML default's model on ``scenario``, its replay buffer filled with an episode of random phases."""
    entry = resolve(load_file(default_config_file("maddpg")), "default", MADDPG)
    env = make_env(scenario)
    keys = ("policy_kwargs", "actor_update", "critic_update")
    model = MADDPG(env, learning_starts=10**9, seed=0, **{k: entry[k] for k in keys if k in entry})
    model.learn(400)
    model.policy.set_training_mode(True)
    return model


def step_ms(model: MADDPG, state: dict, delay: int, steps: int) -> float:
    """Milliseconds per gradient step over ``steps`` steps from ``state`` with a policy delay of ``delay``."""
    model.actor_update = dataclasses.replace(model.actor_update, delay=delay)
    model.policy.load_state_dict(state)
    th.manual_seed(0)
    warm_up = 2
    for step in range(warm_up + steps):
        if step == warm_up:
            start = time.perf_counter()
        model._n_updates += 1
        model._update(model.replay_buffer.sample(model.batch_size))
    return (time.perf_counter() - start) / steps * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="grid4x4")
    parser.add_argument("--delays", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--steps", type=int, default=40, help="gradient steps timed per delay and round")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    th.set_num_threads(args.threads)
    reuse_freed_memory()  # as a training does
    model = default_model(args.scenario)
    state = copy.deepcopy(model.policy.state_dict())
    times: dict[int, list[float]] = {d: [] for d in args.delays}
    for _ in range(args.rounds):
        for delay in args.delays:
            times[delay].append(step_ms(model, state, delay, args.steps))
    base = statistics.median(times[args.delays[0]])
    print(f"{args.scenario}, the YAML default's model, batch {model.batch_size}, {args.threads} thread(s):")
    for delay, values in times.items():
        median = statistics.median(values)
        rounds = ", ".join(f"{v:.1f}" for v in values)
        ratio = f"{median / base:.2f} of delay {args.delays[0]}"
        print(f"  delay {delay}: {median:.1f} ms per gradient step (rounds {rounds}), {ratio}")


if __name__ == "__main__":
    main()
