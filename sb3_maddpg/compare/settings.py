"""A comparison's settings: its controllers, seeds, budget and env settings, and the checks that a
folder's earlier work was done under the same ones."""

from __future__ import annotations

import copy
import dataclasses
import inspect
from collections.abc import Mapping, Sequence
from typing import Any

import yaml

from sb3_maddpg import algos
from sb3_maddpg import config as cfg
from sb3_maddpg.compare.folder import ComparisonFolder, read_settings, record_name
from sb3_maddpg.envs.network import Network
from sb3_maddpg.envs.scenarios import catalogue_settings
from sb3_maddpg.evaluation.runner import controller_names
from sb3_maddpg.maddpg.settings import FLAT_SETTINGS, flat_settings_by_group
from sb3_maddpg.model_builder import run_hyperparams
from sb3_maddpg.runs import load_run_config

# compare.json entries that must match for a folder's results to be reused.
SETTINGS_KEYS = ("timesteps", "env_kwargs", "config_key")


def default_controllers() -> list[str]:
    """fixed, max-pressure and every registered learner."""
    return ["fixed", "max-pressure", *algos.ALGOS]


def parse_controllers(value: str | Sequence[str] | None) -> list[str]:
    """The controllers of a comparison, in order, without repeats.

    :param value: comma-separated names (``"fixed,max-pressure,maddpg"``), a sequence of names, or
        None for :func:`default_controllers`
    """
    if value is None:
        return default_controllers()
    names = [n.strip() for n in value.split(",")] if isinstance(value, str) else [str(n).strip() for n in value]
    names = list(dict.fromkeys(n for n in names if n))
    valid = [*controller_names(), *algos.ALGOS]
    unknown = [n for n in names if n not in valid]
    if unknown or not names:
        what = f"unknown controller(s) {', '.join(map(repr, unknown))}" if unknown else "no controller given"
        raise cfg.ConfigError(f"--algos: {what}; use a comma-separated list of {', '.join(valid)}")
    return names


def parse_seeds(value: str | Sequence[int]) -> list[int]:
    """The evaluation (and training) seeds, in order, without repeats.

    :param value: comma-separated integers (``"0,1,2"``) or a sequence of them
    """
    parts = value.split(",") if isinstance(value, str) else list(value)
    try:
        seeds = [int(str(p).strip()) for p in parts if str(p).strip()]
    except ValueError:
        raise cfg.ConfigError(f"--seeds must be comma-separated integers, e.g. 0,1,2; got {value!r}") from None
    if not seeds or min(seeds) < 0 or max(seeds) > cfg.MAX_SEED:
        raise cfg.ConfigError(f"--seeds must be one or more integers from 0 to {cfg.MAX_SEED}, got {value!r}")
    return list(dict.fromkeys(seeds))


def learner_config(
    algo: str, network: str | Network, config_key: str | None = None, env_kwargs: Mapping[str, Any] | None = None
) -> dict[str, Any]:
    """A learner's hyperparameters for a network, resolved as ``train`` resolves them.

    :param algo: a registered learner's name
    :param network: a catalogue scenario (its entry applies) or a :class:`~sb3_maddpg.envs.network.Network`
        (your own files: the ``default`` entry)
    :param config_key: the entry of ``configs/<algo>.yml`` to use instead of the scenario's (``default``: no
        scenario entry)
    :param env_kwargs: env settings over the entry's (a budget in episodes counts the episodes they make)
    """
    algo_class = algos.algo_spec(algo).load_class()
    return run_hyperparams(algos.default_config_file(algo), config_key, network, algo_class, dict(env_kwargs or {}))[0]


