#!/usr/bin/python3
"""Profiles like the paper's Figs. 2 and 3: density rho (top) and temperature
tau (bottom) of small (left) and large (right) disks against Z = z / a_L,
several runs overlaid, with bands of one standard error and the reservoir
heights marked. Reads granmovie run files (HDF5) with h5py.

    plot_profiles.py OUT.png RUN.h5 [RUN.h5 ...] [--labels L ...] [--title T]
"""
import argparse
import sys
import tomllib

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        if "profiles" not in f:
            sys.exit(f"plot_profiles: {path}: the run has no profiles (its scene has no [profiles] table)")
        scene = tomllib.loads(f.attrs["scene"])
        radius = f["species/radius"][:]
        names = [n.decode() if isinstance(n, bytes) else n for n in f["species/name"][:]]
        return {
            "path": path,
            "scene": scene,
            "a_large": float(radius.max()),
            "names": names,
            "z": f["profiles/z"][:],
            "height": float(f["box/size"][1]),
            "density": f["profiles/density"][:],
            "density_error": f["profiles/density_error"][:],
            "temperature": f["profiles/temperature"][:],
            "temperature_error": f["profiles/temperature_error"][:],
            "reservoirs": f["reservoirs/z"][:],
            "reservoir_t": f["reservoirs/temperature"][:],
        }


def label_of(run, runs):
    """r = ... when the runs differ in restitution, T2/T1 = ... when they differ in temperatures."""
    def ratio(r):
        t = r["reservoir_t"]
        return float(t.max() / t.min()) if len(t) else 1.0
    def restitution(r):
        return r["scene"].get("collisions", {}).get("restitution", 1.0)
    by_ratio = len({round(ratio(r), 6) for r in runs}) > 1
    by_r = len({restitution(r) for r in runs}) > 1
    parts = []
    if by_r or not by_ratio:
        parts.append(f"r = {restitution(run):g}")
    if by_ratio:
        parts.append(f"T2/T1 = {ratio(run):g}")
    return ", ".join(parts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--labels", nargs="*")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    runs = [load(p) for p in args.runs]
    if args.labels and len(args.labels) != len(runs):
        sys.exit(f"plot_profiles: {len(args.labels)} labels for {len(runs)} runs")
    labels = args.labels or [label_of(r, runs) for r in runs]

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, constrained_layout=True)
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(runs)))
    for run, label, colour in zip(runs, labels, colours):
        unit = run["a_large"]  # the paper's length unit on its axes (README: our reading of its units)
        Z = run["z"] / unit
        # The curve closes over the periodic boundary: Z = 0 and Z = L show the same data.
        Zc = np.concatenate([[0.0], Z, [run["height"] / unit]])
        cold = float(run["reservoir_t"].min()) if len(run["reservoir_t"]) else 1.0
        for k in range(min(2, len(run["names"]))):
            for row, (key, scale) in enumerate((("density", 1.0), ("temperature", 1.0 / cold))):
                y = run[key][k] * scale
                e = run[key + "_error"][k] * scale
                ends = 0.5 * (y[0] + y[-1])
                yc = np.concatenate([[ends], y, [ends]])
                ec = np.concatenate([[0.5 * (e[0] + e[-1])], e, [0.5 * (e[0] + e[-1])]])
                ax = axes[row][k]
                ax.plot(Zc, yc, color=colour, lw=1.4, label=label)
                ax.fill_between(Zc, yc - ec, yc + ec, color=colour, alpha=0.25, lw=0)
    first = runs[0]
    for k, name in enumerate(first["names"][:2]):
        axes[0][k].set_title(f"{name} disks")
        axes[0][k].set_ylabel(r"density $\rho$")
        axes[1][k].set_ylabel(r"temperature $\tau = T / T_1$")
        axes[1][k].set_xlabel(r"$Z = z / a_L$")
    for ax in axes.flat:
        for z in first["reservoirs"] / first["a_large"]:
            ax.axvline(z, color="k", lw=0.8, ls="--")
        ax.set_xlim(0, first["height"] / first["a_large"])
        ax.grid(alpha=0.3)
    axes[0][1].legend(fontsize=9)
    if args.title:
        fig.suptitle(args.title)
    fig.savefig(args.output, dpi=120)


if __name__ == "__main__":
    main()
