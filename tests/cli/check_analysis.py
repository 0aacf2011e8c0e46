#!/usr/bin/python3
"""Checks a `granmovie analyze` file against its run file, read with h5py alone
and tools/paper's own code: the measures S and C against claims.py's
functions (the paper's definitions, computed there first), the datasets'
shapes against the run, g(r) near 1 far from contact, the cluster counts
summing to the disks.

    check_analysis.py RUN.h5 ANALYSIS.h5 SRC_DIR [--frames FIRST END]
"""
import math
import os
import sys

import h5py
import numpy as np


def fail(message):
    sys.exit(f"check_analysis: {message}")


def main():
    run_path, analysis_path, src = sys.argv[1:4]
    sys.path.insert(0, os.path.join(src, "tools", "paper"))
    import claims  # noqa: E402
    import runfile  # noqa: E402
    run = runfile.load(run_path)
    frames = len(run.frame_times)
    first, end = 0, frames
    if "--frames" in sys.argv:
        at = sys.argv.index("--frames")
        first, end = int(sys.argv[at + 1]), int(sys.argv[at + 2])
    S = len(run.species)
    N = len(run.particle_species)
    with h5py.File(analysis_path, "r") as f:
        if f.attrs["format"] != "granmovie-analysis" and f.attrs["format"] != b"granmovie-analysis":
            fail("format attribute")
        if (int(f.attrs["first_frame"]), int(f.attrs["end_frame"])) != (first, end):
            fail(f"frames {f.attrs['first_frame']}..{f.attrs['end_frame']}, expected {first}..{end}")
        F = end - first
        np.testing.assert_allclose(f["frame_time"][:], run.frame_times[first:end], rtol=0, atol=0)
        # g(r): [S, S, R], symmetric, near 1 over the last fifth of its range (the gas is dilute there).
        g = f["rdf/g"][:]
        if g.shape[:2] != (S, S) or g.shape[2] != len(f["rdf/r"]):
            fail(f"/rdf/g has shape {g.shape}")
        np.testing.assert_array_equal(g, g.transpose(1, 0, 2))
        if f["rdf/r_edges"][-1] < 10 * run.species.radius.max() * 0.999:
            fail("g(r) stops short of 5 largest diameters")
        tail = g[0, 0, -len(f["rdf/r"]) // 5:]
        if abs(tail.mean() - 1) > 0.1:
            fail(f"g_SS far from contact is {tail.mean():.3f}, not about 1")
        # Clusters: each frame's histogram holds every disk once.
        histogram = f["clusters/size_histogram"][:]
        sizes = np.arange(1, histogram.shape[1] + 1)
        if histogram.shape[0] != F or not np.all(histogram @ sizes == N):
            fail("a frame's cluster sizes do not sum to the disks")
        np.testing.assert_array_equal(histogram.sum(axis=1), f["clusters/count"][:])
        np.testing.assert_allclose(f["clusters/mean_size"][:], N / f["clusters/count"][:], rtol=1e-12)
        # MSD: [F, S], 0 at the first frame.
        msd = f["msd/value"][:]
        if msd.shape != (F, S) or np.any(msd[0] != 0):
            fail(f"/msd/value has shape {msd.shape} or is not 0 at the first frame")
        # Velocities: every species' density integrates to the share inside the bins.
        v, density = f["velocities/v"][:], f["velocities/density"][:]
        for s in range(S):
            inside = 1 - f["velocities/outside"][s] / f["velocities/samples"][s]
            if abs(density[s].sum() * (v[s, 1] - v[s, 0]) - inside) > 1e-9:
                fail(f"species {s}: the velocity density does not integrate to its share inside")
        # The measures, as claims.py computes them on the same run (its frames all).
        measures = f["measures"]
        value, error = claims.clustering(run) if (first, end) == (0, frames) else (None, None)
        if value is not None:
            if not math.isclose(measures.attrs["clustering"], value, rel_tol=1e-12):
                fail(f"C = {measures.attrs['clustering']!r}, claims.py {value!r}")
            if not math.isclose(measures.attrs["clustering_error"], error, rel_tol=1e-9):
                fail(f"C's error = {measures.attrs['clustering_error']!r}, claims.py {error!r}")
        s_value, _ = claims.segregation(run)
        if not math.isclose(measures.attrs["segregation"], s_value, rel_tol=1e-12):
            fail(f"S = {measures.attrs['segregation']!r}, claims.py {s_value!r}")
    print(f"check_analysis: {analysis_path}: S = {s_value:.6f}, C = {value}, as claims.py")


if __name__ == "__main__":
    main()
