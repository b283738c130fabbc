"""Recording an evaluation episode as a video (.mp4 through imageio-ffmpeg's ffmpeg, or .gif).

Frames stream to a hidden partial file beside the target, which takes the final name only when the
episode is over: an interrupted recording leaves no half-written video under that name.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from sb3_maddpg.envs.errors import ScenarioError

VIDEO_FORMATS = (".mp4", ".gif")
FPS = 4  # frames per second of video: at one frame a decision, 4 decisions a second


def check_video(path: str | Path, every: Any = None) -> Path:
    """The video's path, checked before an episode is played; a one-line ScenarioError if it cannot be written.

    :param path: where the video goes (``.mp4`` or ``.gif``)
    :param every: simulation seconds between frames (None: one frame per decision)
    """
    target = Path(path)
    if every is not None and (isinstance(every, bool) or not isinstance(every, int) or every < 1):
        raise ScenarioError(f"--video-every {every!r} is invalid: give the simulation seconds between frames, at least 1")
    if target.suffix.lower() not in VIDEO_FORMATS:
        raise ScenarioError(f"--video {target}: unknown video format {target.suffix or '(none)'!r}; use .mp4 or .gif")
    if target.is_dir():
        raise ScenarioError(f"--video {target} is a folder: give a file name ending in .mp4 or .gif")
    folder = target.parent
    if not folder.is_dir():
        raise ScenarioError(f"--video {target}: the folder {folder} does not exist; create it first")
    if not os.access(folder, os.W_OK):
        raise ScenarioError(f"--video {target}: the folder {folder} is not writable")
    return target


@contextlib.contextmanager
def video_writer(path: Path) -> Iterator[Any]:
    """An imageio writer on a partial file that becomes ``path`` when the block ends without an error.

    :param path: the checked video path (:func:`check_video`)
    """
    import imageio.v2 as imageio  # optional at import time: only recordings need it

    partial = path.with_name(f".{path.stem}.partial{path.suffix}")
    options = {"fps": FPS, "macro_block_size": 16} if path.suffix.lower() == ".mp4" else {"duration": 1000 / FPS, "loop": 0}
    writer = imageio.get_writer(partial, **options)
    try:
        yield writer
        writer.close()
        os.replace(partial, path)
    finally:
        writer.close()
        partial.unlink(missing_ok=True)


class FrameSampler:
    """Decides which decisions' frames go into the video: one every ``every`` simulation seconds.

    :param every: simulation seconds between frames (None: every decision)
    """

    def __init__(self, every: int | None = None) -> None:
        self.every = every
        self._next: float | None = None

    def due(self, sim_time: float) -> bool:
        """Whether the frame at ``sim_time`` is due (and if so, schedule the next).

        :param sim_time: the simulation time of the frame
        """
        if self._next is not None and sim_time < self._next:
            return False
        self._next = sim_time + (self.every or 0)
        return True
