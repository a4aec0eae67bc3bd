#!/usr/bin/python3
"""3D water entry of a cylinder (cases/water_entry_3d): penetration depth against Greenhow &
Lin (1983).

usage: water_entry.py OUTDIR [--validation DIR] [--body cylinder] [--diameter D]
                      [--water-level Z] [--out-prefix PATH]

Reads /bodies/<body> of OUTDIR/series.h5. Impact: the first time the lowest point of the
cylinder (centre - D/2) reaches the still-water level; the impact speed is -v_z there
(linear interpolation between samples). Penetration: (z_c(t0) - z_c(t)) / D against
tau = (t - t0) sqrt(g / D), compared with the experiment (cylinder_entry_rho1000_exp_sun2018fig.csv)
and shown with the SPH and BEM curves of the same figure. The depth error is evaluated at
the experimental points up to one diameter of penetration. Writes <prefix>.png and <prefix>.md
(default prefix OUTDIR/water_entry), and the numbers to OUTDIR/<prefix's name>.json. D (twice the body's radius), the still-water level (the
top of the initial water) and g are the run's (OUTDIR/resolved.yaml) unless --diameter and
--water-level are given; the free fall reported is from the body's first row in series.h5.
"""
import argparse
import json
import os
import sys

import numpy as np

from mrmps_post import case, plotting, series, validation

PAPER_T0, PAPER_V0 = 0.301, 2.955


def curve(vdir, which):
    d = validation.read_table(vdir, f"cylinder_entry_rho1000_{which}_sun2018fig.csv").rows
    if which == "SPH":
        d = d[1:]  # the first row is a stray BEM point (SOURCES.md)
    return d[np.argsort(d[:, 0])]


