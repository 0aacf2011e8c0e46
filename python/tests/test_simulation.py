"""gm.Simulation: bit for bit the frames of `granmovie run`; times, counters, the GIL."""
import re
import threading
import time

import h5py
import numpy as np
import pytest

import granmovie as gm
from conftest import PAPER, SMALL, SOURCE, cli


def stored_frame(path, k):
    """Frame k of a run file read with h5py (an independent reader): time, position, velocity."""
    with h5py.File(path, "r") as f:
        return float(f["frames/time"][k]), f["frames/position"][k], f["frames/velocity"][k]


def assert_same_bits(frame, path, k):
    t, position, velocity = stored_frame(path, k)
    assert frame.time == t
    assert frame.position.tobytes() == np.ascontiguousarray(position, dtype=np.float64).tobytes()
    assert frame.velocity.tobytes() == np.ascontiguousarray(velocity, dtype=np.float64).tobytes()


def test_frames_are_those_of_granmovie_run(small_run):
    scene_path, run_path = small_run
    sim = gm.Simulation(gm.Scene.load(scene_path))
    with h5py.File(run_path, "r") as f:
        times = f["frames/time"][:]
        species = f["particles/species"][:]
    assert len(times) == 11
    for k in (0, 1, 4, len(times) - 1):
        sim.run(until=float(times[k]))
        fr = sim.frame()
        assert_same_bits(fr, run_path, k)
        assert np.array_equal(fr.species, species)
    with h5py.File(run_path, "r") as f:
        assert sim.collisions == int(f["stats"].attrs["collisions"])


def test_paper_gas_frames_bit_for_bit(paper_run):
    overrides, run_path = paper_run
    sc = gm.Scene.load(PAPER, set=overrides)
    sim = gm.Simulation(sc)
    # The times as a user writes them (0.1 + 2 * 0.05 is 0.2 within rounding: snapped to the frame).
    sim.run(until=0.2)
    assert_same_bits(sim.frame(), run_path, 2)
    sim.run()
    assert sim.time == sc.end_time
    assert_same_bits(sim.frame(), run_path, -1)


def test_stopping_at_other_times_changes_nothing(small_run):
    scene_path, run_path = small_run
    sc = gm.Scene.load(scene_path)
    sim = gm.Simulation(sc)
    for t in np.linspace(0.001, 0.13, 17):  # pauses between frames, not at them
        sim.run(until=float(t))
        assert sim.time == pytest.approx(t, abs=1e-12)
    sim.run(until=0.15)
    assert_same_bits(sim.frame(), run_path, 5)


def test_frame_arrays(small_run):
    sc = gm.Scene.load(small_run[0])
    sim = gm.Simulation(sc)
    fr = sim.frame()
    n = sc.particles
    assert len(fr) == n == len(sim) == 330
    assert fr.position.shape == (n, 2) and fr.position.dtype == np.float64
    assert fr.velocity.shape == (n, 2) and fr.velocity.dtype == np.float64
    assert fr.species.shape == (n,) and fr.species.dtype == np.int32
    assert fr.radius.shape == (n,)
    assert np.array_equal(fr.radius, np.where(fr.species == 0, 2.5e-4, 5e-4))
    assert tuple(fr.box) == (0.02, 0.02) == tuple(sc.box)
    assert np.array_equal(fr.reservoir_z, [0.004, 0.014])
    assert fr.scene is sc
    # Views of the frame's own vectors, not copies: the same memory each time, read-only.
    assert np.shares_memory(fr.position, fr.position)
    assert not fr.position.flags.writeable
    with pytest.raises(ValueError):
        fr.position[0, 0] = 1.0
    position = fr.position
    del fr
    assert position.shape == (n, 2) and np.isfinite(position).all()  # the array keeps its frame alive
    assert ((position >= 0) & (position < 0.02)).all()


