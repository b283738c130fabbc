"""The built package carries the scenarios, the configs and the pretrained policies: `pip install .` users get them."""

import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_contains_scenarios(tmp_path: Path) -> None:
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", str(tmp_path), str(ROOT)],
        check=True,
    )
    (wheel,) = tmp_path.glob("sb3_maddpg-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "sb3_maddpg/scenarios/scenarios.yml" in names
    for scenario in ("tiny", "paper-standin"):
        assert f"sb3_maddpg/scenarios/{scenario}/net.net.xml" in names
        assert f"sb3_maddpg/scenarios/{scenario}/routes.rou.xml" in names
    assert "sb3_maddpg/version.txt" in names
    assert "sb3_maddpg/configs/maddpg.yml" in names
    # the shipped policies (sb3-maddpg evaluate --controller pretrained:maddpg)
    for scenario in ("cologne8", "paper-standin"):
        assert f"sb3_maddpg/pretrained/{scenario}/maddpg.yml" in names
        assert f"sb3_maddpg/pretrained/{scenario}/maddpg_seed0.pt" in names
    assert not any(n.startswith("envs/") for n in names), "no top-level envs package may be installed"
