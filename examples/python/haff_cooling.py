#!/usr/bin/env python3
"""Quenches the paper's gas and fits Haff's law to its temperature.

The paper's box (1176 small and 120 large disks, area fraction 0.2) without
its heat-reservoir lines, started at temperature T0 = 1 with restitution r:
left to itself the gas cools. While it stays homogeneous, each collision
takes a fraction (1 - r^2)/4 of the relative kinetic energy along the
line of centres and the collision rate grows as sqrt(T), so

    dT/dt = -T^(3/2) / (t0 sqrt(T0))   =>   T(t) = T0 / (1 + t/t0)^2

(Haff, J. Fluid Mech. 134, 401 (1983)); 1/sqrt(T) is a straight line in t,
fitted here by least squares. The same law fixes how the collisions add
up: their rate goes as sqrt(T), so C(t) = C' t0 ln(1 + t/t0), and
C(t) / ln(1 + t/t0) is constant with the fitted t0 — a check with the
engine's own counter. The script shows frames along the way, plots T(t)
with the fit, and prints T0, t0, the fit's largest relative error and the
spread of C / ln(1 + t/t0).

Near r = 1 the gas stays homogeneous for many t0 (r = 0.98: t0 = 0.05 s);
at r = 0.9 the mixture's two temperatures part at once and clusters come
soon, and the law holds only roughly.

    PYTHONPATH=build/python python3 examples/python/haff_cooling.py -o out/haff
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only: runs where there is no display
import matplotlib.pyplot as plt
import numpy as np

import granmovie as gm

HERE = pathlib.Path(__file__).resolve().parent
PAPER = HERE.parents[1] / "assets/scenes/paper/r0.95_T1.toml"


def temperature(frame):
    """<m v^2 / 2> over all disks (mass units (m/s)^2): the granular temperature in 2D."""
    mass = frame.species_mass[frame.species]
    return float(np.mean(0.5 * mass * np.sum(frame.velocity**2, axis=1)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("-o", "--output", default="out/haff", help="folder for the figures")
    parser.add_argument("--restitution", type=float, default=0.98)
    parser.add_argument("--duration", type=float, default=0.5, help="s of simulated cooling")
    parser.add_argument("--samples", type=int, default=40, help="temperatures measured along the way")
    parser.add_argument("--scene", default=str(PAPER))
    args = parser.parse_args()
    out = pathlib.Path(args.output)
    out.mkdir(parents=True, exist_ok=True)

    scene = gm.Scene.load(args.scene, set=[
        "reservoir=[]",  # no heat reservoirs: the gas cools freely
        f"collisions.restitution={args.restitution}",
        "run.warmup=0", f"run.duration={args.duration}",
        f"frames.interval={args.duration / 4}",
    ])
    sim = gm.Simulation(scene)
    times = np.linspace(0, args.duration, args.samples + 1)
    temps, collisions, shown = [], [], []
    for t in times:
        sim.run(until=float(t))
        frame = sim.frame()
        temps.append(temperature(frame))
        collisions.append(sim.collisions)
        if np.any(np.isclose(t, scene.frame_times)):
            shown.append(frame)
    temps = np.array(temps)

    # Haff's law: 1/sqrt(T) = (1 + t/t0)/sqrt(T0), a line a + b t.
    b, a = np.polyfit(times, 1 / np.sqrt(temps), 1)
    T0, t0 = 1 / a**2, a / b
    haff = T0 / (1 + times / t0) ** 2
    worst = float(np.max(np.abs(temps / haff - 1)))
    per_log = np.array(collisions[1:]) / np.log1p(times[1:] / t0)
    spread = float(per_log.max() / per_log.min() - 1)
    print(f"Haff's law fit: T0 = {T0:.4f}, t0 = {t0:.4f} s; largest relative error {worst:.3%} "
          f"over {len(times)} samples to t = {args.duration} s; collisions / ln(1 + t/t0) within {spread:.2%} "
          f"({sim.collisions} collisions)")

    fig, axes = plt.subplots(1, len(shown), figsize=(3 * len(shown), 3.6))
    for ax, frame in zip(np.atleast_1d(axes), shown):
        ax.imshow(gm.render(frame, set=["render.width=300", "render.height=300"]))
        ax.set_title(f"t = {frame.time:.2f} s, T = {temperature(frame):.3f}")
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(out / "frames.png", dpi=100)

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.loglog(1 + times / t0, temps, "o", ms=3, label="simulation")
    ax.loglog(1 + times / t0, haff, "-", label=f"Haff: T0 / (1 + t/t0)^2, t0 = {t0:.3g} s")
    ax.set_xlabel("1 + t / t0")
    ax.set_ylabel("T (mass units (m/s)$^2$)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "haff.png", dpi=100)
    print(f"wrote {out / 'frames.png'} and {out / 'haff.png'}")
    return worst, spread


if __name__ == "__main__":
    main()
