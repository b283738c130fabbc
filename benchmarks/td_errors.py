"""Where MADDPG's critics' TD errors fall against the Huber loss's bend (|error| = 1), as a training goes on.

The Huber loss (``critic_update.loss: huber``) is squared below an error of 1 and linear above it: it
bounds the pull of a jam's huge errors, but an error above 1 pulls only as hard as one of 1 whatever its
size. This trains MADDPG with an entry of configs/maddpg.yml (``default`` unless ``--config-key`` names
another, merged over it as ``train`` does; no validation; torch on one thread) and prints, for each fifth
of its updates, the median over the updates of each update's quantiles of the critics' absolute TD
errors, the share below 1 and the mean absolute target::

    python benchmarks/td_errors.py --scenario ingolstadt21 --timesteps 1800
    python benchmarks/td_errors.py --scenario ingolstadt21 --timesteps 1800 --reward-scale 0.1
"""

from __future__ import annotations

import argparse
import tempfile

import numpy as np
import torch as th
import yaml

import sb3_maddpg.maddpg.maddpg as maddpg_module
from sb3_maddpg.algos import default_config_file
from sb3_maddpg.config import load_file, resolve
from sb3_maddpg.maddpg import MADDPG
from sb3_maddpg.maddpg.settings import CriticUpdate, settings_of
from sb3_maddpg.training import train

QUANTILES = (0.1, 0.5, 0.9, 0.99)


def recording(loss, rows: list[list[float]]):
    """``loss`` that also appends each call's TD-error quantiles, share below 1 and mean |target| to ``rows``."""

    def recorded(q: th.Tensor, target: th.Tensor, reduction: str = "none") -> th.Tensor:
        errors = (q - target).detach().abs().flatten()
        quantiles = th.quantile(errors, th.tensor(QUANTILES, device=errors.device)).tolist()
        rows.append([*quantiles, float((errors < 1).float().mean()), float(target.abs().mean())])
        return loss(q, target, reduction=reduction)

    return recorded


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="ingolstadt21")
    parser.add_argument("--timesteps", type=int, default=1800, help="network decisions (the schedules follow them)")
    parser.add_argument("--config-key", default="default", help="the entry of configs/maddpg.yml")
    parser.add_argument("--reward-scale", type=float, help="critic_update.reward_scale instead of the entry's")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    file = load_file(default_config_file("maddpg"))
    entry = dict(file[args.config_key], validation=None)  # merged over the file's default, as train() does
    if args.reward_scale is not None:
        entry["critic_update"] = {**(entry.get("critic_update") or {}), "reward_scale": args.reward_scale}
    critic = settings_of(CriticUpdate, resolve({**file, args.config_key: entry}, args.config_key, MADDPG).get("critic_update"))
    rows: list[list[float]] = []
    losses = maddpg_module.CRITIC_LOSSES
    maddpg_module.CRITIC_LOSSES = {**losses, critic.loss: recording(losses[critic.loss], rows)}
    with tempfile.TemporaryDirectory(prefix="td_errors_") as tmp:
        config = f"{tmp}/maddpg.yml"
        with open(config, "w") as out:
            yaml.safe_dump({**file, args.config_key: entry}, out, sort_keys=False)
        train("maddpg", args.scenario, f"{tmp}/run", config_file=config, config_key=args.config_key, timesteps=args.timesteps,
              seed=args.seed, threads=1, progress_bar=False)  # fmt: skip
    if not rows:
        raise SystemExit(f"no update in {args.timesteps} decisions: give more --timesteps than the entry's learning_starts")
    table = np.array(rows)
    print(f"{args.scenario}, {critic.loss} loss, reward scale {critic.reward_scale}, {len(table)} updates")
    print("updates      | " + " ".join(f"p{round(q * 100)}".rjust(7) for q in QUANTILES) + " | below 1 | mean |target|")
    for part in np.array_split(np.arange(len(table)), 5):
        med = np.median(table[part], axis=0)
        cells = " ".join(f"{v:7.2f}" for v in med[: len(QUANTILES)])
        print(f"{part[0]:5d}-{part[-1]:5d}  | {cells} | {med[-2]:7.2f} | {med[-1]:.1f}")


if __name__ == "__main__":
    main()
