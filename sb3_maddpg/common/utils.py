"""Small helpers shared across the package."""

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def data_dir(name: str, repo_folder: str) -> Path:
    """A data folder of the package: installed as ``sb3_maddpg/<name>``, ``<repo_folder>/`` in a checkout.

    setup.cfg maps the repository's top-level data folders (envs/, configs/) into the package, so a
    regular install has them inside it; an editable install or a source checkout reads them in place.

    :param name: the folder's name inside the installed package
    :param repo_folder: the folder's name at the repository's top level
    """
    installed = PACKAGE_DIR / name
    return installed if installed.is_dir() else PACKAGE_DIR.parent / repo_folder
