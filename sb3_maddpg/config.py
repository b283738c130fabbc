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
import math
import re
from collections.abc import Callable, Iterable, Mapping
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


MAX_TIMESTEPS = 10**12  # far beyond any run; past it SB3's schedules lose their precision
MAX_SEED = 2**31 - 1  # SUMO's --seed is a 32-bit signed int


def check_seed(seed: Any, what: str = "--seed") -> int:
    """A seed as a whole number in [0, MAX_SEED]; a ConfigError otherwise.

    :param seed: the seed
    :param what: its name, for the message
    """
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed <= MAX_SEED:
        raise ConfigError(f"{what} must be a whole number from 0 to {MAX_SEED}, got {seed!r}")
    return seed


def check_timesteps(value: Any, what: str = "--timesteps") -> int:
    """A training budget as a whole number in [1, MAX_TIMESTEPS]; a ConfigError otherwise.

    :param value: the budget (network decisions)
    :param what: its name, for the message
    """
    problem = _count(1, MAX_TIMESTEPS)(value)
    if problem:
        raise ConfigError(f"{what} must be {problem} (network decisions), got {value!r}")
    return _whole(value)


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
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except UnicodeDecodeError:
        raise ConfigError(
            f"hyperparameter file {path} is not a text (YAML) file: give the .yml of the hyperparameters"
        ) from None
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
    check_values(merged, algo_class, f"{source} [{scenario}]")
    for key in WHOLE_KEYS:  # rl-zoo writes counts as floats too (`buffer_size: !!float 1e6`)
        if key in merged and isinstance(merged[key], float):
            merged[key] = int(merged[key])
    return merged


def _number(value: Any) -> float | None:
    """A real number's value (bool is none), else None."""
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def _whole(value: Any) -> int | None:
    """A whole number's value (rl-zoo writes counts as floats too: ``1e6``), else None."""
    number = _number(value)
    return int(number) if number is not None and math.isfinite(number) and number.is_integer() else None


def _in_range(low: float, high: float, low_open: bool = False) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        x = _number(value)
        ok = x is not None and (low < x if low_open else low <= x) and x <= high
        return None if ok else f"a number in {'(' if low_open else '['}{low:g}, {high:g}]"

    return check


def _positive(value: Any) -> str | None:
    x = _number(value)
    return None if x is not None and math.isfinite(x) and x > 0 else "a finite number > 0" + _float_hint(value)


def _float_hint(value: Any) -> str:
    """YAML 1.1 reads ``1e-3`` (an exponent without a dot) as text: say how to write the number."""
    if isinstance(value, str) and re.fullmatch(r"[+-]?\d+[eE][+-]?\d+", value.strip()):
        return f" (YAML reads {value} as text: write {value.replace('e', '.0e', 1)} or !!float {value})"
    return ""


def _count(minimum: int, maximum: float = math.inf) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        x = _whole(value)
        ok = x is not None and minimum <= x <= maximum
        bound = f" and <= {maximum:.0e}" if maximum < math.inf else ""
        return None if ok else f"a whole number >= {minimum}{bound}{_float_hint(value)}"

    return check


def _learning_rate(value: Any) -> str | None:
    if isinstance(value, str):
        number = value.removeprefix("lin_")
        try:
            ok = value.startswith("lin_") and math.isfinite(float(number)) and float(number) > 0
        except ValueError:
            ok = False
        return None if ok else "a number > 0 or lin_<number > 0> (a linear decay to 0)" + _float_hint(value)
    return _positive(value)


def _train_freq(value: Any) -> str | None:
    if isinstance(value, (list, tuple)) and len(value) == 2 and value[1] in ("step", "episode"):
        value = value[0]
    return _count(1)(value) and "a whole number >= 1, or [N, 'step' | 'episode']"


def _gradient_steps(value: Any) -> str | None:
    return None if _whole(value) == -1 else _count(1)(value) and "a whole number >= 1, or -1 (as many as decisions)"


OBJECT_KEYS = ("action_noise", "replay_buffer_class")  # constructor arguments that only Python can give
WHOLE_KEYS = ("batch_size", "buffer_size", "learning_starts", "gradient_steps")
POLICY_SET_BY_ALGORITHM = {"self", "observation_space", "action_space", "lr_schedule", "agent_layout"}
# What each hyperparameter may be: a check returning None, or what the value must be.
VALUE_CHECKS: dict[str, Callable[[Any], str | None]] = {
    "gamma": _in_range(0.0, 1.0, low_open=True),
    "tau": _in_range(0.0, 1.0, low_open=True),
    "learning_rate": _learning_rate,
    "actor_learning_rate": _learning_rate,
    "critic_learning_rate": _learning_rate,
    "batch_size": _count(1),
    "buffer_size": _count(1),
    "learning_starts": _count(0),
    "train_freq": _train_freq,
    "gradient_steps": _gradient_steps,
    "max_grad_norm": _positive,
    "noise_std": lambda v: None if _positive(v) is None or _number(v) == 0 else "a finite number >= 0",
    "reward_scale": _positive,
    "exploration_fraction": _in_range(0.0, 1.0),
    "exploration_initial_eps": _in_range(0.0, 1.0),
    "exploration_final_eps": _in_range(0.0, 1.0),
    "n_timesteps": _count(1, MAX_TIMESTEPS),
    "n_envs": _count(1),
}


