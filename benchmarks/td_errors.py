"""Where MADDPG's critics' TD errors fall against the Huber loss's bend (|error| = 1), as a training goes on.

The Huber loss (``critic_update.loss: huber``) is squared below an error of 1 and linear above it: it
bounds the pull of a jam's huge errors, but an error above 1 pulls only as hard as one of 1 whatever its
size. This trains MADDPG with an entry's settings (the YAML ``default`` unless ``--config-key`` says
otherwise; no validation) and prints, for each fifth of its updates, the median over the updates of each
update's quantiles of the critics' absolute TD errors, the share below 1 and the mean absolute target::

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
from sb3_maddpg.config import load_file
from sb3_maddpg.training import train

QUANTILES = (0.1, 0.5, 0.9, 0.99)


def recording(loss, rows: list[list[float]]):
    """``loss`` that also appends each call's TD-error quantiles, share below 1 and mean |target| to ``rows``."""

    def recorded(q: th.Tensor, target: th.Tensor, reduction: str = "none") -> th.Tensor:
        errors = (q - target).detach().abs().flatten()
        quantiles = th.quantile(errors, th.tensor(QUANTILES)).tolist()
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

    entry = dict(load_file(default_config_file("maddpg"))[args.config_key], validation=None)
    critic = dict(entry.get("critic_update") or {})
    if args.reward_scale is not None:
        critic["reward_scale"] = args.reward_scale
    entry["critic_update"] = critic
    loss = critic.get("loss", "mse")
    rows: list[list[float]] = []
    maddpg_module.CRITIC_LOSSES = {**maddpg_module.CRITIC_LOSSES, loss: recording(maddpg_module.CRITIC_LOSSES[loss], rows)}
    with tempfile.TemporaryDirectory(prefix="td_errors_") as tmp:
        config = f"{tmp}/entry.yml"
        with open(config, "w") as file:
            yaml.safe_dump({args.config_key: entry}, file)
        train("maddpg", args.scenario, f"{tmp}/run", config_file=config, config_key=args.config_key, timesteps=args.timesteps,
              seed=args.seed, threads=1, progress_bar=False)  # fmt: skip
    table = np.array(rows)
    print(f"{args.scenario}, {loss} loss, reward scale {critic.get('reward_scale', 1.0)}, {len(table)} updates")
    print("updates      | " + " ".join(f"p{round(q * 100)}".rjust(7) for q in QUANTILES) + " | below 1 | mean |target|")
    for part in np.array_split(np.arange(len(table)), 5):
        med = np.median(table[part], axis=0)
        cells = " ".join(f"{v:7.2f}" for v in med[: len(QUANTILES)])
        print(f"{part[0]:5d}-{part[-1]:5d}  | {cells} | {med[-2]:7.2f} | {med[-1]:.1f}")


if __name__ == "__main__":
    main()
