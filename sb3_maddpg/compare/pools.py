"""The worker pools a parallel comparison runs its tasks on: :class:`~sb3_maddpg.common.processes.LocalPool`
(``--jobs N``: local processes) and :class:`RayPool` (``--ray [ADDRESS]``: Ray actors, locally or on a
cluster), behind one interface, ``apply_async(func, args)`` and results with ``ready()`` and ``get()``.

libsumo runs one simulation per process, so every task gets a fresh process of its own. A task whose
process dies (``kill -9``, out of memory, a lost node) is a result that raises :class:`WorkerDied`, for
that task only; the other tasks go on.
"""

from __future__ import annotations

import socket
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from sb3_maddpg import config as cfg

# The local pool is shared with the training's background validation; compare's modules import it from here.
from sb3_maddpg.common.processes import STOP_WAIT_S, LocalPool, TaskFailed, TaskResult, WorkerDied

_POLL_S = 0.5  # a result not yet sent to an actor is looked at again this often
RAY_MISSING = "--ray needs Ray: pip install 'sb3-maddpg[ray]'"


def check_ray_address(address: str) -> None:
    """A one-line ConfigError unless ``host:port`` (or ``ray://host:port``) answers a TCP connection in 5 s;
    Ray itself would retry for minutes. ``auto`` and ``local`` are left to Ray.

    :param address: what ``--ray`` was given
    """
    if address in ("auto", "local"):
        return
    hostport = address.split("://", 1)[-1].rstrip("/")
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        raise cfg.ConfigError(f"--ray {address}: give the Ray cluster's address as HOST:PORT (or ray://HOST:PORT, auto)")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=5).close()
    except OSError as exc:
        raise cfg.ConfigError(f"--ray {address}: the Ray cluster cannot be reached ({exc})") from None


class _TaskRunner:
    """A Ray actor (one per CPU of the pool) that runs each task in a fresh process of its own, forked by a
    server that imported the tasks' modules once: a task then starts in milliseconds, where a fresh Ray
    worker per task (Ray's ``Pool(maxtasksperchild=1)``) took 4-5 s of Python and torch imports.

    :param preload: modules the fork server imports once
    """

    def __init__(self, preload: tuple[str, ...]) -> None:
        self.pool = LocalPool(1, preload=preload)
        self.pool.start_server()

    def run(self, func: Callable[..., Any], args: tuple[Any, ...]) -> tuple[str, Any]:
        """``("ok", value)``, ``("error", one line)`` or ``("died", one line)`` of ``func(*args)`` in a fresh process."""
        try:
            return "ok", self.pool.apply_async(func, args).get()
        except TaskFailed as exc:
            return "error", str(exc)
        except WorkerDied as exc:
            return "died", str(exc)

    def stop(self) -> None:
        """Stop the running task as Ctrl-C would (it cleans up); called beside :meth:`run` (two threads)."""
        self.pool.terminate()


class RayResult(TaskResult):
    """A task of a :class:`RayPool`: sent to an actor once one is free, ``ready()`` once it has ended.

    :param pool: its pool
    :param func: what to run (a module-level function)
    :param args: its arguments
    """

    def __init__(self, pool: RayPool, func: Callable[..., Any], args: tuple[Any, ...]) -> None:
        self._pool, self._func, self._args = pool, func, args
        self._actor: Any = None
        self._ref: Any = None
        self._reply: tuple[str, Any] | None = None

    def _start(self, actor: Any) -> None:
        self._actor, self._ref = actor, actor.run.remote(self._func, self._args)

    def _collect(self) -> bool:
        if self._reply is not None:
            return True
        if self._ref is None or not self._pool.ray.wait([self._ref], timeout=0)[0]:
            return False
        try:
            self._reply = self._pool.ray.get(self._ref)
        except self._pool.ray.exceptions.RayActorError as exc:  # its actor died (kill -9, a lost node)
            self._reply = ("died", f"its Ray worker died ({' '.join(str(exc).split())[:300]})")
            self._pool._finished(self, dead=True)
        else:
            self._pool._finished(self, dead=False)
        return True

    def ready(self) -> bool:
        """Whether the task has ended (sending waiting tasks to the actors that are free)."""
        self._pool._pump()
        return self._collect()

    def _wait(self, timeout: float | None) -> None:
        timeout = _POLL_S if timeout is None else min(timeout, _POLL_S)
        if self._ref is None:  # waiting for a free actor
            time.sleep(timeout)
        else:
            self._pool.ray.wait([self._ref], timeout=timeout)


