"""Loading trained models for evaluation, with the environment settings they were trained with."""

from __future__ import annotations

import json
import zipfile
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sb3_maddpg.algos import algo_spec
from sb3_maddpg.envs.network import Network, sha256
from sb3_maddpg.envs.scenarios import trained_settings
from sb3_maddpg.runs import load_run_config, run_network

WINDOW_KEYS = ("begin", "end")  # settings in the time base of the network they were given for


def model_env_kwargs(path: str | Path, network: str | Network | None = None, preset: str | None = None) -> dict[str, Any]:
    """The environment settings a model was trained with (from its config.yml), or {}.

    A window given for the run's network (``--begin``/``--end``) stays with that network: on another one
    the scenario's or the files' own window applies.

    :param path: the model's .zip
    :param network: the network it will play: a catalogue name or a Network (the catalogue settings its
        run recorded apply on its own scenario)
    :param preset: the preset asked for, if any (the recorded settings apply under the run's own)
    """
    run = load_run_config(path)
    if run is None:
        return {}
    env_kwargs = dict(run["hyperparams"].get("env_kwargs", {}))
    target = Network.of(network) if network is not None else None
    if target is not None and not _same_network_file(run, target):
        env_kwargs = {k: v for k, v in env_kwargs.items() if k not in WINDOW_KEYS}
    scenario = target.scenario if target is not None else None
    return trained_settings(env_kwargs, run.get("scenario_settings"), run.get("scenario"), scenario, preset)


def _same_network_file(run: dict[str, Any], network: Network) -> bool:
    """Whether a network is read from the same .net.xml (by SHA-256) as the run's, or, for runs from
    before the record, is the same catalogue scenario."""
    record = run.get("network")
    if not isinstance(record, dict) or not isinstance(record.get("files"), list):
        return run.get("scenario") is not None and run.get("scenario") == network.scenario
    recorded = next((f.get("sha256") for f in record["files"] if isinstance(f, dict) and f.get("role") == "net"), None)
    net = next((path for role, path in network.files() if role == "net"), None)
    return net is not None and net.is_file() and sha256(net) == recorded


def model_network(
    path: str | Path, route_file: str | Sequence[str] | None = None, tls_ids: str | Sequence[str] | None = None
) -> Network | None:
    """The network a model's run trained on (its files checked), or None without a run record.

    :param path: the model's .zip
    :param route_file: other demand to play on purpose (None: the run's)
    :param tls_ids: other agent lights (None: the run's)
    """
    run = load_run_config(path)
    if run is None:
        return None
    hint = "; or pass --route-file to play other demand on purpose"
    return run_network(run, Path(path).with_name("config.yml"), route_file, tls_ids, hint)


def load_model(path: str | Path, env: Any) -> Any:
    """Load a model saved by ``sb3-maddpg train`` (or any MADDPG .zip) as a predictor of the joint env.

    :param path: the model's .zip (its config.yml, if any, names the algorithm; else MADDPG)
    :param env: the joint env it will control; its spaces must match the model's
    """
    path = Path(path)
    check_controller_file(path)
    check_model_file(path)
    run = load_run_config(path)
    if run is None and not _is_maddpg(path):
        raise ValueError(
            f"model file {path} has no config.yml beside it to name its algorithm, and it is not a MADDPG model: "
            "keep the config.yml that `sb3-maddpg train` wrote next to it"
        )
    return algo_spec(run["algo"] if run else "maddpg").predictor(path, env)


def check_controller_file(path: str | Path) -> None:
    """Raise a FileNotFoundError unless a controller that names no rule-based controller is an existing file.

    :param path: the controller as given
    """
    if not Path(path).is_file():
        raise FileNotFoundError(f"controller {str(path)!r} is neither fixed, max-pressure, random nor an existing model file")


def check_model_file(path: Path) -> None:
    """Raise a ValueError naming ``path`` unless it is a whole SB3 model archive (every entry's checksum verified).

    SB3 would otherwise fail on a damaged file with an unzip or unpickling traceback. A truncated
    model can still look like a zip archive: the inner archive of a saved tensor file, found in place
    of the lost directory.

    :param path: a saved model's .zip
    """
    if not zipfile.is_zipfile(path):
        raise ValueError(f"model file {path} is not a saved model (not a zip archive): is it corrupt or truncated?")
    try:
        with zipfile.ZipFile(path) as archive:
            names, bad = archive.namelist(), archive.testzip()
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError) as exc:
        problem: str | None = f"{type(exc).__name__}: {exc}"
    else:
        problem = "no 'data' entry" if "data" not in names else None if bad is None else f"entry {bad} fails its checksum"
    if problem is not None:
        raise ValueError(f"model file {path} is corrupt or truncated ({problem}): save or copy the model again")


def _is_maddpg(path: Path) -> bool:
    """Whether an SB3 .zip holds a MADDPG model (its saved policy class is one of ours)."""
    try:
        with zipfile.ZipFile(path) as archive:
            data = json.loads(archive.read("data"))
    except (KeyError, ValueError, zipfile.BadZipFile):
        raise ValueError(f"model file {path} is not a saved SB3 model (no readable 'data' entry): is it corrupt?") from None
    return str(data.get("policy_class", {}).get("__module__", "")).startswith("sb3_maddpg.maddpg")
