#!/usr/bin/python3
"""The paper's claims, turned into measured statements with PASS/FAIL.

    claims.py SWEEP_DIR OUT.md [--quality draft|standard|paper]

SWEEP_DIR is the output of `granmovie sweep` over the paper's scenes (an axis
`scene` over assets/scenes/paper/, several seeds): its sweep.h5 names each
point's scene, and runs/ holds every seed's run.h5. Each scene is measured as
the ensemble of its seeds: profiles averaged over the seeds, errors the
seed-to-seed standard errors (independent runs, so slow modes are in them).
At T2/T1 = 1 the two gaps between the lines are equivalent by symmetry
(Z -> Z + 40): each seed's profiles are folded onto one gap (both gaps
averaged), which doubles the statistics and takes out the slow exchange of
large disks between the gaps; claims.md says so.
Exit status: 0 when every claim passes, 1 when one fails, 2 on bad input. The
statistical target of paper quality (first row) is reported as PASS or NOT MET
and does not change the exit status: it judges our runs, not the paper.

The claims are the table CLAIMS below, one record each: an id, the statement
(the paper's claim as something measured, with its threshold filled in), the
function that measures it and the threshold. claims.md has one row per record,
in that order.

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
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import runfile  # noqa: E402

RUNS_T1 = ["r1.00_T1", "r0.99_T1", "r0.95_T1", "r0.90_T1", "r0.60_T1"]
RUNS_R099 = ["r0.99_T1", "r0.99_T2", "r0.99_T3", "r0.99_T5", "r0.99_T9"]
Z_HOT, Z_COLD, L = 15.0, 55.0, 80.0
SMALL, LARGE = 0, 1  # species indices in the paper's scenes


# --- loading -------------------------------------------------------------------

def load(path):
    """The complete run in PATH (a runfile.Run); exits with a message otherwise."""
    if not os.path.exists(path):
        sys.exit(f"claims: {path}: missing (run tools/reproduce-paper first)")
    try:
        run = runfile.load(path)
    except runfile.RunFileError as e:
        sys.exit(f"claims: {e}")
    if not run.complete:
        sys.exit(f"claims: {path}: the run did not complete")
    if run.profiles is None:
        sys.exit(f"claims: {path}: the run has no profiles (its scene has no [profiles] table)")
    return run


def load_sweep(folder):
    """{scene name: the ensemble of its seeds} from a sweep over the paper's scenes."""
    try:
        sweep, files = runfile.load_sweep(folder)
    except runfile.RunFileError as e:
        sys.exit(f"claims: {e}")
    ensembles = {}
    for point, paths in zip(sweep.points, files):
        scene = [w for w in point.split() if w.startswith("scene=")]
        if not scene:
            sys.exit(f"claims: {sweep.path}: the sweep has no axis over the paper's scenes")
        name = os.path.splitext(os.path.basename(scene[0][len("scene="):]))[0]
        runs = [load(p) for p in paths]
        ensembles[name] = runfile.ensemble(runs, fold_gaps=runfile.gaps_equivalent(runs[0]))
    missing = sorted(set(RUNS_T1 + RUNS_R099) - set(ensembles))
    if missing:
        sys.exit(f"claims: {sweep.path}: no runs of {', '.join(missing)}")
    return ensembles


# --- the measures ----------------------------------------------------------------

def clustering(run, cells=20):
    """(C, its standard error over the frames), or None for a run without frames."""
    if len(run.frame_times) == 0:
        return None
    area = np.pi * run.species.radius[run.particle_species] ** 2
    box = run.box
    values = []
    for p in run.positions():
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
    """(S, its error from redrawing the profiles within their standard errors)."""
    rng = np.random.default_rng(seed)
    rho, err = run.profiles.density, run.profiles.density_error

    def s_of(rho_s, rho_l):
        ratio = rho_l / np.maximum(rho_s, 1e-12)
        return ratio.std() / ratio.mean()
    value = s_of(rho[SMALL], rho[LARGE])
    samples = [s_of(rho[SMALL] + rng.normal(0, 1, rho[SMALL].shape) * err[SMALL],
                    rho[LARGE] + rng.normal(0, 1, rho[LARGE].shape) * err[LARGE]) for _ in range(draws)]
    return value, float(np.std(samples))


