"""The worker pools a parallel comparison runs its tasks on: :class:`~sb3_maddpg.common.processes.LocalPool`
(``--jobs N``: local processes) and :class:`RayPool` (``--ray [ADDRESS]``: Ray actors, locally or on a
cluster), behind one interface, ``apply_async(func, args)`` and results with ``ready()`` and ``get()``.

libsumo runs one simulation per process, so every task gets a fresh process of its own. A task whose
process dies (``kill -9``, out of memory, a lost node) is a result that raises :class:`WorkerDied`, for
that task only; the other tasks go on.
"""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from sb3_maddpg import config as cfg

# The local pool is shared with the training's background validation; compare's modules import it from here.
from sb3_maddpg.common.processes import STOP_WAIT_S, LocalPool, TaskFailed, TaskResult, WorkerDied, one_line

_POLL_S = 0.5  # a result not yet sent to an actor is looked at again this often
_LOOK_EVERY_S = 0.05  # the pool asks Ray about its tasks and actors at most this often (one batched call)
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
    """A Ray actor of a :class:`RayPool` that runs each task in a fresh process of its own, forked by a
    server that imported the tasks' modules (and Ray, which a worker's ``__main__`` imports) once, where a
    fresh Ray worker per task (Ray's ``Pool(maxtasksperchild=1)``) took 4-5 s of imports.

    :param preload: modules the fork server imports once
    """

    def __init__(self, preload: tuple[str, ...]) -> None:
        self.pool = LocalPool(1, preload=("ray", *preload))
        self.pool.start_server()
        self.stopped = threading.Event()

    def run(self, func: Callable[..., Any], args: tuple[Any, ...]) -> tuple[str, Any]:
        """``func(*args)`` in a fresh process: ``("ok", value)``, ``("error", one line)`` or ``("died", one line)``.

        :param func: a module-level function
        :param args: its arguments
        """
        if self.stopped.is_set():
            return "died", "the pool was stopped before the task started"
        try:
            result = self.pool.apply_async(func, args)
            if self.stopped.is_set():  # stop() came while the process started: it may have found nothing to stop
                self.pool.terminate()
            return "ok", result.get()
        except TaskFailed as exc:
            return "error", str(exc)
        except WorkerDied as exc:
            return "died", str(exc)

    def stop(self) -> None:
        """Stop the running task as Ctrl-C would (it cleans up) and start no other; called beside :meth:`run`
        (the actor has two threads)."""
        self.stopped.set()
        self.pool.terminate()


class RayResult(TaskResult):
    """A task of a :class:`RayPool`: sent to an actor once one is ready and free, ``ready()`` once it has ended.

    :param pool: its pool
    :param func: what to run (a module-level function)
    :param args: its arguments
    """

    def __init__(self, pool: RayPool, func: Callable[..., Any], args: tuple[Any, ...]) -> None:
        self._pool, self._func, self._args = pool, func, args
        self._actor: Any = None
        self._ref: Any = None
        self._reply: tuple[str, Any] | None = None

    def ready(self) -> bool:
        """Whether the task has ended (the pool collects its ended tasks and starts waiting ones)."""
        self._pool.poll()
        return self._reply is not None

    def _wait(self, timeout: float | None) -> None:
        timeout = _POLL_S if timeout is None else min(timeout, _POLL_S)
        if self._ref is None:  # waiting for an actor
            time.sleep(timeout)
        else:
            self._pool.ray.wait([self._ref], timeout=timeout)


