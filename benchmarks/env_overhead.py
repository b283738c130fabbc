"""How much the environment adds to SUMO itself.

Times one episode of the joint env under fixed-time control (the network's own programs, so both
runs simulate the same traffic) against the plain ``sumo`` binary on the same scenario, alternating
the two in one run, and prints the ratio of the medians. Target: <= 1.3 on cologne8 at delta_time 5 s.

    python benchmarks/env_overhead.py [--scenario cologne8] [--delta-time 5] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import time

from sb3_maddpg.controllers import FixedTimeController
from sb3_maddpg.envs import get_scenario, make_env
from sb3_maddpg.envs.sumo import sumo_binary


def time_plain_sumo(scenario: str) -> float:
    sc = get_scenario(scenario)
    cmd = [sumo_binary(), "-n", str(sc.net_file), "-r", ",".join(map(str, sc.route_files))]
    cmd += ["--begin", str(sc.begin), "--end", str(sc.end), "--time-to-teleport", "-1", "--seed", "0"]
    cmd += ["--no-step-log", "true", "--no-warnings", "true"]
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def time_env(scenario: str, delta_time: int) -> tuple[float, int]:
    start = time.perf_counter()
    env = make_env(scenario, delta_time=delta_time, signal_control="program")
    controller = FixedTimeController(env)
    obs, _ = env.reset(seed=0)
    steps, done = 0, False
    while not done:
        action, _ = controller.predict(obs)
        obs, _, terminated, truncated, _ = env.step(action)
        steps += 1
        done = terminated or truncated
    env.close()
    return time.perf_counter() - start, steps


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="cologne8")
    parser.add_argument("--delta-time", type=int, default=5)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    time_env(args.scenario, args.delta_time)  # warm-up: file cache, structure probe
    plain, ours = [], []
    for _ in range(args.repeats):
        plain.append(time_plain_sumo(args.scenario))
        t, steps = time_env(args.scenario, args.delta_time)
        ours.append(t)
    p, o = statistics.median(plain), statistics.median(ours)
    print(f"scenario {args.scenario}, delta_time {args.delta_time} s, {steps} env steps, {args.repeats} repeats")
    print(f"plain sumo binary : {p:.2f} s (median)")
    print(f"sb3_maddpg env    : {o:.2f} s (median)")
    print(f"ratio env / sumo  : {o / p:.2f}  (target <= 1.3)")


if __name__ == "__main__":
    main()