def reblock(blocks):
    """Merge neighbouring blocks in pairs: [K,...] -> [K//2,...]."""
    k = blocks.shape[0] // 2 * 2
    return 0.5 * (blocks[0:k:2] + blocks[1:k:2])


def standard_error(blocks):
    return blocks.std(axis=0, ddof=1) / np.sqrt(blocks.shape[0])


CONVERGED_GROWTH = 1.4  # largest growth of the mean error from K to K/4 blocks of a converged run


def error_of_rho_l(run):
    """(error / peak, growth, converged) for rho_L.

    Of an ensemble of seeds: the largest over the bins of the seed-to-seed
    standard error (independent runs: nothing to re-block). Of one run:

    The error is the largest over the bins of the standard error from the run's
    K blocks, corrected by the growth factor g = mean error at K/2 blocks / at K
    blocks when g > 1 (blocks shorter than the correlation time understate it).
    Converged: the mean error at K/4 blocks is within 40 % of the one at K blocks
    (a K/4-block error is itself uncertain by about 1/sqrt(2(K/4 - 1)) per bin,
    less over 80 bins); with fewer than 8 blocks there is nothing to compare.
    """
    peak = run.profiles.density[LARGE].max()
    if getattr(run, "seeds", 1) > 1:
        return float(np.nanmax(run.profiles.density_error[LARGE]) / peak), 1.0, True
    blocks = run.profiles.density_blocks
    if blocks is None or blocks.shape[0] < 8:
        return float(run.profiles.density_error[LARGE].max() / peak), 1.0, True
    large = blocks[:, LARGE, :]
    half, quarter = reblock(large), reblock(reblock(large))
    e_k, e_half, e_quarter = (standard_error(b).mean() for b in (large, half, quarter))
    growth = max(1.0, e_half / e_k)
    return (float(standard_error(large).max() * growth / peak), float(e_quarter / e_k),
            bool(e_quarter / e_k < CONVERGED_GROWTH))


def amplitude(y):
    s = smooth(y)
    return (s.max() - s.min()) / s.mean()


def periodic_distance(a, b):
    d = abs(a - b) % L
    return min(d, L - d)


def peaks(run):
    """Positions of the smoothed rho_L maximum in the gap above the hot line (15..55) and above the cold one (55..95)."""
    Z, s = run.Z, smooth(run.profiles.density[LARGE])
    out = []
    for lo, hi in ((Z_HOT, Z_COLD), (Z_COLD, Z_HOT + L)):
        zz = np.where(Z < lo, Z + L, Z)
        mask = (zz > lo) & (zz < hi)
        out.append(float(zz[mask][np.argmax(s[mask])] % L))
    return out


def tau_min_position(run):
    s = smooth(run.tau[SMALL])
    return float(run.Z[np.argmin(s)])


def near_vs_midway(run):
    n, rho = run.counts, run.profiles.density
    total = (n[SMALL] * rho[SMALL] + n[LARGE] * rho[LARGE]) / n.sum()
    Z = run.Z
    near = np.mean([total[[periodic_distance(z, c) <= 3 for z in Z]].mean() for c in (Z_HOT, Z_COLD)])
    mid = np.mean([total[[periodic_distance(z, c) <= 3 for z in Z]].mean() for c in (35.0, 75.0)])
    return float(near), float(mid)


def linearity(run):
    Z, tau = run.Z, run.tau[SMALL]
    worst = 0.0
    for lo, hi in ((Z_HOT + 5, Z_COLD - 5), (Z_COLD + 5, Z_HOT + L - 5)):
        zz = np.where(Z < Z_HOT, Z + L, Z)
        mask = (zz > lo) & (zz < hi)
        fit = np.polyfit(zz[mask], tau[mask], 1)
        residual = tau[mask] - np.polyval(fit, zz[mask])
        drop = abs(np.polyval(fit, lo) - np.polyval(fit, hi))
        worst = max(worst, float(np.abs(residual).max() / drop))
    return worst