def resolve_settings(
    network: str | Network,
    controllers: Sequence[str],
    seeds: Sequence[int],
    timesteps: int | None,
    env_kwargs: Mapping[str, Any] | None = None,
    config_key: str | None = None,
) -> dict:
    """The settings of a comparison; refuses learners whose configuration wants other env settings.

    :param network: a catalogue scenario's name or a :class:`~sb3_maddpg.envs.network.Network`
    :param controllers: from :func:`parse_controllers`
    :param seeds: from :func:`parse_seeds`
    :param timesteps: the training budget of every learner (default: MADDPG's ``n_timesteps``)
    :param env_kwargs: env settings over the configuration's (``begin``, ``end``, ``preset``, ...)
    :param config_key: every learner's entry in its ``configs/<algo>.yml`` (None: the scenario's, else ``default``)
    """
    network = Network.of(network)
    overrides = dict(env_kwargs or {})
    reference = learner_config("maddpg", network, config_key, overrides)
    env_kwargs = reference["env_kwargs"]
    budget = int(timesteps if timesteps is not None else reference.get("n_timesteps", 10_000))
    budget = cfg.check_timesteps(budget)
    for algo in (c for c in controllers if c in algos.ALGOS):
        own = learner_config(algo, network, config_key, overrides)["env_kwargs"]
        if own != env_kwargs:
            raise cfg.ConfigError(
                f"configs/{algo}.yml asks for env settings {own} on {network.label}, but the comparison runs every "
                f"controller under configs/maddpg.yml's {env_kwargs}: make the two entries' env_kwargs agree"
            )
    entry = config_key or network.scenario or "default"
    source = f"configs/maddpg.yml [{entry}]" + (" and the command line" if overrides else "")
    return {
        "scenario": network.label,
        "network": network.record(),
        "controllers": list(controllers),
        "learners": [c for c in controllers if c in algos.ALGOS],
        "seeds": list(seeds),
        "timesteps": budget,
        "env_kwargs": env_kwargs,
        "env_overrides": overrides,
        "env_kwargs_source": source,
        "config_key": config_key,
        "seed_rule": "a learner trained with seed S is evaluated with seed S; rule-based controllers on the same seeds",
    }


def check_resumable(folder: ComparisonFolder, settings: Mapping[str, Any]) -> None:
    """Refuse a folder that holds a comparison of another network, budget or env settings.

    :param folder: the comparison's files
    :param settings: from :func:`resolve_settings`
    """
    previous = read_settings(folder.root)
    if previous is None:
        return
    # The network by its files' SHA-256 and its lights (its name may differ: other folder, other id order),
    # or by name for folders from before networks were recorded.
    keys = SETTINGS_KEYS if "network" in previous else ("scenario", *SETTINGS_KEYS)
    changed = [f"{k}: {previous.get(k)!r} there, {settings[k]!r} now" for k in keys if previous.get(k) != settings[k]]
    if "network" in previous and Network.digests(previous["network"]) != Network.digests(settings["network"]):
        changed.append(
            f"the network: {record_name(previous['network'])!r} there (other files or lights), {settings['scenario']!r} now"
        )
    if changed:
        raise cfg.ConfigError(
            f"{folder.root} holds a comparison with other settings ({'; '.join(changed)}): use another --out or those settings"
        )


# What the error about a found run that does not match the comparison offers.
REMEDY = "move that run away (compare retrains it), train it again with --retrain-mismatched, or use another --out"
# Hyperparameters checked apart: the budget is the run's n_timesteps (its entry's is overridden), env_kwargs
# with the catalogue settings they relied on.
UNCHECKED_HYPERPARAMS = ("n_timesteps", "env_kwargs")
_UNSET = object()  # a key the mapping lacks


def expected_hyperparams(algo: str, settings: Mapping[str, Any]) -> dict[str, Any]:
    """A learner's hyperparameters as a comparison's training records them in its config.yml (``hyperparams``,
    and ``policy_kwargs`` as its repr), resolved as :func:`~sb3_maddpg.training.train` resolves them.

    :param algo: a registered learner's name
    :param settings: from :func:`resolve_settings`
    """
    algo_class = algos.algo_spec(algo).load_class()
    hyperparams, _ = run_hyperparams(
        algos.default_config_file(algo),
        settings.get("config_key"),
        Network.from_record(settings["network"], "the comparison's settings"),
        algo_class,
        dict(settings["env_overrides"]),
    )
    recorded = {k: v for k, v in hyperparams.items() if k != "policy_kwargs"}
    # through YAML as config.yml is written, so that a value compares with what a run reads back
    return {
        "hyperparams": yaml.safe_load(yaml.safe_dump(recorded)),
        "policy_kwargs": repr(_built_policy_kwargs(algo_class, hyperparams)),
    }


