"""Starting, driving and closing one SUMO simulation through libsumo or traci.

libsumo runs SUMO inside this process: fast, but one simulation per process, and its own errors
say only "Process Error" (the real text goes to file descriptor 2). traci runs a ``sumo`` (or
``sumo-gui``) subprocess per simulation. This module hides those differences and closes SUMO's
traps: a second libsumo start that would silently replace the first is refused, SUMO's error text
is put into the exception, and a half-started simulation is closed.
"""

from __future__ import annotations

import contextlib
import ctypes
import io
import itertools
import os
import signal
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import libsumo
import sumo
import traci

from sb3_maddpg.envs.errors import SimulationError

BACKENDS = ("libsumo", "traci")
# Exceptions that SUMO raises through either API (traci's and libsumo's are distinct classes).
SUMO_ERRORS: tuple[type[Exception], ...] = (
    libsumo.TraCIException,
    libsumo.FatalTraCIError,
    traci.exceptions.TraCIException,
    traci.exceptions.FatalTraCIError,
)
# What a running simulation can raise when SUMO fails or dies: traci's socket also raises
# BrokenPipeError / ConnectionResetError itself when a killed SUMO's socket is written to.
SIMULATION_FAILURES: tuple[type[Exception], ...] = (*SUMO_ERRORS, ConnectionError)
# Seconds a closing SUMO subprocess gets to write its output files and exit before it is killed.
CLOSE_TIMEOUT_S = 60.0

PR_SET_PDEATHSIG = 1  # prctl option (linux/prctl.h): the signal a child gets when its parent dies

_active_libsumo: Simulation | None = None
_labels = itertools.count()


def libsumo_in_use() -> bool:
    """Whether a libsumo simulation is running in this process (libsumo allows only one)."""
    return _active_libsumo is not None


def sumo_binary(name: str = "sumo") -> str:
    """Path of a SUMO program (``sumo``, ``sumo-gui``, ``netconvert``, ...) of the eclipse-sumo wheel.

    The wheel knows its own location, so no SUMO_HOME needs to be set.

    :param name: the program's name
    """
    path = Path(sumo.SUMO_HOME) / "bin" / name
    if not path.exists():
        raise SimulationError(f"SUMO's {name} was not found at {path}: reinstall the eclipse-sumo package")
    return str(path)


def _sumo_error_text(captured: str, exc: BaseException) -> str:
    """SUMO's own error lines, or the exception's text when SUMO printed none."""
    lines = [line.strip() for line in captured.splitlines() if line.strip().startswith("Error")]
    text = "; ".join(lines) if lines else str(exc).strip()
    return " ".join(text.split())  # one line


@contextlib.contextmanager
def _capture_stderr_fd() -> Iterator[list[str]]:
    """Capture what C++ code writes to file descriptor 2 (libsumo's error text)."""
    sys.stderr.flush()
    saved = os.dup(2)
    out: list[str] = []
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield out
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            out.append(tmp.read().decode(errors="replace"))


# prctl, resolved here: the child between fork and exec must not load libraries (other threads may hold locks).
_PRCTL = ctypes.CDLL(None, use_errno=True).prctl if sys.platform.startswith("linux") else None


def _dies_with(parent: int) -> Any:
    """What a SUMO child runs before it starts: the kernel kills it when its parent dies, however the parent
    dies (SIGKILL included), so that no SUMO is left listening on its port (Linux; None elsewhere). The
    kernel means the parent *thread*: only children of the main thread get it, as threads may end early."""
    if _PRCTL is None or threading.current_thread() is not threading.main_thread():
        return None

    def set_death_signal() -> None:
        _PRCTL(PR_SET_PDEATHSIG, signal.SIGKILL)
        if os.getppid() != parent:  # the parent died before prctl took effect
            os._exit(1)

    return set_death_signal


