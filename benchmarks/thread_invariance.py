"""Which operators of one MADDPG update give other bits on more threads: each op runs on 1 and on N threads.

A training takes one torch thread less while a validation plays beside it (docs/speed.md, Threads), so
its update must not depend on the thread count. This script fills a replay buffer by playing a
scenario with the YAML ``default``'s settings, then runs one update and a few rollout steps under a
``TorchDispatchMode`` that computes every operator twice, on copies of its inputs, on 1 and on N
threads, and prints each operator (with its input shapes) whose results differ. Random operators run
once. ``tests/test_maddpg_update.py`` checks the end result (whole updates, bit for bit) on a
synthetic game; this finds the operator to change when it fails.

    python benchmarks/thread_invariance.py [--scenario grid4x4] [--threads 16] [--policy-kwargs "dict(share_critic=True)"]
"""

from __future__ import annotations

import argparse
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

import torch as th
from stable_baselines3.common.vec_env import DummyVecEnv
from torch.utils._python_dispatch import TorchDispatchMode
from torch.utils._pytree import tree_map

from sb3_maddpg import MADDPG, make_env
from sb3_maddpg.algos import default_config_file
from sb3_maddpg.model_builder import build_model, run_hyperparams

RANDOM = ("uniform", "normal", "exponential", "bernoulli", "rand")  # drawn once: a second draw differs anyway


def _copy(value: Any) -> Any:
    return value.clone() if isinstance(value, th.Tensor) else value


def _tensors(value: Any) -> list[th.Tensor]:
    values = value if isinstance(value, (tuple, list)) else [value]
    return [v for v in values if isinstance(v, th.Tensor)]


class TwoThreadCounts(TorchDispatchMode):
    """Runs every operator on 1 thread (the result the program goes on with) and on ``threads``, and counts
    the operators whose floating-point results differ.

    :param threads: the other thread count
    """

    def __init__(self, threads: int) -> None:
        super().__init__()
        self.threads = threads
        self.differ: Counter[tuple[str, str]] = Counter()

    def __torch_dispatch__(
        self, func: Any, types: Any, args: tuple[Any, ...] = (), kwargs: dict[str, Any] | None = None
    ) -> Any:
        kwargs = kwargs or {}
        name = str(func)
        if any(word in name for word in RANDOM):
            return func(*args, **kwargs)
        in_place = name.split(".")[1].endswith("_") if "." in name else False
        other_args, other_kwargs = tree_map(_copy, args), tree_map(_copy, kwargs)
        th.set_num_threads(self.threads)
        other = func(*other_args, **other_kwargs)
        th.set_num_threads(1)
        result = func(*args, **kwargs)
        mine, theirs = (args[0], other_args[0]) if in_place else (result, other)
        for a, b in zip(_tensors(mine), _tensors(theirs)):
            if a.dtype.is_floating_point and a.shape == b.shape and not th.equal(a, b):
                shapes = [tuple(t.shape) for t in _tensors(list(args))]
                self.differ[(name, str(shapes))] += 1
        return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="grid4x4")
    parser.add_argument("--threads", type=int, default=16, help="the thread count compared with one")
    parser.add_argument("--policy-kwargs", default="dict()", help="over the default's policy_kwargs")
    args = parser.parse_args()
    hyperparams, where = run_hyperparams(default_config_file("maddpg"), "default", args.scenario, MADDPG, None)
    hyperparams.pop("validation", None)
    hyperparams["policy_kwargs"] = {**hyperparams["policy_kwargs"], **eval(args.policy_kwargs)}
    venv = DummyVecEnv([lambda: make_env(args.scenario, **hyperparams["env_kwargs"])])
    logs = tempfile.TemporaryDirectory()  # the model's TensorBoard folder, unused
    model = build_model(MADDPG, hyperparams, venv, 0, 0, Path(logs.name), where)
    th.set_num_threads(1)
    model.learn(model.learning_starts + 40)
    check = TwoThreadCounts(args.threads)
    with check:
        model.train(gradient_steps=1, batch_size=model.batch_size)
        model.learn(8, reset_num_timesteps=False)  # rollout steps (and the updates among them)
    venv.close()
    logs.cleanup()
    for (name, shapes), count in sorted(check.differ.items()):
        print(f"{count:3d}x {name} {shapes}")
    differ = len(check.differ)
    print(f"{args.scenario}, {hyperparams['policy_kwargs']}: {differ} operators differ on 1 and {args.threads} threads")


if __name__ == "__main__":
    main()
