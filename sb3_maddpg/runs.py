"""The run folder's record: ``config.yml`` as ``sb3-maddpg train`` writes it, read back for evaluation,
resuming and comparisons, and the versions a result depends on.

``config.yml`` holds the algorithm, the scenario (a catalogue name, or null for your own files), the
seed, the budget, the resolved hyperparameters (with their ``env_kwargs``), the catalogue settings
the run relied on (``scenario_settings``), the package versions and ``network``: the
:meth:`~sb3_maddpg.envs.network.Network.record` of the network, demand and lights it trained on.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import platform
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from sb3_maddpg.common.checks import ConfigError
from sb3_maddpg.common.utils import write_text_atomic
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.network import Network

CONFIG = "config.yml"
CHECKSUM = "# sha256 of the lines below: "
# What every run's config.yml holds, and its type.
REQUIRED = {"algo": str, "seed": int, "n_timesteps": int, "hyperparams": dict}


def versions() -> dict[str, str]:
    """Versions of Python and of the packages a result depends on."""
    out = {"python": platform.python_version()}
    for dist in ("sb3-maddpg", "stable-baselines3", "torch", "gymnasium", "libsumo", "eclipse-sumo", "pettingzoo"):
        try:
            out[dist] = importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            out[dist] = "not installed"
    return out


def write_run_config(folder: Path, run: dict[str, Any]) -> Path:
    """Write a run's ``config.yml`` atomically, headed by the SHA-256 of the lines below it.

    :param folder: the run's folder
    :param run: the settings to record
    """
    body = yaml.safe_dump(run, sort_keys=False)
    return write_text_atomic(folder / CONFIG, f"{CHECKSUM}{hashlib.sha256(body.encode()).hexdigest()}\n{body}")


def _checked_text(path: Path) -> str:
    """config.yml's text, its checksum (if it has one: runs before it had none) verified."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{path} cannot be read ({type(exc).__name__}): restore it, or train the run again") from None
    first, _, body = text.partition("\n")
    if first.startswith(CHECKSUM) and hashlib.sha256(body.encode()).hexdigest() != first.removeprefix(CHECKSUM).strip():
        raise ConfigError(
            f"{path} is damaged (truncated or edited: it does not match its checksum): restore it, or train the run again"
        )
    return text


def load_run_config(model_path: str | Path) -> dict[str, Any] | None:
    """The ``config.yml`` written beside a trained model, or None if there is none.

    :param model_path: the model's .zip
    """
    path = Path(model_path).with_name(CONFIG)
    if not path.is_file():
        return None
    try:
        run = yaml.safe_load(_checked_text(path))
    except yaml.YAMLError:
        run = None
    if not isinstance(run, dict) or "algo" not in run or not isinstance(run.get("hyperparams"), dict):
        raise ConfigError(f"{path} is not a run configuration written by `sb3-maddpg train`: restore or remove it")
    wrong = [key for key, kind in REQUIRED.items() if not isinstance(run.get(key), kind) or isinstance(run.get(key), bool)]
    if not isinstance(run["hyperparams"].get("env_kwargs", {}), dict):
        wrong.append("hyperparams.env_kwargs")
    if wrong:
        raise ConfigError(f"{path} is damaged ({', '.join(wrong)} missing or of the wrong type): restore it, or train again")
    return run


def run_network(
    run: dict[str, Any],
    where: str | Path,
    route_file: str | Sequence[str] | None = None,
    tls_ids: str | Sequence[str] | None = None,
    demand_hint: str = "",
) -> Network:
    """The network a run trained on, its files checked against their recorded SHA-256.

    :param run: the run's config.yml (:func:`load_run_config`)
    :param where: that file, for messages
    :param route_file: other demand to play on purpose (None: the run's)
    :param tls_ids: other agent lights (None: the run's)
    :param demand_hint: what the message of a changed route file adds
    """
    record = run.get("network")
    if record is not None:
        network = Network.from_record(record, str(where), route_file, demand_hint)
    elif run.get("scenario") is not None:  # runs from before the network was recorded
        network = Network(run["scenario"]).with_demand(route_file)
    else:
        raise ScenarioError(f"{where} records no network: name it with --scenario, --net-file/--route-file or --sumocfg")
    return network.with_tls(tls_ids) if tls_ids is not None else network
