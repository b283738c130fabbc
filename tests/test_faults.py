"""Simulator faults on real SUMO: a killed SUMO, a route SUMO rejects mid-run, gridlock, teleports, leaks.

``on_sim_error="raise"`` must turn every mid-episode failure into one clear SimulationError, fast;
``"restart"`` must end the episode (truncated, ``info["sim_error"]``) and let the next reset() run a
fresh SUMO. Nothing (SUMO processes, temporary files, file descriptors) may outlive a failing run.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import tempfile
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import libsumo
import numpy as np
import pytest
from conftest import TINY_NET, TINY_ROUTES, rejected_mid_run_files, run_episode, sumo_children

from sb3_maddpg.envs import SimulationError, SimulationWarning, make_parallel_env
from sb3_maddpg.evaluation.runner import evaluate

pytestmark = pytest.mark.usefixtures("no_sumo_left")

ZEROS = np.zeros(4, dtype=int)


class EnvHung(AssertionError):
    """Raised by ``time_limit``; not an OSError, so traci cannot mistake it for a closed socket."""


@contextlib.contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    """Fail instead of hanging: SIGALRM interrupts a blocked call (e.g. a traci socket read)."""

    def expired(signum: int, frame: Any) -> None:
        raise EnvHung(f"no answer within {seconds} s: the env hangs")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def kill_sumo(before: set[int]) -> None:
    """SIGKILL the one SUMO subprocess started since ``before`` (a crash or the OOM killer, as SUMO sees it)."""
    (pid,) = sumo_children() - before
    os.kill(pid, signal.SIGKILL)


def jam_files(tmp_path: Path, veh_per_hour: float = 300.0) -> tuple[Path, Path]:
    """The tiny network with a heavy flow on each of its 56 routes: with fixed lights it deadlocks (~t=215 s)."""
    text = TINY_ROUTES.read_text()
    flows = "".join(
        f'    <flow id="f_{r}" type="paper_car" route="{r}" begin="0" end="300" vehsPerHour="{veh_per_hour}"/>\n'
        for r in re.findall(r'<route id="([^"]+)"', text)
    )
    routes = tmp_path / "jam.rou.xml"
    routes.write_text(text[: text.index("<vehicle")] + flows + "</routes>\n")
    return TINY_NET, routes


def step_until_done(env: Any, action: np.ndarray = ZEROS) -> tuple[list[np.ndarray], tuple]:
    """Step until the episode ends; return the observations before the last step and the last step's result."""
    seen, result = [], None
    while result is None or not (result[2] or result[3]):
        if result is not None:
            seen.append(result[0])
        result = env.step(action)
    return seen, result


# -- a killed SUMO (traci) --------------------------------------------------------------------------


def test_killed_sumo_raises_a_clear_error_at_once(open_env) -> None:
    env = open_env("tiny", preset="paper", backend="traci")  # 1 s decisions
    before = sumo_children()
    env.reset(seed=0)
    for _ in range(10):
        env.step(ZEROS)
    kill_sumo(before)
    start = time.perf_counter()
    with time_limit(20), pytest.raises(SimulationError) as failure:
        env.step(ZEROS)
    assert time.perf_counter() - start < 5
    message = str(failure.value)
    assert re.fullmatch(r"tiny: SUMO failed at t=10 s: Connection closed by SUMO\. .*killed by signal SIGKILL\)", message)
    with pytest.raises(SimulationError, match=r"not running; call reset\(\)"):
        env.step(ZEROS)
    assert sumo_children() == before  # the dead process was reaped


def test_killed_sumo_with_restart_truncates_and_the_next_episode_runs(open_env) -> None:
    env = open_env("tiny", preset="paper", backend="traci", on_sim_error="restart")
    before = sumo_children()
    env.reset(seed=0)
    good = [env.step(ZEROS)[0] for _ in range(10)]
    kill_sumo(before)
    with time_limit(20), pytest.warns(SimulationWarning, match=r"tiny: SUMO failed at t=10 s: .*SIGKILL.*reset\(\) starts"):
        obs, reward, terminated, truncated, info = env.step(ZEROS)
    assert truncated and not terminated
    np.testing.assert_array_equal(obs, good[-1])  # the last good observation
    assert reward == 0.0 and not info["agent_rewards"].any()
    assert info["sim_time"] == 10.0 and info["teleports"] == 0
    assert re.fullmatch(r"tiny: SUMO failed at t=10 s: [^\n]*SIGKILL\)", info["sim_error"])
    assert env.sim_errors == 1 and sumo_children() == before

    with time_limit(60):
        history = run_episode(env, lambda o: ZEROS, seed=0)  # a fresh SUMO, a whole episode
    assert len(history) == 300 and env.parallel_env.sim_time == 300
    np.testing.assert_array_equal([o for o, _, _ in history[:10]], good)  # the same simulation again
    assert "sim_error" not in history[-1][2] and env.sim_errors == 1


# -- a route SUMO rejects mid-run ------------------------------------------------------------------


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_rejected_route_with_restart_truncates_and_reset_starts_a_fresh_sumo(tmp_path: Path, open_env, backend: str) -> None:
    """libsumo too: after a failure, a new simulation starts in the same process and runs the same traffic."""
    net, routes = rejected_mid_run_files(tmp_path)
    env = open_env(net_file=net, route_file=routes, backend=backend, on_sim_error="restart")
    episodes = []
    for episode in range(2):
        env.reset(seed=3)
        with pytest.warns(SimulationWarning, match="The edge 'NOPE'"):
            seen, (obs, reward, terminated, truncated, info) = step_until_done(env)
        assert truncated and not terminated and reward == 0.0
        assert 0 < info["sim_time"] < 300 and info["sim_time"] == len(seen)
        expected = rf"net: SUMO failed at t={len(seen)} s: (Error: )?The edge 'NOPE' .* is not known\.[^\n]*"
        assert re.fullmatch(expected, info["sim_error"])
        np.testing.assert_array_equal(obs, seen[-1])
        assert env.sim_errors == episode + 1
        episodes.append(np.array(seen))
    np.testing.assert_array_equal(*episodes)


