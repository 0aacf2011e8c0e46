"""Reads a run file with h5py and checks it against docs/run-file.md."""
import sys

import h5py
import numpy as np

path = sys.argv[1]
with h5py.File(path, "r") as f:
    assert f.attrs["format"] == "granmovie-run", f.attrs["format"]
    assert int(f.attrs["format_version"]) == 1
    assert int(f.attrs["complete"]) == 1
    assert "[box]" in f.attrs["scene"]
    n = f["particles/species"].shape[0]
    s = f["species/radius"].shape[0]
    assert f["box/size"].shape == (2,)
    assert [x.decode() if isinstance(x, bytes) else x for x in f["species/name"][:]] == ["small", "large"]
    assert f["species/mass"][1] == 8.0
    species = f["particles/species"][:]
    assert f["particles/radius"].shape == (n,) and f["particles/mass"].shape == (n,)
    assert (f["particles/radius"][:] == f["species/radius"][:][species]).all()
    assert (f["particles/mass"][:] == f["species/mass"][:][species]).all()
    assert "walls" not in f and "box/gravity" not in f  # a periodic box without gravity
    frames = f["frames/time"].shape[0]
    assert f["frames/position"].shape == (frames, n, 2)
    assert f["frames/velocity"].shape == (frames, n, 2)
    pos = f["frames/position"][:]
    w, h = f["box/size"][:]
    assert (pos[..., 0] >= 0).all() and (pos[..., 0] < w).all() and (pos[..., 1] < h).all()
    b = f["profiles/z"].shape[0]
    for name in ("density", "temperature", "density_error", "temperature_error"):
        assert f["profiles/" + name].shape == (s, b), name
    assert np.allclose(f["profiles/density"][:].mean(axis=1), 1.0)
    assert f["profiles/density_blocks"].shape == (f["profiles"].attrs["blocks"], s, b)
    m = f["series/time"].shape[0]
    assert f["series/temperature"].shape == (m, s)
    assert f["series/collisions"].dtype == np.int64
    assert f["series/pressure"].shape == (m,)
    for name in ("wall_collisions", "wall_work", "potential_energy"):
        assert name not in f["series"], name
    for key in ("collisions", "events", "cell_crossings", "reservoir_crossings", "overlaps", "wall_seconds"):
        assert key in f["stats"].attrs, key
print("layout ok:", path)
