#!/usr/bin/python3
"""Flow along a vertical wall: pressure and velocity of the fluid next to it, by height.

For the field outputs nearest to the given times, takes the fluid particles within `--band`
of the wall face x = X (the far wall of the dam breaks) and, in 3D, within `--half-width` of
the centre line y = Y (the probes' line), and prints per height bin of `--dz`: the particle
count, the mean and the least pressure, and the mean velocity away from the wall and up.
A run-up jet that peels off the wall shows as negative "away" speeds and, without
ppe.clamp_negative, negative pressures (docs/validation.md, "The first impact at P1").

  /usr/bin/python3 scripts/wall_profile.py OUTDIR --wall-x 3.2 --times 0.66,0.69,0.72 \
      [--band 0.06] [--dz 0.04] [--zmax 0.4] [--centre-y Y --half-width W] [--plot FILE]
"""
import argparse
import sys

import numpy as np

from mrmps_post import fields, plotting


def field_at(outdir, t):
    try:
        f = fields.read_nearest(outdir, t, ("position", "velocity", "pressure", "kind"))
    except FileNotFoundError:
        sys.exit(f"wall_profile: no field output in {outdir}/fields")
    return f["time"], f["position"], f["velocity"], f["pressure"], f["kind"]


def profile(x, v, p, kind, a):
    """Rows (z0, z1, count, mean p, min p, mean speed away from the wall, mean vertical speed)."""
    vert = 2 if np.ptp(x[:, 2]) > 0 else 1
    side = -1.0 if a.wall_x >= np.median(x[:, 0]) else 1.0  # "away" points into the fluid
    sel = (kind == fields.FLUID) & (np.abs(x[:, 0] - a.wall_x) < a.band)
    if vert == 2 and a.half_width is not None:
        sel &= np.abs(x[:, 1] - a.centre_y) < a.half_width
    rows = []
    for z0 in np.arange(0.0, a.zmax, a.dz):
        m = sel & (x[:, vert] >= z0) & (x[:, vert] < z0 + a.dz)
        if m.any():
            rows.append((z0, z0 + a.dz, int(m.sum()), p[m].mean(), p[m].min(), side * v[m, 0].mean(),
                         v[m, vert].mean()))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--wall-x", type=float, required=True, help="x of the wall face [m]")
    ap.add_argument("--times", required=True, help="comma-separated times [s]")
    ap.add_argument("--band", type=float, default=0.06, help="distance from the wall [m]")
    ap.add_argument("--dz", type=float, default=0.04, help="height bin [m]")
    ap.add_argument("--zmax", type=float, default=0.4)
    ap.add_argument("--centre-y", type=float, default=0.0, help="3D: y of the centre line [m]")
    ap.add_argument("--half-width", type=float, help="3D: keep |y - centre-y| below this [m]")
    ap.add_argument("--plot", help="PNG: mean pressure and speed away from the wall against height")
    a = ap.parse_args()
    try:
        times = [float(t) for t in a.times.split(",")]
    except ValueError:
        sys.exit(f"wall_profile: --times must be numbers separated by commas, got {a.times!r}")
    curves = []
    for t in times:
        tf, x, v, p, kind = field_at(a.outdir, t)
        rows = profile(x, v, p, kind, a)
        curves.append((tf, rows))
        print(f"# {a.outdir}: t = {tf:.4f} s, fluid within {a.band} m of x = {a.wall_x}")
        print("| height (m) | particles | mean p (Pa) | least p (Pa) | away from wall (m/s) | up (m/s) |")
        print("|---|---|---|---|---|---|")
        for z0, z1, n, pm, pmin, vaway, vup in rows:
            print(f"| {z0:.2f}–{z1:.2f} | {n} | {pm:.0f} | {pmin:.0f} | {vaway:+.2f} | {vup:+.2f} |")
    if a.plot:
        plt = plotting.pyplot()
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 4.5), sharey=True)
        for tf, rows in curves:
            z = [0.5 * (r[0] + r[1]) for r in rows]
            ax1.plot([r[3] for r in rows], z, "o-", label=f"t = {tf:.3f} s")
            ax2.plot([r[5] for r in rows], z, "o-", label=f"t = {tf:.3f} s")
        ax1.axvline(0, color="k", lw=0.5)
        ax2.axvline(0, color="k", lw=0.5)
        ax1.set_xlabel("mean pressure (Pa)")
        ax2.set_xlabel("mean speed away from the wall (m/s)")
        ax1.set_ylabel("height (m)")
        ax1.legend(fontsize=8)
        ax1.grid(alpha=0.3)
        ax2.grid(alpha=0.3)
        fig.suptitle(f"fluid within {a.band} m of the wall x = {a.wall_x} ({a.outdir})", fontsize=9)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"figure: {a.plot}")


if __name__ == "__main__":
    main()
