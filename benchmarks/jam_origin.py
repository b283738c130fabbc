"""Where a trained policy's gridlocks start: the junctions inside which a vehicle first stands still.

With teleporting off (RESCO's setting) a gridlock lasts to the end of the episode. This plays a
trained model greedily on each seed, in the env settings it was trained with, and prints, per seed,
the vehicles left in the network at the end and the first junctions on whose internal lanes a
vehicle stood still for over ``--still`` seconds, with the minute of the episode it stopped in.
It also lists the network's pairs of lights joined by a road shorter than ``--short`` metres, where
a queue has no room between two stop lines and reaches back into the junctions. Run:

    python benchmarks/jam_origin.py --model RUN/best_model.zip --seeds 2000,2001,2002,2003
    python benchmarks/jam_origin.py --scenario ingolstadt21   # the short roads only
"""

from __future__ import annotations

import argparse

import sumolib

from sb3_maddpg.compare.settings import parse_seeds
from sb3_maddpg.envs import make_env
from sb3_maddpg.envs.network import Network
from sb3_maddpg.evaluation.models import load_model, model_env_kwargs, model_network


def short_links(net_file: str, shorter_than: float) -> list[tuple[float, str, str, str]]:
    """The roads that join two different lights' junctions, shorter than ``shorter_than`` metres.

    :param net_file: the SUMO network
    :param shorter_than: the longest road listed (m)
    :return: (length, edge, from light, to light), shortest first
    """
    net = sumolib.net.readNet(net_file, withInternal=False)
    light_of = {c[0].getEdge().getToNode().getID(): t.getID() for t in net.getTrafficLights() for c in t.getConnections()}
    found = []
    for edge in net.getEdges():
        a, b = light_of.get(edge.getFromNode().getID()), light_of.get(edge.getToNode().getID())
        if a and b and a != b and edge.getLength() < shorter_than:
            found.append((round(edge.getLength(), 1), edge.getID(), a, b))
    return sorted(found)


def locked_junctions(model_path: str, seed: int, still_s: float) -> tuple[int, dict[str, float]]:
    """Play the model on ``seed``; return the vehicles left at the end and, per junction, the episode
    second at which a vehicle on one of its internal lanes stopped for good (over ``still_s`` s)."""
    env = make_env(model_network(model_path), **model_env_kwargs(model_path))
    try:
        model = load_model(model_path, env)
        obs, _ = env.reset(seed=seed)
        api, begin = env.parallel_env._api, env.parallel_env.begin
        first: dict[str, float] = {}
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, _ = env.step(action)
            done = terminated or truncated
            now = api.simulation.getTime()
            for vehicle in api.vehicle.getIDList():
                lane = api.vehicle.getLaneID(vehicle)
                if lane.startswith(":") and (wait := api.vehicle.getWaitingTime(vehicle)) > still_s:
                    first.setdefault(lane[1:].rsplit("_", 2)[0], now - wait - begin)  # ":<junction>_<link>_<lane>"
        return api.vehicle.getIDCount(), first
    finally:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", help="a trained model (model.zip or best_model.zip of a run)")
    parser.add_argument("--scenario", help="without --model: list this catalogue network's short roads only")
    parser.add_argument("--seeds", type=parse_seeds, default=[0], help="traffic seeds, comma-separated (0)")
    parser.add_argument("--still", type=float, default=300.0, help="seconds a vehicle stands inside a junction (300)")
    parser.add_argument("--short", type=float, default=25.0, help="roads between two lights listed below this (m)")
    parser.add_argument("--show", type=int, default=4, help="junctions listed per seed")
    args = parser.parse_args()
    if not args.model and not args.scenario:
        parser.error("give --model (and --seeds), or --scenario for the short roads alone")
    network = model_network(args.model) if args.model else Network.of(args.scenario)
    if network is None:
        parser.error(f"{args.model} has no config.yml beside it to name its network: give a run's model")
    net_file = next(path for role, path in network.files() if role == "net")
    links = short_links(str(net_file), args.short)
    print(f"roads under {args.short:g} m between two lights of {net_file.name}: {len(links)}")
    for length, edge, a, b in links:
        print(f"  {edge}: {length} m, {a} -> {b}")
    for seed in args.seeds if args.model else []:
        left, first = locked_junctions(args.model, seed, args.still)
        order = sorted(first.items(), key=lambda item: item[1])[: args.show]
        where = ", ".join(f"{junction} (minute {t / 60:.0f})" for junction, t in order) or "none"
        print(f"seed {seed}: {left} vehicles left at the end; locked first: {where}", flush=True)


if __name__ == "__main__":
    main()
