"""One MADDPG update with glibc's default allocator settings against the package's (sb3_maddpg.common.memory).

Each measurement is a fresh process that fills the default's replay buffer by playing the network
(400 decisions, no update yet) and times ``--updates`` updates of its networks (every critic and
actor at batch 512, the targets); ``SB3_MADDPG_KEEP_ALLOCATOR=1`` in its environment keeps glibc's
defaults. The two kinds run in pairs, ``--repeats`` pairs per scenario and thread count, the first of
a pair alternating (ABBA...); the script prints each kind's median and the median of the pairs'
speed-ups.

    python benchmarks/allocator.py --scenarios grid4x4,cologne8 --threads 1 2
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

import numpy as np

from sb3_maddpg.common.memory import KEEP

CHILD = """
import sys, time, numpy as np, torch as th
from sb3_maddpg import MADDPG, make_env
from sb3_maddpg.common.memory import reuse_freed_memory
scenario, threads, updates = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
th.set_num_threads(threads)
env = make_env(scenario)
# the default entry's networks and actor gradient (configs/maddpg.yml), the buffer filled by 400 decisions
kwargs = dict(critic_input="neighbours", share_actor=True, own_action_head=False)
model = MADDPG(env, learning_starts=400, seed=0, actor_update=dict(gradient="expected"), policy_kwargs=kwargs)
model.learn(400)
env.close()
model.train(gradient_steps=5, batch_size=512)  # warm-up
start = time.perf_counter()
model.train(gradient_steps=updates, batch_size=512)
print((time.perf_counter() - start) / updates * 1000, reuse_freed_memory())
"""


def timed(scenario: str, threads: int, updates: int, package: bool) -> float:
    """Milliseconds per update in a fresh process, with the package's allocator settings or glibc's defaults.

    :param scenario: the catalogue scenario
    :param threads: torch's threads
    :param updates: timed updates
    :param package: the package's settings (else ``SB3_MADDPG_KEEP_ALLOCATOR`` keeps glibc's)
    """
    env = {k: v for k, v in os.environ.items() if k != KEEP}
    if not package:
        env[KEEP] = "1"
    command = [sys.executable, "-c", CHILD, scenario, str(threads), str(updates)]
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=True)
    ms, took = done.stdout.split()[-2:]
    if (took == "True") != package:
        sys.exit(f"the child's allocator settings were {'' if took == 'True' else 'not '}set: {done.stdout.strip()}")
    return float(ms)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenarios", default="grid4x4,cologne8")
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--updates", type=int, default=30)
    parser.add_argument("--repeats", type=int, default=3, help="processes of each kind, alternating (default 3)")
    args = parser.parse_args()
    start = time.perf_counter()
    print(f"{'scenario':<9} {'threads':>7} {'glibc ms':>9} {'package ms':>11} {'speed-up':>9}")
    for scenario in args.scenarios.split(","):
        for threads in args.threads:
            times: dict[bool, list[float]] = {False: [], True: []}
            for pair in range(args.repeats):
                for package in (False, True) if pair % 2 == 0 else (True, False):
                    times[package].append(timed(scenario, threads, args.updates, package))
            glibc, package = float(np.median(times[False])), float(np.median(times[True]))
            speedup = float(np.median(np.array(times[False]) / np.array(times[True])))
            print(f"{scenario:<9} {threads:>7} {glibc:>9.1f} {package:>11.1f} {speedup:>8.2f}x")
    print(f"({args.repeats} pairs of processes, medians; {time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
