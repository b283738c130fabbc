"""Play one evaluation episode with any controller and measure it with SUMO's own outputs."""

from __future__ import annotations

import contextlib
import tempfile
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from sb3_maddpg.common.checks import check_seed
from sb3_maddpg.controllers import CONTROLLERS, RandomController
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.joint_env import make_env
from sb3_maddpg.envs.network import NETWORK_KEYS, Network
from sb3_maddpg.envs.scenarios import planned_routes, planned_vehicles
from sb3_maddpg.evaluation.metrics import episode_metrics, read_teleports, read_tripinfo
from sb3_maddpg.evaluation.models import check_controller_file, load_model, model_env_kwargs, model_network
from sb3_maddpg.evaluation.per_light import EntryWait, lane_edge, per_light_metrics, read_edge_data, read_entry_waits
from sb3_maddpg.evaluation.pretrained import is_pretrained, load_pretrained, pretrained_env_kwargs
from sb3_maddpg.evaluation.video import FrameSampler, check_video, video_writer

# SUMO's emission device on every vehicle (HBEFA classes), fuel in ml: tripinfo's <emissions> element
EMISSION_ARGS = ("--device.emissions.probability", "1", "--emissions.volumetric-fuel", "true")
# per light: each vehicle's route and how far along it it got, to charge its wait to enter to the first approach on it
VEHROUTE_ARGS = (
    *("--vehroute-output.last-route", "true", "--vehroute-output.exit-times", "true"),
    *("--vehroute-output.write-unfinished", "true"),
)


class Predictor(Protocol):
    """Anything with SB3's ``predict``: a trained model or a rule-based controller."""

    def predict(
        self, observation: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True
    ) -> Any:
        """Actions for an observation."""


def controller_names() -> list[str]:
    """Names of the rule-based controllers."""
    return list(CONTROLLERS)


def _signal_control(controller: str | Predictor) -> str:
    if isinstance(controller, str):
        return CONTROLLERS[controller].signal_control if controller in CONTROLLERS else "agents"
    return getattr(controller, "signal_control", "agents")


def _build_controller(controller: str | Predictor, env: Any, seed: int, scenario: str | None) -> Predictor:
    if not isinstance(controller, str):
        return controller
    if is_pretrained(controller):
        return load_pretrained(controller, scenario, seed, env)
    if controller == "random":
        return RandomController(env, seed=seed)
    if controller in CONTROLLERS:
        return CONTROLLERS[controller](env)
    return load_model(controller, env)


def _not_entered(traffic: Any, trips: dict[str, np.ndarray], pending: dict[str, float]) -> dict[str, float]:
    """Vehicle id -> (end - planned departure) of each vehicle due in the episode that never entered the network.

    SUMO's pending list misses the vehicles due in the last second (they would enter at the end
    time, which is never simulated), so the route files' planned vehicles fill in the rest.
    """
    seen = set(trips["id"]) | set(pending)
    planned = planned_vehicles(traffic.route_files, traffic.begin, traffic.end)
    return {**pending, **{vid: traffic.end - t for vid, t in planned.items() if vid not in seen}}


def _per_light(
    traffic: Any,
    outputs: dict[str, Path],
    not_entered: dict[str, float],
    pending_routes: dict[str, tuple[str, ...]],
    light_lanes: dict[str, tuple[str, ...]],
) -> dict[str, Any]:
    """The per-light figures, each vehicle's wait to enter charged to the first approach on its route."""
    entry_waits = read_entry_waits(outputs["tripinfo"], outputs["vehroutes"])
    # SUMO's routes of the pending vehicles; the route files' for those it never loaded (due in the last second)
    late = [vid for vid in not_entered if vid not in pending_routes]
    routes = {**(planned_routes(traffic.route_files) if late else {}), **pending_routes}
    entry_waits.update({vid: EntryWait(wait, routes.get(vid, ())) for vid, wait in not_entered.items()})
    lights = {s.tls_id: s.in_lanes for s in traffic.signals}
    others = {lane_edge(lane) for tls, lanes in light_lanes.items() if tls not in lights for lane in lanes}
    history = np.array(traffic.lane_queue_history)
    edges = read_edge_data(outputs["edges"])
    return per_light_metrics(lights, edges, traffic.controlled_lanes, history, entry_waits, others)


def _network(controller: str | Predictor, scenario: str | Network | None, files: dict[str, Any]) -> Network:
    """The network to play: the one named, else the one a trained model's run recorded (with ``files``'
    other demand or lights, if given)."""
    if scenario is not None or files.get("net_file") or files.get("sumocfg"):
        return Network.of(scenario, **files)
    if isinstance(controller, str) and not is_pretrained(controller) and controller not in CONTROLLERS:
        check_controller_file(controller)
        network = model_network(controller, files.get("route_file"), files.get("tls_ids"))
        if network is not None:
            return network
    raise ScenarioError(
        "give --scenario NAME, or --net-file F --route-file F (or --sumocfg F) for your own network"
        + (" (--route-file alone replaces the demand of a trained run's network)" if files.get("route_file") else "")
    )