class Runs:
    """The paper's runs by name, with the measures several claims share computed once."""

    def __init__(self, runs, quality):
        self.runs, self.quality = runs, quality
        self._s, self._c = {}, {}

    def __getitem__(self, name):
        return self.runs[name]

    def S(self, name):
        if name not in self._s:
            self._s[name] = segregation(self.runs[name])
        return self._s[name]

    def C(self, name):
        if name not in self._c:
            self._c[name] = clustering(self.runs[name])
        return self._c[name]

    def fmt_s(self, name):
        value, error = self.S(name)
        return f"{value:.3f} ± {error:.3f}"


# --- what each claim measures ------------------------------------------------------
# measure(runs, threshold) -> (what was measured, as text; whether the claim holds),
# or None when the runs cannot tell (a claim on frames, for runs without frames).

def statistics(runs, percent):
    """Statistical quality of the runs themselves: the error of rho_L, and whether
    the blocks outlast the correlation time (re-blocking)."""
    quality = {name: error_of_rho_l(run) for name, run in runs.runs.items()}
    def how(name):
        run = runs[name]
        parts = [f"{run.seeds} seeds"] if getattr(run, "seeds", 1) > 1 else []
        if getattr(run, "folded", False):
            parts.append("gaps folded")
        return f" ({', '.join(parts)})" if parts else ""
    text = "; ".join(f"{n} {100 * e:.2f} %{how(n)}" + ("" if ok else f" (not converged: ×{g:.2f})")
                     for n, (e, g, ok) in sorted(quality.items()))
    met = max(e for e, _, _ in quality.values()) < percent / 100 and all(ok for _, _, ok in quality.values())
    return text, met


def gap_share(runs, _):
    """The slow mode behind unconverged errors at T2/T1 = 1: the two gaps are
    equivalent, and large disks move between them over many seconds."""
    shares = []
    for name in RUNS_T1:
        ensemble = runs[name]
        members = getattr(ensemble, "members", (ensemble,))
        values = []
        for run in members:  # every seed's blocks, unfolded
            blocks = run.profiles.density_blocks
            if blocks is None:
                continue
            gap = (run.Z > Z_HOT) & (run.Z < Z_COLD)
            values.extend(blocks[:, LARGE, gap].sum(axis=1) / blocks[:, LARGE, :].sum(axis=1))
        if values:
            shares.append(f"{name} {min(values):.2f}–{max(values):.2f}")
    return ("; ".join(shares), None) if shares else None


def peaks_midway(name):
    def measure(runs, within):
        p = peaks(runs[name])
        return f"peaks at Z = {p[0]:.1f}, {p[1]:.1f}", abs(p[0] - 35) <= within and periodic_distance(p[1], 75) <= within
    return measure


def small_disks_background(name):
    def measure(runs, ratio):
        a_s, a_l = amplitude(runs[name].profiles.density[SMALL]), amplitude(runs[name].profiles.density[LARGE])
        return f"A_S = {a_s:.2f}, A_L = {a_l:.2f}", a_s < a_l / ratio
    return measure


def segregation_grows_as_r_falls(runs, _):
    chain = ["r1.00_T1", "r0.99_T1", "r0.95_T1", "r0.90_T1"]
    return (", ".join(f"S({n[1:5]}) = {runs.fmt_s(n)}" for n in chain),
            all(runs.S(a)[0] < runs.S(b)[0] for a, b in zip(chain, chain[1:])))


def segregation_weaker_at_r06(runs, _):
    return (f"S(0.60) = {runs.fmt_s('r0.60_T1')}, S(0.90) = {runs.fmt_s('r0.90_T1')}",
            runs.S("r0.60_T1")[0] < runs.S("r0.90_T1")[0])


