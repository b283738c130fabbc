"""Loading trained models for evaluation, with the environment settings they were trained with."""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

from sb3_maddpg.training import algo_spec, load_run_config


def model_env_kwargs(path: str | Path) -> dict[str, Any]:
    """The environment settings a model was trained with (from its config.yml), or {}.

    :param path: the model's .zip
    """
    run = load_run_config(path)
    return dict(run["hyperparams"].get("env_kwargs", {})) if run else {}


def load_model(path: str | Path, env: Any) -> Any:
    """Load a model saved by ``sb3-maddpg train`` (or any MADDPG .zip) for an env.

    :param path: the model's .zip
    :param env: the joint env it will control; its spaces must match the model's
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"controller {str(path)!r} is neither fixed, max-pressure, random nor an existing model file")
    if not zipfile.is_zipfile(path):
        raise ValueError(f"model file {path} is not a saved model (not a zip archive): is it corrupt or truncated?")
    run = load_run_config(path)
    spec = algo_spec(run["algo"] if run else "maddpg")
    return spec.load_class().load(path, env=spec.wrap_env(env), device="cpu")
