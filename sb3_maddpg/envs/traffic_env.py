"""TrafficSignalEnv: a PettingZoo ParallelEnv with one agent per traffic light of a SUMO network."""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import math
import subprocess
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from sb3_maddpg.envs.errors import ScenarioError, SimulationError, SimulationWarning
from sb3_maddpg.envs.observations import OBSERVATIONS, LaneReadings, ObservationFunction
from sb3_maddpg.envs.render import NetworkRenderer, check_display
from sb3_maddpg.envs.rewards import RewardFunction, lane_priorities
from sb3_maddpg.envs.scenarios import check_sumo_files, read_sumocfg
from sb3_maddpg.envs.signals import (
    TrafficLight,
    approach_lanes,
    lane_capacity,
    neighbour_directions,
    neighbour_lights,
    yellow_state,
)
from sb3_maddpg.envs.sumo import SIMULATION_FAILURES, Simulation, libsumo_in_use

VEH_NUMBER, VEH_HALTING, WAITING_TIME, CO2_EMISSION = 0x10, 0x14, 0x7A, 0x60  # lane variables (traci constants)
LANE_GETTERS = {
    VEH_NUMBER: "getLastStepVehicleNumber",
    VEH_HALTING: "getLastStepHaltingNumber",
    WAITING_TIME: "getWaitingTime",
    CO2_EMISSION: "getCO2Emission",
}
SIGNAL_CONTROL = ("agents", "program")
ON_SIM_ERROR = ("raise", "restart")
HALTING_SPEED_MPS = 0.1  # SUMO's threshold for a halting vehicle


def _positive_int(name: str, value: Any, minimum: int) -> int:
    whole = (isinstance(value, (int, np.integer)) and not isinstance(value, bool)) or (
        isinstance(value, (float, np.floating)) and value.is_integer()  # False for inf and nan
    )
    if not whole or value < minimum:
        raise ScenarioError(f"{name}={value!r} is invalid: it must be a whole number of seconds >= {minimum}")
    return int(value)


DELTA_TIME = 5  # seconds between decisions, where neither the scenario, its preset nor the caller says
EPISODE_SECONDS = 3600  # an episode's length where neither the caller nor a .sumocfg gives its end


def episode_window(begin: Any, end: Any, cfg_begin: float | None = None, cfg_end: float | None = None) -> tuple[int, int]:
    """An episode's begin and end in simulation seconds: those given, else a .sumocfg's, else 0 and
    begin + :data:`EPISODE_SECONDS`.

    :param begin: the begin asked for (None: the config's)
    :param end: the end asked for (None: the config's)
    :param cfg_begin: the .sumocfg's begin, if any
    :param cfg_end: the .sumocfg's end, if any
    """
    begin = _positive_int("begin", begin if begin is not None else (cfg_begin or 0), 0)
    return begin, _positive_int("end", end if end is not None else (cfg_end or begin + EPISODE_SECONDS), 0)


def episode_decisions_in(begin: int, end: int, delta_time: Any) -> int:
    """The decisions of a full episode from ``begin`` to ``end`` every ``delta_time`` seconds (the last one
    cut at the end), at least 1.

    :param begin: the episode's begin (s)
    :param end: its end (s)
    :param delta_time: seconds between decisions
    """
    return max(1, math.ceil((end - begin) / _positive_int("delta_time", delta_time, 1)))


def _structure_args(args: list[str]) -> tuple[str, ...]:
    """SUMO's arguments without its output options (``--tripinfo-output FILE``, ...): what the lights'
    structure depends on, so that evaluations writing to fresh temporary files share one probe."""
    kept, tokens = [], iter(args)
    for token in tokens:
        if token.startswith("--") and "output" in token:
            next(tokens, None)  # every SUMO output option takes a value
        else:
            kept.append(token)
    return tuple(kept)


