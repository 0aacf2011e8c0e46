"""Reads a granmovie run file (HDF5, written by `granmovie run`) with h5py.

    import runfile
    run = runfile.load("out/r0.95/run.h5")
    run.species.name, run.species.radius, run.species.mass
    run.profiles.density[k], run.profiles.density_error[k]   # species k, per bin
    run.series.time, run.stats["collisions"], run.scene["collisions"]
    for position in run.positions(): ...                      # one frame at a time

The layout is described in docs/run-file.md. Everything but the frames is read
when the file is loaded (a few hundred kB for the paper's runs); positions and
velocities, which can be large, are read frame by frame when asked for.
Used by tools/paper/claims.py, tools/paper/plot_profiles.py and
tools/bench/tradeoffs; scripts elsewhere add this folder to sys.path.
"""
import tomllib
from dataclasses import dataclass
from typing import Optional

import h5py
import numpy as np

FORMAT = "granmovie-run"
FORMAT_VERSION = 1


class RunFileError(Exception):
    """A file that is missing or is not a granmovie run file of a known version."""


@dataclass
class Species:
    name: list            # [S] str
    radius: np.ndarray    # [S] m
    mass: np.ndarray      # [S] mass units (the lightest species' mass is 1 by default)

    def __len__(self):
        return len(self.name)


@dataclass
class Profiles:
    z: np.ndarray                   # [B] bin centres (m)
    density: np.ndarray             # [S, B] <n_k(bin)> / N_k * B (1 = uniform)
    density_error: np.ndarray       # [S, B] standard errors from block averaging
    temperature: np.ndarray         # [S, B] <m_k |v|^2 / 2> in the bin
    temperature_error: np.ndarray   # [S, B]
    density_blocks: Optional[np.ndarray]  # [K, S, B] the density of each block
    samples: int
    blocks: int


@dataclass
class Series:
    time: np.ndarray          # [M] s
    temperature: np.ndarray   # [M, S] at the sample time
    collisions: np.ndarray    # [M] int64, cumulative
    pressure: np.ndarray      # [M] over the interval ending at the sample time


@dataclass
class Run:
    path: str
    complete: bool            # False: a stopped or collapsed run (run.h5.partial)
    format_version: int
    program_version: str
    scene_text: str           # the scene as run, --set overrides applied (TOML)
    scene: dict               # the same, parsed
    box: np.ndarray           # [2] width, height (m)
    species: Species
    particle_species: np.ndarray  # [N] int32, index into the species arrays
    reservoir_z: np.ndarray       # [R] m
    reservoir_temperature: np.ndarray  # [R]
    profiles: Optional[Profiles]  # None without [profiles]
    series: Optional[Series]      # None without [series]
    stats: dict               # the engine's counters (int) and wall_seconds (float)
    frame_times: np.ndarray   # [F] s; empty without [frames]

    @property
    def a_large(self):
        """The largest radius: the length unit of the paper's axes, Z = z / a_L."""
        return float(self.species.radius.max())

    @property
    def counts(self):
        """Particles per species."""
        return np.bincount(self.particle_species, minlength=len(self.species))

    @property
    def cold_temperature(self):
        """T1, the lowest reservoir temperature (1 without reservoirs): tau = T / T1."""
        return float(self.reservoir_temperature.min()) if len(self.reservoir_temperature) else 1.0

    @property
    def Z(self):
        """Bin centres in the paper's unit, z / a_L."""
        return self.profiles.z / self.a_large

    @property
    def tau(self):
        """Profile temperatures over T1, [S, B]."""
        return self.profiles.temperature / self.cold_temperature

    def positions(self):
        """The stored positions, [N, 2] (m) per frame, read one frame at a time."""
        with h5py.File(self.path, "r") as f:
            for k in range(len(self.frame_times)):
                yield f["frames/position"][k]

    def frame(self, k):
        """(time, position [N, 2], velocity [N, 2]) of stored frame k."""
        with h5py.File(self.path, "r") as f:
            return float(self.frame_times[k]), f["frames/position"][k], f["frames/velocity"][k]


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def load(path):
    """Reads the run file at `path` (run.h5, or run.h5.partial of a stopped run)."""
    try:
        f = h5py.File(path, "r")
    except FileNotFoundError:
        raise RunFileError(f"{path}: no such file") from None
    except OSError as e:
        raise RunFileError(f"{path}: not an HDF5 file ({e})") from None
    with f:
        if _text(f.attrs.get("format", "")) != FORMAT:
            raise RunFileError(f'{path}: not a granmovie run file (no format = "{FORMAT}")')
        version = int(f.attrs["format_version"])
        if version != FORMAT_VERSION:
            raise RunFileError(f"{path}: format_version {version} is not supported (expected {FORMAT_VERSION})")
        scene_text = _text(f.attrs["scene"])
        profiles = None
        if "profiles" in f:
            g = f["profiles"]
            profiles = Profiles(
                z=g["z"][:], density=g["density"][:], density_error=g["density_error"][:],
                temperature=g["temperature"][:], temperature_error=g["temperature_error"][:],
                density_blocks=g["density_blocks"][:] if "density_blocks" in g else None,
                samples=int(g.attrs["samples"]), blocks=int(g.attrs["blocks"]))
        series = None
        if "series" in f:
            g = f["series"]
            series = Series(time=g["time"][:], temperature=g["temperature"][:], collisions=g["collisions"][:],
                            pressure=g["pressure"][:])
        stats = {}
        if "stats" in f:
            stats = {k: (float(v) if k == "wall_seconds" else int(v)) for k, v in f["stats"].attrs.items()}
        return Run(
            path=str(path),
            complete=int(f.attrs["complete"]) == 1,
            format_version=version,
            program_version=_text(f.attrs["program_version"]),
            scene_text=scene_text,
            scene=tomllib.loads(scene_text),
            box=f["box/size"][:],
            species=Species(name=[_text(n) for n in f["species/name"][:]], radius=f["species/radius"][:],
                            mass=f["species/mass"][:]),
            particle_species=f["particles/species"][:],
            reservoir_z=f["reservoirs/z"][:],
            reservoir_temperature=f["reservoirs/temperature"][:],
            profiles=profiles,
            series=series,
            stats=stats,
            frame_times=f["frames/time"][:] if "frames/time" in f else np.zeros(0),
        )