def clustering_at_r06(runs, factor):
    c10, c9, c6 = runs.C("r1.00_T1"), runs.C("r0.90_T1"), runs.C("r0.60_T1")
    if not (c10 and c9 and c6):
        return None
    return (f"C(1.00) = {c10[0]:.3f}, C(0.90) = {c9[0]:.3f} ± {c9[1]:.3f}, C(0.60) = {c6[0]:.3f} ± {c6[1]:.3f}",
            c6[0] > factor * c9[0])


def density_lower_near_lines(name):
    def measure(runs, _):
        near, mid = near_vs_midway(runs[name])
        return f"near lines {near:.2f}, midway {mid:.2f} (1 = uniform)", near < mid
    return measure


def toward_colder_line(position):
    """Distance to the cold line of position(run) falls as T2/T1 grows: it never
    grows by more than `bins` bins from one ratio to the next, and ends nearer."""
    def measure(runs, bins):
        d = {n: position(runs[n]) for n in RUNS_R099}
        step = bins * (L / len(runs[RUNS_R099[0]].profiles.z))
        ratios = [n.split("_T")[1] for n in RUNS_R099]
        return (", ".join(f"T2/T1 = {t}: {d[n]:.1f}" for t, n in zip(ratios, RUNS_R099)),
                all(d[b] <= d[a] + step for a, b in zip(RUNS_R099, RUNS_R099[1:])) and d[RUNS_R099[-1]] < d[RUNS_R099[0]])
    return measure


def segregation_grows_with_ratio(runs, _):
    ratios = [n.split("_T")[1] for n in RUNS_R099]
    return (", ".join(f"S({t}) = {runs.fmt_s(n)}" for t, n in zip(ratios, RUNS_R099)),
            all(runs.S(a)[0] < runs.S(b)[0] for a, b in zip(RUNS_R099, RUNS_R099[1:])))


def temperature_linear(runs, percent):
    lin = linearity(runs["r0.99_T9"])
    return f"largest departure {100 * lin:.1f} % of the drop across a gap", 100 * lin < percent


# --- the claims --------------------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    id: str
    statement: str              # "{threshold}" is replaced by the threshold
    measure: Callable           # measure(runs, threshold): see above
    threshold: Optional[float]  # None: a plain ordering or comparison
    kind: str = "claim"         # "claim": PASS or FAIL, and FAIL sets exit 1;
                                # "target": PASS or NOT MET at paper quality, else no verdict;
                                # "observation": reported, no verdict
    below_paper: str = ""       # a target's statement below paper quality


CLAIMS = [
    Claim("statistics",
          "Statistics: the error of ρ_L is below {threshold:g} % of its peak in every run, "
          "and the blocks outlast the correlation time",
          statistics, 3, kind="target",
          below_paper="Statistics ({quality} quality: not held to the {threshold:g} % of the paper quality)"),
    Claim("gap-share",
          "Observed (T2/T1 = 1): share of the large disks in the gap Z = 15…55 over the blocks of every seed "
          "(0.50 = even); a drifting share is the slow mode that folding the two gaps takes out",
          gap_share, None, kind="observation"),
    # T2/T1 = 1: large disks in the cold regions midway between the lines.
    *[Claim(f"peaks-midway-{n}",
            f"{n}: ρ_L peaks midway between the lines (Z ≈ 35 and 75, within ±{{threshold:g}})",
            peaks_midway(n), 5) for n in ("r0.99_T1", "r0.95_T1", "r0.90_T1")],
    *[Claim(f"small-background-{n}",
            f"{n}: small disks are a background with much smaller density variation (A_S < A_L / {{threshold:g}})",
            small_disks_background(n), 2) for n in ("r0.99_T1", "r0.95_T1")],
    # Segregation grows as r falls from 1.0 to 0.9, and is weaker at 0.6.
    Claim("segregation-r", "Segregation grows as r falls: S(1.0) < S(0.99) < S(0.95) < S(0.90)",
          segregation_grows_as_r_falls, None),
    Claim("segregation-r0.6", "Segregation is weaker at r = 0.6 than at r = 0.9: S(0.60) < S(0.90)",
          segregation_weaker_at_r06, None),
    Claim("clustering-r0.6", "Clustering appears at r = 0.6: C(0.60) > {threshold:g} C(0.90)",
          clustering_at_r06, 2),
    # Density lower near the lines ("hot") than between them.
    *[Claim(f"density-near-lines-{n}", f"{n}: total density lower near the lines than midway between them",
            density_lower_near_lines(n), None) for n in ("r0.99_T1", "r0.95_T1", "r0.90_T1", "r0.60_T1")],
    # r = 0.99, growing T2/T1: toward the colder line; stronger; linear temperature.
    Claim("peak-toward-cold",
          "The ρ_L peak moves toward the colder line Z1 = 55 as T2/T1 grows "
          "(distance never grows by more than a bin)",
          toward_colder_line(lambda run: min(periodic_distance(z, Z_COLD) for z in peaks(run))), 1),
    Claim("cold-region-toward-cold", "The cold region (minimum of τ_S) moves toward the colder line as T2/T1 grows",
          toward_colder_line(lambda run: periodic_distance(tau_min_position(run), Z_COLD)), 1),
    Claim("segregation-ratio", "Segregation grows with T2/T1: S(1) < S(2) < S(3) < S(5) < S(9) at r = 0.99",
          segregation_grows_with_ratio, None),
    Claim("linear-temperature",
          "At T2/T1 = 9 the temperature between the lines is close to linear "
          "(departure < {threshold:g} % of the drop)",
          temperature_linear, 10),
]