def test_time_counters_and_end(small_run):
    sc = gm.Scene.load(small_run[0])
    sim = gm.Simulation(sc)
    assert sim.time == 0 and sim.collisions == 0
    sim.run(until=0.1)
    assert sim.time == 0.1
    c = sim.collisions
    assert c > 0 and sim.stats["collisions"] == c and sim.stats["events"] > c
    with pytest.raises(ValueError, match="ends at"):
        sim.run(until=sc.end_time + 1)
    sim.run()
    assert sim.time == sc.end_time and sim.collisions > c
    assert sim.profiles.density.shape == (2, 20)
    with h5py.File(small_run[1], "r") as f:
        assert np.array_equal(sim.series.time, f["series/time"][:])
        assert np.array_equal(sim.profiles.density, f["profiles/density"][:])
    sim.run(until=0.05)  # the past: nothing to do
    assert sim.time == sc.end_time
    bare = gm.Simulation(gm.Scene.parse(re.sub(r"\[series\]\ninterval = [^\n]*\n", "", SMALL.read_text())))
    assert bare.series is None and bare.profiles is not None


def test_elastic_gas_keeps_its_energy():
    # No reservoirs, r = 1: the kinetic energy is conserved (to rounding) and equals sum m v^2 / 2 of the frame.
    text = re.sub(r"\[\[reservoir\]\]\nz = [^\n]*\ntemperature = [^\n]*\n", "", SMALL.read_text())
    assert "[[reservoir]]" not in text
    sc = gm.Scene.parse(text, set=["collisions.restitution=1"])
    sim = gm.Simulation(sc)
    e0 = sim.kinetic_energy
    sim.run(until=0.2)
    fr = sim.frame()
    assert sim.collisions > 1000
    assert sim.kinetic_energy == pytest.approx(e0, rel=1e-9)
    mass = fr.species_mass[fr.species]
    assert 0.5 * np.sum(mass * np.sum(fr.velocity**2, axis=1)) == pytest.approx(e0, rel=1e-9)


def test_python_threads_run_while_it_simulates():
    sim = gm.Simulation(gm.Scene.load(PAPER, set=["run.warmup=0", "run.duration=100"]))
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    start = time.monotonic()
    # Simulated time in slices until a second of wall time has passed, so
    # that a fast or a loaded machine both give the thread time to tick.
    until = 0.0
    while time.monotonic() - start < 1.0:
        until += 0.1
        sim.run(until=until)
    elapsed = time.monotonic() - start
    done.set()
    thread.join()
    # A thread blocked by a held GIL would not have ticked at all while run() ran.
    assert ticks > 0.2 * elapsed / 0.001


def test_state_is_guarded_while_running_in_another_thread():
    sim = gm.Simulation(gm.Scene.load(PAPER, set=["run.warmup=0", "run.duration=100"]))
    thread = threading.Thread(target=sim.run, kwargs={"until": 3.0})  # seconds of wall time
    thread.start()
    time.sleep(0.1)
    with pytest.raises(RuntimeError, match="running"):
        sim.frame()
    thread.join()
    assert sim.time == pytest.approx(3.0, abs=1e-12)  # the frame at 3 s (60 frame steps of 0.05 s)


def test_collapse_raises_collapse_error_naming_tc():
    sc = gm.Scene.load(SMALL, set=["collisions.restitution=0.3", "run.duration=5"])
    sim = gm.Simulation(sc)
    with pytest.raises(gm.CollapseError, match=r"inelastic collapse at t = .*set \[collisions\] tc") as caught:
        sim.run()
    e = caught.value
    assert isinstance(e, RuntimeError)
    assert 0 < e.time < sc.end_time and e.collisions > 0
    assert e.suggested_tc == pytest.approx(0.02 * e.initial_free_time)
    with pytest.raises(gm.CollapseError):  # it cannot go on
        sim.run()
    # With the TC model the same run completes.
    tc = gm.Scene.load(SMALL, set=["collisions.restitution=0.3", "run.duration=0.5", f"collisions.tc={e.suggested_tc}"])
    sim = gm.Simulation(tc)
    sim.run()
    assert sim.time == tc.end_time


def test_a_run_files_scene_simulates_that_run_again(small_run):
    run = gm.RunFile(small_run[1])
    sim = gm.Simulation(run.scene)
    sim.run(until=float(run.frame_times[3]))
    stored = run.frames[3]
    fr = sim.frame()
    assert fr.time == stored.time
    assert np.array_equal(fr.position, stored.position) and np.array_equal(fr.velocity, stored.velocity)