def test_parallel_env_restart_truncates_every_agent(tmp_path: Path, open_parallel) -> None:
    net, routes = rejected_mid_run_files(tmp_path)
    env = open_parallel(net_file=net, route_file=routes, on_sim_error="restart")
    env.reset(seed=0)
    actions = dict.fromkeys(env.possible_agents, 0)
    with pytest.warns(SimulationWarning):
        while True:
            obs, rewards, terminations, truncations, infos = env.step(actions)
            if any(truncations.values()):
                break
    assert set(obs) == set(infos) == set(env.possible_agents)
    assert all(truncations.values()) and not any(terminations.values()) and not any(rewards.values())
    assert all("The edge 'NOPE'" in info["sim_error"] and info["teleports"] == 0 for info in infos.values())
    assert env.agents == [] and env.sim_errors == 1
    env.reset(seed=0)
    assert env.agents == env.possible_agents


# -- gridlock and teleports ------------------------------------------------------------------------


def test_gridlock_ends_the_episode(tmp_path: Path, open_env) -> None:
    """Lights held on one phase under heavy demand: spill-back deadlocks the grid, and no one teleports."""
    net, routes = jam_files(tmp_path)
    env = open_env(net_file=net, route_file=routes, end=300, gridlock_cutoff=20, name="jam")
    env.reset(seed=0)
    with pytest.warns(SimulationWarning, match=r"jam: gridlock at t=\d+ s: no vehicle has moved for 20 s") as caught:
        _, (_, _, terminated, truncated, info) = step_until_done(env)
    assert len([w for w in caught if w.category is SimulationWarning]) == 1
    assert truncated and not terminated and info["gridlock"] is True
    assert info["sim_time"] < 300 and info["teleports"] == 0
    vehicles = libsumo.vehicle.getIDList()  # the cut-off episode's simulation stays open, like a finished one
    assert len(vehicles) > 100 and max(libsumo.vehicle.getSpeed(v) for v in vehicles) <= 0.1


def test_without_cutoff_a_moving_network_is_never_cut(tiny_env) -> None:
    history = run_episode(tiny_env, lambda o: ZEROS, seed=0)
    assert len(history) == 300 and not any("gridlock" in info for _, _, info in history)


def test_teleports_are_counted_and_match_the_evaluation(tmp_path: Path, open_env) -> None:
    net, routes = jam_files(tmp_path)
    kwargs = {"net_file": net, "route_file": routes, "end": 300, "time_to_teleport": 30}
    env = open_env(**kwargs)
    env.reset(seed=0)
    counts, started = [], 0
    done = False
    while not done:
        _, _, _, done, info = env.step(ZEROS)
        counts.append(info["teleports"])
        started += libsumo.simulation.getStartingTeleportNumber()  # one-second decisions: one step each
        assert counts[-1] == started
    assert counts == sorted(counts) and counts[-1] > 0 and "gridlock" not in info
    env.close()

    class Hold:
        def predict(self, obs: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True):
            return ZEROS, None

    assert evaluate(Hold(), seed=0, env_kwargs=kwargs)["teleports"] == counts[-1]


# -- nothing outlives a failing run ----------------------------------------------------------------


def _open_fds() -> set[str]:
    return set(os.listdir("/proc/self/fd"))


@pytest.mark.parametrize(
    "failure, backend", [("route rejected", "libsumo"), ("route rejected", "traci"), ("sumo killed", "traci")]
)
def test_nothing_outlives_a_failing_evaluation(tmp_path: Path, monkeypatch, failure: str, backend: str) -> None:
    """SUMO processes, the evaluation's temporary output folder, temporary files, file descriptors."""
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))  # every temporary file of this process goes here
    monkeypatch.setenv("TMPDIR", str(scratch))  # and SUMO's
    if failure == "route rejected":
        net, routes = rejected_mid_run_files(tmp_path)
    else:
        net, routes = TINY_NET, TINY_ROUTES
    processes, fds = sumo_children(), _open_fds()

    class KillAtStep20:
        steps = 0

        def predict(self, obs: np.ndarray, state: Any = None, episode_start: Any = None, deterministic: bool = True):
            self.steps += 1
            if failure == "sumo killed" and self.steps == 20:
                kill_sumo(processes)
            return ZEROS, None

    with time_limit(60), pytest.raises(SimulationError, match="SUMO failed at t="):
        evaluate(KillAtStep20(), seed=0, env_kwargs={"net_file": net, "route_file": routes, "backend": backend})
    assert sumo_children() == processes
    assert list(scratch.iterdir()) == []
    assert _open_fds() == fds


@pytest.mark.parametrize("on_sim_error", ["raise", "restart"])
def test_a_failed_env_closes_cleanly_and_twice(tmp_path: Path, on_sim_error: str) -> None:
    net, routes = rejected_mid_run_files(tmp_path)
    processes, fds = sumo_children(), _open_fds()
    env = make_parallel_env(net_file=net, route_file=routes, backend="traci", on_sim_error=on_sim_error)
    env.reset(seed=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SimulationWarning)
        with contextlib.suppress(SimulationError):
            while env.agents:
                env.step(dict.fromkeys(env.agents, 0))
    env.close()
    env.close()
    assert sumo_children() == processes and _open_fds() == fds
