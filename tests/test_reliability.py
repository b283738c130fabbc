"""Bad input, damaged metadata, divergence and kills, tried as a user would (real SUMO, real subprocesses
and signals): each ends with a one-line error, no traceback, no SUMO left and nothing half-written."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
from conftest import cli_error, sumo_children, torch_on_one_thread
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sb3_maddpg.cli import main

pytestmark = pytest.mark.usefixtures("no_sumo_left")

FAST = {"learning_starts": 16, "batch_size": 16, "buffer_size": 1000, "env_kwargs": {"preset": "resco"}}
CLI = [sys.executable, "-m", "sb3_maddpg.cli"]
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}
# Python's default filters hide these outside __main__: a user of the CLI does not see them
HIDDEN_WARNINGS = (DeprecationWarning, PendingDeprecationWarning, ImportWarning, ResourceWarning)


def _write(path: Path, entry: dict) -> Path:
    path.write_text(yaml.safe_dump({"tiny": entry}))
    return path


def _train(conf: Path, out: Path, *extra: str) -> int:
    return main(
        ["train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "30", "--out", str(out), "--no-progress", *extra]
    )


BAD_ENTRIES = {
    "gamma above 1": ({"gamma": 2.0}, "gamma must be a number in (0, 1]"),
    "negative tau": ({"tau": -1.0}, "tau must be a number in (0, 1]"),
    "nan norm": ({"max_grad_norm": float("nan")}, "max_grad_norm must be a finite number > 0"),
    "batch as text": ({"batch_size": "32"}, "batch_size must be a whole number >= 1, got '32'"),
    "empty batch": ({"batch_size": 0}, "batch_size must be a whole number >= 1"),
    "learning rate text": ({"learning_rate": "abc"}, "learning_rate must be a number > 0 or lin_<number > 0>"),
    "learning rate lin_abc": ({"learning_rate": "lin_abc"}, "got 'lin_abc'"),
    "negative learning rate": ({"learning_rate": -0.001}, "learning_rate must be a finite number > 0"),
    "train_freq 0": ({"train_freq": 0}, "train_freq must be a whole number >= 1"),
    "buffer too large": ({"buffer_size": 1e11}, "GiB of memory and swap: lower buffer_size"),
    "empty buffer": ({"buffer_size": 0}, "buffer_size must be a whole number >= 1"),
    "batch above buffer": ({"batch_size": 64, "buffer_size": 32}, "batch_size 64 is larger than buffer_size 32"),
    "negative layer": ({"policy_kwargs": "dict(net_arch=[-5])"}, "net_arch must list layer sizes >= 1"),
    "policy_kwargs typo (str)": ({"policy_kwargs": "dict(critc_input='joint')"}, "did you mean 'critic_input'?"),
    "policy_kwargs typo (dict)": ({"policy_kwargs": {"share_actr": True}}, "did you mean 'share_actor'?"),
    "an object from YAML": ({"replay_buffer_class": "ReplayBuffer"}, "replay_buffer_class takes a Python object"),
    "float as text": ({"learning_rate": "1e-3"}, "YAML reads 1e-3 as text: write 1.0e-3"),
    "activation no function": ({"policy_kwargs": "dict(activation_fn=5)"}, "the model cannot be built"),
    "env_kwargs typo": ({"env_kwargs": {"presett": "resco"}}, "unknown env_kwargs key 'presett'; did you mean 'preset'?"),
}


@pytest.mark.parametrize("case", list(BAD_ENTRIES))
def test_bad_hyperparameters_are_refused_before_anything_is_written(tmp_path: Path, capsys, case: str) -> None:
    entry, match = BAD_ENTRIES[case]
    conf = _write(tmp_path / "bad.yml", {**FAST, **entry})
    assert _train(conf, tmp_path / "run") == 2
    assert match in cli_error(capsys)
    assert not (tmp_path / "run").exists()


def test_a_diverging_training_stops_with_one_line_and_keeps_its_last_good_checkpoint(tmp_path: Path, capsys) -> None:
    # In range, but rewards of 1e300 overflow the critics: the weights turn NaN within the first gradient steps.
    conf = _write(tmp_path / "huge.yml", {**FAST, "critic_update": {"reward_scale": 1e300}})
    out = tmp_path / "run"
    assert _train(conf, out, "--timesteps", "3000", "--checkpoint-every", "60") == 1
    line = cli_error(capsys)
    assert "the training diverged" in line and "became NaN or infinite" in line
    assert not (out / "model.zip").exists()  # a diverged model is never saved as the run's
    assert not list(out.glob("checkpoint/step-*"))  # nor as a checkpoint


SECONDS = {"bad seed": ["--seed", "-1"], "huge seed": ["--seed", "99999999999"]}


@pytest.mark.parametrize("command", ["train", "evaluate"])
@pytest.mark.parametrize("case", list(SECONDS))
def test_out_of_range_seeds_are_one_line_errors(tmp_path: Path, capsys, command: str, case: str) -> None:
    out = tmp_path / "run"
    argv = ["--scenario", "tiny", *SECONDS[case]]
    if command == "train":
        argv += ["-c", str(_write(tmp_path / "f.yml", FAST)), "--timesteps", "30", "--out", str(out), "--no-progress"]
    else:
        argv += ["--controller", "fixed"]
    assert main([command, *argv]) == 2
    assert "--seed must be a whole number from 0 to 2147483647" in cli_error(capsys)
    assert not out.exists()


@pytest.mark.parametrize(
    ("argv", "match"),
    [
        (["train", "--scenario", "tiny", "--timesteps", "99999999999999999999", "--out", "{tmp}/r"], "--timesteps must be"),
        (["train", "--algo", "", "--scenario", "tiny", "--out", "{tmp}/r"], "--algo is empty"),
        (["train", "--scenario", "tiny", "-c", "{tmp}/binary.yml", "--out", "{tmp}/r"], "is not a text (YAML) file"),
        (
            ["evaluate", "--scenario", "tiny", "--end", "99999999999", "--controller", "fixed"],
            "past the demand's last departure",
        ),
        (["evaluate", "--scenario", "tiny", "--controller", ""], "--controller is empty"),
        (
            ["evaluate", "--scenario", "tiny", "--controller", "fixed", "--json", "{tmp}/file/out.json"],
            "is a file, not a folder",
        ),
    ],
)
def test_bad_command_lines_are_one_line_errors(tmp_path: Path, capsys, argv: list[str], match: str) -> None:
    (tmp_path / "binary.yml").write_bytes(bytes(range(256)))
    (tmp_path / "file").write_text("a file")
    start = time.monotonic()
    assert main([a.format(tmp=tmp_path) for a in argv]) == 2
    assert match in cli_error(capsys)
    assert time.monotonic() - start < 30, "the paths are checked before the episode, not after it"
    assert not (tmp_path / "r").exists()


def _interrupted_run(tmp_path: Path) -> Path:
    """A MADDPG run on tiny killed (SIGKILL) after its first checkpoint."""
    out = tmp_path / "run"
    conf = _write(tmp_path / "f.yml", FAST)
    cmd = [*CLI, "train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "300", "--checkpoint-every", "60"]
    proc = subprocess.Popen(
        [*cmd, "--out", str(out), "--no-progress"], env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    try:
        deadline = time.monotonic() + 120
        while not list(out.glob("checkpoint/step-*/manifest.json")):
            assert proc.poll() is None and time.monotonic() < deadline, "no checkpoint before the run ended"
            time.sleep(0.05)
    finally:
        proc.kill()
        proc.wait()
    return out


@pytest.mark.parametrize("damage", ["files entry", "episodes"])
def test_a_damaged_checkpoint_manifest_is_a_one_line_error(tmp_path: Path, capsys, damage: str) -> None:
    out = _interrupted_run(tmp_path)
    (manifest,) = out.glob("checkpoint/step-*/manifest.json")
    data = json.loads(manifest.read_text())
    if damage == "files entry":
        data["files"]["model.zip"] = "x"
    else:
        data["episodes"] = 9999
    manifest.write_text(json.dumps(data))
    assert main(["train", "--resume", str(out), "--no-progress"]) == 2
    line = cli_error(capsys)
    assert str(manifest.parent) in line
    assert ("manifest entry 'x' is damaged" if damage == "files entry" else "says 9999 episodes") in line


def test_a_damaged_compare_folder_is_a_one_line_error(tmp_path: Path, capsys) -> None:
    out = tmp_path / "cmp"
    argv = ["compare", "--scenario", "tiny", "--algos", "fixed", "--seeds", "0", "--out", str(out), "--no-progress"]
    assert main(argv) == 0
    (result,) = out.glob("evals/fixed/seed0.json")
    result.write_text(result.read_text()[:40])
    capsys.readouterr()
    assert main(argv) == 2
    assert f"{result} is damaged" in cli_error(capsys)
    (out / "compare.json").write_text("[1, 2]")
    assert main(argv) == 2
    assert "compare.json is not the settings of a comparison" in cli_error(capsys)


def _descendants(pid: int) -> set[int]:
    """Process ids of every descendant of ``pid``, read from /proc."""
    children: dict[int, list[int]] = {}
    for proc in Path("/proc").iterdir():
        try:
            stat = (proc / "stat").read_text() if proc.name.isdigit() else ""
        except OSError:
            continue
        if stat:
            children.setdefault(int(stat[stat.rindex(")") + 2 :].split()[1]), []).append(int(proc.name))
    found, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.add(child)
            todo.append(child)
    return found


@pytest.mark.parametrize(
    ("sig", "inline"),
    [(signal.SIGKILL, True), (signal.SIGTERM, True), (signal.SIGKILL, False)],
    ids=["kill-inline", "term-inline", "kill-background"],
)
def test_a_training_killed_during_a_validation_leaves_no_sumo_and_resumes_clean(
    tmp_path: Path, capsys, sig: int, inline: bool
) -> None:
    out = tmp_path / "run"
    conf = _write(tmp_path / "v.yml", {**FAST, "validation": {"seeds": [1000], "start": 0, "every": 60}})
    cmd = [*CLI, "train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "180", "--checkpoint-every", "60"]
    cmd += ["--inline-validation"] if inline else []
    proc = subprocess.Popen(
        [*cmd, "--out", str(out), "--no-progress"], env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT
    )

    def validating() -> set[int]:
        # Inline, a validation runs its episode in a traci SUMO (libsumo holds the training's); in the
        # background, in a worker forked by the fork server (a grandchild, its libsumo in it).
        if inline:
            return sumo_children(proc.pid)
        children = _descendants(proc.pid)
        return {pid for pid in children if any(pid in _descendants(c) for c in children)}

    try:
        deadline = time.monotonic() + 120
        while not (list(out.glob("checkpoint/step-*/manifest.json")) and validating()):
            assert proc.poll() is None and time.monotonic() < deadline, "the training ended before a validation"
            time.sleep(0.01)
        orphans = validating() | _descendants(proc.pid)
        os.kill(proc.pid, sig)
        proc.wait(timeout=60)
        for _ in range(200):  # the kernel kills SUMO with its parent (PR_SET_PDEATHSIG); init reaps it
            alive = [pid for pid in orphans if Path(f"/proc/{pid}").exists()]
            if not alive:
                break
            time.sleep(0.05)
        assert not alive, f"SUMO or a validation worker {alive} outlived the killed training"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    if sig == signal.SIGTERM:  # handled as a Ctrl-C: its validation's temporary folder removed, exit 143
        assert proc.returncode == 143 and not list(out.glob(".validation-*"))
    assert main(["train", "--resume", str(out), "--no-progress"]) == 0, capsys.readouterr().err
    assert not list(out.glob(".validation-*")) and (out / "model.zip").is_file()


def test_ctrl_c_during_a_traci_evaluation_is_one_line(tmp_path: Path) -> None:
    cmd = [*CLI, "evaluate", "--scenario", "cologne8", "--backend", "traci", "--controller", "max-pressure"]
    proc = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while not sumo_children(proc.pid):
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()[1]
            time.sleep(0.05)
        time.sleep(1.0)  # well into the episode
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: SUMO gets it too
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 130 and err.strip() == "sb3-maddpg: interrupted", err[-3000:]


def test_sigterm_during_evaluate_removes_its_temporary_folder(tmp_path: Path) -> None:
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    cmd = [*CLI, "evaluate", "--scenario", "cologne8", "--controller", "max-pressure"]
    proc = subprocess.Popen(cmd, env={**ENV, "TMPDIR": str(tmp)}, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list(tmp.glob("sb3_maddpg_eval_*")):
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()[1]
        time.sleep(0.02)
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143 and "Traceback" not in err, err
    assert not list(tmp.glob("sb3_maddpg_eval_*"))


# Entries drawn from valid and invalid values of the keys a user writes most.
VALUES = {
    "gamma": st.sampled_from([0.5, 0.99, 1.0, 0.0, 1.5, "0.9", None]),
    "batch_size": st.sampled_from([16, 32, 0, -1, "16", 2.5, 16.0]),
    "learning_rate": st.sampled_from([1e-3, "lin_1e-3", "lin_x", 0, -1.0, float("inf")]),
    "train_freq": st.sampled_from([1, 2, 0, [1, "step"], [1, "week"]]),
    "tau": st.sampled_from([0.01, 1.0, 0.0, 2.0]),
    "policy_kwargs": st.sampled_from(
        ["dict(net_arch=[16])", "dict(net_arch=[0])", "dict(nett_arch=[16])", "dict(activation_fn=5)", {"share_actor": True}]
    ),
    "bogus_key": st.sampled_from([1]),
}


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    entry=st.dictionaries(st.sampled_from(sorted(VALUES)), st.none(), max_size=4).flatmap(
        lambda keys: st.fixed_dictionaries({k: VALUES[k] for k in keys})
    )
)
def test_every_entry_trains_or_fails_with_one_line_before_writing(
    tmp_path_factory: pytest.TempPathFactory, capfd: pytest.CaptureFixture[str], entry: dict
) -> None:
    # The CLI's main in this process (a fresh interpreter per example would spend its 3 s on imports; the
    # test below takes the real `sb3-maddpg train` process); capfd reads what SUMO writes to fd 2 as well.
    tmp = tmp_path_factory.mktemp("entry")
    conf = _write(tmp / "e.yml", {**FAST, **entry})
    out = tmp / "run"
    capfd.readouterr()
    with torch_on_one_thread(), warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        code = _train(conf, out)
    if code == 0:
        assert (out / "model.zip").is_file()
    else:
        assert code == 2 and cli_error(capfd)
        shown = [w for w in caught if not issubclass(w.category, HIDDEN_WARNINGS)]  # more lines a user would see
        assert not shown, [str(w.message) for w in shown]
        assert not out.exists(), f"{entry} failed after writing {sorted(p.name for p in out.iterdir())}"


def test_a_bad_entry_ends_the_train_process_with_one_line_before_writing(tmp_path: Path) -> None:
    conf = _write(tmp_path / "e.yml", {**FAST, "gamma": 2.0})
    out = tmp_path / "run"
    cmd = [*CLI, "train", "--scenario", "tiny", "-c", str(conf), "--timesteps", "30", "--out", str(out), "--no-progress"]
    proc = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and len(lines) == 1, proc.stderr
    assert lines[0].startswith("sb3-maddpg: error: ") and "gamma must be a number in (0, 1]" in lines[0]
    assert not out.exists()


@pytest.fixture
def full_disk(tmp_path: Path) -> Iterator[Path]:
    """A real file system with no space left: a 64 KiB tmpfs filled to the brim (needs root to mount)."""
    mount = tmp_path / "full"
    mount.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mount)], capture_output=True).returncode:
        pytest.skip("mounting a small tmpfs needs root")
    try:
        fd = os.open(mount / "filler", os.O_WRONLY | os.O_CREAT)
        with contextlib.suppress(OSError):  # until the disk is full
            while True:
                os.write(fd, b"x" * 1024)
        os.close(fd)
        yield mount
    finally:
        subprocess.run(["umount", str(mount)], check=True)


def test_a_full_disk_names_the_file_being_written(full_disk: Path, capsys) -> None:
    out = full_disk / "result.json"
    assert main(["evaluate", "--scenario", "tiny", "--preset", "resco", "--controller", "fixed", "--json", str(out)]) == 2
    line = cli_error(capsys)
    assert f"no space left on the device to write {out}" in line
    assert not out.exists() and not list(full_disk.glob(".result.json.*"))  # no half-written file
