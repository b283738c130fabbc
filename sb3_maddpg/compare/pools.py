"""The worker pools a parallel comparison runs its tasks on: :class:`~sb3_maddpg.common.processes.LocalPool`
(``--jobs N``: local processes) and Ray's multiprocessing-compatible pool (``--ray [ADDRESS]``), behind one
interface, ``apply_async(func, args)`` and results with ``ready()`` and ``get()``.

libsumo runs one simulation per process, so every task gets a fresh process of its own. A task whose
process dies (``kill -9``, out of memory) is a result that raises, for that task only (:class:`WorkerDied`
here, Ray's ``ActorDiedError`` there); the other tasks go on.
"""

from __future__ import annotations

import socket
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from sb3_maddpg import config as cfg

# The local pool is shared with the training's background validation; compare's modules import it from here.
from sb3_maddpg.common.processes import LocalPool, TaskFailed, WorkerDied  # noqa: F401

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


@contextmanager
def ray_pool(address: str | None, jobs: int | None) -> Iterator[tuple[Any, int]]:
    """Ray's multiprocessing-compatible pool, one fresh actor per task, on a local Ray (``address`` None:
    ``jobs`` CPUs, default all) or on the cluster at ``address``, and how many tasks it runs at once;
    Ray is shut down afterwards if started here.

    :param address: the cluster's address, or None
    :param jobs: the pool's size (None: the cluster's CPUs)
    """
    try:
        import ray
        from ray.util.multiprocessing import Pool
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
        # num_cpus=1: each worker takes a CPU, so a cluster spreads them over its nodes
        pool = Pool(processes=jobs or cpus, maxtasksperchild=1, ray_remote_args={"num_cpus": 1})
        try:
            yield pool, jobs or cpus
        finally:
            pool.terminate()
    finally:
        if started:
            ray.shutdown()
