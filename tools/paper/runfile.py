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
The compiled module `granmovie` (docs/python.md) reads run files too; these
scripts keep to h5py because they must run where it is not built (a build
without pybind11) and where `granmovie profiles` runs them from an installed
tree with any python3.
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
    # Rough disks (None otherwise): <I w^2> in the bin, [S, B], and its block error.
    rotational_temperature: Optional[np.ndarray] = None
    rotational_temperature_error: Optional[np.ndarray] = None


@dataclass
class Series:
    time: np.ndarray          # [M] s
    temperature: np.ndarray   # [M, S] at the sample time
    collisions: np.ndarray    # [M] int64, cumulative
    pressure: np.ndarray      # [M] over the interval ending at the sample time
    # With walls (None otherwise, and in files written before them): [M, 4] in
    # the order bottom, top, left, right, cumulative since t = 0.
    wall_collisions: Optional[np.ndarray] = None  # int64
    wall_work: Optional[np.ndarray] = None        # change of the disks' kinetic energy at each wall
    potential_energy: Optional[np.ndarray] = None  # [M] with gravity
    rotational_temperature: Optional[np.ndarray] = None  # [M, S] <I w^2> with rough disks


@dataclass
class Walls:
    """The walls' parameters, [4] each in the order bottom, top, left, right."""
    present: np.ndarray       # bool
    restitution: np.ndarray
    amplitude: np.ndarray     # m
    frequency: np.ndarray     # Hz
    phase: np.ndarray         # rad
    temperature: np.ndarray   # 0 where the wall is not thermal

    def offset(self, t):
        """How far (m) each wall's surface is inside its box edge at simulated time t."""
        moving = (self.amplitude > 0) & (self.frequency > 0)
        return np.where(moving, self.amplitude * (1 + np.sin(2 * np.pi * self.frequency * t + self.phase)), 0.0)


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
    particle_radius: np.ndarray   # [N] m (from the species in files written before it was stored)
    particle_mass: np.ndarray     # [N] mass units
    walls: Optional[Walls]        # None without walls
    gravity: np.ndarray           # [2] (gx, gz) m/s^2; zeros without gravity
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

    def spins(self, k):
        """Rough disks: (angular velocity [N] rad/s, orientation [N] rad) of stored frame k;
        None for smooth disks."""
        with h5py.File(self.path, "r") as f:
            if "frames/angular_velocity" not in f:
                return None
            return f["frames/angular_velocity"][k], f["frames/orientation"][k]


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
                samples=int(g.attrs["samples"]), blocks=int(g.attrs["blocks"]),
                **{name: g[name][:] for name in ("rotational_temperature", "rotational_temperature_error") if name in g})
        series = None
        if "series" in f:
            g = f["series"]
            optional = {name: g[name][:] for name in ("wall_collisions", "wall_work", "potential_energy", "rotational_temperature")
                        if name in g}
            series = Series(time=g["time"][:], temperature=g["temperature"][:], collisions=g["collisions"][:],
                            pressure=g["pressure"][:], **optional)
        walls = None
        if "walls" in f:
            g = f["walls"]
            walls = Walls(present=g["present"][:] != 0, restitution=g["restitution"][:], amplitude=g["amplitude"][:],
                          frequency=g["frequency"][:], phase=g["phase"][:], temperature=g["temperature"][:])
        particle_species = f["particles/species"][:]
        species_radius, species_mass = f["species/radius"][:], f["species/mass"][:]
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
            species=Species(name=[_text(n) for n in f["species/name"][:]], radius=species_radius, mass=species_mass),
            particle_species=particle_species,
            particle_radius=f["particles/radius"][:] if "particles/radius" in f else species_radius[particle_species],
            particle_mass=f["particles/mass"][:] if "particles/mass" in f else species_mass[particle_species],
            walls=walls,
            gravity=f["box/gravity"][:] if "box/gravity" in f else np.zeros(2),
            reservoir_z=f["reservoirs/z"][:],
            reservoir_temperature=f["reservoirs/temperature"][:],
            profiles=profiles,
            series=series,
            stats=stats,
            frame_times=f["frames/time"][:] if "frames/time" in f else np.zeros(0),
        )


# --- ensembles of seeds ----------------------------------------------------------

