#!/usr/bin/python3
"""A rough run's GSD export read back by gsd.hoomd: each frame's orientation,
moment of inertia and angular momentum against the run file, in HOOMD-blue's
2D conventions (docs/export.md): q = (cos(phi/2), 0, 0, sin(phi/2)),
moment_inertia = (0, 0, I), angmom = 2 q (x) (0, 0, 0, I w); HOOMD's body
angular momentum 1/2 (q* (x) p) must come back as (0, 0, 0, I w).

    check_rough_export.py RUN.h5 OUT.gsd
"""
import sys

import gsd.hoomd
import h5py
import numpy as np


def product(a, b):  # quaternions (real, i, j, k), row by row
    w1, x1, y1, z1 = a.T
    w2, x2, y2, z2 = b.T
    return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=1)


def main(run_path, gsd_path):
    with h5py.File(run_path, "r") as f:
        omega, phi = f["frames/angular_velocity"][:], f["frames/orientation"][:]
        inertia = f["particles/moment_of_inertia"][:] * 1e6  # mass units mm^2
    with gsd.hoomd.open(gsd_path, "rb") as t:
        assert len(t) == len(omega), (len(t), len(omega))
        for k, frame in enumerate(t):
            q = frame.particles.orientation.astype(float)
            np.testing.assert_allclose(q[:, 0], np.cos(phi[k] / 2), atol=1e-6)
            np.testing.assert_allclose(q[:, 3], np.sin(phi[k] / 2), atol=1e-6)
            np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, atol=1e-6)
            np.testing.assert_allclose(frame.particles.moment_inertia[:, 2], inertia, rtol=1e-6)
            p = frame.particles.angmom.astype(float)
            conj = q * np.array([1, -1, -1, -1])
            body = 0.5 * product(conj, p)
            scale = np.abs(inertia * omega[k]).max()
            np.testing.assert_allclose(body[:, 3], inertia * omega[k], atol=1e-5 * scale)
            np.testing.assert_allclose(body[:, :3], 0, atol=1e-5 * scale)
    print(f"{gsd_path}: {len(omega)} frames of spins as HOOMD-blue reads them")


if __name__ == "__main__":
    main(*sys.argv[1:])