def evaluate(
    controller: str | Predictor,
    scenario: str | Network | None = None,
    *,
    seed: int = 0,
    env_kwargs: dict[str, Any] | None = None,
    per_light: bool = False,
    emissions: bool = True,
    queues: bool = True,
    video: str | Path | None = None,
    video_every: int | None = None,
) -> dict[str, Any]:
    """Play one episode and return its metrics (see :mod:`sb3_maddpg.evaluation.metrics`).

    A model saved by ``sb3-maddpg train`` plays, by default, the network its run recorded (its files
    checked against their SHA-256), and the env settings it trained under.

    :param controller: ``"fixed"``, ``"max-pressure"``, ``"random"``, a saved model's path,
        ``"pretrained:maddpg"`` (the policy shipped for the scenario, see
        :mod:`sb3_maddpg.evaluation.pretrained`), or any object with SB3's ``predict`` (its
        ``signal_control`` attribute, if any, is honoured)
    :param scenario: a catalogue scenario or a :class:`~sb3_maddpg.envs.network.Network`; None with
        ``net_file``/``route_file`` or ``sumocfg`` in env_kwargs, or for a trained model's own network
    :param seed: the episode's seed (SUMO's seed, and the random controller's)
    :param env_kwargs: further arguments of :func:`sb3_maddpg.make_env` (preset, begin, end, route_file, tls_ids, ...)
    :param per_light: add ``per_light``: delay, queue and throughput per light and per approach
        (:mod:`sb3_maddpg.evaluation.per_light`)
    :param emissions: run SUMO's emission device for the CO2, fuel and NOx metrics (off: slightly faster
        episodes without those keys, what model selection during training uses)
    :param queues: record the queues every simulation second for ``queue_mean`` and the series' queues
        (off: quicker episodes whose queues are NaN, what model selection during training uses)
    :param video: record the episode into this ``.mp4`` or ``.gif`` file (the network drawn from its geometry)
    :param video_every: simulation seconds between the video's frames (None: one per decision)
    """
    check_seed(seed)
    video_path = check_video(video, video_every) if video is not None else None
    if isinstance(controller, str) and not controller.strip():
        raise ScenarioError("--controller is empty: give fixed, max-pressure, random, a model's .zip or pretrained:maddpg")
    kwargs = dict(env_kwargs or {})
    network = _network(controller, scenario, {k: kwargs.pop(k) for k in NETWORK_KEYS if k in kwargs})
    if is_pretrained(controller):
        kwargs = {**pretrained_env_kwargs(controller, network.scenario, kwargs.get("preset")), **kwargs}  # as trained
    elif isinstance(controller, str) and controller not in CONTROLLERS:
        kwargs = {**model_env_kwargs(controller, network, kwargs.get("preset")), **kwargs}  # as trained
    with tempfile.TemporaryDirectory(prefix="sb3_maddpg_eval_") as tmp:
        files = {name: Path(tmp) / f"{name}.xml" for name in ("tripinfo", "statistics", "edges", "vehroutes")}
        tripinfo, stats = files["tripinfo"], files["statistics"]
        outputs = ["--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished", "true"]
        outputs += ["--statistic-output", str(stats), *(EMISSION_ARGS if emissions else ())]
        if per_light:
            outputs += ["--edgedata-output", str(files["edges"]), "--vehroute-output", str(files["vehroutes"]), *VEHROUTE_ARGS]
        kwargs["sumo_args"] = [*kwargs.get("sumo_args", ()), *outputs]
        kwargs.setdefault("signal_control", _signal_control(controller))
        kwargs["on_sim_error"] = "raise"  # a restarted episode would be scored as if it were whole
        if video_path is not None:
            kwargs["render_mode"] = "rgb_array"
        label = controller if isinstance(controller, str) else type(controller).__name__
        env = make_env(network, record_queues=queues, **kwargs)
        try:
            policy = _build_controller(controller, env, seed, network.scenario)
            traffic = env.parallel_env
            traffic.render_title = label
            with video_writer(video_path) if video_path is not None else contextlib.nullcontext() as writer:
                frames = FrameSampler(video_every)
                obs, _ = env.reset(seed=seed)
                done = False
                while not done:
                    if writer is not None and frames.due(traffic.sim_time):
                        writer.append_data(env.render())
                    action, _ = policy.predict(obs, deterministic=True)
                    obs, _, terminated, truncated, _ = env.step(action)
                    done = terminated or truncated
                if writer is not None:
                    writer.append_data(env.render())  # the episode's last state
            pending = traffic.pending_vehicles()
            pending_routes = traffic.pending_routes() if per_light else {}  # read before SUMO closes
            light_lanes = traffic.all_light_lanes() if per_light else {}
            queue = list(traffic.queue_history)
        finally:
            env.close()  # SUMO writes its outputs on close
        trips = read_tripinfo(tripinfo)
        not_entered = _not_entered(traffic, trips, pending)
        waits = np.array(list(not_entered.values()), dtype=np.float64)
        metrics = episode_metrics(trips, waits, queue, read_teleports(stats), traffic.begin, traffic.end)
        if per_light:
            metrics["per_light"] = _per_light(traffic, files, not_entered, pending_routes, light_lanes)
    return {"scenario": network.label, "controller": label, "seed": seed, **metrics}
