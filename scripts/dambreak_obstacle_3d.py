#!/usr/bin/python3
"""3D dam break with a box obstacle (cases/dambreak_obstacle_3d): MARIN / SPHERIC Test 2.

usage: dambreak_obstacle_3d.py OUTDIR [--validation DIR] [--out-prefix PATH]

Reads OUTDIR/series.h5 (/probes/P1..P8, /gauges/H1..H4) and the experimental series in
--validation (default ../shared/validation beside the repository):
marin_spheric2_pressure_P1-P8_fullrate_0-2s.csv (peaks before 2 s), ..._every5th.csv (after),
marin_spheric2_heights_every10th.csv (columns named by the gauge's x, GEOMETRY.md).
When series.h5 has no gauges (a run of a case file without them), the heights are computed
from the field files with the solver's definition (validation_series.gauge_level).

Writes <prefix>_pressure.png (P1..P8 against t), <prefix>_heights.png (H1..H4),
<prefix>_snapshots.png (side views of the central slice coloured by pressure) and <prefix>.md (peak pressure and
time per probe against the experiment, raw and over a 10 ms running mean; RMS height error per
gauge). Default prefix OUTDIR/dambreak_obstacle_3d.
"""
import argparse
import os
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_fields import draw_particles, field_files  # noqa: E402
from validation_series import (DEFAULT_VALIDATION, G, gauge, gauge_level, nearest_frame, peak, probe,  # noqa: E402
                               read_csv, running_mean)

PROBES = [f"P{k}" for k in range(1, 9)]
GAUGES = {"H1": 0.496, "H2": 0.992, "H3": 1.488, "H4": 2.638}  # x [m], GEOMETRY.md; y = 0.5
GAUGE_Y = 0.5
SMOOTH = 0.010  # s: running mean for the smoothed peaks (MPS pressure is spiky)


def experiment_pressure(vdir):
    """t and {probe: pressure}: the full-rate file up to 2 s, then every 5th row."""
    _, full = read_csv(os.path.join(vdir, "marin_spheric2_pressure_P1-P8_fullrate_0-2s.csv"))
    names, sparse = read_csv(os.path.join(vdir, "marin_spheric2_pressure_P1-P8_every5th.csv"))
    d = np.vstack([full, sparse[sparse[:, 0] > full[:, 0].max()]])
    return d[:, 0], {n.split("_")[0]: d[:, i] for i, n in enumerate(names) if i > 0}


def experiment_heights(vdir):
    names, d = read_csv(os.path.join(vdir, "marin_spheric2_heights_every10th.csv"))
    out = {}
    for i, n in enumerate(names[1:], start=1):  # 'H_x0.496_m(file_H3)': by x, not by file label
        x = float(n.split("_x")[1].split("_m")[0])
        name = min(GAUGES, key=lambda g: abs(GAUGES[g] - x))
        out[name] = d[:, i]
    return d[:, 0], out


