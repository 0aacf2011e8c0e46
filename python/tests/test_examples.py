"""examples/python/: the scripts run headless (matplotlib's Agg), and what they measure holds."""
import os
import runpy
import subprocess
import sys

import numpy as np

from conftest import SOURCE

EXAMPLES = SOURCE / "examples/python"


def run_script(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                            env=env, timeout=300)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_haff_cooling(tmp_path, monkeypatch):
    # In this process (runpy), as `python3 haff_cooling.py -o DIR ...` runs it, to read what main() measured.
    monkeypatch.setattr(sys, "argv", ["haff_cooling.py", "-o", str(tmp_path)])
    worst, spread = runpy.run_path(str(EXAMPLES / "haff_cooling.py"), run_name="example")["main"]()
    assert (tmp_path / "frames.png").stat().st_size > 0 and (tmp_path / "haff.png").stat().st_size > 0
    # Haff's law holds while the gas stays homogeneous (r = 0.98, ten t0): the fit within a few per cent at
    # every sample (measured: 2.5 %), and the collisions add up as its ln(1 + t/t0) (measured: within 1 %).
    assert worst < 0.04
    assert spread < 0.04


def test_profile_against_the_run_file(small_run, tmp_path, monkeypatch):
    _, path = small_run
    out = run_script("profile_vs_run_file.py", path, "-o", tmp_path / "density.png")
    assert "wrote" in out and (tmp_path / "density.png").stat().st_size > 0
    monkeypatch.setattr(sys, "argv", ["profile_vs_run_file.py", str(path), "-o", str(tmp_path / "again.png")])
    from_frames, from_run = runpy.run_path(str(EXAMPLES / "profile_vs_run_file.py"), run_name="example")["main"]()
    # Every disk of every frame is in one bin: the mean over bins is 1 exactly, as the run's (to rounding).
    assert np.allclose(from_frames.mean(axis=1), 1.0, rtol=1e-12)
    assert np.allclose(from_run.mean(axis=1), 1.0, rtol=1e-9)
    # 11 frames of 300 small disks over 20 bins: about 165 a bin, a noise near 8 %; the two estimates agree to it.
    assert np.mean(np.abs(from_frames[0] - from_run[0])) < 0.15