def _built_policy_kwargs(algo_class: type, hyperparams: Mapping[str, Any]) -> dict[str, Any]:
    """``policy_kwargs`` as a training records them: after the algorithm's constructor, which may add its
    own (SB3's DDPG sets ``n_critics``). The constructor runs without an env or networks: no simulation."""
    if "policy_kwargs" not in hyperparams:  # the class then builds its own dict, which the record does not show
        return {}
    built = copy.deepcopy(dict(hyperparams))
    policy_kwargs = built["policy_kwargs"]
    try:
        algo_class(built.get("policy", "MlpPolicy"), None, _init_setup_model=False, **cfg.constructor_kwargs(built))
    except (TypeError, ValueError, AttributeError, KeyError, AssertionError):
        return dict(hyperparams.get("policy_kwargs", {}))  # a class that needs its env: the configuration's alone
    return policy_kwargs


def _differences(there: Mapping[str, Any], now: Mapping[str, Any], keys: Sequence[str]) -> list[str]:
    """``key: value there, value now`` of each key whose values differ (a missing key shown as unset)."""

    def shown(value: Any) -> str:
        return "(unset)" if value is _UNSET else repr(value)

    pairs = [(k, there.get(k, _UNSET), now.get(k, _UNSET)) for k in keys]
    differ = [(k, a, b) for k, a, b in pairs if (a is _UNSET) != (b is _UNSET) or (a is not _UNSET and a != b)]
    return [f"{k}: {shown(a)} there, {shown(b)} now" for k, a, b in differ]


def _grouped(hyperparams: Mapping[str, Any]) -> dict[str, Any]:
    """MADDPG's hyperparameters with 0.1.0's flat settings (``actor_gradient``, ...) in the groups they moved to."""
    grouped = {k: v for k, v in hyperparams.items() if k not in FLAT_SETTINGS}
    for group, fields in flat_settings_by_group(hyperparams).items():
        grouped[group] = {**grouped.get(group, {}), **fields}
    return grouped


def _filled(algo_class: type, hyperparams: Mapping[str, Any]) -> dict[str, Any]:
    """Hyperparameters with the constructor's defaults for the keys they leave out and each settings group's
    defaults for the fields it leaves out: a key spelled out at its default value is no difference."""
    signature = inspect.signature(algo_class.__init__).parameters.items()
    filled = {k: p.default for k, p in signature if p.default is not inspect.Parameter.empty and k not in cfg.RESERVED}
    filled.update(hyperparams)
    for group in cfg.SETTINGS_GROUPS:
        if group.group in filled:
            value = filled[group.group]
            fields = dataclasses.asdict(value) if dataclasses.is_dataclass(value) else dict(value or {})
            filled[group.group] = {**dataclasses.asdict(group()), **fields}
    return filled


