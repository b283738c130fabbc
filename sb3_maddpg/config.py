"""Hyperparameters in rl-zoo's YAML format: ``configs/<algo>.yml``.

Top-level keys are scenario names or gymnasium ids (``cologne8`` or ``sb3_maddpg/cologne8-v0``),
plus ``default``, whose values every scenario starts from. Each entry holds the algorithm's
constructor arguments and rl-zoo's special keys: ``n_timesteps``, ``policy``, ``policy_kwargs``
(a Python expression in a string, as rl-zoo writes it), ``env_kwargs`` and ``n_envs``, and our
``validation`` (model selection on held-out seeds: :class:`ValidationSettings`, run by
:mod:`sb3_maddpg.validation`; ``validation: null`` in an entry drops the default's). A learning
rate may be ``lin_<value>`` (linear decay to 0, as in rl-zoo). Unknown keys are an error that
names them and the closest valid key.
"""

from __future__ import annotations

import copy
import inspect
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch as th
import yaml
from stable_baselines3.common.utils import LinearSchedule

# MAX_SEED and check_seed (with ConfigError and did_you_mean) stay importable from here, as before.
from sb3_maddpg.common.checks import (  # noqa: F401
    MAX_SEED,
    ConfigError,
    check_seed,
    count,
    device_problem,
    did_you_mean,
    float_hint,
    number,
    whole,
)
from sb3_maddpg.envs.network import NETWORK_KEYS
from sb3_maddpg.envs.traffic_env import TrafficSignalEnv
from sb3_maddpg.maddpg.settings import FLAT_SETTINGS, ActorUpdate, CriticUpdate, Exploration, settings_of

SETTINGS_GROUPS = (Exploration, ActorUpdate, CriticUpdate)  # MADDPG's grouped settings, checked before a run starts

SPECIAL_KEYS = {
    "n_timesteps": (int, list),  # network decisions, or [N, episode]
    "policy": str,
    "policy_kwargs": (str, dict),
    "env_kwargs": dict,
    "n_envs": int,
    "validation": dict,  # model selection on held-out seeds (sb3_maddpg.validation)
}
COUNT_KEYS = ("n_timesteps", "n_envs")  # rl-zoo writes them as floats too (`!!float 1e6`)
# Constructor arguments the training run sets itself.
RESERVED = {"env", "seed", "tensorboard_log", "verbose", "_init_setup_model"}


MAX_TIMESTEPS = 10**12  # far beyond any run; past it SB3's schedules lose their precision
UNITS = ("step", "episode")  # what [N, unit] counts: network decisions, or full episodes of the network


def decisions_problem(minimum: int) -> Callable[[Any], str | None]:
    """A check of a count of network decisions: a whole number >= ``minimum``, or ``[N, 'episode']`` (N full
    episodes; ``[N, 'step']``: N decisions), as SB3's ``train_freq`` is written.

    :param minimum: the smallest allowed N
    """
    check = count(minimum, MAX_TIMESTEPS)

    def problem(value: Any) -> str | None:
        if isinstance(value, (list, tuple)) and len(value) == 2 and value[1] in UNITS:
            value = value[0]
        wrong = check(value)
        return wrong and f"{wrong} (network decisions) or [N, 'episode'] (N full episodes)"

    return problem


def in_decisions(value: Any, episode: int) -> int:
    """A count of network decisions given as a whole number or as ``[N, unit]`` (:func:`decisions_problem`).

    :param value: the count
    :param episode: the network decisions in one full episode of the network
    """
    if isinstance(value, (list, tuple)):
        return whole(value[0]) * (episode if value[1] == "episode" else 1)
    return whole(value)


