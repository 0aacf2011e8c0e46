#!/usr/bin/python3
"""The claim of the rough segregation scene (assets/scenes/rough/), measured: PASS/FAIL.

    claims.py SWEEP_DIR OUT.md

SWEEP_DIR is the output of `granmovie sweep tools/rough/segregation_sweep.toml
-o SWEEP_DIR`: the paper's r = 0.90, T2/T1 = 1 run with smooth disks (beta = -1)
and rough ones (beta = 0 and 1), several seeds each. Exit 0 when the claim
holds, 1 when it fails, 2 on bad input.

The segregation strength is the paper claims' S = std_Z(rho_L/rho_S) /
mean_Z(rho_L/rho_S) of each point's seed-mean profiles (the two gaps between
the lines folded onto one, as tools/paper/claims.py does), its error from
redrawing the profiles within their seed-to-seed standard errors. The claim:

- rough-segregation: rough disks with beta = 0 segregate more than smooth ones
  at r = 0.9 (S(beta=0) > S(beta=-1)), by more than SIGMAS combined standard
  errors. Each collision also loses energy from its tangential part, and the
  reservoir lines give none back to the spins: the gas between the lines is
  cooled harder, as by a lower r, and the paper's segregation grows as r
  falls (down to 0.9). Measured with tools/rough/segregation_sweep.toml (4
  seeds): S = 0.784 +- 0.003 smooth, 0.870 +- 0.004 at beta = 0, 0.835 +-
  0.002 at beta = 1.

The table also gives S at beta = 1 (perfectly rough: no tangential loss, but
energy shared with rotation) and each point's mean rotational temperature over
translational one, for the record.
"""
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paper"))
import claims as paper  # noqa: E402
import runfile  # noqa: E402

SIGMAS = 2.0


def beta_of(overrides):
    for word in overrides.split():
        key, _, value = word.partition("=")
        if key == "collisions.tangential_restitution":
            return float(value)
    return -1.0


def main(args):
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder, output = args
    try:
        sweep, files = runfile.load_sweep(folder)
    except runfile.RunFileError as e:
        print(f"claims: {e}", file=sys.stderr)
        return 2
    rows, s = [], {}
    for overrides, paths in zip(sweep.points, files):
        runs = [runfile.load(p) for p in paths if os.path.exists(p)]
        if not runs:
            continue
        beta = beta_of(overrides)
        ensemble = runfile.ensemble(runs, fold_gaps=runfile.gaps_equivalent(runs[0]))
        value, error = paper.segregation(ensemble)
        s[beta] = (value, error)
        ratio = []
        for r in runs:
            with h5py.File(r.path, "r") as f:
                if "series/rotational_temperature" in f:
                    rot, tr = f["series/rotational_temperature"][:], f["series/temperature"][:]
                    ratio.append(np.mean(rot) / np.mean(tr))
        rows.append((beta, len(runs), value, error, np.mean(ratio) if ratio else float("nan")))
    if -1.0 not in s or 0.0 not in s:
        print("claims: the sweep needs the points beta = -1 and beta = 0", file=sys.stderr)
        return 2
    (s_smooth, e_smooth), (s_rough, e_rough) = s[-1.0], s[0.0]
    combined = float(np.hypot(e_smooth, e_rough))
    holds = s_rough - s_smooth > SIGMAS * combined
    lines = ["# Rough disks in the paper's segregation scene (r = 0.90, T2/T1 = 1)", "",
             "| beta | seeds | S | error | T_rot / T_tr |", "|---|---|---|---|---|"]
    for beta, seeds, value, error, ratio in sorted(rows):
        lines.append(f"| {beta:g} | {seeds} | {value:.4f} | {error:.4f} | {ratio:.3f} |")
    lines += ["", f"rough-segregation: S(beta=0) = {s_rough:.4f} > S(beta=-1) = {s_smooth:.4f} by more than "
              f"{SIGMAS:g} combined errors ({combined:.4f}): {'PASS' if holds else 'FAIL'} "
              f"(difference {(s_rough - s_smooth) / combined:.1f} errors)", ""]
    with open(output, "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
