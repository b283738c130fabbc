"""Does SUMO repeat its second simulation in a process? Plain libsumo, none of the package's code in the runs.

Each run is a fresh Python process that plays two simulations of a catalogue network one after the
other through libsumo (SUMO seeds 11 and 22; every light set to one of its program's states, drawn
from a seeded generator, every 10 s) and hashes every vehicle's lane position after each decision.
The script prints how many runs ended with each pair of hashes (the first simulation's, the
second's): one line when SUMO repeats itself.
``--torch`` imports torch in the runs first, as a training process does.

    python benchmarks/sumo_repeatability.py --runs 8
    python benchmarks/sumo_repeatability.py --runs 8 --torch
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import random
import subprocess
import sys

SEEDS = (11, 22)
DECISION_S = 10


def sumo_args(scenario: str) -> list[str]:
    """SUMO's command line for a catalogue scenario, as the env starts it (without its seed).

    :param scenario: the catalogue scenario
    """
    from sb3_maddpg.envs.scenarios import get_scenario

    entry = get_scenario(scenario)
    args = ["sumo", "-n", str(entry.net_file), "-r", ",".join(map(str, entry.route_files))]
    args += ["--begin", str(entry.begin), "--end", str(entry.end)]
    return [*args, "--time-to-teleport", "-1", "--no-step-log", "--no-warnings"]


def play(args: list[str]) -> str:
    """Play the two simulations in this process; the hashes of their vehicles' positions, one per simulation.

    :param args: SUMO's command line, without its seed
    """
    import libsumo

    end = float(args[args.index("--end") + 1])
    rng, hashes = random.Random(0), []
    for seed in SEEDS:
        digest = hashlib.sha256()
        libsumo.start([*args, "--seed", str(seed)])
        lights = libsumo.trafficlight.getIDList()
        states = {t: [p.state for p in libsumo.trafficlight.getAllProgramLogics(t)[0].phases] for t in lights}
        while libsumo.simulation.getTime() < end:
            for tls in lights:
                libsumo.trafficlight.setRedYellowGreenState(tls, rng.choice(states[tls]))
            libsumo.simulationStep(libsumo.simulation.getTime() + DECISION_S)
            positions = ";".join(f"{v}:{libsumo.vehicle.getLanePosition(v):.3f}" for v in libsumo.vehicle.getIDList())
            digest.update(positions.encode())
        libsumo.close()
        hashes.append(digest.hexdigest()[:12])
    return " ".join(hashes)


def main() -> None:
    if sys.argv[1:2] == ["--play"]:  # one run: --play [--torch] SUMO's command line
        args = sys.argv[2:]
        if args[:1] == ["--torch"]:
            import torch  # noqa: F401  (what is measured: its import alone)

            args = args[1:]
        print(play(args))
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="cologne1", help="a RESCO network (default cologne1)")
    parser.add_argument("--runs", type=int, default=8, help="fresh processes (default 8)")
    parser.add_argument("--torch", action="store_true", help="import torch in each run first")
    args = parser.parse_args()
    command = [sys.executable, __file__, "--play", *(["--torch"] if args.torch else []), *sumo_args(args.scenario)]
    outcomes: collections.Counter[str] = collections.Counter()
    for _ in range(args.runs):
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"a run failed ({done.returncode}): {done.stderr.strip()[-2000:]}")
        outcomes[done.stdout.strip()] += 1
    print(f"{args.scenario}, {args.runs} runs{' with torch imported' if args.torch else ''} (first simulation, second):")
    for outcome, count in outcomes.most_common():
        print(f"  {count} x {outcome}")


if __name__ == "__main__":
    main()
