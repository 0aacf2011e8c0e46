#!/usr/bin/python3
"""The paper's claims, turned into measured statements with PASS/FAIL.

    claims.py RUNS_DIR OUT.md [--quality draft|standard|paper]

RUNS_DIR holds one folder per run of the paper, named like the scenes in
assets/scenes/paper/ (r1.00_T1, r0.99_T9, ...), each with its run.h5.
Exit status: 0 when every claim passes, 1 when one fails, 2 on bad input. The
statistical target of paper quality (first row) is reported as PASS or NOT MET
and does not change the exit status: it judges our runs, not the paper.

The measures (Z = z / a_L, 80 bins, reservoirs at Z2 = 15 hot, Z1 = 55 cold):
- segregation strength S = std_Z(rho_L / rho_S) / mean_Z(rho_L / rho_S): how far
  the local large-disk fraction departs from its mean, relative to it. Both
  species gather in cold regions at strong dissipation; S measures how much
  more the large ones do. Its error comes from redrawing the profiles within
  their standard errors (200 draws).
- amplitude A_k = (max - min) / mean of rho_k after a 5-bin running mean.
- peaks of rho_L: the maximum of the smoothed profile in each gap between the
  lines; distance to the cold line Z1 = 55 (periodic).
- clustering C = <var(nu_cell)> / <nu>^2 over the frames, nu_cell the area
  fraction of a 20 x 20 grid of cells of side 4 a_L (about 8 small diameters).
- near-line vs midway density: total number density within 3 of each line vs
  within 3 of the midpoints Z = 35 and 75.
- linearity of tau between the lines at T2/T1 = 9: the largest departure of the
  small-disk temperature from a straight line fitted over each gap (5 units
  from the lines left out), relative to the temperature drop across the gap.
"""
import os
import sys

import h5py
import numpy as np

RUNS_T1 = ["r1.00_T1", "r0.99_T1", "r0.95_T1", "r0.90_T1", "r0.60_T1"]
RUNS_R099 = ["r0.99_T1", "r0.99_T2", "r0.99_T3", "r0.99_T5", "r0.99_T9"]
Z_HOT, Z_COLD, L = 15.0, 55.0, 80.0


def load(folder):
    path = os.path.join(folder, "run.h5")
    if not os.path.exists(path):
        sys.exit(f"claims: {path}: missing (run tools/reproduce-paper first)")
    with h5py.File(path, "r") as f:
        if int(f.attrs["complete"]) != 1:
            sys.exit(f"claims: {path}: the run did not complete")
        a_l = float(f["species/radius"][:].max())
        run = {
            "Z": f["profiles/z"][:] / a_l,
            "rho": f["profiles/density"][:],
            "rho_err": f["profiles/density_error"][:],
            "rho_blocks": f["profiles/density_blocks"][:] if "profiles/density_blocks" in f else None,
            "tau": f["profiles/temperature"][:] / f["reservoirs/temperature"][:].min(),
            "counts": np.bincount(f["particles/species"][:]),
            "radius": f["species/radius"][:],
            "box": f["box/size"][:],
            "species": f["particles/species"][:],
            "clustering": None,
        }
        if "frames/position" in f and f["frames/position"].shape[0] > 0:
            run["clustering"] = clustering(f["frames/position"], run["radius"][run["species"]], run["box"])
    return run


def clustering(positions, radius, box, cells=20):
    area = np.pi * radius**2
    values = []
    for k in range(positions.shape[0]):
        p = positions[k]
        ix = np.minimum((p[:, 0] / box[0] * cells).astype(int), cells - 1)
        iz = np.minimum((p[:, 1] / box[1] * cells).astype(int), cells - 1)
        nu = np.zeros((cells, cells))
        np.add.at(nu, (iz, ix), area)
        nu /= box[0] * box[1] / cells**2
        values.append(nu.var() / nu.mean() ** 2)
    return float(np.mean(values)), float(np.std(values) / np.sqrt(len(values)))


