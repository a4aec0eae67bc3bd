#!/usr/bin/python3
"""3D dam break (cases/dambreak_3d): wall pressure at P1 and P2 against Buchner (2002).

usage: dambreak_3d.py OUTDIR [OUTDIR ...] [--validation DIR] [--out-prefix PATH] [--height H] [--rho RHO]

Reads OUTDIR/series.h5 (/probes/P1, /probes/P2) and the experimental series
(buchner2002_dambreak2d_P{1,2}_trixiparticles.csv in --validation, default
../shared/validation beside the repository). Plots P/(rho g H) against t sqrt(g/H) for both
probes, renders side views at t = 0.50 s and 0.76 s coloured by pressure, and prints the
peak pressures and peak times with their errors, raw and over a 10 ms running mean (MPS pressure is spiky; the
experimental series is sampled every ~25 ms), and the arrival time (first tau where the
running mean exceeds 0.05 rho g H). Writes <out-prefix>_pressure.png,
<out-prefix>_snapshots.png and <out-prefix>.md (default prefix OUTDIR/dambreak_3d). H, rho and
g are the first run's (OUTDIR/resolved.yaml: the initial water height, fluid.density,
|fluid.gravity|) unless --height and --rho are given.

With several OUTDIRs (an ensemble: runs of one case that differ only at round-off, e.g. in
-pressure_ksp_rtol or the rank count), the table has a row per run and probe, then per probe
the mean, standard deviation and range of the errors over the runs; the plot shows each run's
running mean and the ensemble's; the snapshots are the first run's; the default prefix is
the first OUTDIR's.
"""
import argparse
import os
import sys

import numpy as np

from mrmps_post import case, fields, plotting, series, validation
from mrmps_post.signals import peak, running_mean

SMOOTH = 0.010  # s: running mean for the smoothed peaks
ARRIVAL = 0.05  # P / (rho g H) that marks the arrival of the water at a probe
SNAPSHOTS = (0.50, 0.76)  # s: the side views
IMPACT_LEVEL = 0.3  # P / (rho g H): the first rise of P1 above it times the first impact
IMPACT_WINDOW = (2.4, 3.2)  # tau: the first impact at P1 in the experiment


def first_impact(tau, p, te, pe):
    """P1's first impact: the first tau where p exceeds IMPACT_LEVEL, and the largest p over
    IMPACT_WINDOW, each beside the experiment's (te, pe); None where a signal never rises."""
    def rise(t, v):
        up = np.nonzero(v > IMPACT_LEVEL)[0]
        return float(t[up[0]]) if len(up) else None

    def window_max(t, v):
        w = (t >= IMPACT_WINDOW[0]) & (t <= IMPACT_WINDOW[1])
        return float(v[w].max()) if w.any() else None

    return {"rise": rise(tau, p), "rise_exp": rise(te, pe), "peak": window_max(tau, p),
            "peak_exp": window_max(te, pe)}


def impact_line(label, imp):
    """A line of the first-impact table (P1)."""
    rise = "never" if imp["rise"] is None else f"{imp['rise']:.2f} ({imp['rise'] - imp['rise_exp']:+.2f})"
    peak = "–" if imp["peak"] is None else f"{imp['peak']:.3f} ({100 * (imp['peak'] / imp['peak_exp'] - 1):+.1f}%)"
    return f"| {label} | {imp['rise_exp']:.2f} | {rise} | {imp['peak_exp']:.3f} | {peak} |"


def probe_result(outdir, name, exp, scale_t, scale_p):
    """One run's signal at probe `name` and its peaks, against the experiment (te, pe)."""
    te, pe = exp
    g = series.read_series(outdir).probe(name)
    t, p = g["time"], g["pressure"]
    r = {"tau": t * scale_t, "raw_series": p / scale_p, "mean_series": running_mean(t, p, SMOOTH) / scale_p}
    wet = r["mean_series"] > ARRIVAL
    r["arrival"] = float(r["tau"][np.argmax(wet)]) if wet.any() else float("nan")
    r["complete"] = r["tau"].max() >= te[int(np.argmax(pe))]
    if r["complete"]:  # peaks over the experimental window
        r["raw"], _ = peak(r["tau"], r["raw_series"], te.min() - 0.5, te.max())
        r["mean"], r["tmean"] = peak(r["tau"], r["mean_series"], te.min() - 0.5, te.max())
    return r


def table_row(label, name, exp, r):
    te, pe = exp
    ie = int(np.argmax(pe))
    arrival_e = te[np.argmax(pe > ARRIVAL)]
    arrival_s = "never" if np.isnan(r["arrival"]) else f"{r['arrival']:.2f}"
    lead = f"| {label}{name} | {pe[ie]:.3f} | "
    if not r["complete"]:
        return lead + f"(run ends at tau {r['tau'].max():.2f}, before the peak) | | | | {te[ie]:.2f} | | | " \
                      f"{arrival_e:.2f} | {arrival_s} |"
    return lead + f"{r['raw']:.3f} | {100 * (r['raw'] / pe[ie] - 1):+.1f}% | {r['mean']:.3f} | " \
                  f"{100 * (r['mean'] / pe[ie] - 1):+.1f}% | {te[ie]:.2f} | {r['tmean']:.2f} | " \
                  f"{r['tmean'] - te[ie]:+.2f} | {arrival_e:.2f} | {arrival_s} |"


