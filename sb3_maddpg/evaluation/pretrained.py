"""The pretrained MADDPG policies shipped with the package: ``--controller pretrained:maddpg``.

``pretrained/<scenario>/`` (installed as ``sb3_maddpg/pretrained``) holds, for each training seed S,
``maddpg_seed<S>.pt`` (the actors only, :class:`~sb3_maddpg.maddpg.actors.MADDPGActors`) and one
``maddpg.yml`` with the env settings they were trained under and the command that trained them.
Evaluating with seed S plays the actors trained with seed S, as ``sb3-maddpg compare`` pairs them;
a seed that was not shipped plays the first shipped one.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from sb3_maddpg.common.utils import data_dir, write_text_atomic
from sb3_maddpg.envs.errors import ScenarioError
from sb3_maddpg.envs.scenarios import trained_settings
from sb3_maddpg.runs import load_run_config, versions

PREFIX = "pretrained:"
ALGOS = ("maddpg",)


def pretrained_dir() -> Path:
    """The folder of the shipped policies."""
    return data_dir("pretrained", "pretrained")


def is_pretrained(controller: Any) -> bool:
    """Whether a controller name asks for a shipped policy (``pretrained:<algo>``).

    :param controller: a controller name or object
    """
    return isinstance(controller, str) and controller.startswith(PREFIX)


def available() -> dict[str, list[int]]:
    """Scenario -> the training seeds of its shipped MADDPG actors (as its ``maddpg.yml`` lists them)."""
    found: dict[str, list[int]] = {}
    for manifest in sorted(pretrained_dir().glob("*/maddpg.yml")):
        seeds = _read_manifest(manifest).get("seeds", [])
        found[manifest.parent.name] = sorted(int(s) for s in seeds)
    return {scenario: seeds for scenario, seeds in found.items() if seeds}


def _read_manifest(path: Path) -> dict[str, Any]:
    try:
        manifest = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        problem = type(exc).__name__
        raise ScenarioError(f"cannot read the pretrained policy's {path} ({problem}): reinstall sb3-maddpg") from None
    if not isinstance(manifest, dict):
        raise ScenarioError(f"{path} is not a pretrained policy's manifest: reinstall sb3-maddpg")
    return manifest


def _manifest(controller: str, scenario: str | None) -> tuple[Path, dict[str, Any]]:
    """The folder and manifest of the policy shipped for ``scenario``; a ScenarioError if there is none."""
    algo = controller.removeprefix(PREFIX)
    if algo not in ALGOS:
        raise ScenarioError(f"unknown pretrained controller {controller!r}: use one of {', '.join(PREFIX + a for a in ALGOS)}")
    path = pretrained_dir() / str(scenario) / f"{algo}.yml"
    manifest = _read_manifest(path) if scenario is not None and path.is_file() else {}
    if not manifest.get("seeds"):
        names = ", ".join(available()) or "none"
        raise ScenarioError(
            f"no pretrained {algo} policy for scenario {scenario!r} (shipped: {names}): train one with "
            f"`sb3-maddpg train --scenario {scenario or 'NAME'} --out DIR` and evaluate DIR/model.zip"
        )
    return path.parent, manifest


def pretrained_env_kwargs(controller: str, scenario: str | None, preset: str | None = None) -> dict[str, Any]:
    """The env settings a shipped policy was trained under.

    :param controller: ``pretrained:<algo>``
    :param scenario: the catalogue scenario
    :param preset: the preset asked for, if any (the recorded catalogue settings apply under the run's own)
    """
    manifest = _manifest(controller, scenario)[1]
    recorded = manifest.get("scenario_settings")
    return trained_settings(manifest.get("env_kwargs", {}), recorded, manifest.get("scenario"), scenario, preset)


def load_pretrained(controller: str, scenario: str | None, seed: int, env: Any) -> Any:
    """The shipped actors for a scenario, as a predictor of its joint env.

    :param controller: ``pretrained:<algo>``
    :param scenario: the catalogue scenario
    :param seed: the evaluation seed: the actors trained with it if shipped, else the first shipped
    :param env: the joint env they will control
    """
    from sb3_maddpg.maddpg.actors import MADDPGActors

    folder, manifest = _manifest(controller, scenario)
    seeds = sorted(int(s) for s in manifest["seeds"])
    trained_with = seed if seed in seeds else seeds[0]
    actors = MADDPGActors.load(folder / f"maddpg_seed{trained_with}.pt")
    actors.check_env(env)
    return actors


def export_pretrained(models: dict[int, Path], scenario: str, dest: str | Path | None = None, **manifest: Any) -> Path:
    """Write the actors of trained MADDPG models (one per training seed) as a scenario's shipped policies.

    :param models: training seed -> the MADDPG model's .zip (with the config.yml ``train`` wrote beside it)
    :param scenario: the catalogue scenario they were trained on
    :param dest: the root folder (default: the package's ``pretrained/``)
    :param manifest: further entries of ``maddpg.yml`` (the training command, the measured results)
    """
    from sb3_maddpg.maddpg import MADDPG
    from sb3_maddpg.maddpg.actors import MADDPGActors

    folder = Path(dest or pretrained_dir()) / scenario
    folder.mkdir(parents=True, exist_ok=True)
    env_kwargs: dict[str, Any] | None = None
    recorded: dict[str, Any] | None = None
    for seed, path in sorted(models.items()):
        run = load_run_config(path) or {}
        kwargs = dict(run.get("hyperparams", {}).get("env_kwargs", {}))
        settings = run.get("scenario_settings")
        if env_kwargs is not None and (kwargs, settings) != (env_kwargs, recorded):
            raise ValueError(
                f"{path} was trained under env settings {kwargs} (catalogue: {settings}), "
                f"the other seeds under {env_kwargs} (catalogue: {recorded})"
            )
        env_kwargs, recorded = kwargs, settings
        model = MADDPG.load(path, device="cpu")
        MADDPGActors.from_model(model, {"scenario": scenario, "seed": seed, "env_kwargs": kwargs}).save(
            folder / f"maddpg_seed{seed}.pt"
        )
    info = {"scenario": scenario, "seeds": sorted(models), "env_kwargs": env_kwargs or {}}
    if recorded is not None:
        info["scenario_settings"] = recorded
    info.update(**manifest, versions=versions())
    write_text_atomic(folder / "maddpg.yml", yaml.safe_dump(info, sort_keys=False))
    exported = {f"maddpg_seed{seed}.pt" for seed in models}
    for stale in folder.glob("maddpg_seed*.pt"):  # a seed not exported again must not lie beside the others
        if stale.name not in exported:
            stale.unlink()
    return folder