def smooth(y, width=5):
    kernel = np.ones(width) / width
    padded = np.concatenate([y[-width:], y, y[:width]])
    return np.convolve(padded, kernel, mode="same")[width:-width]


def segregation(run, draws=200, seed=1):
    rng = np.random.default_rng(seed)
    def s_of(rho_s, rho_l):
        ratio = rho_l / np.maximum(rho_s, 1e-12)
        return ratio.std() / ratio.mean()
    value = s_of(run["rho"][0], run["rho"][1])
    samples = [s_of(run["rho"][0] + rng.normal(0, 1, run["rho"][0].shape) * run["rho_err"][0],
                    run["rho"][1] + rng.normal(0, 1, run["rho"][1].shape) * run["rho_err"][1]) for _ in range(draws)]
    return value, float(np.std(samples))


def reblock(blocks):
    """Merge neighbouring blocks in pairs: [K,...] -> [K//2,...]."""
    k = blocks.shape[0] // 2 * 2
    return 0.5 * (blocks[0:k:2] + blocks[1:k:2])


def standard_error(blocks):
    return blocks.std(axis=0, ddof=1) / np.sqrt(blocks.shape[0])


def error_of_rho_l(run):
    """(error / peak, growth, converged) for rho_L.

    The error is the largest over the bins of the standard error from the run's
    K blocks, corrected by the growth factor g = mean error at K/2 blocks / at K
    blocks when g > 1 (blocks shorter than the correlation time understate it).
    Converged: the mean error at K/4 blocks is within 40 % of the one at K blocks
    (a K/4-block error is itself uncertain by about 1/sqrt(2(K/4 - 1)) per bin,
    less over 80 bins); with fewer than 8 blocks there is nothing to compare.
    """
    blocks = run["rho_blocks"]
    peak = run["rho"][1].max()
    if blocks is None or blocks.shape[0] < 8:
        return float(run["rho_err"][1].max() / peak), 1.0, True
    large = blocks[:, 1, :]
    half, quarter = reblock(large), reblock(reblock(large))
    e_k, e_half, e_quarter = (standard_error(b).mean() for b in (large, half, quarter))
    growth = max(1.0, e_half / e_k)
    return float(standard_error(large).max() * growth / peak), float(e_quarter / e_k), bool(e_quarter / e_k < 1.4)


def amplitude(y):
    s = smooth(y)
    return (s.max() - s.min()) / s.mean()


def periodic_distance(a, b):
    d = abs(a - b) % L
    return min(d, L - d)


def peaks(run):
    """Positions of the smoothed rho_L maximum in the gap above the hot line (15..55) and above the cold one (55..95)."""
    Z, s = run["Z"], smooth(run["rho"][1])
    out = []
    for lo, hi in ((Z_HOT, Z_COLD), (Z_COLD, Z_HOT + L)):
        zz = np.where(Z < lo, Z + L, Z)
        mask = (zz > lo) & (zz < hi)
        out.append(float(zz[mask][np.argmax(s[mask])] % L))
    return out


def tau_min_position(run):
    s = smooth(run["tau"][0])
    return float(run["Z"][np.argmin(s)])


def near_vs_midway(run):
    n = run["counts"]
    total = (n[0] * run["rho"][0] + n[1] * run["rho"][1]) / n.sum()
    Z = run["Z"]
    near = np.mean([total[[periodic_distance(z, c) <= 3 for z in Z]].mean() for c in (Z_HOT, Z_COLD)])
    mid = np.mean([total[[periodic_distance(z, c) <= 3 for z in Z]].mean() for c in (35.0, 75.0)])
    return float(near), float(mid)


def linearity(run):
    Z, tau = run["Z"], run["tau"][0]
    worst = 0.0
    for lo, hi in ((Z_HOT + 5, Z_COLD - 5), (Z_COLD + 5, Z_HOT + L - 5)):
        zz = np.where(Z < Z_HOT, Z + L, Z)
        mask = (zz > lo) & (zz < hi)
        fit = np.polyfit(zz[mask], tau[mask], 1)
        residual = tau[mask] - np.polyval(fit, zz[mask])
        drop = abs(np.polyval(fit, lo) - np.polyval(fit, hi))
        worst = max(worst, float(np.abs(residual).max() / drop))
    return worst


