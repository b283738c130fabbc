"""Which observation learns better: MADDPG (Table 1 settings) with the `lanes` and `paper` states.

For each observation, trains MADDPG with seed 0 for a budget of env steps, then prints the mean
`delay_mean` (s/veh) over evaluation seeds 0-2 beside random and max-pressure control under the
same env settings.

    python benchmarks/observation_ablation.py --scenario tiny --timesteps 1500 --learning-starts 100 --preset resco
    python benchmarks/observation_ablation.py --scenario cologne8 --timesteps 7200 --learning-starts 360
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from sb3_maddpg import MADDPG, make_env
from sb3_maddpg.evaluation import evaluate

SEEDS = (0, 1, 2)


def mean_delay(controller, scenario: str, env_kwargs: dict) -> float:
    return float(np.mean([evaluate(controller, scenario, seed=s, env_kwargs=env_kwargs)["delay_mean"] for s in SEEDS]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="tiny")
    parser.add_argument("--timesteps", type=int, default=1500)
    parser.add_argument("--learning-starts", type=int, default=100)
    parser.add_argument("--preset", default=None, help="paper or resco (default: the scenario's)")
    args = parser.parse_args()
    base = {"preset": args.preset} if args.preset else {}
    rows = []
    for observation in ("lanes", "paper"):
        env_kwargs = {**base, "observation": observation}
        env = make_env(args.scenario, **env_kwargs)
        start = time.perf_counter()
        model = MADDPG(env, learning_starts=args.learning_starts, seed=0)
        model.learn(args.timesteps)
        env.close()
        rows.append((observation, mean_delay(model, args.scenario, env_kwargs), time.perf_counter() - start))
    random, max_pressure = (mean_delay(c, args.scenario, base) for c in ("random", "max-pressure"))
    print(f"{args.scenario}, {args.timesteps} steps, seed 0, delay_mean (s/veh) over evaluation seeds {SEEDS}:")
    for observation, delay, seconds in rows:
        print(f"  MADDPG observation={observation:5s}: {delay:8.2f}   (train + eval {seconds:.0f} s)")
    print(f"  random                  : {random:8.2f}")
    print(f"  max-pressure            : {max_pressure:8.2f}")


if __name__ == "__main__":
    main()
