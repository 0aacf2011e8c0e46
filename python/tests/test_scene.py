"""gm.Scene: loading, overrides and the messages of bad scenes; the package's names."""
import re
import subprocess

import numpy as np
import pytest

import granmovie as gm
from conftest import PAPER, SMALL, cli


def test_load_with_overrides():
    sc = gm.Scene.load(PAPER, set=["collisions.restitution=0.9"])
    assert sc.restitution == 0.9 and "restitution = 0.9" in sc.text
    assert sc.particles == 1296 and tuple(sc.box) == (0.04, 0.04)
    assert [s["name"] for s in sc.species] == ["small", "large"]
    assert [s["count"] for s in sc.species] == [1176, 120]
    assert sc.species[1]["mass"] == pytest.approx(8 * sc.species[0]["mass"])  # mass_exponent = 3, a_L = 2 a_S
    assert sc.title == "r = 0.95, T2/T1 = 1" and sc.source == str(PAPER)
    assert sc.warmup == 2.0 and sc.duration == 6.25 and sc.end_time == 8.25 and sc.frame_interval == 0.05
    assert len(sc.frame_times) == 126 and sc.frame_times[0] == 2.0 and sc.frame_times[-1] == 8.25
    assert "r0.95_T1.toml" in repr(sc)


def test_quality_presets_as_the_command_line():
    draft = gm.Scene.load(PAPER, quality="draft")
    assert draft.duration == pytest.approx(6.25 / 16) and draft.warmup == 1.0 and draft.frame_interval == 0.1
    with pytest.raises(ValueError, match="quality"):
        gm.Scene.load(PAPER, quality="best")


def test_parse_and_with_set():
    sc = gm.Scene.parse(SMALL.read_text(), source="mine")
    assert sc.particles == 330 and sc.source == "mine" and sc.frame_interval == 0.02
    more = sc.with_set(["species.large.count=10"])
    assert more.particles == 310 and sc.particles == 330
    loaded = gm.Scene.load(SMALL).with_set(["run.duration=1"])
    assert loaded.duration == 1 and loaded.source == str(SMALL)


def test_text_is_what_a_run_file_stores(small_run):
    assert gm.Scene.load(small_run[0]).text == gm.RunFile(small_run[1]).scene.text


def test_bad_key_names_file_line_and_key(tmp_path):
    path = tmp_path / "bad.toml"
    text = SMALL.read_text().replace("restitution = 0.95", "restitusion = 0.95")
    path.write_text(text)
    line = text.splitlines().index("restitusion = 0.95") + 1
    with pytest.raises(ValueError) as e:
        gm.Scene.load(path)
    message = str(e.value)
    assert message.startswith(f"{path}:{line}: collisions.restitusion: unknown key")
    # The same words as granmovie run's.
    result = cli("run", path, "-o", tmp_path / "out", check=False)
    assert result.returncode == 2 and message in result.stderr


def test_bad_values_and_overrides_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="collisions.restitution"):
        gm.Scene.load(SMALL, set=["collisions.restitution=2"])
    with pytest.raises(ValueError, match="nosuch"):
        gm.Scene.load(SMALL, set=["nosuch.key=1"])
    bad = tmp_path / "broken.toml"
    bad.write_text("[box\nwidth = 1\n")
    with pytest.raises(ValueError, match="broken.toml"):
        gm.Scene.load(bad)
    with pytest.raises(ValueError):  # an initial state that cannot be placed
        gm.Simulation(gm.Scene.load(SMALL, set=["species.small.count=100000"]))


def test_missing_scene_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        gm.Scene.load(tmp_path / "none.toml")
    assert e.value.filename == str(tmp_path / "none.toml") and "none.toml" in str(e.value)


def test_version_is_the_programs():
    assert re.fullmatch(r"\d+\.\d+\.\d+", gm.__version__)
    assert cli("--version").stdout.strip() == f"granmovie {gm.__version__}"
