"""Pictures: gm.render against granmovie render's PNGs, PNG files, comparisons, movies, _repr_png_."""
import re

import numpy as np
import pytest

import granmovie as gm
from conftest import PAPER, cli


def test_render_equals_granmovie_render(small_run, tmp_path):
    _, path = small_run
    run = gm.RunFile(path)
    for k in (0, 7):
        cli("render", path, "--frame", k, "-o", tmp_path / f"cli_{k}.png")
        expected = gm.read_png(tmp_path / f"cli_{k}.png")
        image = gm.render(run.frames[k])
        assert image.dtype == np.uint8 and image.shape == expected.shape and image.shape[2] == 3
        assert np.array_equal(image, expected)
        assert np.array_equal(run.render(k), expected)
    # A look override, both ways.
    cli("render", path, "--frame", 3, "-o", tmp_path / "speed.png", "--set", 'render.color_by="speed"',
        "--set", "render.width=300", "--set", "render.height=300")
    speed = gm.read_png(tmp_path / "speed.png")
    assert speed.shape[0] == 300  # the colour bar beside the box widens the page
    assert np.array_equal(run.render(3, set=['render.color_by="speed"', "render.width=300", "render.height=300"]), speed)


def test_simulated_frame_draws_as_the_runs_snapshot(paper_run):
    # granmovie run wrote snapshot.png of its last frame; the same frame simulated here draws the same pixels.
    overrides, path = paper_run
    sim = gm.Simulation(gm.Scene.load(PAPER, set=overrides))
    sim.run()
    snapshot = gm.read_png(path.parent / "snapshot.png")
    assert snapshot.shape == (1024, 1024, 3)
    assert np.array_equal(gm.render(sim.frame()), snapshot)


def test_render_needs_a_scene_and_look_overrides_only(small_run):
    sc, run = gm.Scene.load(small_run[0]), gm.RunFile(small_run[1])
    bare = gm.Frame(0.0, (0.02, 0.02), np.array([[0.01, 0.01]]), np.array([0], dtype=np.int32), np.array([1e-3]))
    with pytest.raises(ValueError, match="no scene"):
        gm.render(bare)
    assert gm.render(bare, sc).shape == gm.render(run.frames[0]).shape
    small = gm.render(run.frames[0], set=["render.width=64", "render.height=64"])
    assert small.shape == (64, 64, 3)
    with pytest.raises(ValueError, match="only the look"):
        gm.render(run.frames[0], set=["collisions.restitution=0.5"])
    with pytest.raises(ValueError, match="render.width"):
        gm.render(run.frames[0], set=["render.width=-3"])


def test_frame_from_arrays_draws_as_the_stored_one(small_run):
    run = gm.RunFile(small_run[1])
    fr = run.frames[4]
    copy = gm.Frame(fr.time, fr.box, np.array(fr.position), np.array(fr.species), np.array(fr.species_radius),
                    velocity=np.array(fr.velocity), species_mass=np.array(fr.species_mass),
                    reservoir_z=np.array(fr.reservoir_z), scene=run.scene)
    assert np.array_equal(gm.render(copy), gm.render(fr))
    moved = np.array(fr.position)
    moved[:, 0] = (moved[:, 0] + 0.005) % fr.box[0]
    shifted = gm.Frame(fr.time, fr.box, moved, fr.species, fr.species_radius, scene=run.scene)
    assert gm.compare_images(gm.render(fr), gm.render(shifted)).bad_pixels > 1000
    with pytest.raises(ValueError, match="species"):
        gm.Frame(0.0, (1, 1), np.zeros((2, 2)), np.array([0, 3], dtype=np.int32), np.array([0.1]))
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        gm.Frame(0.0, (1, 1), np.zeros(4), np.array([0, 0], dtype=np.int32), np.array([0.1]))


