"""A task for a pool's worker that imports nothing itself: which modules its process already had."""

import sys


def imported(names: list[str]) -> list[bool]:
    """Whether each module was in this process when the task began.

    :param names: module names
    """
    return [name in sys.modules for name in names]