@functools.cache
def _read_signals(
    args: tuple[str, ...], backend: str, name: str, reach: float, tls_ids: tuple[str, ...] | None = None
) -> tuple[tuple[TrafficLight, ...], tuple[tuple[int, ...], ...], tuple[tuple[int, ...], ...], dict[str, tuple[str, ...]]]:
    """Every agent light's structure (all lights, or ``tls_ids``), which of them neighbour which and in
    which direction, and the lanes read for each of theirs (read once with a short simulation)."""
    # A probe must not replace a running libsumo simulation of this process: use a subprocess then.
    sim = Simulation(list(args), backend="traci" if backend == "libsumo" and libsumo_in_use() else backend, name=name)
    api = sim.start()
    try:
        every = sorted(api.trafficlight.getIDList())
        if not every:
            raise ScenarioError(f"{name} has no traffic lights: nothing to control")
        if tls_ids is not None:
            _check_tls_ids(api, name, tls_ids, every)
        lights = tuple(TrafficLight.from_sumo(api, tls) for tls in (sorted(tls_ids) if tls_ids else every))
        neighbours = neighbour_lights(api, lights)
        slots = neighbour_directions(api, lights, neighbours)
        read = approach_lanes(api, lights, reach)
        if reach > 0:
            lights = tuple(
                dataclasses.replace(
                    s,
                    lane_capacity=lane_capacity(api, s.in_lanes, read),
                    out_lane_capacity=lane_capacity(api, s.out_lanes, read),
                )
                for s in lights
            )
        return lights, neighbours, slots, read
    finally:
        sim.close()


def _check_tls_ids(api: Any, name: str, tls_ids: Sequence[str], every: Sequence[str]) -> None:
    """A ScenarioError for the first of ``tls_ids`` that is not a traffic light of the network, listing its lights."""
    junctions = set(api.junction.getIDList())
    for tls in tls_ids:
        if tls not in every:
            what = f"junction {tls!r} has no traffic light" if tls in junctions else f"{tls!r} is not a traffic light"
            shown = ", ".join(every[:30]) + (f", ... ({len(every)} in all)" if len(every) > 30 else "")
            raise ScenarioError(f"{name}: {what} of the network; its lights: {shown}")


