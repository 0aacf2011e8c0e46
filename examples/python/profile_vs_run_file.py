#!/usr/bin/env python3
"""Measures a density profile from a run file's frames and plots it against
the profile the run itself accumulated.

`granmovie run` samples the profiles every [profiles] interval (often 1 ms);
the frames are stored far more rarely ([frames] interval). The histogram of
the stored frames' heights, per species, normalised like the run's
(<n_k(bin)> / N_k * bins, 1 = uniform), is a coarser estimate of the same
profile: the plot shows both, with the run's block errors.

    build/bin/granmovie run assets/scenes/paper/r0.95_T1.toml -o out/r0.95
    PYTHONPATH=build/python python3 examples/python/profile_vs_run_file.py out/r0.95/run.h5 -o out/r0.95/density.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import granmovie as gm


def frame_profile(run):
    """Density per species and bin from the stored frames, [S, B], normalised as run.profiles.density."""
    p = run.profiles
    height = run.scene.box[1]
    edges = np.linspace(0, height, p.bins + 1)
    counts = np.zeros((p.species, p.bins))
    for frame in run.frames:
        for k in range(p.species):
            counts[k] += np.histogram(frame.position[frame.species == k, 1], bins=edges)[0]
    per_species = np.bincount(run.frames[0].species, minlength=p.species)
    return counts / (len(run.frames) * per_species[:, None]) * p.bins


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="a run file with [profiles] and [frames]")
    parser.add_argument("-o", "--output", default="density.png")
    args = parser.parse_args()
    run = gm.RunFile(args.run)
    if run.profiles is None or len(run.frames) == 0:
        raise SystemExit(f"{args.run}: needs profiles and frames")
    p = run.profiles
    from_frames = frame_profile(run)
    a_large = max(s["radius"] for s in run.scene.species)
    Z = p.z / a_large
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for k, species in enumerate(run.scene.species):
        line = ax.errorbar(Z, p.density[k], yerr=p.density_error[k], fmt="-", lw=1,
                           label=f"{species['name']}: the run's profile ({p.samples} samples)")
        ax.plot(Z, from_frames[k], "o", ms=3, color=line[0].get_color(),
                label=f"{species['name']}: its {len(run.frames)} stored frames")
    ax.set_xlabel("Z = z / a_L")
    ax.set_ylabel("density (1 = uniform)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    # How far apart: the frames' estimate against the run's, in units of the run's error plus the frames' own noise.
    spread = np.abs(from_frames - p.density)
    print(f"wrote {args.output}; mean |frames - run| = {spread.mean():.3f} (uniform = 1)")
    return from_frames, p.density


if __name__ == "__main__":
    main()
