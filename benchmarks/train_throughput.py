"""Env steps per second of a whole MADDPG training run, and where the time goes.

Trains MADDPG with the Table 1 settings (a learning step every env step, batch 512) on a scenario
(default grid4x4, 16 agents) and prints the env steps per second and the shares of the wall time
spent inside the environment (SUMO and the env's own code) and in everything else (action
selection and learning). Both shares come from the same run.

    python benchmarks/train_throughput.py [--scenario grid4x4] [--timesteps 1500] [--share-critic]
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym

from sb3_maddpg import MADDPG, make_env


class StepTimer(gym.Wrapper):
    """Accumulates the wall time spent in the wrapped env's reset and step."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.seconds = 0.0

    def reset(self, **kwargs):
        start = time.perf_counter()
        try:
            return self.env.reset(**kwargs)
        finally:
            self.seconds += time.perf_counter() - start

    def step(self, action):
        start = time.perf_counter()
        try:
            return self.env.step(action)
        finally:
            self.seconds += time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="grid4x4")
    parser.add_argument("--timesteps", type=int, default=1500)
    parser.add_argument("--learning-starts", type=int, default=512, help="steps before the first update")
    parser.add_argument("--share-critic", action="store_true", help="use the O(N) shared critic")
    args = parser.parse_args()
    env = StepTimer(make_env(args.scenario))
    model = MADDPG(env, learning_starts=args.learning_starts, policy_kwargs={"share_critic": args.share_critic}, seed=0)
    start = time.perf_counter()
    model.learn(args.timesteps)
    total = time.perf_counter() - start
    env.close()
    n_agents = env.unwrapped.agent_layout.n_agents
    print(f"scenario {args.scenario} ({n_agents} agents), {args.timesteps} env steps, Table 1 settings,")
    print(f"first update after {args.learning_starts} steps, shared critic: {args.share_critic}")
    print(f"env steps per second : {args.timesteps / total:.1f}")
    print(f"time in the env      : {env.seconds / total:.0%}  (SUMO + observations and rewards)")
    print(f"time in the learner  : {1 - env.seconds / total:.0%}  (action selection + updates)")


if __name__ == "__main__":
    main()