class TrafficSignalEnv(ParallelEnv):
    """One agent per traffic-light-controlled intersection of a SUMO network.

    Every ``delta_time`` seconds each agent chooses its next green phase among its light's feasible
    green phases (in no fixed order). A change first shows a yellow state for ``yellow_time``
    seconds (spanning several decisions when ``delta_time < yellow_time``, as in the paper's 1 s
    steps with 4 s yellow); while it runs, and until the green has lasted ``min_green`` seconds,
    the agent's choice is ignored. See :mod:`sb3_maddpg.envs.observations` and
    :mod:`sb3_maddpg.envs.rewards` for what agents see and get. ``neighbours`` lists, per agent,
    the agents whose traffic reaches it or that its traffic reaches (see
    :func:`~sb3_maddpg.envs.signals.neighbour_lights`): what MADDPG's neighbourhood critics read;
    ``neighbour_slots`` gives each neighbour its compass direction
    (:func:`~sb3_maddpg.envs.signals.neighbour_directions`), where a shared critic reads it.

    :param net_file: the SUMO network (.net.xml)
    :param route_file: the demand: one route file or a list of them
    :param sumocfg: a .sumocfg instead of net_file (its other settings are kept); a route_file
        given with it replaces the config's demand
    :param tls_ids: the traffic lights that are agents (default: all); the others run their own
        programs, and the metrics stay network-wide
    :param begin: start of the episode in simulation seconds (default: the config's, else 0)
    :param end: end of the episode (default: the config's, else begin + 3600)
    :param delta_time: seconds between decisions
    :param yellow_time: seconds of yellow when the green phase changes
    :param min_green: seconds a green phase lasts at least before it may change
    :param max_green: seconds a green phase lasts at most: an agent that asks to keep a green that
        long gets its next green phase instead (a safety rule of real controllers; it keeps a
        light from starving its other approaches into a deadlock); None: no limit
    :param observation: ``"lanes"`` (per-lane state), ``"lanes+out"`` (the same and the outgoing lanes' volumes
        and queues), ``"lanes+short-out"`` (those of the short roads into another light only) or ``"paper"``
        (the paper's two-value state); :mod:`sb3_maddpg.envs.observations`
    :param reward: ``"paper"``, ``"queue"``, ``"pressure"``, ``"diff-waiting-time"`` or ``"co2"``
        (:mod:`sb3_maddpg.envs.rewards`)
    :param reward_weights: the paper reward's a1, b1, a2, b2
    :param priority_lanes: traffic light id -> lane or edge ids of priority approaches (paper's Lp)
    :param reward_scale: multiplies every reward (the paper's r_c)
    :param signal_control: ``"agents"`` (actions set the signals) or ``"program"`` (the network's own
        fixed-time programs run and actions are ignored: the fixed-time baseline)
    :param backend: ``"libsumo"`` (fast, one simulation per process) or ``"traci"``
    :param render_mode: ``"rgb_array"``: :meth:`render` returns a frame of the network drawn from its
        geometry (lanes coloured by queue, signal states, vehicles; no display needed);
        ``"human"``: sumo-gui shows the simulation (through traci, chosen for it; needs a display)
    :param sumo_seed: SUMO's random seed for every episode; None draws one per episode from the
        env's generator (seeded by ``reset(seed=...)``, which also uses its seed for that episode)
    :param time_to_teleport: SUMO's --time-to-teleport (s): a vehicle that has not moved for that long
        is teleported ahead (SUMO's remedy for gridlock); -1 disables teleporting (RESCO's setting).
        ``info["teleports"]`` counts the episode's teleports so far.
    :param detection_range: how far (m) from its junction a light sees along its lanes, as RESCO's
        detectors see 200 m: an incoming lane shorter than this is read together with the lanes
        upstream of it, an outgoing lane with the lanes downstream, through junctions without a
        light (:func:`~sb3_maddpg.envs.signals.approach_lanes`); observations, rewards and
        max-pressure all use these sums. 0 reads each lane alone. Lanes longer than the range are
        read whole.
    :param gridlock_cutoff: end the episode early (truncated, ``info["gridlock"] = True``, a
        :class:`SimulationWarning`) once vehicles are in the network but none has moved (speed above
        0.1 m/s) for this many simulation seconds, checked at every decision; None never cuts off
    :param record_queues: record the mean queue over the controlled lanes every simulation second
        (``queue_history``) and each controlled lane's queue (``lane_queue_history``, lanes
        ``controlled_lanes``), for evaluation
    :param sumo_args: further SUMO options, e.g. output files
    :param on_sim_error: what a step does when SUMO fails or dies mid-episode: ``"raise"`` a
        :class:`SimulationError` naming the scenario, simulation time and SUMO's message, or
        ``"restart"``: close the failed simulation, warn (:class:`SimulationWarning`) and end the
        episode (truncated) with the last good observation, zero rewards and ``info["sim_error"]``;
        the next ``reset()`` starts a fresh SUMO and ``sim_errors`` counts the failures. A failure in
        ``reset()`` always raises.
    :param name: what to call the scenario in messages

    Every step's info holds ``sim_time``, ``teleports`` and, when the episode ended that way,
    ``gridlock`` or ``sim_error``.
    """

    metadata = {"name": "sb3_maddpg_traffic_v0", "render_modes": ["human", "rgb_array"], "is_parallelizable": True}

    def __init__(
        self,
        net_file: str | Path | None = None,
        route_file: str | Path | Sequence[str | Path] | None = None,
        *,
        sumocfg: str | Path | None = None,
        tls_ids: Sequence[str] | None = None,
        begin: int | None = None,
        end: int | None = None,
        delta_time: int = DELTA_TIME,
        yellow_time: int = 3,
        min_green: int = 5,
        max_green: int | None = None,
        observation: str = "lanes",
        reward: str = "paper",
        reward_weights: Mapping[str, float] | None = None,
        priority_lanes: Mapping[str, Sequence[str]] | None = None,
        reward_scale: float = 1.0,
        signal_control: str = "agents",
        backend: str = "libsumo",
        render_mode: str | None = None,
        sumo_seed: int | None = None,
        time_to_teleport: int = -1,
        detection_range: float = 0.0,
        gridlock_cutoff: int | None = None,
        record_queues: bool = False,
        sumo_args: Sequence[str] = (),
        on_sim_error: str = "raise",
        name: str | None = None,
    ) -> None:
        net, routes, cfg_begin, cfg_end = self._resolve_inputs(net_file, route_file, sumocfg)
        self.name = name or (Path(sumocfg).stem if sumocfg else net.name.removesuffix(".net.xml"))
        self.begin, self.end = episode_window(begin, end, cfg_begin, cfg_end)
        self.delta_time = _positive_int("delta_time", delta_time, 1)
        self.yellow_time = _positive_int("yellow_time", yellow_time, 0)
        self.min_green = _positive_int("min_green", min_green, 0)
        self.max_green = None if max_green is None else _positive_int("max_green", max_green, max(self.min_green, 1))
        if observation not in OBSERVATIONS:
            raise ScenarioError(f"unknown observation {observation!r}: use one of {', '.join(OBSERVATIONS)}")
        if signal_control not in SIGNAL_CONTROL:
            raise ScenarioError(f"unknown signal_control {signal_control!r}: use one of {', '.join(SIGNAL_CONTROL)}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ScenarioError(
                f"unsupported render_mode {render_mode!r}: use None, 'rgb_array' (frames, no display) or 'human' (sumo-gui)"
            )
        if render_mode == "human":
            check_display()
            backend = "traci"  # libsumo has no GUI
        if on_sim_error not in ON_SIM_ERROR:
            raise ScenarioError(f"unknown on_sim_error {on_sim_error!r}: use one of {', '.join(map(repr, ON_SIM_ERROR))}")
        time_to_teleport = _positive_int("time_to_teleport", time_to_teleport, -1)
        if not isinstance(detection_range, (int, float)) or isinstance(detection_range, bool) or not detection_range >= 0:
            raise ScenarioError(f"detection_range={detection_range!r} is invalid: it must be a distance in metres >= 0")
        self.detection_range = float(detection_range)
        self.gridlock_cutoff = None if gridlock_cutoff is None else _positive_int("gridlock_cutoff", gridlock_cutoff, 1)
        check_sumo_files(net, routes, self.begin, self.end)
        self.route_files = routes
        self.observation_kind = observation
        self.signal_control = signal_control
        self.backend = backend
        self.render_mode = render_mode
        self.render_title = ""  # what rgb_array frames name (the controller), set by whoever drives the env
        self._net_file = net
        self._renderer: NetworkRenderer | None = None
        self._last_frame: np.ndarray | None = None
        self.sumo_seed = sumo_seed
        self.record_queues = record_queues
        self.on_sim_error = on_sim_error
        self.sim_errors = 0  # simulations that failed mid-episode and were restarted, over the env's lifetime
        inputs = ["-c", str(sumocfg)] if sumocfg else ["-n", str(net)]
        if routes and (route_file is not None or not sumocfg):  # on the command line, -r overrides the config's
            inputs += ["-r", ",".join(str(r) for r in routes)]
        self._base_args = [
            *inputs,
            *("--begin", str(self.begin), "--end", str(self.end)),
            *("--time-to-teleport", str(time_to_teleport), "--no-step-log", "true", "--no-warnings", "true"),
            *map(str, sumo_args),
        ]
        if tls_ids is not None and (isinstance(tls_ids, str) or not all(isinstance(t, str) for t in tls_ids)):
            raise ScenarioError(f"tls_ids must be a list of traffic light ids, got {tls_ids!r}")
        self.signals, self.neighbours, self.neighbour_slots, read = _read_signals(
            _structure_args(self._base_args),
            backend,
            self.name,
            self.detection_range,
            tuple(dict.fromkeys(tls_ids)) if tls_ids else None,
        )
        self.possible_agents = [s.tls_id for s in self.signals]
        self.agents: list[str] = []
        self._action_spaces = {s.tls_id: spaces.Discrete(s.n_phases) for s in self.signals}

        lanes = list(dict.fromkeys([lane for s in self.signals for lane in (*s.in_lanes, *s.out_lanes)]))
        index = {lane: i for i, lane in enumerate(lanes)}
        self._lanes = lanes
        self._in_idx = [np.array([index[lane] for lane in s.in_lanes]) for s in self.signals]
        self._out_idx = [np.array([index[lane] for lane in s.out_lanes]) for s in self.signals]
        # SUMO is read lane by lane (raw); each of the lights' lanes sums the raw lanes read for it.
        raw = list(dict.fromkeys([*lanes, *(x for lane in lanes for x in read[lane])]))  # lane i is raw lane i
        raw_index = {lane: i for i, lane in enumerate(raw)}
        self._raw_lanes = raw
        self.lanes_read: dict[str, tuple[str, ...]] = {lane: read[lane] for lane in lanes}
        self._members = np.array([raw_index[x] for lane in lanes for x in read[lane]])
        self._member_starts = np.cumsum([0, *[len(read[lane]) for lane in lanes[:-1]]])
        self._alone = len(self._members) == len(lanes)  # every lane read alone: no sums needed
        self._controlled = np.unique(np.concatenate(self._in_idx))  # the queue metric's lanes (raw = own index)
        self.lanes: tuple[str, ...] = tuple(lanes)
        self.in_lane_index, self.out_lane_index = self._in_idx, self._out_idx
        self.observe = ObservationFunction(observation, self.signals, self._in_idx, len(lanes), self._out_idx)
        self._observation_spaces = {s.tls_id: space for s, space in zip(self.signals, self.observe.spaces)}
        self._n_phases = np.array([s.n_phases for s in self.signals])
        self._green_index = [{state: k for k, state in enumerate(s.green_states)} for s in self.signals]
        self.reward_fn = RewardFunction(
            reward, self._in_idx, self._out_idx, lane_priorities(self.signals, priority_lanes), reward_weights, reward_scale
        )
        self._sim: Simulation | None = None
        # mg of CO2 emitted on each raw lane since the last reading: added up only for the "co2" reward
        self._emitted: np.ndarray | None = np.zeros(len(raw)) if reward == "co2" else None
        self._rng = np.random.default_rng(sumo_seed)
        self.lane_queue_history: list[np.ndarray] = []  # per second, the halting vehicles of each controlled lane
        self.controlled_lanes: tuple[str, ...] = tuple(lanes[i] for i in self._controlled)
        self.episode_seed: int | None = None
        self.last_readings: LaneReadings | None = None
        self._last_time: float | None = None  # simulation time of the last good state (None: not started)
        self._last_obs: np.ndarray | None = None  # what a restarted step returns
        self._teleports = 0
        self._still_since: float | None = None  # when the vehicles were first seen all halting (gridlock)
        self._reset_signal_state()

    def _reset_signal_state(self) -> None:
        n = len(self.signals)
        self._phase = np.zeros(n, dtype=int)  # current green phase of each agent
        self._next_phase = np.zeros(n, dtype=int)  # the green that follows the running yellow
        self._yellow_until = np.full(n, -np.inf)
        self._green_since = np.full(n, float(self.begin))

    @staticmethod
    def _resolve_inputs(net_file, route_file, sumocfg) -> tuple[Path, tuple[Path, ...], float | None, float | None]:
        routes = None
        if route_file is not None:
            routes = tuple(Path(r) for r in ([route_file] if isinstance(route_file, (str, Path)) else list(route_file)))
        if sumocfg is not None:
            if net_file is not None:
                raise ScenarioError("give either sumocfg or net_file, not both (route_file beside it replaces its demand)")
            net, cfg_routes, begin, end = read_sumocfg(Path(sumocfg))
            return net, routes or cfg_routes, begin, end
        if net_file is None or not routes:
            raise ScenarioError("a traffic env needs net_file and route_file (or sumocfg, or a scenario name)")
        return Path(net_file), routes, None, None

    # -- PettingZoo API -------------------------------------------------------------------------

    def observation_space(self, agent: str) -> spaces.Box:
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Discrete:
        return self._action_spaces[agent]

    @property
    def sim_time(self) -> float:
        """Current simulation time (s)."""
        return float(self._api.simulation.getTime())

    @property
    def queue_history(self) -> list[float]:
        """With ``record_queues``: every simulation second, the mean halting vehicles per controlled lane."""
        return [float(halting.mean()) for halting in self.lane_queue_history]

    @property
    def phases(self) -> np.ndarray:
        """Index of each agent's current green phase (the last one, during a yellow)."""
        return self._phase.copy()

    @property
    def _api(self) -> Any:
        if self._sim is None or not self._sim.running:
            raise SimulationError(f"{self.name}: the simulation is not running; call reset() first")
        return self._sim.api

    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict]:
        obs = self.reset_joint(seed, options)
        return self._split(obs), {a: {} for a in self.agents}

    def step(self, actions: Mapping[str, int]) -> tuple[dict, dict, dict, dict, dict]:
        missing = set(self.agents) - set(actions)
        if missing:
            raise ValueError(f"actions are missing for agent(s) {', '.join(sorted(missing))}")
        agents = self.agents
        obs, rewards, done, info = self.step_joint(np.array([actions[a] for a in self.possible_agents]))
        return (
            self._split(obs),
            {a: float(r) for a, r in zip(agents, rewards)},
            {a: False for a in agents},
            {a: done for a in agents},
            {a: dict(info) for a in agents},
        )

    def _split(self, joint_obs: np.ndarray) -> dict[str, np.ndarray]:
        return {a: joint_obs[sl].copy() for a, sl in zip(self.possible_agents, self.observe.slices)}

    def reset_joint(self, seed: int | None = None, options: dict | None = None) -> np.ndarray:
        """Start an episode; return the joint observation (all agents' observations, agent order).

        :param seed: seed of this episode's SUMO run and of the env's generator
        :param options: unused
        """
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self.episode_seed = int(
            seed if seed is not None else self.sumo_seed if self.sumo_seed is not None else self._rng.integers(2**31 - 1)
        )
        self.close()
        self._sim = Simulation(
            [*self._base_args, "--seed", str(self.episode_seed)],
            backend=self.backend,
            use_gui=self.render_mode == "human",
            name=self.name,
        )
        self._last_time = None
        api = self._sim.start()
        try:
            if self.backend == "traci":
                variables = [v for v in LANE_GETTERS if v != CO2_EMISSION or self._emitted is not None]
                for lane in self._raw_lanes:
                    api.lane.subscribe(lane, variables)
            self._reset_signal_state()
            if self._emitted is not None:
                self._emitted[:] = 0.0
            if self.signal_control == "agents":
                for s in self.signals:
                    api.trafficlight.setRedYellowGreenState(s.tls_id, s.green_states[0])
            else:
                self._read_program_phases()
            readings = self._read_lanes()
            self._last_time = self.sim_time
        except SIMULATION_FAILURES as exc:
            raise self._failure(exc) from None
        self.reward_fn.reset(readings)
        self.lane_queue_history = []
        self._teleports, self._still_since = 0, None
        self.agents = list(self.possible_agents)
        self._last_obs = self._observe(readings, self._last_time)
        return self._last_obs

    def step_joint(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, dict[str, Any]]:
        """Apply one green-phase index per agent (agent order) and simulate ``delta_time`` seconds.

        Returns the joint observation, the agents' rewards, whether the episode has ended (time limit,
        gridlock cut-off or, with ``on_sim_error="restart"``, a SUMO failure: all truncations) and the
        step's info (``sim_time``, ``teleports``, and ``gridlock`` or ``sim_error`` when they ended it).

        :param actions: one green-phase index per agent
        """
        if not self.agents:
            started = self._sim is not None and self._sim.running
            state = "the episode is over" if started else "no episode is running"
            raise SimulationError(f"{self.name}: {state}; call reset()")
        chosen = self._check_actions(actions)
        start = self._last_time  # the time of the last good state, kept for messages and restarts
        try:
            if self.signal_control == "agents":
                self._apply(chosen, start)
            self._advance(start, min(start + self.delta_time, self.end))
            readings = self._read_lanes()
            now = self.sim_time
            # SUMO's running total: exact although one simulationStep may cover several seconds.
            self._teleports = int(self._api.simulation.getParameter("", "stats.teleports.total"))
            gridlock = self.gridlock_cutoff is not None and self._gridlocked(readings, now)
        except SIMULATION_FAILURES as exc:
            error = self._failure(exc)
            if self.on_sim_error == "raise":
                raise error from None
            return self._restarted(error)
        rewards = self.reward_fn(readings)
        obs = self._last_obs = self._observe(readings, now)
        self._last_time = now
        info: dict[str, Any] = {"sim_time": now, "teleports": self._teleports}
        if gridlock:
            info["gridlock"] = True
            warnings.warn(
                f"{self.name}: gridlock at t={now:g} s: no vehicle has moved for {now - self._still_since:g} s "
                f"(gridlock_cutoff={self.gridlock_cutoff}); the episode is cut off (truncated)",
                SimulationWarning,
                stacklevel=3,  # the caller of env.step
            )
        done = gridlock or now >= self.end
        if done:
            self.agents = []
        return obs, rewards, done, info

    def render(self) -> np.ndarray | None:
        """With ``render_mode="rgb_array"``, a ``(640, 640, 3)`` uint8 frame of the running simulation.

        sumo-gui renders by itself when ``render_mode="human"``; without a render mode there is nothing to draw.
        """
        if self.render_mode != "rgb_array":
            return None
        if self._sim is None or not self._sim.running:  # closed, or restarted after a SUMO failure: the last view
            return self._last_frame
        if self._renderer is None:
            queue_lanes = list(dict.fromkeys(lane for s in self.signals for lane in s.in_lanes))
            self._renderer = NetworkRenderer(self._net_file, self.possible_agents, queue_lanes)
        self._renderer.title = self.render_title
        self._last_frame = self._renderer.frame(self._api, self.sim_time)
        return self._last_frame

    def close(self) -> None:
        """Close the simulation (idempotent); SUMO writes its output files now."""
        sim = getattr(self, "_sim", None)  # absent when __init__ failed
        if sim is not None:
            sim.close()
            self._sim = None

    def __del__(self) -> None:
        self.close()

    # -- internals --------------------------------------------------------------------------------

    def _restarted(self, error: SimulationError) -> tuple[np.ndarray, np.ndarray, bool, dict[str, Any]]:
        """End the episode after a SUMO failure (the simulation is closed): the next reset() starts a new one."""
        self.sim_errors += 1
        self.agents = []
        message = f"{error} [episode truncated; the next reset() starts a new SUMO]"
        warnings.warn(message, SimulationWarning, stacklevel=4)  # point at the caller of env.step
        info = {"sim_time": self._last_time, "teleports": self._teleports, "sim_error": str(error)}
        return self._last_obs.copy(), np.zeros(len(self.signals)), True, info

    def _gridlocked(self, readings: LaneReadings, now: float) -> bool:
        """Whether vehicles are in the network but none has moved for ``gridlock_cutoff`` seconds.

        The lanes just read usually show a moving vehicle, which settles it without a query; else the
        vehicles are asked for their speed until one is found moving.
        """
        api = self._api
        if np.any(readings.vehicles > readings.halting):
            still = False
        else:
            vehicles = api.vehicle.getIDList()
            still = bool(vehicles) and not any(api.vehicle.getSpeed(v) > HALTING_SPEED_MPS for v in vehicles)
        if not still:
            self._still_since = None
            return False
        if self._still_since is None:
            self._still_since = now
        return now - self._still_since >= self.gridlock_cutoff

    def _failure(self, exc: BaseException) -> SimulationError:
        """Close the simulation and describe the failure: scenario, simulation time, SUMO's message."""
        when = "start-up" if self._last_time is None else f"t={self._last_time:g} s"
        if self._sim is not None and self._sim.backend == "traci" and self._sim._proc is not None:
            with contextlib.suppress(subprocess.TimeoutExpired):
                self._sim._proc.wait(timeout=5)  # let a dying SUMO finish writing its error
        text = self._sim.error_text(exc) if self._sim is not None else " ".join(str(exc).split())
        self.close()
        return SimulationError(f"{self.name}: SUMO failed at {when}: {text}")

    def _check_actions(self, actions: np.ndarray) -> np.ndarray:
        chosen = np.asarray(actions).reshape(-1)
        if chosen.shape[0] != len(self.signals):
            raise ValueError(f"expected {len(self.signals)} actions (one per traffic light), got {chosen.shape[0]}")
        whole = chosen.dtype.kind in "iu" or (
            chosen.dtype.kind == "f" and bool(np.all(np.isfinite(chosen))) and bool(np.all(np.mod(chosen, 1) == 0))
        )
        if not whole:
            raise ValueError(f"actions must be whole green-phase indices, got {chosen}")
        chosen = chosen.astype(np.int64)
        bad = np.flatnonzero((chosen < 0) | (chosen >= self._n_phases))
        if len(bad):
            i = bad[0]
            raise ValueError(
                f"action {chosen[i]} for traffic light {self.possible_agents[i]!r} is out of range: "
                f"it has {self._n_phases[i]} green phases (0-{self._n_phases[i] - 1})"
            )
        return chosen

    def _apply(self, chosen: np.ndarray, now: float) -> None:
        api = self._api
        can_switch = self._can_switch(now)
        if self.max_green is not None:
            held = can_switch & (chosen == self._phase) & (now - self._green_since >= self.max_green)
            chosen = np.where(held, (self._phase + 1) % self._n_phases, chosen)
        for i in np.flatnonzero(can_switch & (chosen != self._phase)):
            s = self.signals[i]
            if self.yellow_time > 0:
                api.trafficlight.setRedYellowGreenState(
                    s.tls_id, yellow_state(s.green_states[self._phase[i]], s.green_states[chosen[i]])
                )
                self._yellow_until[i] = now + self.yellow_time
                self._next_phase[i] = chosen[i]
            else:
                api.trafficlight.setRedYellowGreenState(s.tls_id, s.green_states[chosen[i]])
                self._phase[i] = chosen[i]
                self._green_since[i] = now

    def _advance(self, now: float, target: float) -> None:
        """Simulate up to ``target``, ending yellows on time; one second at a time when recording queues or
        adding up the lanes' CO2 (the ``"co2"`` reward)."""
        api = self._api
        yellow = self._yellow_until
        if self.record_queues or self._emitted is not None:
            stops = [float(t) for t in range(int(now) + 1, int(target) + 1)]
        else:
            stops = [*sorted(set(yellow[(yellow > now) & (yellow < target)].tolist())), target]
        for t in stops:
            api.simulationStep(float(t))
            ending = np.flatnonzero(self._yellow_until == t)
            for i in ending:
                s = self.signals[i]
                api.trafficlight.setRedYellowGreenState(s.tls_id, s.green_states[self._next_phase[i]])
                self._phase[i] = self._next_phase[i]
                self._green_since[i] = t
            if self._emitted is not None:
                self._emitted += self._lane_values(CO2_EMISSION)[0]  # mg/s over this one-second step
            if self.record_queues:
                (halting,) = self._lane_values(VEH_HALTING)
                self.lane_queue_history.append(halting[self._controlled])
        if self.signal_control == "program":
            self._read_program_phases()

    def _read_program_phases(self) -> None:
        get_state = self._api.trafficlight.getRedYellowGreenState
        for i, s in enumerate(self.signals):
            green = self._green_index[i].get(get_state(s.tls_id))
            if green is not None:  # during the program's yellows the last green stays current
                self._phase[i] = green

    def _lane_values(self, *variables: int) -> list[np.ndarray]:
        """The lanes' values of some lane variables, one array per variable.

        traci reads them from one subscription message; libsumo calls are in-process function
        calls, which measured cheaper than libsumo's subscriptions (0.64 s against 0.76 s for a
        cologne8 episode at 5 s steps, 60 lanes, plain SUMO 0.61 s).
        """
        api, lanes = self._api, self._raw_lanes
        if self.backend == "traci":
            results = [api.lane.getAllSubscriptionResults()[lane] for lane in lanes]
            return [np.array([r[var] for r in results], dtype=np.float64) for var in variables]
        return [np.fromiter(map(getattr(api.lane, LANE_GETTERS[var]), lanes), np.float64, len(lanes)) for var in variables]

    def _read_lanes(self) -> LaneReadings:
        api, raw = self._api, self._raw_lanes
        vehicles, halting, waiting = self._lane_values(VEH_NUMBER, VEH_HALTING, WAITING_TIME)
        co2 = None
        if self._emitted is not None:  # the CO2 emitted since the last reading, then counted from zero again
            co2, self._emitted = self._emitted, np.zeros(len(raw))
        first_wait = np.zeros(len(raw))
        # Only a halting vehicle has a waiting time, so lanes without one need no look-up.
        for i in np.flatnonzero(halting):
            front = api.lane.getLastStepVehicleIDs(raw[i])[-1]  # SUMO lists the front vehicle last
            first_wait[i] = api.vehicle.getWaitingTime(front)
        if not self._alone:  # a lane's readings sum those of the lanes read for it; its front waits longest
            members, starts = self._members, self._member_starts
            vehicles, halting, waiting = (np.add.reduceat(v[members], starts) for v in (vehicles, halting, waiting))
            first_wait = np.maximum.reduceat(first_wait[members], starts)
            co2 = None if co2 is None else np.add.reduceat(co2[members], starts)
        self.last_readings = LaneReadings(vehicles, halting, waiting, first_wait, co2)
        return self.last_readings

    def _can_switch(self, now: float) -> np.ndarray:
        """Which lights may change their green now: no yellow running and the minimum green served."""
        return (now >= self._yellow_until) & (now - self._green_since >= self.min_green)

    def _observe(self, readings: LaneReadings, now: float) -> np.ndarray:
        return self.observe(readings, self._phase, self._can_switch(now))

    def pending_vehicles(self) -> dict[str, float]:
        """The vehicles that are due but could not enter the network yet, with their delay so far (s)."""
        api = self._api
        return {v: float(api.vehicle.getDepartDelay(v)) for v in api.simulation.getPendingVehicles()}

    def all_light_lanes(self) -> dict[str, tuple[str, ...]]:
        """Every traffic light of the network, an agent or not (``tls_ids``), -> the incoming lanes it controls."""
        api = self._api
        return {tls: tuple(dict.fromkeys(api.trafficlight.getControlledLanes(tls))) for tls in api.trafficlight.getIDList()}

    def pending_routes(self) -> dict[str, tuple[str, ...]]:
        """The edges SUMO routed each vehicle still waiting to enter along (a trip is routed at its first try)."""
        api = self._api
        return {v: tuple(api.vehicle.getRoute(v)) for v in api.simulation.getPendingVehicles()}