def heights_from_fields(outdir):
    """{gauge: (t, height)} from the field files (solver definition; floor z = 0)."""
    rows = []
    for f in field_files(outdir):
        with h5py.File(f, "r") as h:
            pos, kind, size = h["position"][:].reshape(-1, 3), h["kind"][:], h["size"][:]
            rows.append([float(h.attrs["time"])] +
                        [gauge_level(pos, kind, size, (x, GAUGE_Y), 0.0) for x in GAUGES.values()])
    r = np.array(rows)
    return {g: (r[:, 0], r[:, 1 + k]) for k, g in enumerate(GAUGES)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--validation", default=DEFAULT_VALIDATION)
    ap.add_argument("--out-prefix")
    a = ap.parse_args()
    prefix = a.out_prefix or os.path.join(a.outdir, "dambreak_obstacle_3d")
    series = os.path.join(a.outdir, "series.h5")
    if not os.path.exists(series):
        sys.exit(f"dambreak_obstacle_3d: no {series}")
    run = os.path.basename(os.path.normpath(a.outdir))

    # Pressure at P1..P8.
    te, pe = experiment_pressure(a.validation)
    sim = {n: probe(series, n) for n in PROBES}
    t_end = max(t.max() for t, _ in sim.values())
    tmax = min(t_end, te.max())
    fig, axes = plt.subplots(4, 2, figsize=(11, 10), sharex=True)
    rows = ["| probe | exp. peak [Pa] | exp. t [s] | mrmps peak [Pa] | mrmps t [s] | peak error | t error | "
            f"exp. {1000 * SMOOTH:.0f} ms mean peak | mrmps {1000 * SMOOTH:.0f} ms mean peak | error |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for ax, n in zip(axes.T.ravel(), PROBES):
        t, p = sim[n]
        we = te <= tmax
        ax.plot(te[we], pe[n][we], "k-", lw=0.6, label=f"experiment {n}")
        ax.plot(t, p, "r-", lw=0.6, alpha=0.8, label=f"mrmps {n}")
        ax.set_ylabel("P [Pa]")
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
        ep, et = peak(te, pe[n], 0, tmax)
        sp, st = peak(t, p, 0, tmax)
        eps, _ = peak(te, running_mean(te, pe[n], SMOOTH), 0, tmax)
        sps, _ = peak(t, running_mean(t, p, SMOOTH), 0, tmax)
        rows.append(f"| {n} | {ep:.0f} | {et:.3f} | {sp:.0f} | {st:.3f} | {100 * (sp / ep - 1):+.0f}% | "
                    f"{st - et:+.3f} s ({100 * (st / et - 1):+.0f}%) | {eps:.0f} | {sps:.0f} | "
                    f"{100 * (sps / eps - 1):+.0f}% |")
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
        ax.set_xlim(0, tmax)
    fig.suptitle(f"MARIN dam break with box: pressure on the box, front face P1-P4 (left), top P5-P8 (right) ({run})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + "_pressure.png", dpi=120)
    plt.close(fig)

    # Heights at H1..H4.
    th, he = experiment_heights(a.validation)
    sim_h = {g: gauge(series, g) for g in GAUGES}
    source = "series.h5 /gauges"
    if any(v is None for v in sim_h.values()):
        sim_h = heights_from_fields(a.outdir)
        source = "field files (the solver's gauge definition, every field output)"
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    hrows = ["| gauge | x [m] | samples | RMS error [m] | exp. max [m] | RMS / exp. max | mean error [m] |",
             "|---|---|---|---|---|---|---|"]
    for ax, g in zip(axes, GAUGES):
        t, h = sim_h[g]
        w = th <= tmax
        ax.plot(th[w], he[g][w], "k-", lw=0.8, label=f"experiment {g} (x = {GAUGES[g]})")
        ax.plot(t, h, "r.-", lw=0.6, ms=2, label=f"mrmps {g}")
        ax.set_ylabel("height [m]")
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
        inside = t <= th.max()
        diff = h[inside] - np.interp(t[inside], th, he[g])
        rms, emax = float(np.sqrt(np.mean(diff ** 2))), float(he[g][w].max())
        hrows.append(f"| {g} | {GAUGES[g]} | {inside.sum()} | {rms:.4f} | {emax:.3f} | {100 * rms / emax:.0f}% | "
                     f"{diff.mean():+.4f} |")
    axes[-1].set_xlabel("t [s]")
    axes[-1].set_xlim(0, tmax)
    fig.suptitle(f"MARIN dam break with box: water height ({run}; mrmps from {source.split(' (')[0]})", fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + "_heights.png", dpi=120)
    plt.close(fig)

    # Snapshots: side views of the slice |y - 0.5| <= 0.2 m (through the box and the probes,
    # y = 0.471), coloured by pressure.
    files = field_files(a.outdir)
    if files:
        times = [t for t in (0.3, 0.45, 0.6, 1.0, 1.5, 2.0) if t <= t_end + 1e-9][:4]
        fig, axes = plt.subplots(len(times), 1, figsize=(10, 1.9 * len(times) + 0.8), constrained_layout=True)
        axes = np.atleast_1d(axes)
        pc = None
        for ax, t in zip(axes, times):
            fr = nearest_frame(a.outdir, t)
            pos = fr["position"].reshape(-1, 3)
            s = np.abs(pos[:, 1] - GAUGE_Y) <= 0.2
            pc = draw_particles(ax, pos[s], fr["kind"][s], fr["size"][s], fr["pressure"][s], clim=(0, 6000),
                                cmap="jet", limits=False)
            ax.add_patch(plt.Rectangle((0.66, 0.0), 0.16, 0.16, fc="none", ec="k", lw=1.2))  # the box
            ax.set_xlim(0, 3.24)
            ax.set_ylim(0, 0.7)
            ax.set_title(f"t = {fr['time']:.2f} s: side view x-z of the fluid with |y - 0.5| <= 0.2 m, box outlined",
                         fontsize=9)
        fig.colorbar(pc, ax=list(axes), label="pressure (Pa)", shrink=0.8)
        fig.savefig(prefix + "_snapshots.png", dpi=120)
        plt.close(fig)

    text = (f"Run {run}, to t = {t_end:.3f} s; experiment over 0-{tmax:.3f} s.\n\n" + "\n".join(rows) +
            f"\n\nWater heights (mrmps from {source}; RMS over the mrmps samples against the "
            "experiment interpolated to their times):\n\n" + "\n".join(hrows) + "\n")
    print(text)
    with open(prefix + ".md", "w") as f:
        f.write(text)
    print(f"figures: {prefix}_pressure.png, {prefix}_heights.png, {prefix}_snapshots.png")


if __name__ == "__main__":
    main()