def budgets_in_decisions(hyperparams: Mapping[str, Any], episode: int, where: str = "config") -> dict[str, Any]:
    """Resolved hyperparameters whose budget (``n_timesteps``) and validation schedule (``start``, ``every``)
    count network decisions, those given in episodes multiplied out: what a run records and trains with.

    :param hyperparams: the output of :func:`resolve`
    :param episode: the network decisions in one full episode of the network (``sb3_maddpg.envs.episode_decisions``)
    :param where: the file and key, for messages
    """
    out = dict(hyperparams)
    if "n_timesteps" in out:
        out["n_timesteps"] = _counted(f"{where}: n_timesteps", out["n_timesteps"], episode)
    if isinstance(out.get("validation"), Mapping):
        fields = ("start", "every")
        given = out["validation"].items()
        out["validation"] = {k: _counted(f"{where}: validation.{k}", v, episode) if k in fields else v for k, v in given}
    return out


def _counted(name: str, value: Any, episode: int) -> int:
    decisions = in_decisions(value, episode)
    if decisions > MAX_TIMESTEPS:
        raise ConfigError(
            f"{name} {value!r} is {decisions:.3g} network decisions ({episode} an episode), past {MAX_TIMESTEPS:.0e}: "
            "give fewer"
        )
    return decisions


def check_timesteps(value: Any, what: str = "--timesteps") -> int:
    """A training budget as a whole number in [1, MAX_TIMESTEPS]; a ConfigError otherwise.

    :param value: the budget (network decisions)
    :param what: its name, for the message
    """
    problem = count(1, MAX_TIMESTEPS)(value)
    if problem:
        raise ConfigError(f"{what} must be {problem} (network decisions), got {value!r}")
    return whole(value)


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


VALIDATION_FIELDS = ("seeds", "start", "every", "tolerance")  # the keys of a `validation` entry


@dataclass(frozen=True)
class ValidationSettings:
    """When and on which traffic to validate (the ``validation`` entry of a hyperparameter file).

    :param seeds: SUMO seeds of the validation episodes (one episode each)
    :param start: network decisions before the first validation
    :param every: network decisions between validations (validations wait for an episode's end)
    :param tolerance: standard errors (of the mean over the seeds) by which a later policy's mean delay may
        exceed the lowest one and still replace it as ``best_model.zip``: of two policies that the seeds
        cannot tell apart, the run keeps the one trained longer (the one-standard-error rule); 0: the lowest
        (with one seed the standard error is 0: the lowest, a tie going to the later policy)
    """

    seeds: tuple[int, ...]
    start: int = 0
    every: int = 1
    tolerance: float = 1.0

    @classmethod
    def from_config(cls, value: Mapping[str, Any], where: str) -> ValidationSettings:
        """Read a resolved ``validation`` entry, whose ``start`` and ``every`` count network decisions (an
        entry's ``[N, episode]`` counted for its network: :func:`budgets_in_decisions`); a ConfigError names
        what is wrong.

        :param value: the entry (``seeds``, optional ``start``, ``every`` and ``tolerance``)
        :param where: the file and key, for the message
        """
        cls.check(value, where)
        schedule = {name: value.get(name, default) for name, default in (("start", cls.start), ("every", cls.every))}
        for name, given in schedule.items():
            if isinstance(given, (list, tuple)) and given[1] == "episode":
                raise ConfigError(
                    f"{where}: validation.{name} {given!r} counts episodes: count them for the network first "
                    "(sb3_maddpg.model_builder.run_hyperparams)"
                )
        start, every = (in_decisions(schedule[name], 1) for name in ("start", "every"))  # whole numbers or [N, step]
        return cls(tuple(int(s) for s in value["seeds"]), start, every, float(value.get("tolerance", cls.tolerance)))

    @staticmethod
    def check(value: Any, where: str) -> None:
        """Raise a ConfigError naming what is wrong in a ``validation`` entry (``start`` and ``every`` in network
        decisions or ``[N, episode]``).

        :param value: the entry
        :param where: the file and key, for the message
        """
        if not isinstance(value, Mapping):
            raise ConfigError(
                f"{where}: validation must be a dictionary with seeds (and start, every, tolerance), got {value!r}"
            )
        for key in value:
            if key not in VALIDATION_FIELDS:
                hint = did_you_mean(str(key), VALIDATION_FIELDS, f"; use {', '.join(VALIDATION_FIELDS)}")
                raise ConfigError(f"{where}: unknown key {key!r} in validation{hint}")
        seeds = value.get("seeds")
        if not isinstance(seeds, list) or not seeds or not all(_is_count(s) for s in seeds):
            raise ConfigError(f"{where}: validation.seeds must be a list of integer SUMO seeds >= 0, got {seeds!r}")
        if len(set(seeds)) != len(seeds):
            raise ConfigError(f"{where}: validation.seeds repeats a seed: {seeds!r}; list each seed once")
        start, every = value.get("start", 0), value.get("every", 1)
        for name, given, minimum in (("start", start, 0), ("every", every, 1)):
            problem = decisions_problem(minimum)(given)
            if problem:
                raise ConfigError(f"{where}: validation.{name} must be {problem}, got {given!r}")
        tolerance = value.get("tolerance", ValidationSettings.tolerance)
        if isinstance(tolerance, bool) or not isinstance(tolerance, int | float) or not 0 <= tolerance < float("inf"):
            raise ConfigError(f"{where}: validation.tolerance must be a number >= 0 (standard errors), got {tolerance!r}")


