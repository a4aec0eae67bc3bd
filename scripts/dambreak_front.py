#!/usr/bin/python3
"""Surge-front position of a 2D dam-break run vs. experiments / reference MPS.

usage: dambreak_front.py OUTDIR [--validation DIR] [--column-width L]
                         [--out-prefix PATH] [--check TOL] [--check-sets KEYS]

Set-up assumed: water column against the left inner wall x = 0, floor at y = 0, flow
towards +x. L defaults to the width of the run's first fluid box (OUTDIR/resolved.yaml).

Front rule (robust against splash): take the fluid particles (kind 0) whose
centre lies in the floor band y < 2*s (s = median fluid particle `size`), sort
them by x and walk from the leftmost one to the right while consecutive
particles are at most 2*s apart.  x_front is the x of the last particle of that
chain, i.e. the largest x of a floor particle that still has a fluid neighbour
within 2*s behind it and is connected to the bulk at the wall.  Isolated
droplets ahead of the front (or blobs that separated by a gap > 2*s) are
ignored.  x_front is a particle-centre position (no half-spacing added).

Non-dimensionalisation: T = t*sqrt(2 g / L), Z = x_front / L, g = 9.81.

For every reference data set the points with T in [0.5, 2.5] are compared with
the linearly interpolated simulated Z(T); the relative error (Z_sim-Z_ref)/Z_ref
is summarised (n, mean, max |.|, RMS) as a markdown table, printed and saved
to <out-prefix>.md (the numbers also to <out-prefix>.json); the plot goes to <out-prefix>.png (default OUTDIR/front.*).

--check TOL exits 1 if max |rel. error| against any data set of --check-sets
(default mm225,k95: Martin & Moyce (1952) a=2.25in and Koshizuka et al. (1995)
experiment; ko96 is the Koshizuka & Oka (1996) MPS calculation) exceeds TOL,
else prints PASS.
Always exits 1 if the run has < 5 output files or does not reach T = 2.5.
"""
import argparse
import json
import os
import sys

import numpy as np

from mrmps_post import case, fields, plotting, validation

G = 9.81
T_LO, T_HI = 0.5, 2.5

# (key, label, file, T column, Z column, is experiment, used by --check)
DATASETS = [
    ("mm225", "Martin & Moyce 1952, a = 2.25 in (exp.)",
     "martin_moyce_1952_front_a2.25in_n2eq2_openmps.csv",
     "T_t_sqrt_2g_over_a", "Z_x_over_a", True, True),
    ("mm1125", "Martin & Moyce 1952, a = 1.125 in (exp.)",
     "martin_moyce_1952_front_a1.125in_n2eq2_openmps.csv",
     "T_t_sqrt_2g_over_a", "Z_x_over_a", True, False),
    ("k95", "Koshizuka et al. 1995 (exp.)",
     "koshizuka_etal_1995_front_exp_openmps.csv",
     "T_t_sqrt_2g_over_L", "Z_x_over_L", True, True),
    ("ko96", "Koshizuka & Oka 1996 (MPS calc.)",
     "koshizuka_oka_1996_front_mps_calc_openmps.csv",
     "T_t_sqrt_2g_over_L", "Z_x_over_L", False, False),
]


def front_position(pos, kind, size):
    """x_front by the connected-floor-chain rule (see module docstring); nan if no fluid."""
    fluid = kind == fields.FLUID
    if not np.any(fluid):
        return np.nan
    s = float(np.median(size[fluid]))
    x = pos[fluid, 0]
    y = pos[fluid, 1]
    xf = np.sort(x[y < 2.0 * s])
    if xf.size == 0:
        return np.nan
    gaps = np.nonzero(np.diff(xf) > 2.0 * s)[0]
    return float(xf[gaps[0]] if gaps.size else xf[-1])


def front_series(outdir):
    """(t, x_front) of every field file, in time order."""
    t, xfront = [], []
    for f in fields.field_files(outdir):
        d = fields.read_frame(f, ("position", "kind", "size"))
        t.append(d["time"])
        xfront.append(front_position(np.asarray(d["position"], float).reshape(-1, 3),
                                     np.asarray(d["kind"]).astype(int), np.asarray(d["size"], float)))
    t, xfront = np.asarray(t), np.asarray(xfront)
    order = np.argsort(t, kind="stable")
    return t[order], xfront[order]


