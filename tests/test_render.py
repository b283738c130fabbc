"""Rendering without a display: rgb_array frames, gymnasium's RecordVideo, evaluate's --video."""

from __future__ import annotations

import os
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
from conftest import cli_error
from gymnasium.wrappers import RecordVideo

from sb3_maddpg.cli import main
from sb3_maddpg.envs import ScenarioError, make_env
from sb3_maddpg.evaluation import evaluate

pytestmark = pytest.mark.usefixtures("no_sumo_left")


def _red_pixels(frame: np.ndarray) -> int:
    r, g, b = (frame[..., i].astype(int) for i in range(3))
    return int(((r > 200) & (g < 40) & (b < 40)).sum())


def test_rgb_array_frames_have_the_documented_shape_and_show_a_switch(open_env) -> None:
    env = open_env("tiny", render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(3):
        env.step(np.zeros(env.action_space.shape, dtype=int))
    frame = env.render()
    assert frame.shape == (640, 640, 3) and frame.dtype == np.uint8
    assert np.array_equal(env.render(), frame)  # the same state draws the same frame
    api, light = env.parallel_env._sim.api, env.parallel_env.signals[0]
    api.trafficlight.setRedYellowGreenState(light.tls_id, "r" * len(api.trafficlight.getRedYellowGreenState(light.tls_id)))
    switched = env.render()
    assert not np.array_equal(switched, frame)
    assert _red_pixels(switched) > _red_pixels(frame)  # the light's green markers turned red


def test_no_render_mode_renders_nothing(open_env) -> None:
    env = open_env("tiny")
    env.reset(seed=0)
    assert env.render() is None


def test_record_video_writes_a_playable_file(tmp_path: Path) -> None:
    env = RecordVideo(make_env("tiny", render_mode="rgb_array", end=60), str(tmp_path), episode_trigger=lambda _: True)
    try:
        env.reset(seed=0)
        done, steps = False, 0
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done, steps = terminated or truncated, steps + 1
    finally:
        env.close()
    (video,) = tmp_path.glob("*.mp4")
    frames = iio.imread(video)
    assert (
        frames.ndim == 4 and frames.shape[1:] == (640, 640, 3) and len(frames) == steps + 1
    )  # the reset's frame, then one per step


@pytest.mark.parametrize(("kwargs", "message"), [({"render_mode": "rgb"}, "unsupported render_mode 'rgb'")])
def test_bad_render_modes_are_one_line_errors(kwargs: dict, message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        make_env("tiny", **kwargs)


def test_human_rendering_without_a_display_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(ScenarioError, match=r"needs a display for sumo-gui.*rgb_array"):
        make_env("tiny", render_mode="human")


def test_evaluate_records_a_gif_with_a_frame_every_few_seconds(tmp_path: Path) -> None:
    video = tmp_path / "fixed.gif"
    plain = evaluate("fixed", "tiny", seed=0, env_kwargs={"end": 60})
    recorded = evaluate("fixed", "tiny", seed=0, env_kwargs={"end": 60}, video=video, video_every=20)
    assert recorded["delay_mean"] == plain["delay_mean"]  # recording does not change the episode
    frames = iio.imread(video)
    assert len(frames) == 4  # t = 0, 20, 40 s and the last state at 60 s
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fixed.gif"]  # no partial file left


@pytest.mark.parametrize(
    ("name", "every", "message"),
    [
        ("out.avi", None, "unknown video format '.avi'"),
        ("out", None, "unknown video format"),
        ("missing/out.mp4", None, "does not exist"),
        ("out.mp4", 0, "--video-every 0 is invalid"),
        ("out.mp4", 2.5, "--video-every 2.5 is invalid"),
    ],
)
def test_bad_video_arguments_fail_before_the_episode(tmp_path: Path, name: str, every, message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        evaluate("fixed", "tiny", seed=0, video=tmp_path / name, video_every=every)


def test_a_video_to_a_folder_is_refused(tmp_path: Path) -> None:
    (tmp_path / "clip.mp4").mkdir()
    with pytest.raises(ScenarioError, match="is a folder"):
        evaluate("fixed", "tiny", seed=0, video=tmp_path / "clip.mp4")


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write to any folder")
def test_a_video_to_an_unwritable_folder_is_refused(tmp_path: Path) -> None:
    locked = tmp_path / "locked"
    locked.mkdir(mode=0o500)
    with pytest.raises(ScenarioError, match="not writable"):
        evaluate("fixed", "tiny", seed=0, video=locked / "clip.mp4")


class _Interrupting:
    """A controller interrupted (Ctrl-C) after a few decisions."""

    def __init__(self, after: int) -> None:
        self.left = after

    def predict(self, observation: np.ndarray, state=None, episode_start=None, deterministic: bool = True):
        self.left -= 1
        if self.left < 0:
            raise KeyboardInterrupt
        return np.zeros(4, dtype=int), None


def test_an_interrupted_recording_leaves_no_video(tmp_path: Path) -> None:
    with pytest.raises(KeyboardInterrupt):
        evaluate(_Interrupting(after=5), "tiny", seed=0, video=tmp_path / "clip.mp4")
    assert list(tmp_path.iterdir()) == []


def test_cli_records_a_video_and_refuses_video_every_alone(tmp_path: Path, capsys) -> None:
    video = tmp_path / "fixed.gif"
    args = ["evaluate", "--scenario", "tiny", "--controller", "fixed", "--end", "30"]
    assert main([*args, "--video", str(video), "--video-every", "10"]) == 0
    assert len(iio.imread(video)) == 4 and f"wrote {video}" in capsys.readouterr().out
    assert main([*args, "--video-every", "10"]) == 2
    assert "--video-every needs --video" in cli_error(capsys)