def test_walls_and_gravity_bit_for_bit(tmp_path):
    # A vibrated bed (walls, gravity): the other compiled set of rules, and the optional fields of frames and series.
    from conftest import SOURCE, cli
    scene = SOURCE / "assets/scenes/walls/brazil_nut.toml"
    overrides = ["run.warmup=0.1", "run.duration=0.2", "frames.interval=0.05", "output.movie=\"\"",
                 "output.snapshot=\"\""]
    cli("run", scene, "-o", tmp_path, "--quiet", *[a for s in overrides for a in ("--set", s)])
    run = gm.RunFile(tmp_path / "run.h5")
    sim = gm.Simulation(gm.Scene.load(scene, set=overrides))
    for k in (1, -1):
        sim.run(until=float(run.frame_times[k]))
        fr, stored = sim.frame(), run.frames[k]
        assert fr.time == stored.time
        assert np.array_equal(fr.position, stored.position) and np.array_equal(fr.velocity, stored.velocity)
        assert fr.walls == stored.walls and {w["side"] for w in fr.walls} >= {"bottom"}
    assert run.series.wall_collisions.shape == (len(run.series), 4)
    assert run.series.potential_energy.shape == (len(run.series),)
    assert np.array_equal(sim.series.wall_work, run.series.wall_work)


# Rough disks for a moment: 256 of the cooling gas's disks over 0.05 s.
ROUGH = SOURCE / "assets/scenes/rough/cooling.toml"
ROUGH_SHORT = ["species.disk.count=256", "box.width=0.01", "box.height=0.01", "run.duration=0.05",
               "frames.interval=0.01", "series.interval=0.01", "profiles.bins=4", "profiles.interval=0.002"]


def test_rough_spins_are_those_of_granmovie_run(tmp_path):
    """Frame.angular_velocity and .orientation, from a simulation and from the run file, are the
    bits `granmovie run` stored (read back with h5py); Series.rotational_temperature too."""
    cli("run", ROUGH, "-o", tmp_path, "--quiet", *[a for s in ROUGH_SHORT for a in ("--set", s)])
    path = tmp_path / "run.h5"
    with h5py.File(path, "r") as f:
        times = f["frames/time"][:]
        omega = f["frames/angular_velocity"][:]
        phi = f["frames/orientation"][:]
        rotational = f["series/rotational_temperature"][:]
    assert len(times) == 6
    sim = gm.Simulation(gm.Scene.load(ROUGH, set=ROUGH_SHORT))
    run = gm.RunFile(path)
    for k in (0, 2, len(times) - 1):
        sim.run(until=float(times[k]))
        for fr in (sim.frame(), run.frames[k]):
            assert_same_bits(fr, path, k)
            assert fr.angular_velocity.shape == fr.orientation.shape == (256,)
            assert fr.angular_velocity.tobytes() == np.ascontiguousarray(omega[k], dtype=np.float64).tobytes()
            assert fr.orientation.tobytes() == np.ascontiguousarray(phi[k], dtype=np.float64).tobytes()
            assert np.all((fr.orientation >= 0) & (fr.orientation < 2 * np.pi))
    assert run.series.rotational_temperature.shape == rotational.shape == (5, 1)  # at 0.01, ..., 0.05 s
    assert run.series.rotational_temperature.tobytes() == rotational.astype(np.float64).tobytes()
    assert sim.series.rotational_temperature.tobytes() == rotational.astype(np.float64).tobytes()
    with h5py.File(path, "r") as f:
        for name in ("rotational_temperature", "rotational_temperature_error"):
            stored = f["profiles/" + name][()]
            assert stored.shape == (1, 4)
            assert getattr(run.profiles, name).tobytes() == stored.astype(np.float64).tobytes(), name
            assert getattr(sim.profiles, name).tobytes() == stored.astype(np.float64).tobytes(), name
    # The rough gas spins up from rest or from equipartition: its rotational temperature is positive.
    assert np.all(rotational > 0)


def test_smooth_frames_have_no_spins(small_run):
    scene_path, run_path = small_run
    fr = gm.Simulation(gm.Scene.load(scene_path)).frame()
    assert fr.angular_velocity is None and fr.orientation is None
    stored = gm.RunFile(run_path)
    assert stored.frames[0].angular_velocity is None and stored.frames[0].orientation is None
    assert stored.series.rotational_temperature is None
    assert stored.profiles.rotational_temperature is None and stored.profiles.rotational_temperature_error is None