class Simulation:
    """One SUMO simulation.

    :param args: SUMO command-line options, without the binary (e.g. ``["-n", "a.net.xml"]``)
    :param backend: ``"libsumo"`` (in-process, one simulation per process) or ``"traci"``
        (a SUMO subprocess; needed for sumo-gui and for several simulations in one process)
    :param use_gui: run sumo-gui (traci backend only)
    :param name: what to call this simulation in error messages (e.g. the scenario name)
    """

    def __init__(self, args: list[str], backend: str = "libsumo", use_gui: bool = False, name: str = "simulation") -> None:
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}: use one of {', '.join(BACKENDS)}")
        if use_gui and backend == "libsumo":
            raise ValueError("sumo-gui needs backend='traci' (libsumo has no GUI)")
        self.args = list(args)
        self.backend = backend
        self.use_gui = use_gui
        self.name = name
        self.api: Any = None
        self._proc: subprocess.Popen | None = None
        self._label: str | None = None
        self._stderr: Any = None  # the traci subprocess's stderr, kept for SUMO's error text

    @property
    def running(self) -> bool:
        """Whether the simulation is started and not yet closed."""
        return self.api is not None

    def start(self) -> Any:
        """Start SUMO and return its API object (the ``libsumo`` module or a traci connection)."""
        global _active_libsumo
        if self.running:
            raise SimulationError(f"{self.name}: the simulation is already running; close it first")
        if self.backend == "libsumo":
            if _active_libsumo is not None:
                raise SimulationError(
                    f"cannot start {self.name}: libsumo already runs {_active_libsumo.name} in this process and "
                    "allows one simulation per process; close that env first, use backend='traci', or run the "
                    "envs in subprocesses (SubprocVecEnv)"
                )
            with _capture_stderr_fd() as captured:
                try:
                    libsumo.start(["sumo", *self.args])
                except SUMO_ERRORS as exc:
                    with contextlib.suppress(*SUMO_ERRORS):  # a failed start can leave a half-started sim
                        libsumo.close()
                    failure: BaseException | None = exc
                else:
                    failure = None
            if failure is not None:
                raise SimulationError(f"SUMO could not start {self.name}: {_sumo_error_text(captured[0], failure)}")
            _active_libsumo = self
            self.api = libsumo
        else:
            self._start_traci()
        return self.api

    def _start_traci(self) -> None:
        self._label = f"sb3_maddpg_{os.getpid()}_{next(_labels)}"
        port = traci.getFreeSocketPort()
        self._stderr = tempfile.TemporaryFile()
        cmd = [sumo_binary("sumo-gui" if self.use_gui else "sumo"), *self.args, "--remote-port", str(port)]
        if self.use_gui:
            cmd += ["--start", "--quit-on-end"]
        self._proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=self._stderr, preexec_fn=_dies_with(os.getpid()))
        try:
            # SUMO opens its port a few tens of ms after its start: traci.init would sleep a whole
            # second before its first retry. Poll briefly instead, just as patiently overall (60 s).
            with contextlib.redirect_stdout(io.StringIO()):  # traci prints "Retrying in ... seconds"
                connection = traci.connect(port, numRetries=1200, proc=self._proc, waitBetweenRetries=0.05, label=self._label)
            connection.getVersion()  # SUMO answers once it has loaded the inputs, or fails on them here
        except SUMO_ERRORS as exc:
            try:
                self._proc.wait(timeout=10)
            except subprocess.TimeoutExpired:  # SUMO hangs instead of exiting: do not leave it behind
                self._proc.kill()
                self._proc.wait()
            text = self.error_text(exc)
            self._proc = None
            self._stderr.close()
            raise SimulationError(f"SUMO could not start {self.name}: {text}") from None
        self.api = connection

    def error_text(self, exc: BaseException) -> str:
        """SUMO's own error lines (traci: from the subprocess's stderr), else the exception's text, as one line.

        :param exc: the exception SUMO's API raised
        """
        captured = ""
        if self._stderr is not None and not self._stderr.closed:
            self._stderr.seek(0)
            captured = self._stderr.read().decode(errors="replace")
        text = _sumo_error_text(captured, exc)
        status = self._proc.poll() if self._proc is not None else None
        if status is not None and status < 0:  # e.g. killed by the OOM killer or a user: say so
            text += f" (the SUMO process {self._proc.pid} was killed by signal {signal.Signals(-status).name})"
        elif status:
            text += f" (the SUMO process exited with status {status})"
        return text

    @property
    def pid(self) -> int | None:
        """Process id of the SUMO subprocess (traci backend), or None."""
        return self._proc.pid if self._proc is not None else None

    def close(self) -> None:
        """Close the simulation; safe to call more than once and after SUMO died."""
        global _active_libsumo
        if not self.running:
            return
        told_to_close = False
        if self.backend == "libsumo":
            with contextlib.suppress(*SUMO_ERRORS, OSError):
                self.api.close()
                told_to_close = True
        else:  # traci's close would wait for the subprocess without a time limit: wait here instead
            # Any error: after a Ctrl-C that reached SUMO too (one process group), traci's close reads what the
            # cut exchange left in the socket (struct.error, KeyError, ...); the connection is gone, SUMO is reaped below.
            with contextlib.suppress(Exception):
                self.api.close(wait=False)
                told_to_close = True
        self.api = None
        if self.backend == "libsumo":
            _active_libsumo = None
        elif self._proc is not None:
            try:  # a SUMO that got the close command writes its outputs and exits; any other is killed
                self._proc.wait(timeout=CLOSE_TIMEOUT_S if told_to_close else 0)
            except subprocess.TimeoutExpired:  # a hung SUMO must not hang the caller
                self._proc.kill()
                self._proc.wait()
            self._proc = None
        if self._stderr is not None:
            self._stderr.close()
            self._stderr = None
