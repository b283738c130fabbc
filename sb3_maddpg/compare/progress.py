"""The comparison's overall progress bar."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn


class ProgressBar:
    """One bar over all the comparison's trainings and evaluations; paused while SB3 draws its own.

    :param total: the number of tasks
    :param enabled: draw it (False: a silent bar)
    :param console: where it is drawn (default: rich's)
    """

    def __init__(self, total: int, enabled: bool, console: Console | None) -> None:
        self.progress = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
            console=console,
            disable=not enabled,
        )
        self.task = self.progress.add_task("compare", total=total)

    def step(self, description: str) -> None:
        """Show the task that runs now.

        :param description: e.g. ``"train maddpg (seed 0)"``
        """
        self.progress.update(self.task, description=description)

    def done(self) -> None:
        """Count one task as done."""
        self.progress.advance(self.task)

    @contextmanager
    def paused(self) -> Iterator[None]:
        """Hide the bar while the block runs."""
        # rich allows one live display at a time, and SB3's progress bar is one.
        self.progress.stop()
        try:
            yield
        finally:
            self.progress.start()
