"""Tasks that each run in a fresh process of their own: :class:`LocalPool`, ``apply_async(func, args)``
and results with ``ready()`` and ``get()``.

libsumo runs one simulation per process, so a task that plays SUMO beside another simulation of this
process (a comparison's trainings, a training's validation episodes) gets a fresh process. A task whose
process dies (``kill -9``, out of memory) is a result that raises, for that task only
(:class:`WorkerDied`); a worker whose parent is gone, however it ended, kills itself (and its libsumo
simulation with it).
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import multiprocessing.forkserver
import os
import pickle
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterable
from multiprocessing.connection import Connection
from typing import Any

STOP_WAIT_S = 10.0  # how long a stopped worker may take to clean up (train() removes its temporary files)


class WorkerDied(RuntimeError):
    """A task's worker process ended without a result (killed, or out of memory)."""


class TaskFailed(RuntimeError):
    """A task raised in its worker; the message is the worker's exception, in one line."""


def one_line(exc: BaseException) -> str:
    """An exception's message on one line (at most 1,000 characters): a task's error as its pool reports it.

    :param exc: the exception
    """
    return " ".join(str(exc).split())[:1000]


def _interrupt(signum: int, frame: Any) -> None:
    raise KeyboardInterrupt


def _die_with(watch: Connection) -> None:
    """A worker's watchdog thread: kill the worker (its libsumo simulation with it) once the process that
    started it (a comparison, a training) is gone, however it ended (kill -9 included); ``watch`` reads EOF then."""
    try:
        watch.recv()
    except (EOFError, OSError):
        pass
    os.kill(os.getpid(), signal.SIGKILL)


def _worker_main(conn: Connection, watch: Connection, func: Callable[..., Any], args: tuple[Any, ...]) -> None:
    """A worker process: run ``func(*args)`` and send back ``("ok", value)`` or ``("error", one line)``."""
    # Not PR_SET_PDEATHSIG: the parent is the fork server, which outlives the comparison while workers run.
    threading.Thread(target=_die_with, args=(watch,), daemon=True).start()
    signal.signal(signal.SIGTERM, _interrupt)  # a stop cleans up as Ctrl-C does: train() removes what it half-wrote
    try:
        reply: tuple[str, Any] = ("ok", func(*args))
    except BaseException as exc:  # Ctrl-C included: the parent hears of every end
        reply = ("error", f"{type(exc).__name__}: {one_line(exc)}"[:1000])
    try:
        conn.send(reply)
    except (TypeError, AttributeError, pickle.PicklingError) as exc:  # a value that does not pickle
        conn.send(("error", f"its result could not be sent back ({exc})"))
    except OSError:  # the parent is gone
        pass
    finally:
        conn.close()


class TaskResult:
    """What a pool's ``apply_async`` returns: ``ready()`` once the task has ended, ``get()`` its value.

    A pool's result sets ``_reply`` to ``("ok", value)``, ``("error", one line)`` or ``("died", one line)``
    and says how to wait for a change (``_wait``).
    """

    _reply: tuple[str, Any] | None

    def ready(self) -> bool:
        """Whether the task has ended."""
        raise NotImplementedError

    def _wait(self, timeout: float | None) -> None:
        """Wait until the task may have ended, or ``timeout`` seconds (None: no limit)."""
        raise NotImplementedError

    def get(self, timeout: float | None = None) -> Any:
        """The task's value; raises :class:`TaskFailed` or :class:`WorkerDied`, or TimeoutError if not ready.

        :param timeout: seconds to wait (None: until it ends, the tasks queued before it first)
        """
        deadline = None if timeout is None else time.monotonic() + timeout
        while not self.ready():
            left = None if deadline is None else deadline - time.monotonic()
            if left is not None and left <= 0:
                raise TimeoutError
            self._wait(left)
        status, value = self._reply
        if status == "ok":
            return value
        raise (TaskFailed if status == "error" else WorkerDied)(value)


class LocalResult(TaskResult):
    """A task of a :class:`LocalPool`: started when a process is free, ``ready()`` once it has ended.

    :param pool: its pool
    :param func: what to run (a module-level function: the worker imports it)
    :param args: its arguments (picklable)
    """

    def __init__(self, pool: LocalPool, func: Callable[..., Any], args: tuple[Any, ...]) -> None:
        self._pool, self._func, self._args = pool, func, args
        self._process: Any = None
        self._conn: Connection | None = None
        self._alive: Connection | None = None
        self._reply: tuple[str, Any] | None = None

    def _start(self) -> None:
        receive, send = self._pool.context.Pipe(duplex=False)
        watch, self._alive = self._pool.context.Pipe(duplex=False)  # held here: EOF in the child once this process ends
        target_args = (send, watch, self._func, self._args)
        # Not daemonic: a worker may start workers of its own (a comparison's training validates in one); it
        # dies with this process through its watchdog, and terminate() stops it.
        self._process = self._pool.context.Process(target=_worker_main, args=target_args, daemon=False)
        self._process.start()
        send.close()  # the child's ends: EOF here once the child is gone
        watch.close()
        self._conn = receive

    @property
    def started(self) -> bool:
        """Whether its process has started."""
        return self._process is not None

    @property
    def pid(self) -> int | None:
        """Its worker's process id, once started."""
        return self._process.pid if self._process is not None else None

    def _collect(self) -> bool:
        if self._reply is not None:
            return True
        if self._conn is None or not (self._conn.poll() or not self._process.is_alive()):
            return False
        try:
            self._reply = self._conn.recv()
        except (EOFError, OSError):  # no reply: the process died
            self._process.join()
            code = self._process.exitcode
            how = f"signal {-code}" if code is not None and code < 0 else f"exit status {code}"
            self._reply = ("died", f"its worker process {self._process.pid} died ({how}) without a result")
        self._conn.close()
        self._alive.close()
        self._process.join()
        self._pool._finished(self)
        return True

    def ready(self) -> bool:
        """Whether the task has ended (starting waiting tasks of the pool as processes free up)."""
        self._pool._pump()
        return self._collect()

    def _wait(self, timeout: float | None) -> None:
        self._pool.wait_any(timeout)