def column_width(outdir):
    """Width along x of the run's first fluid box (the water column)."""
    return float(case.read_case_or_exit(outdir, "dambreak_front", "--column-width").column().size[0])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    validation.add_option(ap)
    ap.add_argument("--column-width", type=float, help="L [m] (default: from OUTDIR/resolved.yaml)")
    ap.add_argument("--out-prefix", help="default OUTDIR/front")
    ap.add_argument("--check", type=float, metavar="TOL")
    ap.add_argument("--check-sets", default="mm225,k95",
                    help="comma-separated data-set keys checked by --check: mm225, mm1125, k95, ko96")
    a = ap.parse_args(argv)
    prefix = a.out_prefix or os.path.join(a.outdir, "front")

    files = fields.field_files(a.outdir)
    if len(files) < 5:
        print(f"dambreak_front: FAIL: only {len(files)} output file(s) in {a.outdir}/fields "
              f"(need >= 5)", file=sys.stderr)
        return 1
    L = a.column_width if a.column_width is not None else column_width(a.outdir)

    t, xfront = front_series(a.outdir)
    ok = np.isfinite(xfront)
    T = t[ok] * np.sqrt(2.0 * G / L)
    Z = xfront[ok] / L
    if T.size < 2:
        print("dambreak_front: FAIL: fewer than 2 files with fluid on the floor", file=sys.stderr)
        return 1
    Tmin, Tmax = float(T.min()), float(T.max())

    # Compare with reference data
    rows, refs = [], {}
    check_sets = set(a.check_sets.split(","))
    unknown = check_sets - {d[0] for d in DATASETS}
    if unknown:
        ap.error("unknown --check-sets keys: " + ", ".join(sorted(unknown)))
    for key, label, fname, tc, zc, is_exp, checked in DATASETS:
        checked = key in check_sets
        try:
            table = validation.read_table(a.validation, fname)
        except FileNotFoundError:
            print(f"dambreak_front: warning: missing validation file {validation.path(a.validation, fname)}",
                  file=sys.stderr)
            continue
        Tr, Zr = table.column(tc), table.column(zc)
        refs[key] = (label, Tr, Zr, is_exp)
        sel = (Tr >= T_LO) & (Tr <= T_HI) & (Tr >= Tmin) & (Tr <= Tmax)
        if not np.any(sel):
            rows.append((key, label, 0, np.nan, np.nan, np.nan, checked))
            continue
        rel = (np.interp(Tr[sel], T, Z) - Zr[sel]) / Zr[sel]
        rows.append((key, label, int(sel.sum()), float(rel.mean()),
                     float(np.abs(rel).max()), float(np.sqrt(np.mean(rel ** 2))), checked))

    md = [f"Dam-break surge front, L = {L:g} m, {len(files)} outputs, "
          f"T range [{Tmin:.3f}, {Tmax:.3f}], comparison window T in [{T_LO}, {T_HI}]",
          "",
          "| data set | n | mean rel. err | max abs rel. err | RMS rel. err |",
          "|---|---:|---:|---:|---:|"]
    for _, label, n, mean, mx, rms, _c in rows:
        md.append(f"| {label} | {n} | {mean:+.3f} | {mx:.3f} | {rms:.3f} |")
    table = "\n".join(md) + "\n"
    print(table)
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    with open(prefix + ".md", "w") as fh:
        fh.write(table)
    with open(prefix + ".json", "w") as fh:
        json.dump({"column_width": L, "outputs": len(files), "T_range": [Tmin, Tmax], "window": [T_LO, T_HI],
                   "sets": [{"key": key, "label": label, "n": n, "mean": mean, "max_abs": mx, "rms": rms}
                            for key, label, n, mean, mx, rms, _c in rows]}, fh, indent=1)

    # Plot
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(7, 5), dpi=150)
    ax.axvspan(T_LO, T_HI, color="0.9", zorder=0, label=f"comparison window")
    ax.plot(T, Z, "-", color="C0", lw=2, label="mrmps", zorder=3)
    markers = {"mm225": ("o", "C1"), "mm1125": ("s", "C2"), "k95": ("^", "C3"), "ko96": ("x", "k")}
    for key, (label, Tr, Zr, is_exp) in refs.items():
        mk, c = markers[key]
        ax.plot(Tr, Zr, mk, color=c, ms=5, mfc="none" if is_exp else c,
                ls="none" if is_exp else ":", lw=0.8, label=label, zorder=4)
    ax.set_xlabel(r"$T = t\,\sqrt{2g/L}$")
    ax.set_ylabel(r"$Z = x_\mathrm{front}/L$")
    ax.set_title(f"Dam-break surge front (L = {L:g} m)")
    ax.set_xlim(0, max(3.0, Tmax))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(prefix + ".png")
    plt.close(fig)
    print(f"plot: {prefix}.png\ntable: {prefix}.md")

    status = 0
    if Tmax < T_HI * (1.0 - 1e-6):
        print(f"dambreak_front: FAIL: run reaches only T = {Tmax:.3f} < {T_HI} "
              f"(t = {t.max():.4f} s; need t >= {T_HI / np.sqrt(2 * G / L):.4f} s)", file=sys.stderr)
        status = 1
    if Tmin > T_LO:
        print(f"dambreak_front: warning: first output at T = {Tmin:.3f} > {T_LO}; "
              "reference points before it are not compared", file=sys.stderr)

    if a.check is not None:
        failed = []
        for key, label, n, mean, mx, rms, checked in rows:
            if not checked:
                continue
            if n == 0 or not np.isfinite(mx):
                failed.append(f"{label}: no points compared")
            elif mx > a.check:
                failed.append(f"{label}: max |rel. err| = {mx:.4f} > {a.check:g}")
        missing = [d[1] for d in DATASETS if d[0] in check_sets and d[0] not in refs]
        failed += [f"{m}: validation file missing" for m in missing]
        if failed:
            for msg in failed:
                print(f"dambreak_front: FAIL: {msg}", file=sys.stderr)
            status = 1
        elif status == 0:
            summ = ", ".join(f"{label}: max {mx:.4f}, RMS {rms:.4f}"
                             for _, label, n, mean, mx, rms, c in rows if c)
            print(f"PASS (tol {a.check:g}): {summ}")
    return status


if __name__ == "__main__":
    sys.exit(main())
