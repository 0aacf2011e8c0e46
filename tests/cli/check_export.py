#!/usr/bin/python3
"""Checks files written by `granmovie export` against the run file they came from.

    check_export.py RUN.h5 OUT.gsd|OUT.xyz [--frames K L] [--every N]

GSD files are read with gsd.hoomd (Debian's python3-gsd), the reader HOOMD-blue's
users have; extended XYZ files with the small parser below, which follows the
format as OVITO reads it (a count line, a line of key=value pairs with quoted
values, then one line per particle, columns as Properties declares). Every
exported frame is compared with the run file's (read with h5py): box, step,
time, species names, type ids, diameters, masses, positions and velocities, to
float32 rounding (GSD) or to the 9 digits written (XYZ). Exit 0 when all agree,
1 with the first difference. Lengths in both files are millimetres.
"""
import argparse
import shlex
import sys

import h5py
import numpy as np

MM = 1000.0  # millimetres per metre (granmovie/io/trajectory_writer.hpp)


def fail(message):
    sys.exit(f"check_export: {message}")


def close(name, got, want, rtol, atol):
    got, want = np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64)
    if got.shape != want.shape:
        fail(f"{name}: shape {got.shape}, expected {want.shape}")
    if not np.allclose(got, want, rtol=rtol, atol=atol):
        worst = np.max(np.abs(got - want))
        fail(f"{name}: differs by up to {worst:g} (rtol {rtol:g}, atol {atol:g})")


def load_run(path):
    with h5py.File(path, "r") as f:
        return {
            "box": f["box/size"][()],
            "names": [n.decode() if isinstance(n, bytes) else str(n) for n in f["species/name"][()]],
            "radius": f["species/radius"][()],
            "mass": f["species/mass"][()],
            "species": f["particles/species"][()],
            # Each disk's own (drawn, with a radius spread; else its species').
            "disk_radius": f["particles/radius"][()],
            "disk_mass": f["particles/mass"][()],
            "time": f["frames/time"][()],
            "position": f["frames/position"][()],
            "velocity": f["frames/velocity"][()],
        }


def check_gsd(run, path, frames):
    import gsd.hoomd

    with gsd.hoomd.open(path, "rb") as trajectory:
        if len(trajectory) != len(frames):
            fail(f"{path}: {len(trajectory)} frames, expected {len(frames)}")
        w, h = run["box"] * MM
        span = max(w, h)
        # float32 keeps 24 bits: half a unit in the last place of the largest value.
        f32 = np.finfo(np.float32).eps
        for j, k in enumerate(frames):
            s = trajectory[j]
            where = f"{path} frame {j} (run frame {k})"
            if s.configuration.step != k:
                fail(f"{where}: step {s.configuration.step}")
            if s.configuration.dimensions != 2:
                fail(f"{where}: dimensions {s.configuration.dimensions}")
            close(f"{where}: box", s.configuration.box, [w, h, 0, 0, 0, 0], f32, 0)
            if list(s.particles.types) != run["names"]:
                fail(f"{where}: types {s.particles.types}, expected {run['names']}")
            if s.particles.N != len(run["species"]) or s.particles.typeid.dtype != np.uint32:
                fail(f"{where}: N {s.particles.N}, typeid {s.particles.typeid.dtype}")
            if not np.array_equal(s.particles.typeid, run["species"]):
                fail(f"{where}: typeid differs from /particles/species")
            close(f"{where}: diameter", s.particles.diameter, 2 * run["disk_radius"] * MM, f32, 0)
            close(f"{where}: mass", s.particles.mass, run["disk_mass"], f32, 0)
            p = run["position"][k]
            want = np.column_stack([(p[:, 0] - run["box"][0] / 2) * MM, (p[:, 1] - run["box"][1] / 2) * MM,
                                    np.zeros(len(p))])
            close(f"{where}: position", s.particles.position, want, 0, span * f32)
            if np.any(np.abs(s.particles.position[:, :2]) > np.array([w, h]) / 2):
                fail(f"{where}: a position outside HOOMD's box [-L/2, L/2]")
            v = run["velocity"][k] * MM
            vmax = np.max(np.abs(v)) if v.size else 0
            close(f"{where}: velocity", s.particles.velocity, np.column_stack([v, np.zeros(len(v))]), 0, vmax * f32)
            if s.log.get("time") is None or float(s.log["time"][0]) != run["time"][k]:
                fail(f"{where}: log/time {s.log.get('time')}, expected {run['time'][k]!r}")


