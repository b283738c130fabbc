"""What a background validation's process costs beyond its episodes: its fork server's imports, side by side.

A validation plays in a process forked from this process's fork server (``sb3_maddpg.common.processes.LocalPool``),
which imports ``sb3_maddpg.validation.WORKER_MODULES`` once. multiprocessing keeps one fork server per process and
reads its preload list only when it starts, so what a task still has to import depends on who started it. The
script trains MADDPG on tiny for two episodes into a temporary folder, then times one validation seed of it,
``--tasks`` times in a row, from a pool of each kind below, each kind in a fresh process, ``--rounds`` rounds
(the kinds' order alternating), and prints each kind's median seconds per task and its ratio to the package's:

- ``package``: the validation's pool as the package makes it;
- ``runner``: a server that imported only the evaluation runner and ``torch._dynamo`` (the preload before
  the validation's own module was added to it);
- ``bare``: a server started with nothing preloaded, before the pool (SB3's ``SubprocVecEnv`` started it so
  for ``n_envs > 1`` before the package's simulation workers spawned).

    python benchmarks/validation_worker.py [--rounds 3] [--tasks 5]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing.forkserver
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

KINDS = ("package", "runner", "bare")
FAST = {"learning_starts": 32, "batch_size": 32, "buffer_size": 2000, "env_kwargs": {"preset": "resco"}}


def timed_tasks(kind: str, model: str, tasks: int) -> list[float]:
    """Seconds per validation task (seed 100 of tiny) from a pool of ``kind``, in this fresh process.

    :param kind: one of :data:`KINDS`
    :param model: the candidate's ``model.zip``
    :param tasks: how many tasks, one after another
    """
    from sb3_maddpg.common.processes import LocalPool
    from sb3_maddpg.envs.network import Network
    from sb3_maddpg.validation import WORKER_MODULES, _play_in_worker

    if kind == "bare":
        multiprocessing.forkserver.ensure_running()
    preload = {"package": WORKER_MODULES, "runner": ("sb3_maddpg.evaluation.runner", "torch._dynamo"), "bare": ()}[kind]
    pool = LocalPool(1, preload=preload)
    pool.start_server()
    network, env_kwargs = Network.of("tiny"), {"preset": "resco", "backend": "libsumo"}
    pool.apply_async(_play_in_worker, (model, network, [], env_kwargs)).get(300)  # the server's own imports done
    seconds = []
    for _ in range(tasks):
        start = time.perf_counter()
        pool.apply_async(_play_in_worker, (model, network, [100], env_kwargs)).get(300)
        seconds.append(time.perf_counter() - start)
    return seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="rounds of every kind (default 3)")
    parser.add_argument("--tasks", type=int, default=5, help="validation tasks per kind and round (default 5)")
    parser.add_argument("--kind", choices=KINDS, help=argparse.SUPPRESS)  # one kind, in the fresh process
    parser.add_argument("--model", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.rounds < 1 or args.tasks < 1:
        parser.error("--rounds and --tasks must be >= 1")
    if args.kind is not None:
        print(json.dumps(timed_tasks(args.kind, args.model, args.tasks)))
        return

    from sb3_maddpg.training import train

    with tempfile.TemporaryDirectory() as tmp:
        conf = Path(tmp) / "fast.yml"
        conf.write_text(yaml.safe_dump({"tiny": FAST}))
        model = train("maddpg", "tiny", Path(tmp) / "run", config_file=conf, timesteps=60, seed=0, progress_bar=False)
        seconds: dict[str, list[float]] = {kind: [] for kind in KINDS}
        for round_ in range(args.rounds):
            for kind in KINDS if round_ % 2 == 0 else KINDS[::-1]:
                cmd = [sys.executable, __file__, "--kind", kind, "--model", str(model), "--tasks", str(args.tasks)]
                done = subprocess.run(cmd, capture_output=True, text=True, check=True)
                seconds[kind] += json.loads(done.stdout.splitlines()[-1])
    medians = {kind: statistics.median(values) for kind, values in seconds.items()}
    print(f"{'fork server':<10} {'s per validation task (median)':>32} {'vs package':>11}")
    for kind in KINDS:
        print(f"{kind:<10} {medians[kind]:>32.3f} {medians[kind] / medians['package']:>10.2f}x")


if __name__ == "__main__":
    main()
