#!/usr/bin/python3
"""3D dam break (cases/dambreak_3d): wall pressure at P1 and P2 against Buchner (2002).

usage: dambreak_3d.py OUTDIR [--validation DIR] [--out-prefix PATH] [--height 0.6]

Reads OUTDIR/series.h5 (/probes/P1, /probes/P2) and the experimental series
(buchner2002_dambreak2d_P{1,2}_trixiparticles.csv in --validation, default
../shared/validation beside the repository). Plots P/(rho g H) against t sqrt(g/H) for both
probes, renders side views at t = 0.50 s and 0.76 s coloured by pressure, and prints the
peak pressures and peak times with their errors, raw and over a 10 ms running mean (MPS pressure is spiky; the
experimental series is sampled every ~25 ms), and the arrival time (first tau where the
running mean exceeds 0.05 rho g H). Writes <out-prefix>_pressure.png,
<out-prefix>_snapshots.png and <out-prefix>.md (default prefix OUTDIR/dambreak_3d).
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_fields import draw_particles, field_files  # noqa: E402
from validation_series import (DEFAULT_VALIDATION, G, nearest_frame, peak, probe, read_csv,  # noqa: E402
                               running_mean)

SMOOTH = 0.010  # s: running mean for the smoothed peaks
ARRIVAL = 0.05  # P / (rho g H) that marks the arrival of the water at a probe


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--validation", default=DEFAULT_VALIDATION)
    ap.add_argument("--out-prefix")
    ap.add_argument("--height", type=float, default=0.6, help="water column height H [m]")
    ap.add_argument("--rho", type=float, default=1000.0)
    a = ap.parse_args()
    prefix = a.out_prefix or os.path.join(a.outdir, "dambreak_3d")
    series = os.path.join(a.outdir, "series.h5")
    if not os.path.exists(series):
        sys.exit(f"dambreak_3d: no {series}")
    scale_t, scale_p = np.sqrt(G / a.height), a.rho * G * a.height

    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    rows = ["| probe | exp. peak P/(rho g H) | sim. peak | error | sim. 10 ms mean peak | error | exp. peak tau | "
            "sim. peak tau (10 ms mean) | tau error | exp. arrival tau | sim. arrival tau |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for ax, name in zip(axes, ("P1", "P2")):
        t, p = probe(series, name)
        tau, ps = t * scale_t, p / scale_p
        pm = running_mean(t, p, SMOOTH) / scale_p
        _, d = read_csv(os.path.join(a.validation, f"buchner2002_dambreak2d_{name}_trixiparticles.csv"))
        te, pe = d[:, 0], d[:, 1]
        ax.plot(te, pe, "k.", ms=4, label=f"Buchner (2002), {name}")
        ax.plot(tau, ps, "r-", lw=0.5, alpha=0.5, label=f"mrmps, {name}")
        ax.plot(tau, pm, "b-", lw=1.2, label=f"mrmps, {name}, {1000 * SMOOTH:.0f} ms running mean")
        ax.set_ylabel("P / (rho g H)")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        # Peaks over the experimental window; arrival: first crossing of ARRIVAL.
        ie = int(np.argmax(pe))
        arrival_e = te[np.argmax(pe > ARRIVAL)]
        wet = pm > ARRIVAL
        arrival_s = f"{tau[np.argmax(wet)]:.2f}" if wet.any() else "never"
        if tau.max() >= te[ie]:
            raw, _ = peak(tau, ps, te.min() - 0.5, te.max())
            mean, tmean = peak(tau, pm, te.min() - 0.5, te.max())
            rows.append(f"| {name} | {pe[ie]:.3f} | {raw:.3f} | {100 * (raw / pe[ie] - 1):+.1f}% | {mean:.3f} | "
                        f"{100 * (mean / pe[ie] - 1):+.1f}% | {te[ie]:.2f} | {tmean:.2f} | {tmean - te[ie]:+.2f} | "
                        f"{arrival_e:.2f} | {arrival_s} |")
        else:
            rows.append(f"| {name} | {pe[ie]:.3f} | (run ends at tau {tau.max():.2f}, before the peak) | | | | "
                        f"{te[ie]:.2f} | | | {arrival_e:.2f} | {arrival_s} |")
    axes[-1].set_xlabel("t sqrt(g / H)")
    fig.suptitle(f"3D dam break, wall pressure ({os.path.basename(os.path.normpath(a.outdir))})", fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + "_pressure.png", dpi=130)
    plt.close(fig)

    files = field_files(a.outdir)
    if files:
        fig, axes = plt.subplots(2, 1, figsize=(9, 5.5))
        pc = None
        for ax, t in zip(axes, (0.50, 0.76)):
            fr = nearest_frame(a.outdir, t)
            pc = draw_particles(ax, fr["position"], fr["kind"], fr["size"], fr["pressure"],
                                clim=(0, 0.5 * scale_p), cmap="jet")
            ax.set_title(f"t = {fr['time']:.2f} s (side view x-z, fluid)", fontsize=9)
        fig.colorbar(pc, ax=axes, label="pressure (Pa)", shrink=0.8)
        fig.savefig(prefix + "_snapshots.png", dpi=130)
        plt.close(fig)
    table = "\n".join(rows)
    print(table)
    with open(prefix + ".md", "w") as f:
        f.write(table + "\n")
    print(f"figures: {prefix}_pressure.png, {prefix}_snapshots.png")


if __name__ == "__main__":
    main()