class RayPool:
    """At most ``processes`` Ray actors of one CPU each (a cluster spreads them over its nodes), started as
    tasks need them; each task goes to an actor that Ray has placed and that is free, and runs in a fresh
    process there (:class:`_TaskRunner`). A task whose actor dies (``kill -9``, out of memory, a lost node)
    fails, and the actor is dropped; a new one starts when a task needs it.

    :param ray: the ``ray`` module (initialised)
    :param processes: the actors at most
    :param preload: modules each actor's fork server imports once
    """

    def __init__(self, ray: Any, processes: int, preload: tuple[str, ...]) -> None:
        self.ray, self.processes, self._preload = ray, processes, preload
        # two threads: stop() runs beside a task's run()
        self._actor_class = ray.remote(num_cpus=1, max_concurrency=2)(_TaskRunner)
        self._starting: dict[Any, Any] = {}  # an actor's readiness reference -> the actor
        self._free: list[Any] = []
        self._waiting: list[RayResult] = []
        self._running: dict[Any, RayResult] = {}  # a task's reference -> its result
        self._polled = 0.0

    def apply_async(self, func: Callable[..., Any], args: tuple[Any, ...] = ()) -> RayResult:
        """Queue ``func(*args)``; it starts once an actor is ready and free.

        :param func: a module-level function
        :param args: its arguments
        """
        result = RayResult(self, func, args)
        self._waiting.append(result)
        self.poll(force=True)
        return result

    def poll(self, force: bool = False) -> None:
        """Collect the ended tasks and actors that have started, start waiting tasks on free actors, and
        start actors for the tasks still waiting; a batched look at Ray, at most every :data:`_LOOK_EVERY_S` unless ``force``.

        :param force: look now
        """
        if not force and time.monotonic() - self._polled < _LOOK_EVERY_S:
            return
        self._polled = time.monotonic()
        refs = [*self._running, *self._starting]
        done = self.ray.wait(refs, num_returns=len(refs), timeout=0)[0] if refs else []
        for ref in done:
            if ref in self._running:
                self._ended(self._running.pop(ref), ref)
            else:
                self._started(self._starting.pop(ref), ref)
        while self._waiting and self._free:
            result, actor = self._waiting.pop(0), self._free.pop(0)
            try:
                result._actor, result._ref = actor, actor.run.remote(result._func, result._args)
            except Exception as exc:  # e.g. arguments that do not serialise: that task fails, the others go on
                result._reply = ("error", f"it could not be sent to a Ray worker: {type(exc).__name__}: {one_line(exc)}")
                self._free.append(actor)
                continue
            self._running[result._ref] = result
        actors = len(self._starting) + len(self._free) + len(self._running)
        for _ in range(min(len(self._waiting) - len(self._starting), self.processes - actors)):
            actor = self._actor_class.remote(self._preload)
            self._starting[actor.__ray_ready__.remote()] = actor

    def _started(self, actor: Any, ref: Any) -> None:
        try:
            self.ray.get(ref)
        except self.ray.exceptions.RayError:  # it died starting: a new one starts if a task still waits
            self.ray.kill(actor)
        else:
            self._free.append(actor)

    def _ended(self, result: RayResult, ref: Any) -> None:
        try:
            result._reply = self.ray.get(ref)
        except self.ray.exceptions.RayTaskError as exc:  # run() itself raised: the actor goes on
            result._reply = ("error", one_line(exc.cause if exc.cause is not None else exc))
        except self.ray.exceptions.RayError as exc:  # its actor died, its node, or its result was lost
            result._reply = ("died", f"its Ray worker died ({one_line(exc)})")
            self.ray.kill(result._actor)  # gone or unreachable: never to run a task again
            return
        self._free.append(result._actor)

    def terminate(self) -> None:
        """Stop every running task (each cleans up as after Ctrl-C), drop the waiting ones, end the actors."""
        for result in self._waiting:
            result._reply = ("died", "the pool was stopped before the task started")
        self._waiting.clear()
        running = [result._actor for result in self._running.values()]
        stops = [actor.stop.remote() for actor in running]
        self.ray.wait(stops, num_returns=len(stops), timeout=STOP_WAIT_S + 5)
        for actor in [*running, *self._free, *self._starting.values()]:
            self.ray.kill(actor)
        for result in self._running.values():
            result._reply = ("died", "the pool was stopped while the task ran")
        self._running.clear()
        self._free.clear()
        self._starting.clear()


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
