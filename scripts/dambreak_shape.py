#!/usr/bin/python3
"""Free-surface shape of a 2D dam-break run against Koshizuka & Oka (1996).

For each time of the reference profiles (`koshizuka_oka_1996_surface_shape_openmps.csv` in
the validation directory: outline points at t = 0.1 ... 1.0 s), takes the field output
nearest to it and measures
the distance from every reference point to the run's outline (cells of 1.5 l0 that hold fluid
next to an empty cell) and prints its mean and largest value (m and in % of the column height
H), and the reach of each surface along the floor. --check C exits 1 when a mean exceeds C H.

  /usr/bin/python3 scripts/dambreak_shape.py OUTDIR [--validation ../shared/validation]
      [--times 0.1,0.2,0.3,0.4] [--height H] [--plot FILE] [--out FILE.md] [--check C]

Set-up assumed: column against the left wall x = 0, floor y = 0 (cases/dambreak_2d.yaml). H
defaults to the height of the run's initial water (OUTDIR/resolved.yaml).
"""
import argparse
import sys

import numpy as np

from mrmps_post import case, fields, plotting, validation

REFERENCE = "koshizuka_oka_1996_surface_shape_openmps.csv"


def read_reference(directory):
    """{t: outline points (n x 2) [m]} of the reference file (its x and z are in cm)."""
    try:
        d = validation.read_table(directory, REFERENCE)
    except FileNotFoundError as e:
        sys.exit(f"dambreak_shape: {e}")
    t_s, x, z = d.column("t_s"), d.column("x_cm"), d.column("z_cm")
    out = {}
    for t in np.unique(t_s):
        m = t_s == t
        out[round(float(t), 6)] = np.column_stack([x[m], z[m]]) * 1e-2  # cm -> m
    return out


def nearest_field(outdir, t):
    """(time, fluid positions, solid positions, fluid sizes) of the field file nearest to t."""
    try:
        fr = fields.read_nearest(outdir, t, ("kind", "position", "size"))
    except FileNotFoundError:
        sys.exit(f"dambreak_shape: no field output in {outdir}/fields")
    fl = fr["kind"] == fields.FLUID
    return fr["time"], fr["position"][fl], fr["position"][~fl], fr["size"][fl]


def outline(x, solids, size):
    """Centres of the outline cells of the fluid: cells of side 1.5 l0 that hold a fluid
    particle and have an empty 4-neighbour cell (no fluid, no wall). Resolution 0.75 l0."""
    l0 = float(np.median(size))
    h = 1.5 * l0
    lo = np.minimum(x.min(axis=0), solids.min(axis=0))[:2] - 2 * h
    def cells(p):
        return np.floor((p[:, :2] - lo) / h).astype(int)
    cf, cs = cells(x), cells(solids)
    shape = np.maximum(cf.max(axis=0), cs.max(axis=0)) + 3
    fluid = np.zeros(shape, bool)
    solid = np.zeros(shape, bool)
    fluid[cf[:, 0], cf[:, 1]] = True
    solid[cs[:, 0], cs[:, 1]] = True
    empty = ~fluid & ~solid
    edge = np.zeros(shape, bool)
    for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        edge |= np.roll(np.roll(empty, dx, axis=0), dy, axis=1)
    i, j = np.nonzero(fluid & edge)
    return np.column_stack([lo[0] + (i + 0.5) * h, lo[1] + (j + 0.5) * h]), l0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    validation.add_option(ap)
    ap.add_argument("--times", default="0.1,0.2,0.3,0.4")
    ap.add_argument("--height", type=float, help="initial column height [m] (default: from OUTDIR/resolved.yaml)")
    ap.add_argument("--plot")
    ap.add_argument("--out", help="write the table (markdown) here too")
    ap.add_argument("--time-tol", type=float, default=0.005, help="largest |output time - t| [s]")
    ap.add_argument("--check", type=float, help="exit 1 if a mean distance exceeds CHECK times H")
    a = ap.parse_args()
    if a.height is None:
        a.height = case.read_case_or_exit(a.outdir, "dambreak_shape", "--height").fluid_height()
    ref = read_reference(a.validation)
    try:
        times = [round(float(t), 6) for t in a.times.split(",")]
    except ValueError:
        sys.exit(f"dambreak_shape: --times must be numbers separated by commas, got {a.times!r}")
    missing = [t for t in times if t not in ref]
    if missing:
        sys.exit(f"dambreak_shape: no reference profile at t = {missing}; the file has {sorted(ref)}")
    lines = [f"Free surface of {a.outdir} against Koshizuka & Oka (1996) ({REFERENCE}); H = {a.height:g} m", "",
             "| t (s) | their points | mean distance | largest | mean / largest in % of H | "
             "reach along the floor: mrmps / theirs |",
             "|---|---|---|---|---|---|"]
    used = []
    panels = []
    failed = []
    for t in times:
        tf, x, solids, size = nearest_field(a.outdir, t)
        if abs(tf - t) > a.time_tol:
            sys.exit(f"dambreak_shape: the output nearest to t = {t} s is at {tf:.4f} s "
                     f"(more than {a.time_tol} s away): run to that time with outputs close to it")
        edge, l0 = outline(x, solids, size)
        r = ref[t]
        d = np.sqrt(((r[:, None, :] - edge[None, :, :]) ** 2).sum(axis=2)).min(axis=1)
        floor = x[:, 1] < 2 * l0
        reach_sim = x[floor, 0].max() if floor.any() else float("nan")
        lines.append(f"| {t:.1f} | {len(r)} | {1000 * d.mean():.1f} mm | {1000 * d.max():.1f} mm | "
                     f"{100 * d.mean() / a.height:.1f} / {100 * d.max() / a.height:.1f} | "
                     f"{reach_sim:.3f} / {r[:, 0].max():.3f} m |")
        used.append(f"{tf:.4f}")
        if a.check is not None and d.mean() > a.check * a.height:
            failed.append(t)
        panels.append((t, tf, x, r))
    lines.append("")
    lines.append(f"Field outputs used (s): {', '.join(used)}")
    text = "\n".join(lines)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")
    if a.plot:
        plt = plotting.pyplot()
        top = max(0.3, max(r[:, 1].max() for _, _, _, r in panels) + 0.02)
        right = max(max(x[:, 0].max() for _, _, x, _ in panels), max(r[:, 0].max() for *_, r in panels)) + 0.01
        ncol = 2 if len(panels) > 2 else 1
        nrow = (len(panels) + ncol - 1) // ncol
        w = 5.5
        fig, axes = plt.subplots(nrow, ncol, figsize=(w * ncol, nrow * (0.6 + w * top / right)), squeeze=False)
        for ax in axes.flat[len(panels):]:
            ax.set_visible(False)
        for ax, (t, tf, x, r) in zip(axes.flat, panels):
            ax.scatter(x[:, 0], x[:, 1], s=0.3, c="tab:blue", label=f"mrmps, t = {tf:.3f} s")
            ax.plot(r[:, 0], r[:, 1], "k.-", ms=3, lw=0.8, label=f"Koshizuka & Oka (1996), t = {t:.1f} s")
            ax.set_aspect("equal")
            ax.set_xlim(0, right)
            ax.set_ylim(0, top)
            ax.legend(fontsize=7, loc="upper right")
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)
        print(f"figure: {a.plot}")
    if a.check is not None:
        if failed:
            sys.exit(f"FAIL: mean distance above {a.check:g} H at t = {failed}")
        print(f"PASS: mean distance within {a.check:g} H at every time")


if __name__ == "__main__":
    main()