class RayPool:
    """``processes`` Ray actors of one CPU each (a cluster spreads them over its nodes), each task on a free
    one, in a fresh process there (:class:`_TaskRunner`); an actor that dies fails its task and is replaced.

    :param ray: the ``ray`` module (initialised)
    :param processes: the actors
    :param preload: modules each actor's fork server imports once
    """

    def __init__(self, ray: Any, processes: int, preload: tuple[str, ...]) -> None:
        self.ray, self.processes, self._preload = ray, processes, preload
        # two threads: stop() runs beside a task's run()
        self._actor_class = ray.remote(num_cpus=1, max_concurrency=2)(_TaskRunner)
        self._free = [self._new_actor() for _ in range(processes)]
        self._waiting: list[RayResult] = []
        self._running: list[RayResult] = []

    def _new_actor(self) -> Any:
        return self._actor_class.remote(self._preload)

    def apply_async(self, func: Callable[..., Any], args: tuple[Any, ...] = ()) -> RayResult:
        """Queue ``func(*args)``; it starts once an actor is free.

        :param func: a module-level function
        :param args: its arguments
        """
        result = RayResult(self, func, args)
        self._waiting.append(result)
        self._pump()
        return result

    def _pump(self) -> None:
        for result in list(self._running):
            result._collect()
        while self._waiting and self._free:
            result = self._waiting.pop(0)
            result._start(self._free.pop(0))
            self._running.append(result)

    def _finished(self, result: RayResult, dead: bool) -> None:
        if result in self._running:  # not after terminate()
            self._running.remove(result)
            self._free.append(self._new_actor() if dead else result._actor)

    def terminate(self) -> None:
        """Stop every running task (each cleans up as after Ctrl-C), drop the waiting ones, end the actors."""
        for result in self._waiting:
            result._reply = ("died", "the pool was stopped before the task started")
        self._waiting.clear()
        actors = [r._actor for r in self._running] + self._free
        stops = [r._actor.stop.remote() for r in self._running]
        self.ray.wait(stops, num_returns=len(stops), timeout=STOP_WAIT_S + 5)
        for actor in actors:
            self.ray.kill(actor)
        self._running.clear()
        self._free.clear()


@contextmanager
def ray_pool(address: str | None, jobs: int | None, preload: tuple[str, ...] = ()) -> Iterator[tuple[RayPool, int]]:
    """A :class:`RayPool` on a local Ray (``address`` None: ``jobs`` CPUs, default all) or on the cluster at
    ``address``, and how many tasks it runs at once; Ray is shut down afterwards if started here.

    :param address: the cluster's address, or None
    :param jobs: the pool's size (None: the cluster's CPUs)
    :param preload: modules each actor's fork server imports once (the tasks' own)
    """
    try:
        import ray
    except ImportError:
        raise cfg.ConfigError(RAY_MISSING) from None
    started = not ray.is_initialized()
    if started:
        if address is not None:
            check_ray_address(address)
        try:
            if address is None:
                # Ray starts its workers at nice 15; a comparison's tasks are the work, and on a busy machine
                # they would get a sliver of its cores (a 17 s compare took 18 minutes beside 4 busy processes).
                ray.init(
                    num_cpus=jobs,
                    include_dashboard=False,
                    logging_level="ERROR",
                    log_to_driver=False,
                    _system_config={"worker_niceness": 0},
                )
            else:
                ray.init(address=address, logging_level="ERROR", log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            where = f"at {address}" if address else "locally"
            raise cfg.ConfigError(f"--ray: Ray could not start {where} ({' '.join(str(exc).split())})") from None
    try:
        cpus = int(ray.cluster_resources().get("CPU", 0))
        if jobs is not None and jobs > cpus:
            raise cfg.ConfigError(f"--jobs {jobs} is more than the {cpus} CPUs of the Ray cluster")
        pool = RayPool(ray, jobs or cpus, preload)
        try:
            yield pool, pool.processes
        finally:
            pool.terminate()
    finally:
        if started:
            ray.shutdown()