def rows(runs, quality):
    """(statement, measured, verdict, kind) for each record the runs can tell, in table order."""
    out = []
    for claim in CLAIMS:
        result = claim.measure(runs, claim.threshold)
        if result is None:
            continue
        measured, holds = result
        statement = claim.statement
        if claim.kind == "claim":
            verdict = "PASS" if holds else "FAIL"
        elif claim.kind == "target" and quality == "paper":
            verdict = "PASS" if holds else "NOT MET"
        else:
            verdict = "—"
            statement = claim.below_paper or statement
        out.append((statement.format(threshold=claim.threshold, quality=quality), measured, verdict, claim.kind))
    return out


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
    ensembles = load_sweep(folder)
    runs = Runs({name: ensembles[name] for name in sorted(set(RUNS_T1 + RUNS_R099))}, quality)
    table = rows(runs, quality)

    # A quality target is reported (met or not), but the claims are what pass or fail.
    failed = sum(1 for r in table if r[3] == "claim" and r[2] == "FAIL")
    judged = sum(1 for r in table if r[3] == "claim")
    target = next((r[2] for r in table if r[3] == "target" and r[2] != "—"), None)
    with open(output, "w") as out:
        out.write("# The paper's claims, measured\n\n")
        seeds = sorted({r.seeds for r in runs.runs.values()})
        out.write(f"Runs in `{folder}`, {'/'.join(map(str, seeds))} seeds per scene: each scene's profiles are the "
                  "mean over its seeds, and its errors the seed-to-seed standard errors. At T2/T1 = 1 each seed's "
                  "profiles are folded onto one gap first (both gaps averaged: Z and Z + 40 are equivalent by "
                  "symmetry), which doubles the statistics and takes out the slow exchange of large disks between "
                  "the gaps; the unfolded profiles are in `sweep.h5` and `figure2_unfolded.png`. ")
        out.write(f"Measures defined in `tools/paper/claims.py`. "
                  f"Quality: {quality}. {judged - failed} of {judged} claims pass"
                  + {"PASS": "; the statistical target is met (first row)",
                     "NOT MET": "; the statistical target is NOT MET (first row)"}.get(target, "")
                  + ".\n\n")
        out.write("| claim | measured | verdict |\n|---|---|---|\n")
        for text, measured, verdict, _ in table:
            out.write(f"| {text} | {measured} | {verdict} |\n")
    print(f"claims: {judged - failed} of {judged} pass"
          + {"PASS": ", statistical target met", "NOT MET": ", statistical target NOT MET"}.get(target, "")
          + f"; wrote {output}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