def test_png_round_trip_and_errors(tmp_path):
    rng = np.random.default_rng(7)
    image = rng.integers(0, 256, size=(37, 53, 3), dtype=np.uint8)
    gm.write_png(image, tmp_path / "x.png")
    assert np.array_equal(gm.read_png(tmp_path / "x.png"), image)
    rgba = np.dstack([image, np.full((37, 53), 255, np.uint8)])
    gm.write_png(rgba, tmp_path / "rgba.png")
    assert np.array_equal(gm.read_png(tmp_path / "rgba.png"), image)
    with pytest.raises(FileNotFoundError):
        gm.read_png(tmp_path / "none.png")
    (tmp_path / "bad.png").write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    with pytest.raises(OSError, match="bad.png"):
        gm.read_png(tmp_path / "bad.png")
    with pytest.raises(OSError):
        gm.write_png(image, tmp_path / "no" / "such" / "folder.png")
    with pytest.raises(ValueError, match="uint8"):
        gm.write_png(image.astype(np.float32), tmp_path / "f.png")


def test_compare_images_counts_as_granmovie_compare(tmp_path):
    a = np.full((20, 30, 3), 100, np.uint8)
    b = a.copy()
    b[3, 4] = [140, 100, 100]   # one channel 40 levels off: bad at threshold 32
    b[5, 6] = [110, 100, 100]   # 10 off: not bad
    c = gm.compare_images(a, b)
    assert c.bad_pixels == 1 and c.max_difference == 40 and c.same_size
    assert c.rms == pytest.approx(np.sqrt((40**2 + 10**2) / a.size))
    assert c["rms"] == c.rms and c.as_dict()["bad_pixels"] == 1
    assert gm.compare_images(a, b, threshold=5).bad_pixels == 2
    assert gm.compare_images(a, a).bad_pixels == 0
    assert not gm.compare_images(a, a[:10]).same_size
    gm.write_png(a, tmp_path / "a.png")
    gm.write_png(b, tmp_path / "b.png")
    result = cli("compare", tmp_path / "a.png", tmp_path / "b.png", check=False)
    assert result.returncode == 1
    rms, worst, bad = re.match(r"rms ([\d.]+) levels, max difference (\d+) levels, (\d+) pixels off", result.stdout).groups()
    assert float(rms) == pytest.approx(c.rms, abs=5e-5) and int(worst) == c.max_difference and int(bad) == c.bad_pixels
    diff = gm.difference_image(a, b)
    assert diff.shape == a.shape and tuple(diff[3, 4]) != tuple(diff[0, 0])


def test_movie_frame_by_frame(small_run, tmp_path):
    sc = gm.Scene.load(small_run[0])
    sim = gm.Simulation(sc)
    with gm.Movie(tmp_path / "x.mp4", sc) as movie:
        for t in sc.frame_times[:5]:
            sim.run(until=float(t))
            movie.add(sim.frame())
        assert movie.frames == 5
        w, h = movie.size
        movie.add(np.zeros((h, w, 3), np.uint8))
        with pytest.raises(ValueError, match="px"):
            movie.add(np.zeros((h + 2, w, 3), np.uint8))
    assert (tmp_path / "x.mp4").stat().st_size > 1000
    assert not list(tmp_path.glob("*.partial*"))
    # Stopped by an exception: kept under its partial name, as a stopped run's movie.
    with pytest.raises(KeyError):
        with gm.Movie(tmp_path / "y.mp4", sc) as movie:
            movie.add(sim.frame())
            raise KeyError("stop")
    assert not (tmp_path / "y.mp4").exists() and list(tmp_path.glob("y*.partial*"))
    with pytest.raises(OSError):
        gm.Movie(tmp_path / "none" / "z.mp4", sc)


def test_pictures_for_jupyter(small_run):
    run = gm.RunFile(small_run[1])
    png = run.frames[2]._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    image = gm.render(run.frames[2])
    assert isinstance(image, gm.Image) and isinstance(image, np.ndarray)
    assert image._repr_png_() == gm.png_bytes(image) == png
    assert run._repr_png_() == gm.png_bytes(run.render(-1))
    bare = gm.Frame(0.0, (1, 1), np.zeros((0, 2)), np.zeros(0, np.int32), np.array([0.1]))
    assert bare._repr_png_() is None  # no scene, no look


def test_render_from_other_threads(small_run):
    # One renderer for the process, one thread drawing at a time: the same pixels from any thread.
    import threading
    fr = gm.RunFile(small_run[1]).frames[3]
    expected = gm.render(fr)
    images = {}
    threads = [threading.Thread(target=lambda i=i: images.__setitem__(i, gm.render(fr))) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(images) == 3 and all(np.array_equal(image, expected) for image in images.values())
