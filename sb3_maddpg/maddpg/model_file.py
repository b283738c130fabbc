"""What a saved MADDPG model file holds, read before SB3 loads it: bad files and other envs are one-line errors.

SB3's ``load`` reports a file that is no model, or an env whose spaces differ from the model's, in
messages of its own (or tracebacks); :meth:`~sb3_maddpg.maddpg.MADDPG.load` checks both first.
"""

from __future__ import annotations

import io
import json
import pathlib
import zipfile
from typing import Any

from stable_baselines3.common.save_util import json_to_data, open_path
from stable_baselines3.common.type_aliases import GymEnv


def incomplete_model(path: Any, error: BaseException) -> ValueError:
    """The error for a model file that misses part of what a model holds.

    :param path: the file
    :param error: what reading it raised
    """
    return ValueError(f"{path} is not a complete MADDPG model ({error!r}): load a file written by MADDPG.save()")


def saved_data(path: str | pathlib.Path | io.BufferedIOBase, custom_objects: dict[str, Any] | None) -> dict[str, Any]:
    """A model file's saved attributes (its ``data`` member), or a one-line ValueError if it holds none.

    :param path: the zip file (SB3 adds ``.zip`` to a name without it) or a file-like
    :param custom_objects: objects to replace when unpickling
    """
    file = open_path(path, "r", verbose=0, suffix="zip")
    start = file.tell()
    try:
        if not zipfile.is_zipfile(file):
            raise ValueError(f"{path} is not a model file (not a zip archive): load a file written by MADDPG.save()")
        file.seek(start)
        with zipfile.ZipFile(file) as archive:
            text = archive.read("data").decode()
        data = json_to_data(text, custom_objects)
        missing = [key for key in ("observation_space", "action_space") if key not in data]
        if missing:
            raise KeyError(missing[0])
    except (KeyError, zipfile.BadZipFile, EOFError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise incomplete_model(path, e) from e
    finally:
        if isinstance(path, (str, pathlib.Path)):
            file.close()
        else:
            file.seek(start)
    return data


def check_saved_spaces(data: dict[str, Any], env: GymEnv, path: Any) -> None:
    """Refuse an env whose spaces are not the saved model's (SB3 would, with a message of its own).

    :param data: the model's saved attributes
    :param env: the env it is loaded with
    :param path: the model file, for the message
    """
    observation_space, action_space = data["observation_space"], data["action_space"]
    if env.observation_space != observation_space or env.action_space != action_space:
        raise ValueError(
            f"the model in {path} was trained on another env (observations {observation_space}, actions {action_space}; "
            f"this env: {env.observation_space}, {env.action_space}): load it with an env of the same agents"
        )
