#!/usr/bin/python3
"""The claims of the walls scenes (assets/scenes/walls/), measured: PASS/FAIL.

    claims.py GALLERY_DIR OUT.md

GALLERY_DIR is the output of tools/gallery: GALLERY_DIR/NAME/run.h5 for each
scene NAME. A scene that is not there is left out (its row says so); exit 0
when every claim measured holds, 1 when one fails, 2 on bad input.

The claims, each a measured statement with its threshold:
- brazil_nut: the large intruder rises through the vibrated bed. Its height
  above the bed's centre of mass, h(t) = z_I - <z>_bed, in intruder
  diameters, averaged over the last quarter of the frames, exceeds its value
  over the first twentieth by RISE diameters, and the intruder ends in the
  upper half of the bed (h > 0). The standard error of the late mean is over
  blocks of frames (the intruder moves slowly: neighbouring frames are not
  independent).
- thermal_floor: the density falls with height: the density of the bottom
  quarter of the box (above the first bin, where the floor's stroke is) is
  more than DROP times that of the top quarter, and a straight-line fit of
  ln(density) against z over the lower half has a negative slope, more than
  SLOPE_SIGMAS standard errors from zero.
- reservoirs_walls: the gas is heated at the lines: the small disks'
  temperature is higher within 3 a_L of each line than midway between them
  (Z = 35), and the large disks gather midway: rho_L / rho_S within 3 of the
  midpoint is higher than within 3 of the lines.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paper"))
import runfile  # noqa: E402

RISE = 1.0          # intruder diameters
DROP = 2.0          # bottom-quarter density over top-quarter density
SLOPE_SIGMAS = 5.0  # standard errors


def blocked_error(values, blocks=8):
    values = np.asarray(values)
    k = len(values) // blocks
    if k < 1:
        return float("nan")
    means = values[: k * blocks].reshape(blocks, k).mean(axis=1)
    return float(means.std(ddof=1) / np.sqrt(blocks))


def brazil_nut(run):
    names = run.species.name
    if "intruder" not in names or len(run.frame_times) < 20:
        return None
    k = names.index("intruder")
    intruder = run.particle_species == k
    diameter = 2 * float(run.species.radius[k])
    h = np.array([(p[intruder, 1].mean() - p[~intruder, 1].mean()) / diameter for p in run.positions()])
    frames = len(h)
    early = h[: max(1, frames // 20)].mean()
    late_values = h[-(frames // 4):]
    late, error = float(late_values.mean()), blocked_error(late_values)
    measured = (f"h rose from {early:+.2f} to {late:+.2f} ± {error:.2f} intruder diameters "
                f"(first 1/20 and last 1/4 of {frames} frames)")
    return measured, late - early > RISE + 2 * error and late > 0, \
        f"the intruder rises through the vibrated bed by more than {RISE:g} of its diameters, to above the bed's centre of mass"


def thermal_floor(run):
    if run.profiles is None:
        return None
    z, rho = run.profiles.z, run.profiles.density.sum(axis=0)
    err = np.sqrt((run.profiles.density_error ** 2).sum(axis=0))
    bins = len(z)
    quarter = bins // 4
    bottom, top = rho[1:quarter + 1].mean(), rho[-quarter:].mean()
    # The fit of ln(rho) takes the bins of the lower half that hold disks: an
    # empty bin has neither a logarithm nor an error (its zero error would
    # otherwise weigh it without bound). The weight of ln(rho) is rho / error.
    lower = np.zeros(bins, dtype=bool)
    lower[1:bins // 2] = True
    lower &= (rho > 0) & (err > 0)
    if lower.sum() < 3:
        return (f"bottom/top quarter density {bottom / max(top, 1e-12):.1f}; too few occupied bins in the lower half to fit",
                False, f"on a thermal floor under gravity the density falls with height (more than {DROP:g}× from the bottom to the top quarter)")
    coeffs, cov = np.polyfit(z[lower], np.log(rho[lower]), 1, w=rho[lower] / err[lower], cov=True)
    slope, slope_error = coeffs[0], np.sqrt(cov[0, 0])
    measured = (f"bottom/top quarter density {bottom / max(top, 1e-12):.1f}; "
                f"d ln(rho)/dz = {slope:.1f} ± {slope_error:.1f} /m over the lower half")
    return measured, bottom > DROP * top and slope < -SLOPE_SIGMAS * slope_error, \
        f"on a thermal floor under gravity the density falls with height (more than {DROP:g}× from the bottom to the top quarter)"


def reservoirs_walls(run):
    if run.profiles is None or len(run.reservoir_z) < 2 or len(run.species) < 2:
        return None
    Z = run.Z
    lines = run.reservoir_z / run.a_large
    mid = lines.mean()
    near = np.zeros_like(Z, dtype=bool)
    for line in lines:
        near |= np.abs(Z - line) < 3
    middle = np.abs(Z - mid) < 3
    small, large = int(np.argmin(run.species.radius)), int(np.argmax(run.species.radius))
    tau = run.profiles.temperature[small]
    rho = run.profiles.density
    ratio = rho[large] / np.maximum(rho[small], 1e-12)
    t_near, t_mid = tau[near].mean(), tau[middle].mean()
    r_near, r_mid = ratio[near].mean(), ratio[middle].mean()
    measured = (f"T_S near the lines {t_near:.3g}, midway {t_mid:.3g}; "
                f"rho_L/rho_S near the lines {r_near:.2f}, midway {r_mid:.2f}")
    return measured, t_near > t_mid and r_mid > r_near, \
        "between walls the lines heat the gas (T_S higher near them) and the large disks gather midway between them"


CLAIMS = {"brazil_nut": brazil_nut, "thermal_floor": thermal_floor, "reservoirs_walls": reservoirs_walls}


def main(argv):
    if len(argv) != 3:
        print("usage: claims.py GALLERY_DIR OUT.md", file=sys.stderr)
        return 2
    folder, out = argv[1], argv[2]
    rows, failed = [], False
    for name, measure in CLAIMS.items():
        path = os.path.join(folder, name, "run.h5")
        if not os.path.exists(path):
            rows.append((name, "(not run)", "—", "—"))
            continue
        try:
            run = runfile.load(path)
        except runfile.RunFileError as e:
            print(f"claims.py: {e}", file=sys.stderr)
            return 2
        result = measure(run)
        if result is None:
            rows.append((name, "(the run has no frames or profiles to measure)", "—", "—"))
            continue
        measured, holds, statement = result
        failed |= not holds
        rows.append((name, statement, measured, "PASS" if holds else "FAIL"))
    with open(out, "w") as f:
        f.write("# Claims of the walls scenes\n\n| scene | claim | measured | verdict |\n|---|---|---|---|\n")
        for row in rows:
            f.write("| " + " | ".join(row) + " |\n")
    for row in rows:
        print(f"{row[3]:5} {row[0]}: {row[2]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