def run_mismatch(
    run: Mapping[str, Any], algo: str, seed: int, settings: Mapping[str, Any], expected: Mapping[str, Any]
) -> str | None:
    """How a trained run differs from the training the comparison would do, as a phrase (``"was trained
    with another budget (n_timesteps: 600 there, 1500 now)"``); None when it does not.

    Checked: the network (its files' SHA-256 and lights), the learner, the seed, the env settings (with the
    catalogue settings the run relied on), the budget and the resolved hyperparameters.

    :param run: the run's config.yml (:func:`~sb3_maddpg.runs.load_run_config`)
    :param algo: the learner the comparison trains there
    :param seed: the seed it trains it with
    :param settings: from :func:`resolve_settings`
    :param expected: from :func:`expected_hyperparams`
    """
    recorded = run.get("network")
    if recorded is not None and Network.digests(recorded) != Network.digests(settings["network"]):
        return f"was trained on another network, demand or lights ({record_name(recorded)!r}, not {settings['scenario']!r})"
    if run["algo"] != algo:
        return f"was trained by another learner (algo: {run['algo']!r} there, {algo!r} now)"
    scenario, env_kwargs = settings["network"]["scenario"], settings["env_kwargs"]
    now = {**catalogue_settings(scenario, env_kwargs.get("preset")), **env_kwargs}
    trained = {**(run.get("scenario_settings") or now), **run["hyperparams"].get("env_kwargs", {})}  # older runs: theirs
    reasons = []
    changed = [
        f"{k}={trained.get(k)!r} there, {now.get(k)!r} now" for k in sorted({*trained, *now}) if trained.get(k) != now.get(k)
    ]
    if changed:
        reasons.append(f"under other env settings ({'; '.join(changed)})")
    if run["seed"] != seed:
        reasons.append(f"with another seed (seed: {run['seed']!r} there, {seed!r} now)")
    if run["n_timesteps"] != settings["timesteps"]:
        reasons.append(f"with another budget (n_timesteps: {run['n_timesteps']!r} there, {settings['timesteps']!r} now)")
    there, want = run["hyperparams"], expected["hyperparams"]
    if algo == "maddpg":
        there = _grouped(there)  # a folder's runs from 0.1.0 record MADDPG's settings flat
    algo_class = algos.algo_spec(algo).load_class()
    there, want = _filled(algo_class, there), _filled(algo_class, want)
    keys = [k for k in dict.fromkeys([*want, *there]) if k not in UNCHECKED_HYPERPARAMS]
    changed = _differences(there, want, keys) + _differences(run, expected, ["policy_kwargs"])
    if changed:
        reasons.append(f"with other hyperparameters ({'; '.join(changed)})")
    return f"was trained {' and '.join(reasons)}" if reasons else None


def check_trained_runs(
    folder: ComparisonFolder, settings: Mapping[str, Any], retrain_mismatched: bool = False
) -> list[tuple[str, int]]:
    """The trained runs of the folder that do not match the comparison, to be trained again; without
    ``retrain_mismatched``, a one-line ConfigError naming the first of them and how it differs.

    Every training the comparison reuses (its ``model.zip`` there, no ``diverged.json``) must be the one it
    would do: the same network, env settings (its env_kwargs, and the catalogue settings it relied on: a
    later change of either would have the rule-based controllers play another problem than the one the
    models learned), seed, budget and resolved hyperparameters (:func:`run_mismatch`). A ``diverged.json``
    is the comparison's own record of its training, and is kept.

    :param folder: the comparison's files
    :param settings: from :func:`resolve_settings`
    :param retrain_mismatched: return the mismatched runs instead of refusing them
    """
    mismatched: list[tuple[str, int, str]] = []
    for algo in settings["learners"]:
        expected: dict[str, Any] | None = None  # resolved once per learner, and only if a run is there
        for seed in settings["seeds"]:
            model = folder.model(algo, seed)
            if not model.is_file() or folder.diverged(algo, seed).is_file():
                continue
            run = load_run_config(model)
            if run is None:  # not a run of `train`: nothing tells what it is, and a retraining may not replace it
                raise cfg.ConfigError(
                    f"{folder.run_dir(algo, seed)} holds a model.zip without the config.yml of its training (its budget "
                    "and hyperparameters cannot be checked): move that run away (compare retrains it) or use another --out"
                )
            expected = expected if expected is not None else expected_hyperparams(algo, settings)
            why = run_mismatch(run, algo, seed, settings, expected)
            if why is not None:
                mismatched.append((algo, seed, why))
    if mismatched and not retrain_mismatched:
        algo, seed, why = mismatched[0]
        others = len(mismatched) - 1
        more = f" ({others} other run{'s do' if others > 1 else ' does'} not match either)" if others else ""
        raise cfg.ConfigError(f"{folder.run_dir(algo, seed)} {why}: {REMEDY}{more}")
    return [(algo, seed) for algo, seed, _ in mismatched]
