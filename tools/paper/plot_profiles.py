#!/usr/bin/python3
"""Profiles like the paper's Figs. 2 and 3: density rho (top) and temperature
tau (bottom) of small (left) and large (right) disks against Z = z / a_L,
several runs overlaid, with bands of one standard error and the reservoir
heights marked. Reads granmovie run files (HDF5) with runfile.py.

    plot_profiles.py OUT.png RUN.h5 [RUN.h5 ...] [--labels L ...] [--title T] [--fold]

A curve may be several runs of one scene with different seeds, given as
RUN1.h5,RUN2.h5,...: it is their mean, with the seed-to-seed standard error.
A sweep's merge (DIR/sweep.h5) is one such curve per point with a complete
run, labelled by the point's axis values.
--fold folds each curve whose two gaps between the lines are equivalent
(two lines half a box apart at one temperature) onto one gap, repeated.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runfile  # noqa: E402


def load(path):
    try:
        run = runfile.load(path)
    except runfile.RunFileError as e:
        sys.exit(f"plot_profiles: {e}")
    if run.profiles is None:
        sys.exit(f"plot_profiles: {path}: the run has no profiles (its scene has no [profiles] table)")
    return run


def load_curve(argument, fold):
    """One curve: a run file, or seeds of one scene joined by commas (their ensemble)."""
    runs = [load(p) for p in argument.split(",")]
    folded = fold and runfile.gaps_equivalent(runs[0])
    if len(runs) == 1 and not folded:
        return runs[0]
    return runfile.ensemble(runs, fold_gaps=folded)


def label_of(run, runs):
    """r = ... when the runs differ in restitution, T2/T1 = ... when they differ in temperatures."""
    def ratio(r):
        t = r.reservoir_temperature
        return float(t.max() / t.min()) if len(t) else 1.0
    def restitution(r):
        return r.scene.get("collisions", {}).get("restitution", 1.0)
    by_ratio = len({round(ratio(r), 6) for r in runs}) > 1
    by_r = len({restitution(r) for r in runs}) > 1
    parts = []
    if by_r or not by_ratio:
        parts.append(f"r = {restitution(run):g}")
    if by_ratio:
        parts.append(f"T2/T1 = {ratio(run):g}")
    return ", ".join(parts)


def seed_of(run):
    """The run's seed ("seeds" and their number for an ensemble)."""
    members = getattr(run, "members", ())
    if members:
        return f"{len(members)} seeds"
    return f"seed {run.scene.get('initial', {}).get('seed', 1)}"


def distinct(labels, runs):
    """Labels told apart: runs of one scene that share a label get their seeds
    added, and any still alike their place on the command line."""
    labels = list(labels)
    for label in list(labels):
        if labels.count(label) > 1:
            labels = [f"{lab}, {seed_of(r)}" if lab == label else lab for lab, r in zip(labels, runs)]
    seen = {}
    for k, label in enumerate(labels):
        seen[label] = seen.get(label, 0) + 1
    return [f"{lab} (#{k + 1})" if seen[lab] > 1 else lab for k, lab in enumerate(labels)]


def curves_of(argument, fold):
    """[(label or None, curve)]: a sweep's merge one per point with a complete
    run (its label the point's axis values), anything else one curve."""
    path = argument.split(",")[0]
    try:
        import h5py
        with h5py.File(path, "r") as f:
            sweep = f.attrs.get("format") in ("granmovie-sweep", b"granmovie-sweep")
            complete = f["points/complete"][()] if sweep else None
    except OSError:
        sweep = False
    if not sweep or "," in argument:
        return [(None, load_curve(argument, fold))]
    try:
        points, files = runfile.load_sweep(os.path.dirname(os.path.abspath(path)))
    except runfile.RunFileError as e:
        sys.exit(f"plot_profiles: {e}")
    curves = []
    for p, point_files in enumerate(files):
        done = [f for k, f in enumerate(point_files) if complete[p, k] == 1]
        if done:
            curves.append((points.points[p] or f"point {p}", load_curve(",".join(done), fold)))
    return curves


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--labels", nargs="*")
    parser.add_argument("--title", default="")
    parser.add_argument("--fold", action="store_true", help="fold curves with equivalent gaps onto one gap")
    args = parser.parse_args()
    named = [c for argument in args.runs for c in curves_of(argument, args.fold)]
    runs = [run for _, run in named]
    if args.labels and len(args.labels) != len(runs):
        sys.exit(f"plot_profiles: {len(args.labels)} labels for {len(runs)} curves")
    labels = args.labels or distinct([name or label_of(r, runs) for name, r in named], runs)

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, constrained_layout=True)
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(runs)))
    for run, label, colour in zip(runs, labels, colours):
        unit = run.a_large  # the paper's length unit on its axes (docs/model.md: our reading of its units)
        Z = run.Z
        # The curve closes over the periodic boundary: Z = 0 and Z = L show the same data.
        Zc = np.concatenate([[0.0], Z, [run.box[1] / unit]])
        cold = run.cold_temperature
        p = run.profiles
        for k in range(min(2, len(run.species))):
            for row, (value, error, scale) in enumerate(((p.density, p.density_error, 1.0),
                                                         (p.temperature, p.temperature_error, 1.0 / cold))):
                y = value[k] * scale
                e = error[k] * scale
                ends = 0.5 * (y[0] + y[-1])
                yc = np.concatenate([[ends], y, [ends]])
                ec = np.concatenate([[0.5 * (e[0] + e[-1])], e, [0.5 * (e[0] + e[-1])]])
                ax = axes[row][k]
                ax.plot(Zc, yc, color=colour, lw=1.4, label=label)
                ax.fill_between(Zc, yc - ec, yc + ec, color=colour, alpha=0.25, lw=0)
    first = runs[0]
    for k, name in enumerate(first.species.name[:2]):
        axes[0][k].set_title(f"{name} disks")
        axes[0][k].set_ylabel(r"density $\rho$")
        axes[1][k].set_ylabel(r"temperature $\tau = T / T_1$")
        axes[1][k].set_xlabel(r"$Z = z / a_L$")
    for ax in axes.flat:
        for z in first.reservoir_z / first.a_large:
            ax.axvline(z, color="k", lw=0.8, ls="--")
        ax.set_xlim(0, first.box[1] / first.a_large)
        ax.grid(alpha=0.3)
    axes[0][1].legend(fontsize=9)
    title = args.title
    if any(getattr(r, "folded", False) for r in runs):
        title += (": " if title else "") + "both gaps averaged (Z and Z + L/2, equivalent by symmetry)"
    seeds = {getattr(r, "seeds", 1) for r in runs}
    if seeds != {1}:
        title += f"; mean of {'/'.join(str(k) for k in sorted(seeds))} seeds, bands: seed-to-seed standard error"
    if title:
        fig.suptitle(title, fontsize=10)
    fig.savefig(args.output, dpi=120)


if __name__ == "__main__":
    main()