def fold(profiles):
    """The profiles folded onto one half of the box and repeated: bins b and
    b + B/2 merged (densities averaged, temperatures weighted by density), as
    the symmetry Z -> Z + L/2 allows when the two gaps between the lines are
    equivalent (two lines half a box apart at equal temperatures). Averaging
    the two gaps doubles the statistics and takes out the slow exchange of
    disks between them."""
    def halves(y):
        h = y.shape[-1] // 2
        return y[..., :h], y[..., h:2 * h]
    d1, d2 = halves(profiles.density)
    t1, t2 = halves(profiles.temperature)
    density = 0.5 * (d1 + d2)
    weight = np.maximum(d1 + d2, 1e-300)
    temperature = (d1 * t1 + d2 * t2) / weight
    twice = lambda y: np.concatenate([y, y], axis=-1)  # noqa: E731
    nan = np.full_like(profiles.density, np.nan)
    return Profiles(z=profiles.z, density=twice(density), density_error=nan, temperature=twice(temperature),
                    temperature_error=nan, density_blocks=None, samples=profiles.samples, blocks=profiles.blocks)


@dataclass
class Ensemble(Run):
    """Runs of one scene with different seeds, seen as one run: its profiles
    are the mean over the seeds, with the seed-to-seed standard error
    (std with ddof 1 / sqrt(K)); its frames are every seed's."""
    members: tuple = ()
    folded: bool = False

    @property
    def seeds(self):
        return len(self.members)

    def positions(self):
        for run in self.members:
            yield from run.positions()


def ensemble(runs, fold_gaps=False):
    """The Ensemble of runs (at least one) of the same scene but for the seed;
    fold_gaps: fold each seed's profiles first (see fold)."""
    runs = list(runs)
    profiles = [fold(r.profiles) if fold_gaps else r.profiles for r in runs]
    k = len(runs)

    def mean_and_error(values):
        values = np.array(values)
        error = values.std(axis=0, ddof=1) / np.sqrt(k) if k > 1 else np.full(values.shape[1:], np.nan)
        return values.mean(axis=0), error
    density, density_error = mean_and_error([p.density for p in profiles])
    temperature, temperature_error = mean_and_error([p.temperature for p in profiles])
    first = runs[0]
    combined = Profiles(z=first.profiles.z, density=density, density_error=density_error, temperature=temperature,
                        temperature_error=temperature_error, density_blocks=None,
                        samples=sum(p.samples for p in profiles), blocks=k)
    stats = {key: sum(r.stats.get(key, 0) for r in runs) for key in first.stats}
    return Ensemble(path=first.path, complete=all(r.complete for r in runs), format_version=first.format_version,
                    program_version=first.program_version, scene_text=first.scene_text, scene=first.scene,
                    box=first.box, species=first.species, particle_species=first.particle_species,
                    particle_radius=first.particle_radius, particle_mass=first.particle_mass, walls=first.walls,
                    gravity=first.gravity, reservoir_z=first.reservoir_z, reservoir_temperature=first.reservoir_temperature,
                    profiles=combined, series=first.series, stats=stats,
                    frame_times=np.concatenate([r.frame_times for r in runs]),
                    members=tuple(runs), folded=fold_gaps)


def gaps_equivalent(run):
    """True when the box's two gaps between its lines are images of each other
    under Z -> Z + L/2: two lines half a box apart, at one temperature."""
    z, t = run.reservoir_z, run.reservoir_temperature
    if len(z) != 2 or t[0] != t[1] or run.profiles is None or len(run.profiles.z) % 2:
        return False
    return bool(np.isclose(abs(z[1] - z[0]), 0.5 * run.box[1], rtol=1e-12, atol=0))


@dataclass
class Sweep:
    path: str
    points: list      # [P] the point's overrides ("key=value" words)
    seeds: np.ndarray  # [P, K]
    complete: bool


def load_sweep(folder):
    """DIR/sweep.h5 of `granmovie sweep`, and the run files of each point:
    (Sweep, [[run path per seed] per point]). See docs/sweeps.md."""
    import os
    path = os.path.join(folder, "sweep.h5")
    try:
        f = h5py.File(path, "r")
    except (FileNotFoundError, OSError) as e:
        raise RunFileError(f"{path}: cannot read ({e})") from None
    with f:
        if _text(f.attrs.get("format", "")) != "granmovie-sweep":
            raise RunFileError(f'{path}: not a granmovie sweep file (no format = "granmovie-sweep")')
        points = [_text(p) for p in f["points/overrides"][:]]
        seeds = f["points/seeds"][:]
        sweep = Sweep(path=path, points=points, seeds=seeds, complete=int(f.attrs["complete"]) == 1)
    digits = len(str(max(len(points), 2) - 1))
    files = [[os.path.join(folder, "runs", f"p{p:0{digits}d}-s{s}", "run.h5") for s in seeds[p]]
             for p in range(len(points))]
    return sweep, files
