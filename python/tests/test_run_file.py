"""gm.RunFile against h5py's reading of the same file; bad files raise, never abort."""
import os
import pathlib
import shutil

import h5py
import numpy as np
import pytest

import granmovie as gm
from conftest import SOURCE, SMALL


def test_run_file_reads_what_h5py_reads(small_run):
    _, path = small_run
    run = gm.RunFile(path)
    with h5py.File(path, "r") as f:
        stored = f.attrs["scene"]
        assert run.scene.text == (stored.decode() if isinstance(stored, bytes) else stored)
        times = f["frames/time"][:]
        assert len(run.frames) == len(run) == len(times) == 11
        assert np.array_equal(run.frame_times, times) and np.array_equal(run.frames.times, times)
        for k in (0, 5, -1, -11):
            fr = run.frames[k]
            assert fr.time == times[k]
            assert np.array_equal(fr.position, f["frames/position"][k])
            assert np.array_equal(fr.velocity, f["frames/velocity"][k])
            assert np.array_equal(fr.species, f["particles/species"][:])
            assert fr.scene is run.scene
        g = f["profiles"]
        for name in ("z", "density", "density_error", "temperature", "temperature_error", "density_blocks"):
            assert np.array_equal(getattr(run.profiles, name), g[name][:]), name
        assert run.profiles.density.shape == (2, 20)
        assert run.profiles.samples == int(g.attrs["samples"]) and run.profiles.blocks == int(g.attrs["blocks"])
        g = f["series"]
        for name in ("time", "temperature", "collisions", "pressure"):
            assert np.array_equal(getattr(run.series, name), g[name][:]), name
        assert run.series.wall_collisions is None and run.series.potential_energy is None
        stats = dict(f["stats"].attrs)
        assert set(stats) == set(run.stats)  # the counters the file stores, and no others
        for key, value in stats.items():
            assert run.stats[key] == value, key
    assert run.complete and run.particles == 330
    assert run.has("profiles/density") and not run.has("walls")
    assert [fr.time for fr in run.frames] == list(times)
    assert [fr.time for fr in run.frames[1:6:2]] == list(times[1:6:2])
    with pytest.raises(IndexError, match="11 frames"):
        run.frames[11]
    with pytest.raises(IndexError):
        run.frames[-12]


def test_run_file_scene_is_the_scene_as_run(small_run):
    scene_path, path = small_run
    assert gm.RunFile(path).scene.text == gm.Scene.load(scene_path).text
    # Its look may change (as granmovie render --set), not its physics.
    assert gm.RunFile(path, set=["render.width=64", "render.height=48"]).render(0).shape == (48, 64, 3)
    with pytest.raises(ValueError, match="only the look"):
        gm.RunFile(path, set=["collisions.restitution=0.5"])


def test_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        gm.RunFile(tmp_path / "none.h5")
    assert e.value.filename == str(tmp_path / "none.h5")


def test_damaged_files_are_os_errors(small_run, tmp_path):
    _, path = small_run
    data = path.read_bytes()
    for size in (0, 8, 512, len(data) // 3, len(data) - 4096):
        cut = tmp_path / f"cut_{size}.h5"
        cut.write_bytes(data[:size])
        with pytest.raises(OSError, match=str(cut)):
            run = gm.RunFile(cut)
            [run.frames[k] for k in range(len(run.frames))]
            run.profiles, run.series
    text = tmp_path / "scene.h5"
    shutil.copy(SMALL, text)
    with pytest.raises(OSError, match="scene.h5"):
        gm.RunFile(text)
    with pytest.raises(OSError):
        gm.RunFile(tmp_path)  # a folder


def read_everything(run):
    for k in range(len(run.frames)):
        fr = run.frames[k]
        assert fr.position.shape == (run.particles, 2)
        assert fr.species.shape == (run.particles,)
    run.profiles, run.series, run.stats, run.scene.text


def corpus(name):
    """The committed corpus of a fuzz target, and the inputs a fuzzing run found, when there is one."""
    folders = [SOURCE / "tests/fuzz/corpus" / name]
    if os.environ.get("GRANMOVIE_FUZZ_CORPUS"):
        folders.append(pathlib.Path(os.environ["GRANMOVIE_FUZZ_CORPUS"]) / name)
    files = sorted(p for folder in folders if folder.is_dir() for p in folder.iterdir() if p.is_file())
    assert files, f"no corpus for {name}"
    return files


def test_fuzz_corpus_of_run_files_never_aborts(tmp_path):
    outcomes = {}
    for path in corpus("fuzz_run_file"):
        try:
            read_everything(gm.RunFile(path))
            outcomes[path.name] = "read"
        except (OSError, ValueError) as e:
            outcomes[path.name] = type(e).__name__
    assert outcomes["minimal_3_disks.h5"] == "read"
    assert outcomes["stopped_2_disks.h5"] == "read"
    assert all(o in ("read", "OSError", "ValueError") for o in outcomes.values())


def test_fuzz_corpus_of_scenes_never_aborts():
    for path in corpus("fuzz_scene"):
        try:
            gm.Scene.load(path)
        except ValueError:
            pass
    assert gm.Scene.load(SOURCE / "tests/fuzz/corpus/fuzz_scene/paper_r0.95_T1.toml").particles == 1296


def test_fuzz_corpus_of_pngs_never_aborts():
    read = 0
    for path in corpus("fuzz_png"):
        try:
            image = gm.read_png(path)
            assert image.dtype == np.uint8 and image.ndim == 3 and image.shape[2] == 3
            read += 1
        except OSError:
            pass
    assert read >= 5