def parse_xyz(path):
    """Frames of an extended XYZ file: (info dict, {property: array}) each."""
    frames = []
    with open(path) as f:
        lines = f.read().split("\n")
    at = 0
    while at < len(lines) and lines[at].strip():
        n = int(lines[at])
        info = {}
        for item in shlex.split(lines[at + 1]):
            key, _, value = item.partition("=")
            info[key] = value
        columns, kinds, at_col = [], [], 0
        spec = info["Properties"].split(":")
        for name, kind, count in zip(spec[0::3], spec[1::3], spec[2::3]):
            columns.append((name, at_col, int(count)))
            kinds.append(kind)
            at_col += int(count)
        rows = [lines[at + 2 + i].split() for i in range(n)]
        if any(len(r) != at_col for r in rows):
            fail(f"{path}: a particle line without {at_col} columns near line {at + 3}")
        props = {}
        for (name, first, count), kind in zip(columns, kinds):
            cells = [r[first:first + count] for r in rows]
            props[name] = np.array(cells, dtype=str if kind == "S" else float).reshape(n, count)
        frames.append((info, props))
        at += 2 + n
    return frames


def check_xyz(run, path, frames):
    parsed = parse_xyz(path)
    if len(parsed) != len(frames):
        fail(f"{path}: {len(parsed)} frames, expected {len(frames)}")
    w, h = run["box"] * MM
    digits = 1e-8  # 9 significant digits written
    for j, k in enumerate(frames):
        info, props = parsed[j]
        where = f"{path} frame {j} (run frame {k})"
        lattice = np.array(info["Lattice"].split(), dtype=float).reshape(3, 3)
        close(f"{where}: Lattice", lattice[:2], [[w, 0, 0], [0, h, 0]], digits, 0)
        if not lattice[2, 2] > 0 or np.any(lattice[2, :2] != 0):
            fail(f"{where}: third lattice vector {lattice[2]}")
        if info.get("pbc") != "T T F":
            fail(f"{where}: pbc {info.get('pbc')!r}")
        if int(info["Step"]) != k or float(info["Time"]) != run["time"][k]:
            fail(f"{where}: Step {info['Step']}, Time {info['Time']}, expected {k}, {run['time'][k]!r}")
        for needed in ("species", "pos", "velo", "radius", "mass"):
            if needed not in props:
                fail(f"{where}: no {needed} column")
        names = [run["names"][s] for s in run["species"]]
        if list(props["species"][:, 0]) != names:
            fail(f"{where}: species column differs from the run's names")
        p = run["position"][k] * MM
        close(f"{where}: pos", props["pos"], np.column_stack([p, np.zeros(len(p))]), digits, 0)
        v = run["velocity"][k] * MM
        close(f"{where}: velo", props["velo"], np.column_stack([v, np.zeros(len(v))]), digits, 0)
        close(f"{where}: radius", props["radius"][:, 0], run["disk_radius"] * MM, digits, 0)
        close(f"{where}: mass", props["mass"][:, 0], run["disk_mass"], digits, 0)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("run")
    parser.add_argument("output")
    parser.add_argument("--frames", nargs=2, type=int, metavar=("K", "L"))
    parser.add_argument("--every", type=int, default=1)
    a = parser.parse_args()
    run = load_run(a.run)
    first, end = a.frames if a.frames else (0, len(run["time"]))
    frames = list(range(first, min(end, len(run["time"])), a.every))
    if a.output.endswith(".gsd"):
        check_gsd(run, a.output, frames)
    else:
        check_xyz(run, a.output, frames)
    print(f"check_export: {a.output}: {len(frames)} frames agree with {a.run}")


if __name__ == "__main__":
    main()
