"""Hyperparameters in rl-zoo's YAML format: ``configs/<algo>.yml``.

Top-level keys are scenario names or gymnasium ids (``cologne8`` or ``sb3_maddpg/cologne8-v0``),
plus ``default``, whose values every scenario starts from. Each entry holds the algorithm's
constructor arguments and rl-zoo's special keys: ``n_timesteps``, ``policy``, ``policy_kwargs``
(a Python expression in a string, as rl-zoo writes it), ``env_kwargs`` and ``n_envs``, and our
``validation`` (model selection on held-out seeds, :mod:`sb3_maddpg.validation`). A learning
rate may be ``lin_<value>`` (linear decay to 0, as in rl-zoo). Unknown keys are an error that
names them and the closest valid key.
"""

from __future__ import annotations

import copy
import difflib
import inspect
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import torch as th
import yaml
from stable_baselines3.common.utils import LinearSchedule

SPECIAL_KEYS = {
    "n_timesteps": int,
    "policy": str,
    "policy_kwargs": (str, dict),
    "env_kwargs": dict,
    "n_envs": int,
    "validation": dict,  # model selection on held-out seeds (sb3_maddpg.validation)
}
COUNT_KEYS = ("n_timesteps", "n_envs")  # rl-zoo writes them as floats too (`!!float 1e6`)
# Constructor arguments the training run sets itself.
RESERVED = {"env", "seed", "tensorboard_log", "verbose", "device", "_init_setup_model"}


class ConfigError(ValueError):
    """A hyperparameter file or entry that cannot be used."""


def allowed_keys(algo_class: type) -> set[str]:
    """Keys an entry for this algorithm may hold.

    :param algo_class: the SB3 algorithm class
    """
    params = set(inspect.signature(algo_class.__init__).parameters) - {"self", "args", "kwargs"}
    return (params - RESERVED) | set(SPECIAL_KEYS)


def load_file(path: str | Path) -> dict[str, Any]:
    """Read a hyperparameter file.

    :param path: the YAML file
    """
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"hyperparameter file {path} does not exist")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as exc:
        raise ConfigError(f"hyperparameter file {path} is not valid YAML: {' '.join(str(exc).split())}") from None
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise ConfigError(f"hyperparameter file {path} must map scenario names (and `default`) to dictionaries")
    return data


def did_you_mean(name: str, choices: Iterable[str], otherwise: str = "") -> str:
    """A message's hint for a misspelled name: ``"; did you mean 'x'?"`` with the closest choice, else ``otherwise``.

    :param name: the name given
    :param choices: the valid names
    :param otherwise: the hint when no choice is close
    """
    close = difflib.get_close_matches(name, sorted(choices), n=1)
    return f"; did you mean {close[0]!r}?" if close else otherwise


def check_entry(entry: Mapping[str, Any], algo_class: type, where: str) -> None:
    """Raise a ConfigError naming any unknown key (with the closest valid one) or a wrongly typed special key.

    :param entry: one scenario's hyperparameters
    :param algo_class: the algorithm they are for
    :param where: the file and key, for the message
    """
    valid = allowed_keys(algo_class)
    for key, value in entry.items():
        if key not in valid:
            raise ConfigError(f"{where}: unknown key {key!r} for {algo_class.__name__}{did_you_mean(key, valid)}")
        expected = SPECIAL_KEYS.get(key)
        if key in COUNT_KEYS and isinstance(value, float) and value.is_integer():
            continue
        if (expected is not None and not isinstance(value, expected)) or (expected is int and isinstance(value, bool)):
            names = " or ".join(t.__name__ for t in (expected if isinstance(expected, tuple) else (expected,)))
            raise ConfigError(f"{where}: {key} must be {names}, got {value!r}")
        if key == "validation":
            from sb3_maddpg.validation import ValidationSettings

            ValidationSettings.from_config(value, where)


def _policy_kwargs(value: str | dict, where: str) -> dict[str, Any]:
    if isinstance(value, dict):
        return dict(value)
    try:  # rl-zoo writes policy_kwargs as a Python expression, e.g. "dict(net_arch=[64, 64])"
        result = eval(value, {"__builtins__": {}}, {"dict": dict, "nn": th.nn, "th": th})
    except Exception as exc:
        raise ConfigError(f"{where}: policy_kwargs {value!r} is not a valid expression ({exc})") from None
    if not isinstance(result, dict):
        raise ConfigError(f"{where}: policy_kwargs must give a dict, got {value!r}")
    return result


def resolve(data: Mapping[str, Any], scenario: str, algo_class: type, source: str = "config") -> dict[str, Any]:
    """The hyperparameters of one scenario: ``default`` updated by the scenario's entry.

    :param data: the file's contents (:func:`load_file`)
    :param scenario: a scenario name, a gymnasium id, or another top-level key (e.g. ``paper``)
    :param algo_class: the algorithm they are for
    :param source: the file's name, for messages
    """
    for key, entry in data.items():
        check_entry(entry, algo_class, f"{source} [{key}]")
    name = scenario.removeprefix("sb3_maddpg/").removesuffix("-v0")
    own = next((data[k] for k in (scenario, name, f"sb3_maddpg/{name}-v0") if k in data), {})
    merged = copy.deepcopy(dict(data.get("default", {})))
    env_kwargs = {**merged.get("env_kwargs", {}), **own.get("env_kwargs", {})}
    merged.update(copy.deepcopy(own))
    merged["env_kwargs"] = env_kwargs
    for key in COUNT_KEYS:
        if key in merged:
            merged[key] = int(merged[key])
    if "policy_kwargs" in merged:
        merged["policy_kwargs"] = _policy_kwargs(merged["policy_kwargs"], f"{source} [{scenario}]")
    if "n_envs" in merged and merged["n_envs"] < 1:
        raise ConfigError(f"{source} [{scenario}]: n_envs must be >= 1, got {merged['n_envs']}")
    return merged


def check_key(data: Mapping[str, Any], key: str, source: str) -> None:
    """Raise a ConfigError if an entry asked for by name (``--config-key``) is not in the file.

    :param data: the file's contents
    :param key: the entry's name
    :param source: the file's name, for the message
    """
    if key not in data:
        hint = did_you_mean(key, [k for k in data if k != "default"], f"; its entries: {', '.join(data)}")
        raise ConfigError(f"{source} has no entry {key!r}{hint}")


def constructor_kwargs(hyperparams: Mapping[str, Any]) -> dict[str, Any]:
    """The algorithm's constructor arguments of resolved hyperparameters (special keys removed, schedules built).

    :param hyperparams: the output of :func:`resolve`
    """
    kwargs = {k: v for k, v in hyperparams.items() if k not in SPECIAL_KEYS or k == "policy_kwargs"}
    for key in ("learning_rate", "actor_learning_rate", "critic_learning_rate"):
        value = kwargs.get(key)
        if isinstance(value, str) and value.startswith("lin_"):
            kwargs[key] = LinearSchedule(float(value[4:]), 0.0, 1.0)
    return kwargs
