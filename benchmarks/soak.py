"""Resident memory over many episodes: env resets must not leak.

Runs 50 short episodes (a new SUMO simulation each) under random control and prints the resident
set size after the first episode and after the last, and the growth. Target: under 5%.

    python benchmarks/soak.py [--scenario cologne8] [--episodes 50] [--seconds 300]
"""

from __future__ import annotations

import argparse
import resource

import numpy as np

from sb3_maddpg import make_env


def rss_mib() -> float:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="cologne8")
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seconds", type=int, default=300, help="simulated seconds per episode")
    args = parser.parse_args()
    probe = make_env(args.scenario)
    begin = probe.parallel_env.begin
    probe.close()
    env = make_env(args.scenario, end=begin + args.seconds)
    rng = np.random.default_rng(0)
    first = None
    for episode in range(args.episodes):
        env.reset(seed=episode)
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(rng.integers(env.action_space.nvec))
            done = terminated or truncated
        if episode == 0:
            first = rss_mib()
    env.close()
    last = rss_mib()
    print(f"{args.scenario}: {args.episodes} episodes of {args.seconds} s, one SUMO start each")
    print(f"resident memory after episode 1: {first:.1f} MiB, after episode {args.episodes}: {last:.1f} MiB")
    print(f"growth: {100 * (last - first) / first:+.1f}%  (target < 5%)")


if __name__ == "__main__":
    main()