def band_check(depth, tau, sph, bem):
    """Distance of the depth from the band between the SPH and BEM curves, where both are
    defined: the largest (in D) up to a depth of 1 D, and the largest relative to the nearer
    band edge from 1 D to 2 D. None when the run has no sample on both curves."""
    lo_t, hi_t = max(sph[0, 0], bem[0, 0]), min(sph[-1, 0], bem[-1, 0])
    sel = (tau >= lo_t) & (tau <= hi_t) & (depth <= 2.0)
    if not sel.any():
        return None
    a, b = np.interp(tau[sel], sph[:, 0], sph[:, 1]), np.interp(tau[sel], bem[:, 0], bem[:, 1])
    lo, hi, d = np.minimum(a, b), np.maximum(a, b), depth[sel]
    out = np.maximum(lo - d, 0.0) + np.maximum(d - hi, 0.0)
    edge = np.where(d < lo, lo, hi)
    shallow, deep = d <= 1.0, d > 1.0
    return {"to_1D": float(out[shallow].max()) if shallow.any() else 0.0,
            "to_2D": float((out[deep] / edge[deep]).max()) if deep.any() else 0.0,
            "deepest": float(d.max())}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    validation.add_option(ap)
    ap.add_argument("--body", default="cylinder")
    ap.add_argument("--diameter", type=float, help="D [m] (default: twice the body's radius)")
    ap.add_argument("--water-level", type=float, help="still-water level [m] (default: top of the initial water)")
    ap.add_argument("--out-prefix")
    a = ap.parse_args()
    prefix = a.out_prefix or os.path.join(a.outdir, "water_entry")
    run = case.read_case_or_exit(a.outdir, "water_entry")
    try:
        g = series.read_series(a.outdir).body(a.body)
    except (FileNotFoundError, KeyError) as e:
        sys.exit(f"water_entry: {e.args[0]}")
    t, z, w = g["time"], g["position"][:, -1], g["velocity"][:, -1]
    D = a.diameter if a.diameter is not None else 2 * float(run.body(a.body)["radius"])
    level = a.water_level if a.water_level is not None else run.fluid_top()
    G = run.g
    drop = z[0] - D / 2 - level  # free fall of the lowest point to the water
    bottom = z - D / 2 - level
    hit = np.nonzero(bottom <= 0)[0]
    if len(hit) == 0 or hit[0] == 0:
        sys.exit(f"water_entry: the cylinder did not reach the water (lowest point {bottom.min():+.4f} m "
                 f"above it at t = {t[-1]:.3f} s)")
    k = hit[0]
    f = bottom[k - 1] / (bottom[k - 1] - bottom[k])
    t0 = t[k - 1] + f * (t[k] - t[k - 1])
    v0 = -(w[k - 1] + f * (w[k] - w[k - 1]))
    z0 = z[k - 1] + f * (z[k] - z[k - 1])
    tau = (t - t0) * np.sqrt(G / D)
    depth = (z0 - z) / D
    exp = curve(a.validation, "exp")
    after = tau >= 0
    sim_at = np.interp(exp[:, 0], tau[after], depth[after], right=np.nan)
    use = exp[:, 1] <= 1.0 + 1e-9
    errs = (sim_at[use] - exp[use, 1]) / exp[use, 1]

    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(tau[after], depth[after], "r-", label="mrmps")
    ax.plot(exp[:, 0], exp[:, 1], "ko", label="Greenhow & Lin (1983), exp.")
    for which, style in (("SPH", "b--"), ("BEM", "g:")):
        c = curve(a.validation, which)
        ax.plot(c[:, 0], c[:, 1], style, lw=1, label=f"{which} (Sun et al. 2018 figure)")
    ax.axhline(1.0, color="0.7", lw=0.8)
    ax.set_xlabel("(t - t0) sqrt(g / D)")
    ax.set_ylabel("penetration / D")
    ax.set_xlim(0, max(2.0, float(exp[:, 0].max()) + 0.1))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Water entry, D = {D} m: impact t0 = {t0:.4f} s at {v0:.3f} m/s", fontsize=9)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=130)
    plt.close(fig)

    lines = [f"impact: t0 = {t0:.4f} s (paper {PAPER_T0} s), speed {v0:.3f} m/s (paper {PAPER_V0} m/s; "
             f"free fall of {drop:.3f} m: {np.sqrt(2 * G * max(drop, 0.0)):.3f} m/s)",
             "", "| tau | exp. depth / D | mrmps | error |", "|---|---|---|---|"]
    for (te, de), s in zip(exp, sim_at):
        lines.append(f"| {te:.3f} | {de:.3f} | {s:.3f} | {100 * (s / de - 1):+.1f}% |" if np.isfinite(s)
                     else f"| {te:.3f} | {de:.3f} | (run ended) | |")
    # Against the BEM and SPH curves of the same figure, on the simulated samples from 0.25 D
    # (relative differences of small depths are noise of the digitised curves) to 1 D.
    result = {"t0": float(t0), "v0": float(v0), "paper_t0": PAPER_T0, "paper_v0": PAPER_V0, "drop": float(drop),
              "free_fall_v0": float(np.sqrt(2 * G * max(drop, 0.0))), "diameter": D,
              "points": [{"tau": float(te), "exp": float(de), "sim": float(s) if np.isfinite(s) else None}
                         for (te, de), s in zip(exp, sim_at)]}
    for which in ("BEM", "SPH"):
        c = curve(a.validation, which)
        sel = after & (depth <= 1.0) & (tau >= c[:, 0].min()) & (tau <= c[:, 0].max()) & (depth > 0.25)
        if sel.any():
            ref = np.interp(tau[sel], c[:, 0], c[:, 1])
            result[which] = {"largest": float(np.max(np.abs(depth[sel] / ref - 1))),
                             "mean": float(np.mean(depth[sel] / ref - 1)), "samples": int(sel.sum())}
            lines.append(f"\nagainst {which} from 0.25 to 1 diameter: largest difference "
                         f"{100 * np.max(np.abs(depth[sel] / ref - 1)):.1f}%, mean {100 * np.mean(depth[sel] / ref - 1):+.1f}% "
                         f"({sel.sum()} samples)")
    band = band_check(depth[after], tau[after], curve(a.validation, "SPH"), curve(a.validation, "BEM"))
    if band:
        result["band"] = band
        lines.append(f"\noutside the SPH-BEM band: up to 1 D at most {band['to_1D']:.3f} D (target 0.1 D), "
                     f"from 1 D to {band['deepest']:.2f} D at most {100 * band['to_2D']:.1f}% (target 10% until 2 D)")
    if np.isfinite(errs).any():
        lines.append(f"\nlargest depth error up to one diameter: {100 * np.nanmax(np.abs(errs)):.1f}% "
                     f"({np.isfinite(errs).sum()} points)")
    text = "\n".join(lines)
    print(text)
    with open(prefix + ".md", "w") as fo:
        fo.write(text + "\n")
    with open(os.path.join(a.outdir, os.path.basename(prefix) + ".json"), "w") as fo:  # for scripts/validate --report
        json.dump(result, fo, indent=1)
    print(f"figure: {prefix}.png")


if __name__ == "__main__":
    main()