_PRELOADED: list[str] = []  # what this process's fork server imports once it starts


def share_fork_server(preload: Iterable[str]) -> None:
    """Add ``preload`` to the modules this process's fork server imports when it starts.

    multiprocessing keeps one fork server per process, whoever starts it, and reads its preload list only
    then: a pool's modules are added to those of the pools before it instead of replacing them, and the
    package starts no server without them (its ``SubprocVecEnv`` workers spawn). A task forked from a server
    that lacks its modules imports them itself (docs/speed.md, "Validation in the background").

    :param preload: module names
    """
    _PRELOADED.extend(name for name in preload if name not in _PRELOADED)
    if _PRELOADED:
        multiprocessing.set_forkserver_preload(list(_PRELOADED))


class LocalPool:
    """At most ``processes`` tasks at a time, each in a fresh process (as ``multiprocessing.Pool`` with
    ``maxtasksperchild=1``, but a killed worker fails its own task instead of hanging the pool).

    Processes start by ``forkserver`` (a server that imported the package once forks each worker: quick,
    and no state of this process is copied) on Linux, ``spawn`` elsewhere.

    :param processes: how many tasks run at once
    :param preload: modules the fork server imports once (Linux; added to those of the pools before,
        :func:`share_fork_server`)
    """

    def __init__(self, processes: int, preload: tuple[str, ...] = ()) -> None:
        method = "forkserver" if sys.platform.startswith("linux") else "spawn"
        self.context = multiprocessing.get_context(method)
        if method == "forkserver":
            share_fork_server(preload)
        self.processes = processes
        self._waiting: list[LocalResult] = []
        self._running: list[LocalResult] = []

    def start_server(self) -> None:
        """Start the fork server now, so that it imports the preloaded modules beside this process's work
        instead of holding back the first task (nothing to do without a fork server)."""
        if self.context.get_start_method() == "forkserver":
            multiprocessing.forkserver.ensure_running()

    def apply_async(self, func: Callable[..., Any], args: tuple[Any, ...] = ()) -> LocalResult:
        """Queue ``func(*args)``; it starts once fewer than ``processes`` tasks run.

        :param func: a module-level function
        :param args: its arguments
        """
        result = LocalResult(self, func, args)
        self._waiting.append(result)
        self._pump()
        return result

    def _pump(self) -> None:
        for result in list(self._running):  # the ended ones free their places
            result._collect()
        while self._waiting and len(self._running) < self.processes:
            result = self._waiting.pop(0)
            try:
                result._start()
            except Exception as exc:  # e.g. arguments that do not pickle: that task fails, the others go on
                result._reply = ("error", f"its process could not start: {type(exc).__name__}: {exc}"[:1000])
                continue
            self._running.append(result)

    def running(self) -> int:
        """How many tasks run now (the ended ones collected, waiting ones started where a process is free)."""
        self._pump()
        return len(self._running)

    def wait_any(self, timeout: float | None = None) -> None:
        """Wait until a running task ends (its reply, or its process's end), or ``timeout`` seconds.

        :param timeout: seconds (None: no limit)
        """
        self._pump()
        # The pipe (a reply, or EOF once no process holds its other end) and the process itself (its end).
        ends = [end for r in self._running if r._conn is not None for end in (r._conn, r._process.sentinel)]
        if ends:
            multiprocessing.connection.wait(ends, timeout)

    def _finished(self, result: LocalResult) -> None:
        if result in self._running:
            self._running.remove(result)

    def terminate(self) -> None:
        """Stop every running task (each cleans up as after Ctrl-C) and drop the waiting ones."""
        for result in self._waiting:
            result._reply = ("died", "the pool was stopped before the task started")
        self._waiting.clear()
        # All asked at once (SIGTERM, a cleanup as after Ctrl-C), then each given what is left of the wait.
        alive = [result._process for result in self._running if result._process.is_alive()]
        for process in alive:
            process.terminate()
        deadline = time.monotonic() + STOP_WAIT_S
        for process in alive:
            process.join(max(0.0, deadline - time.monotonic()))
            if process.is_alive():
                process.kill()
                process.join()
        self._running.clear()