def ensemble_rows(name, exp, results):
    """Mean, standard deviation and range over the runs of the peak errors (%) and peak times."""
    pe_max = exp[1].max()
    done = [r for r in results if r["complete"]]
    if len(done) < 2:
        return []
    rows = []
    for key, what in (("raw", "peak error"), ("mean", "10 ms mean peak error")):
        e = np.array([100 * (r[key] / pe_max - 1) for r in done])
        rows.append(f"| {name} | {what} | {e.mean():+.1f}% | {e.std(ddof=1):.1f} | {e.min():+.1f}% to "
                    f"{e.max():+.1f}% | {len(done)} |")
    tm = np.array([r["tmean"] for r in done])
    rows.append(f"| {name} | 10 ms mean peak tau | {tm.mean():.2f} | {tm.std(ddof=1):.2f} | {tm.min():.2f} to "
                f"{tm.max():.2f} | {len(done)} |")
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    validation.add_option(ap)
    ap.add_argument("--out-prefix")
    ap.add_argument("--height", type=float, help="water column height H [m] (default: the first run's)")
    ap.add_argument("--rho", type=float, help="fluid density (default: the first run's)")
    a = ap.parse_args()
    prefix = a.out_prefix or os.path.join(a.outdirs[0], "dambreak_3d")
    for d in a.outdirs:
        if not series.has_series(d):
            sys.exit(f"dambreak_3d: no {series.series_path(d)}")
    run = case.read_case_or_exit(a.outdirs[0], "dambreak_3d")
    height = a.height if a.height is not None else run.fluid_height()
    rho = a.rho if a.rho is not None else run.density
    scale_t, scale_p = np.sqrt(run.g / height), rho * run.g * height
    plt = plotting.pyplot()
    several = len(a.outdirs) > 1
    run_name = [os.path.basename(os.path.normpath(d)) for d in a.outdirs]

    fig, axes = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    rows = ["| probe | exp. peak P/(rho g H) | sim. peak | error | sim. 10 ms mean peak | error | exp. peak tau | "
            "sim. peak tau (10 ms mean) | tau error | exp. arrival tau | sim. arrival tau |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    summary = []
    for ax, name in zip(axes, ("P1", "P2")):
        d = validation.read_table(a.validation, f"buchner2002_dambreak2d_{name}_trixiparticles.csv").rows
        exp = (d[:, 0], d[:, 1])
        results = [probe_result(o, name, exp, scale_t, scale_p) for o in a.outdirs]
        ax.plot(exp[0], exp[1], "k.", ms=4, label=f"Buchner (2002), {name}")
        if several:
            for r, label in zip(results, run_name):
                ax.plot(r["tau"], r["mean_series"], lw=0.8, alpha=0.7, label=f"{label}, 10 ms mean")
            tau = results[0]["tau"]
            mean = np.mean([np.interp(tau, r["tau"], r["mean_series"], right=np.nan) for r in results], axis=0)
            ax.plot(tau, mean, "k-", lw=1.6, label=f"mrmps, mean of {len(results)} runs")
        else:
            r = results[0]
            ax.plot(r["tau"], r["raw_series"], "r-", lw=0.5, alpha=0.5, label=f"mrmps, {name}")
            ax.plot(r["tau"], r["mean_series"], "b-", lw=1.2,
                    label=f"mrmps, {name}, {1000 * SMOOTH:.0f} ms running mean")
        ax.set_ylabel("P / (rho g H)")
        ax.legend(fontsize=7 if several else 8)
        ax.grid(alpha=0.3)
        rows += [table_row(f"{label} " if several else "", name, exp, r) for r, label in zip(results, run_name)]
        if name == "P1":
            impacts = [(label, first_impact(r["tau"], r["mean_series"], *exp)) for r, label in zip(results, run_name)]
        summary += ensemble_rows(name, exp, results)
    axes[-1].set_xlabel("t sqrt(g / H)")
    title = f"{len(a.outdirs)} runs" if several else run_name[0]
    fig.suptitle(f"3D dam break, wall pressure ({title})", fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + "_pressure.png", dpi=130)
    plt.close(fig)

    frames = fields.frames(a.outdirs[0])
    if frames:
        fig, axes = plt.subplots(2, 1, figsize=(9, 5.5))
        pc = None
        for ax, t in zip(axes, SNAPSHOTS):
            fr = fields.read_frame(fields.nearest(frames, t).path, ("position", "kind", "size", "pressure"))
            pc = plotting.draw_frame(ax, fr, clim=(0, 0.5 * scale_p), cmap="jet")
            ax.set_title(f"t = {fr['time']:.2f} s (side view x-z, fluid)", fontsize=9)
        fig.colorbar(pc, ax=axes, label="pressure (Pa)", shrink=0.8)
        fig.savefig(prefix + "_snapshots.png", dpi=130)
        plt.close(fig)
    rows += ["", f"| P1 first impact | exp. first rise above {IMPACT_LEVEL} rho g H (tau) | sim. (difference) | "
             f"exp. largest P over tau {IMPACT_WINDOW[0]}-{IMPACT_WINDOW[1]} | sim. 10 ms mean (error) |",
             "|---|---|---|---|---|"] + [impact_line(label, imp) for label, imp in impacts]
    if summary:
        rows += ["", "| probe | over the runs | mean | standard deviation | range | runs |",
                 "|---|---|---|---|---|---|"] + summary
    table = "\n".join(rows)
    print(table)
    with open(prefix + ".md", "w") as f:
        f.write(table + "\n")
    print(f"figures: {prefix}_pressure.png" + (f", {prefix}_snapshots.png" if frames else ""))


if __name__ == "__main__":
    main()