def main():
    args = sys.argv[1:]
    quality = "paper"
    if len(args) == 4 and args[2] == "--quality" and args[3] in ("draft", "standard", "paper"):
        quality = args[3]
        args = args[:2]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    folder, output = args
    runs = {name: load(os.path.join(folder, name)) for name in sorted(set(RUNS_T1 + RUNS_R099))}
    S = {name: segregation(run) for name, run in runs.items()}
    rows = []

    def claim(text, measured, ok):
        rows.append((text, measured, "PASS" if ok else "FAIL"))

    def fmt_s(name):
        return f"{S[name][0]:.3f} ± {S[name][1]:.3f}"

    # 0. Statistical quality of the runs themselves: the error of rho_L, and
    # whether the blocks outlast the correlation time (re-blocking).
    quality_rows = {name: error_of_rho_l(run) for name, run in runs.items()}
    worst = max(quality_rows, key=lambda n: quality_rows[n][0])
    text = "; ".join(f"{n} {100 * e:.2f} %" + ("" if ok else f" (not converged: ×{g:.2f})")
                     for n, (e, g, ok) in sorted(quality_rows.items()))
    unconverged = [n for n, (e, g, ok) in quality_rows.items() if not ok]
    if quality == "paper":
        met = quality_rows[worst][0] < 0.03 and not unconverged
        rows.append(("Statistics: the error of ρ_L is below 3 % of its peak in every run, "
                     "and the blocks outlast the correlation time", text, "PASS" if met else "NOT MET"))
    else:
        rows.append((f"Statistics ({quality} quality: not held to the 3 % of the paper quality)", text, "—"))

    # The slow mode behind unconverged errors at T2/T1 = 1: the two gaps are
    # equivalent, and large disks move between them over many seconds.
    shares = []
    for name in RUNS_T1:
        blocks = runs[name]["rho_blocks"]
        if blocks is None:
            continue
        gap = (runs[name]["Z"] > Z_HOT) & (runs[name]["Z"] < Z_COLD)
        share = blocks[:, 1, gap].sum(axis=1) / blocks[:, 1, :].sum(axis=1)
        shares.append(f"{name} {share.min():.2f}–{share.max():.2f}")
    if shares:
        rows.append(("Observed (T2/T1 = 1): share of the large disks in the gap Z = 15…55 over the blocks "
                     "(0.50 = even); a drifting share is a slow mode that longer blocks must outlast",
                     "; ".join(shares), "—"))

    # 1. T2/T1 = 1: large disks in the cold regions midway between the lines.
    for name in ("r0.99_T1", "r0.95_T1", "r0.90_T1"):
        p = peaks(runs[name])
        claim(f"{name}: ρ_L peaks midway between the lines (Z ≈ 35 and 75, within ±5)",
              f"peaks at Z = {p[0]:.1f}, {p[1]:.1f}",
              abs(p[0] - 35) <= 5 and periodic_distance(p[1], 75) <= 5)
    for name in ("r0.99_T1", "r0.95_T1"):
        a_s, a_l = amplitude(runs[name]["rho"][0]), amplitude(runs[name]["rho"][1])
        claim(f"{name}: small disks are a background with much smaller density variation (A_S < A_L / 2)",
              f"A_S = {a_s:.2f}, A_L = {a_l:.2f}", a_s < 0.5 * a_l)

    # 2. Segregation grows as r falls from 1.0 to 0.9, and is weaker at 0.6.
    chain = ["r1.00_T1", "r0.99_T1", "r0.95_T1", "r0.90_T1"]
    claim("Segregation grows as r falls: S(1.0) < S(0.99) < S(0.95) < S(0.90)",
          ", ".join(f"S({n[1:5]}) = {fmt_s(n)}" for n in chain),
          all(S[a][0] < S[b][0] for a, b in zip(chain, chain[1:])))
    claim("Segregation is weaker at r = 0.6 than at r = 0.9: S(0.60) < S(0.90)",
          f"S(0.60) = {fmt_s('r0.60_T1')}, S(0.90) = {fmt_s('r0.90_T1')}", S["r0.60_T1"][0] < S["r0.90_T1"][0])
    c9, c6 = runs["r0.90_T1"]["clustering"], runs["r0.60_T1"]["clustering"]
    c10 = runs["r1.00_T1"]["clustering"]
    if c9 and c6 and c10:
        claim("Clustering appears at r = 0.6: C(0.60) > 2 C(0.90)",
              f"C(1.00) = {c10[0]:.3f}, C(0.90) = {c9[0]:.3f} ± {c9[1]:.3f}, C(0.60) = {c6[0]:.3f} ± {c6[1]:.3f}",
              c6[0] > 2 * c9[0])

    # 3. Density lower near the lines ("hot") than between them.
    for name in ("r0.99_T1", "r0.95_T1", "r0.90_T1", "r0.60_T1"):
        near, mid = near_vs_midway(runs[name])
        claim(f"{name}: total density lower near the lines than midway between them",
              f"near lines {near:.2f}, midway {mid:.2f} (1 = uniform)", near < mid)

    # 4. r = 0.99, growing T2/T1: toward the colder line; stronger; linear temperature.
    d_peak = {n: min(periodic_distance(z, Z_COLD) for z in peaks(runs[n])) for n in RUNS_R099}
    d_cold = {n: periodic_distance(tau_min_position(runs[n]), Z_COLD) for n in RUNS_R099}
    ratios = [n.split("_T")[1] for n in RUNS_R099]
    claim("The ρ_L peak moves toward the colder line Z1 = 55 as T2/T1 grows (distance never grows by more than a bin)",
          ", ".join(f"T2/T1 = {t}: {d_peak[n]:.1f}" for t, n in zip(ratios, RUNS_R099)),
          all(d_peak[b] <= d_peak[a] + 1.0 for a, b in zip(RUNS_R099, RUNS_R099[1:])) and
          d_peak[RUNS_R099[-1]] < d_peak[RUNS_R099[0]])
    claim("The cold region (minimum of τ_S) moves toward the colder line as T2/T1 grows",
          ", ".join(f"T2/T1 = {t}: {d_cold[n]:.1f}" for t, n in zip(ratios, RUNS_R099)),
          all(d_cold[b] <= d_cold[a] + 1.0 for a, b in zip(RUNS_R099, RUNS_R099[1:])) and
          d_cold[RUNS_R099[-1]] < d_cold[RUNS_R099[0]])
    claim("Segregation grows with T2/T1: S(1) < S(2) < S(3) < S(5) < S(9) at r = 0.99",
          ", ".join(f"S({t}) = {fmt_s(n)}" for t, n in zip(ratios, RUNS_R099)),
          all(S[a][0] < S[b][0] for a, b in zip(RUNS_R099, RUNS_R099[1:])))
    lin = linearity(runs["r0.99_T9"])
    claim("At T2/T1 = 9 the temperature between the lines is close to linear (departure < 10 % of the drop)",
          f"largest departure {100 * lin:.1f} % of the drop across a gap", lin < 0.10)

    failed = sum(1 for r in rows if r[2] == "FAIL")
    # A quality target not met is reported, but the claims are what pass or fail.
    judged = sum(1 for r in rows if r[2] in ("PASS", "FAIL"))
    with open(output, "w") as out:
        out.write("# The paper's claims, measured\n\n")
        out.write(f"Runs in `{folder}`; measures defined in `tools/paper/claims.py`. "
                  f"Quality: {quality}. {judged - failed} of {judged} claims pass"
                  + ("; the statistical target is NOT MET (first row)" if any(r[2] == "NOT MET" for r in rows) else "")
                  + ".\n\n")
        out.write("| claim | measured | verdict |\n|---|---|---|\n")
        for text, measured, verdict in rows:
            out.write(f"| {text} | {measured} | {verdict} |\n")
    print(f"claims: {judged - failed} of {judged} pass; wrote {output}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