def _net_arch(value: Any) -> bool:
    layers = list(value.values()) if isinstance(value, dict) else [value]
    return all(isinstance(sizes, list) and all(_whole(n) is not None and _whole(n) >= 1 for n in sizes) for sizes in layers)


def check_values(hyperparams: Mapping[str, Any], algo_class: type, where: str) -> None:
    """Raise a ConfigError naming the first hyperparameter out of its range (:data:`VALUE_CHECKS`), an
    unknown ``policy_kwargs`` or ``env_kwargs`` key, a layer size that is not a whole number >= 1, or a
    batch larger than the buffer.

    :param hyperparams: resolved hyperparameters (:func:`resolve`)
    :param algo_class: the algorithm they are for
    :param where: the file and key, for messages
    """
    for key, check in VALUE_CHECKS.items():
        problem = check(hyperparams[key]) if key in hyperparams else None
        if problem:
            raise ConfigError(f"{where}: {key} must be {problem}, got {hyperparams[key]!r}")
    for key in OBJECT_KEYS:
        if hyperparams.get(key) is not None:
            raise ConfigError(
                f"{where}: {key} takes a Python object, which a YAML entry cannot give: leave it out "
                f"(or pass it to the algorithm in Python), got {hyperparams[key]!r}"
            )
    batch, buffer = _whole(hyperparams.get("batch_size")), _whole(hyperparams.get("buffer_size"))
    if batch is not None and buffer is not None and batch > buffer:
        raise ConfigError(f"{where}: batch_size {batch} is larger than buffer_size {buffer}: a batch is drawn from the buffer")
    policy_kwargs = hyperparams.get("policy_kwargs", {})
    policy = getattr(algo_class, "policy_aliases", {}).get(hyperparams.get("policy", "MlpPolicy"))
    if policy is not None:
        # The policy's own arguments; the algorithm passes the spaces, the schedule and MADDPG's agent layout.
        valid = set(inspect.signature(policy.__init__).parameters) - POLICY_SET_BY_ALGORITHM
        unknown = [key for key in policy_kwargs if key not in valid]
        if unknown:
            hint = did_you_mean(unknown[0], valid)
            raise ConfigError(f"{where}: unknown policy_kwargs key {unknown[0]!r} for {policy.__name__}{hint}")
    if "net_arch" in policy_kwargs and not _net_arch(policy_kwargs["net_arch"]):
        raise ConfigError(f"{where}: policy_kwargs net_arch must list layer sizes >= 1, got {policy_kwargs['net_arch']!r}")
    check_env_settings(hyperparams.get("env_kwargs", {}), where)


def check_env_settings(env_kwargs: Mapping[str, Any], where: str) -> None:
    """Raise a ConfigError for an env setting that the env does not take, or that names the network
    (a run records its network apart from its settings: ``--net-file``/``--route-file``/``--sumocfg``/``--tls``).

    :param env_kwargs: env settings (a config entry's ``env_kwargs``, or the command line's)
    :param where: the file and key, for messages
    """
    from sb3_maddpg.envs.network import NETWORK_KEYS
    from sb3_maddpg.envs.traffic_env import TrafficSignalEnv

    env_keys = (set(inspect.signature(TrafficSignalEnv.__init__).parameters) - {"self", *NETWORK_KEYS}) | {"preset"}
    for key in env_kwargs:
        if key in NETWORK_KEYS:
            raise ConfigError(
                f"{where}: env_kwargs {key!r} names the network: give it as the network instead "
                "(--net-file, --route-file, --sumocfg, --tls; Network(...) in Python), so that the run records it"
            )
        if key not in env_keys:
            raise ConfigError(f"{where}: unknown env_kwargs key {key!r}{did_you_mean(key, env_keys)}")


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
    if isinstance(kwargs.get("train_freq"), list):  # YAML has no tuples; SB3 reads [N, unit] only as one
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    for key in ("learning_rate", "actor_learning_rate", "critic_learning_rate"):
        value = kwargs.get(key)
        if isinstance(value, str) and value.startswith("lin_"):
            kwargs[key] = LinearSchedule(float(value[4:]), 0.0, 1.0)
    return kwargs
