#!/usr/bin/python3
"""granmovie's SSIM against scikit-image's, on frames granmovie draws.

    check_ssim.py GRANMOVIE_BIN_DIR SOURCE_DIR

The reference is skimage.metrics.structural_similarity with the parameters of
Wang et al. (2004) that granmovie uses: an 11 x 11 Gaussian window of sigma
1.5 px, K1 = 0.01, K2 = 0.03, data range 255, population (not sample)
covariances, each of R, G, B, averaged. The two implementations differ only
in the order of their floating-point sums: they must agree to 1e-9.
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from matplotlib import image as mpimg
from skimage.metrics import structural_similarity

TOLERANCE = 1e-9


def read_rgb(path):
    # matplotlib reads 8-bit PNGs as floats k / 255, exactly: back to levels.
    return np.rint(mpimg.imread(path)[:, :, :3] * 255.0).astype(np.float64)


def main():
    granmovie = os.path.join(sys.argv[1], "granmovie")
    scene = os.path.join(sys.argv[2], "assets/scenes/tests/small_mixture.toml")
    with tempfile.TemporaryDirectory(prefix="granmovie-ssim-") as work:
        def run(*args):
            subprocess.run([granmovie, *args], check=True, cwd=work, capture_output=True, timeout=120)

        run("run", scene, "-o", "run", "--quiet")
        # Pairs from nearly equal (aliased against anti-aliased edges) to unlike (other frames),
        # in colour (a colour map) and at a size that is not square.
        run("render", "run/run.h5", "-o", "a.png", "--set", "render.width=301", "--set", "render.height=257")
        run("render", "run/run.h5", "-o", "b.png", "--set", "render.width=301", "--set", "render.height=257",
            "--set", "render.antialias=false")
        run("render", "run/run.h5", "--frame", "4", "-o", "e.png", "--set", "render.width=301",
            "--set", "render.height=257")
        run("render", "run/run.h5", "--frame", "4", "-o", "c.png", "--set", "render.width=301",
            "--set", "render.height=257", "--set", 'render.color_by="speed"')
        run("render", "run/run.h5", "--frame", "9", "-o", "d.png", "--set", "render.width=301",
            "--set", "render.height=257", "--set", 'render.color_by="speed"')
        failures = []
        for x, y in (("a.png", "b.png"), ("a.png", "e.png"), ("c.png", "d.png"), ("a.png", "a.png")):
            p = subprocess.run([granmovie, "compare", x, y, "--min-ssim", "-1", "--threshold", "255", "--json"],
                               cwd=work, capture_output=True, text=True, timeout=60, check=True)
            ours = json.loads(p.stdout)["goldens"][0]["comparison"]["ssim"]
            theirs = structural_similarity(read_rgb(os.path.join(work, x)), read_rgb(os.path.join(work, y)),
                                           channel_axis=2, gaussian_weights=True, sigma=1.5,
                                           use_sample_covariance=False, data_range=255, K1=0.01, K2=0.03)
            ok = abs(ours - theirs) <= TOLERANCE
            print(f"{x} {y}: granmovie {ours:.12f}, scikit-image {theirs:.12f} {'ok' if ok else 'DIFFER'}")
            if not ok:
                failures.append((x, y))
        if failures:
            sys.exit(1)
        print("ssim ok")


if __name__ == "__main__":
    main()