def _is_count(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def check_entry(entry: Mapping[str, Any], algo_class: type, where: str) -> None:
    """Raise a ConfigError naming any unknown key (with the closest valid one) or a wrongly typed special key.

    :param entry: one scenario's hyperparameters
    :param algo_class: the algorithm they are for
    :param where: the file and key, for the message
    """
    valid = allowed_keys(algo_class)
    for key, value in entry.items():
        if key not in valid:
            if key in FLAT_SETTINGS and FLAT_SETTINGS[key][0].group in valid:  # a 0.1.0 config's flat MADDPG key
                group, field = FLAT_SETTINGS[key][0].group, FLAT_SETTINGS[key][1]
                raise ConfigError(f"{where}: {key} is now {group}.{field}: write `{group}: {{{field}: {value!r}}}`")
            raise ConfigError(f"{where}: unknown key {key!r} for {algo_class.__name__}{did_you_mean(key, valid)}")
        expected = SPECIAL_KEYS.get(key)
        if key == "validation" and value is None:  # an entry's way to drop the default's validation
            continue
        if key == "n_timesteps":  # network decisions, or [N, episode]
            problem = decisions_problem(1)(value)
            if problem:
                raise ConfigError(f"{where}: n_timesteps must be {problem}, got {value!r}")
            continue
        if key in COUNT_KEYS and isinstance(value, float) and value.is_integer():
            continue
        if (expected is not None and not isinstance(value, expected)) or (expected is int and isinstance(value, bool)):
            names = " or ".join(t.__name__ for t in (expected if isinstance(expected, tuple) else (expected,)))
            raise ConfigError(f"{where}: {key} must be {names}, got {value!r}")
        if key == "validation":
            ValidationSettings.check(value, where)  # an [N, episode] schedule is counted once the network is known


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
    # Dictionaries of settings merge key by key: a scenario's entry changes the fields it names.
    nested = {
        key: {**merged[key], **own[key]}
        for key in (group.group for group in SETTINGS_GROUPS)
        if isinstance(merged.get(key), Mapping) and isinstance(own.get(key), Mapping)
    }
    nested["env_kwargs"] = {**merged.get("env_kwargs", {}), **own.get("env_kwargs", {})}
    merged.update(copy.deepcopy(own))
    merged.update(copy.deepcopy(nested))
    if merged.get("validation", ()) is None:
        del merged["validation"]  # `validation: null`: this entry selects no model
    for key in COUNT_KEYS:
        if key in merged and not isinstance(merged[key], (list, tuple)):  # [N, episode]: counted once the network is known
            merged[key] = int(merged[key])
    if "policy_kwargs" in merged:
        merged["policy_kwargs"] = _policy_kwargs(merged["policy_kwargs"], f"{source} [{scenario}]")
    check_values(merged, algo_class, f"{source} [{scenario}]")
    for key in WHOLE_KEYS:  # rl-zoo writes counts as floats too (`buffer_size: !!float 1e6`)
        if key in merged and isinstance(merged[key], float):
            merged[key] = int(merged[key])
    return merged


def _in_range(low: float, high: float, low_open: bool = False) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        x = number(value)
        ok = x is not None and (low < x if low_open else low <= x) and x <= high
        return None if ok else f"a number in {'(' if low_open else '['}{low:g}, {high:g}]"

    return check


def _positive(value: Any) -> str | None:
    x = number(value)
    return None if x is not None and math.isfinite(x) and x > 0 else "a finite number > 0" + float_hint(value)


def _learning_rate(value: Any) -> str | None:
    if isinstance(value, str):
        rate = value.removeprefix("lin_")
        try:
            ok = value.startswith("lin_") and math.isfinite(float(rate)) and float(rate) > 0
        except ValueError:
            ok = False
        return None if ok else "a number > 0 or lin_<number > 0> (a linear decay to 0)" + float_hint(value)
    return _positive(value)


def _train_freq(value: Any) -> str | None:
    if value == "auto":  # MADDPG's: from the number of agents
        return None
    if isinstance(value, (list, tuple)) and len(value) == 2 and value[1] in ("step", "episode"):
        value = value[0]
    return count(1)(value) and "a whole number >= 1, [N, 'step' | 'episode'], or 'auto' (MADDPG)"


def _gradient_steps(value: Any) -> str | None:
    return None if whole(value) == -1 else count(1)(value) and "a whole number >= 1, or -1 (as many as decisions)"


OBJECT_KEYS = ("action_noise", "replay_buffer_class")  # constructor arguments that only Python can give
WHOLE_KEYS = ("batch_size", "buffer_size", "learning_starts", "gradient_steps")
POLICY_SET_BY_ALGORITHM = {"self", "observation_space", "action_space", "lr_schedule", "agent_layout"}
# What each hyperparameter may be: a check returning None, or what the value must be.
VALUE_CHECKS: dict[str, Callable[[Any], str | None]] = {
    "gamma": _in_range(0.0, 1.0, low_open=True),
    "tau": _in_range(0.0, 1.0, low_open=True),
    "learning_rate": _learning_rate,
    "batch_size": count(1),
    "buffer_size": count(1),
    "learning_starts": count(0),
    "train_freq": _train_freq,
    "gradient_steps": _gradient_steps,
    "max_grad_norm": _positive,
    "noise_std": lambda v: None if _positive(v) is None or number(v) == 0 else "a finite number >= 0",
    "exploration_fraction": _in_range(0.0, 1.0),
    "exploration_initial_eps": _in_range(0.0, 1.0),
    "exploration_final_eps": _in_range(0.0, 1.0),
    "n_timesteps": decisions_problem(1),
    "n_envs": count(1),
    "device": device_problem,
}


def _net_arch(value: Any) -> bool:
    layers = list(value.values()) if isinstance(value, dict) else [value]
    return all(isinstance(sizes, list) and all(whole(n) is not None and whole(n) >= 1 for n in sizes) for sizes in layers)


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
    if hyperparams.get("train_freq") == "auto" and not getattr(algo_class, "accepts_auto_train_freq", False):
        raise ConfigError(
            f"{where}: train_freq 'auto' is MADDPG's (a step per two lights' decisions): give {algo_class.__name__} "
            "a whole number >= 1"
        )
    for group in SETTINGS_GROUPS:
        if group.group in hyperparams and group.group in allowed_keys(algo_class):
            try:
                settings_of(group, hyperparams[group.group])
            except (TypeError, ValueError) as exc:
                raise ConfigError(f"{where}: {exc}") from None
    for key in OBJECT_KEYS:
        if hyperparams.get(key) is not None:
            raise ConfigError(
                f"{where}: {key} takes a Python object, which a YAML entry cannot give: leave it out "
                f"(or pass it to the algorithm in Python), got {hyperparams[key]!r}"
            )
    batch, buffer = whole(hyperparams.get("batch_size")), whole(hyperparams.get("buffer_size"))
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
        hint = did_you_mean(key, list(data), f"; its entries: {', '.join(data)}")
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
