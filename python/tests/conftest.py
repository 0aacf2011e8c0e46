"""Shared fixtures of the Python module's tests (run by ctest: python/tests/CMakeLists.txt).

GRANMOVIE_BIN names the granmovie program of the same build, GRANMOVIE_SOURCE the
source tree; PYTHONPATH holds build/python. Every test writes into its own
tmp_path (pytest's, under a --basetemp that ctest makes fresh for each run).
"""
import os
import pathlib
import subprocess

import pytest

import granmovie as gm

SOURCE = pathlib.Path(os.environ.get("GRANMOVIE_SOURCE", pathlib.Path(__file__).resolve().parents[2]))
SMALL = SOURCE / "assets/scenes/tests/small_mixture.toml"
PAPER = SOURCE / "assets/scenes/paper/r0.95_T1.toml"
# The paper's gas for a moment: a fifth of a second after a tenth of warm-up.
PAPER_SHORT = ["run.warmup=0.1", "run.duration=0.2", "frames.interval=0.05", "profiles.interval=0.01"]


def granmovie_bin():
    path = os.environ.get("GRANMOVIE_BIN")
    if not path:
        pytest.skip("GRANMOVIE_BIN is not set (ctest sets it to the build's granmovie)")
    return path


def cli(*args, check=True):
    """Runs the granmovie program; returns the CompletedProcess."""
    result = subprocess.run([granmovie_bin(), *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and result.returncode != 0:
        raise AssertionError(f"granmovie {' '.join(map(str, args))} exited {result.returncode}: {result.stderr}")
    return result


@pytest.fixture(scope="session")
def small_run(tmp_path_factory):
    """`granmovie run` of the small mixture: (scene path, run file path)."""
    out = tmp_path_factory.mktemp("small_run")
    cli("run", SMALL, "-o", out, "--quiet")
    return SMALL, out / "run.h5"


@pytest.fixture(scope="session")
def paper_run(tmp_path_factory):
    """`granmovie run` of the paper's r = 0.95 gas, shortened: (overrides, run file path)."""
    out = tmp_path_factory.mktemp("paper_run")
    cli("run", PAPER, "-o", out, "--quiet", *[a for s in PAPER_SHORT for a in ("--set", s)])
    return PAPER_SHORT, out / "run.h5"
