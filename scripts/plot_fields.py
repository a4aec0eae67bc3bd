#!/usr/bin/python3
"""Plot one mrmps output file (default: the last OUTDIR/fields/NNNNNN.h5).

usage: plot_fields.py OUTDIR_or_FILE [--out PNG] [--field pressure]

Fluid particles (kind 0) are drawn as squares of side `size` (to scale),
coloured by the field; walls/dummies (kind 1, 2) grey; body (kind 3) dark.
2D runs (all z == 0) are plotted in x-y; 3D runs as an x-z side view of the
fluid only, drawn far-to-near so particles with smaller y are on top.
Default output: OUTDIR/last.png.
"""
import argparse
import glob
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
import numpy as np  # noqa: E402
import h5py  # noqa: E402


def field_files(outdir):
    """Sorted list of complete output files OUTDIR/fields/NNNNNN.h5 (*.tmp ignored)."""
    files = glob.glob(os.path.join(outdir, "fields", "*.h5"))
    files = [f for f in files if re.fullmatch(r"\d{6}\.h5", os.path.basename(f))]
    return sorted(files)


def read_fields(path, names=("position", "kind", "size")):
    with h5py.File(path, "r") as h:
        d = {n: h[n][()] for n in names if n in h}
        d["time"] = float(h.attrs.get("time", np.nan))
        d["step"] = int(h.attrs.get("step", -1))
    return d


def squares(cx, cy, s):
    """Vertices (N,4,2) of axis-aligned squares of side s centred at (cx, cy)."""
    h = 0.5 * np.asarray(s)[:, None]
    dx = np.array([-1, 1, 1, -1])[None, :] * h
    dy = np.array([-1, -1, 1, 1])[None, :] * h
    return np.stack([cx[:, None] + dx, cy[:, None] + dy], axis=-1)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("target", help="output directory or a single .h5 file")
    ap.add_argument("--out", help="PNG to write (default OUTDIR/last.png)")
    ap.add_argument("--field", default="pressure", help="dataset used to colour fluid particles")
    a = ap.parse_args(argv)

    if os.path.isdir(a.target):
        outdir = a.target
        files = field_files(outdir)
        if not files:
            sys.exit(f"plot_fields: no fields/NNNNNN.h5 files in {outdir}")
        path = files[-1]
    else:
        path = a.target
        outdir = os.path.dirname(os.path.dirname(os.path.abspath(path)))
    out = a.out or os.path.join(outdir, "last.png")

    with h5py.File(path, "r") as h:
        if a.field not in h:
            sys.exit(f"plot_fields: dataset '{a.field}' not in {path} (have: {', '.join(h.keys())})")
    d = read_fields(path, ("position", "kind", "size", a.field))
    pos = np.asarray(d["position"], dtype=float).reshape(-1, 3)
    kind = np.asarray(d["kind"]).astype(int)
    size = np.asarray(d["size"], dtype=float)
    val = np.asarray(d[a.field], dtype=float)
    if val.ndim == 2:  # vector field: colour by magnitude
        val = np.linalg.norm(val, axis=1)
    is3d = pos.size > 0 and np.any(np.abs(pos[:, 2]) > 0)

    fig, ax = plt.subplots(figsize=(10, 6), dpi=150)
    fluid = kind == 0
    if is3d:
        # Side view x-z, fluid only; draw large y first so that near (small y) ends on top.
        idx = np.nonzero(fluid)[0]
        idx = idx[np.argsort(-pos[idx, 1], kind="stable")]
        xs, ys = pos[idx, 0], pos[idx, 2]
        ylabel = "z [m]"
        layers = []
        fl = (xs, ys, size[idx], val[idx])
    else:
        ylabel = "y [m]"
        layers = [((kind == 1) | (kind == 2), "0.65"), (kind == 3, "0.15")]
        fl = (pos[fluid, 0], pos[fluid, 1], size[fluid], val[fluid])

    for mask, colour in layers:
        if np.any(mask):
            pc = PolyCollection(squares(pos[mask, 0], pos[mask, 1], size[mask]),
                                facecolors=colour, edgecolors="none")
            ax.add_collection(pc)
    mappable = None
    if fl[0].size:
        pc = PolyCollection(squares(fl[0], fl[1], fl[2]), array=fl[3],
                            cmap="viridis", edgecolors="none")
        finite = fl[3][np.isfinite(fl[3])]
        if finite.size:
            lo, hi = np.percentile(finite, [0.5, 99.5]) if finite.size > 100 else (finite.min(), finite.max())
            if hi <= lo:
                hi = lo + 1e-12
            pc.set_clim(lo, hi)
        ax.add_collection(pc)
        mappable = pc

    # Axis limits from all drawn particles
    if is3d:
        bx, by, bs = fl[0], fl[1], fl[2]
    else:
        bx, by, bs = pos[:, 0], pos[:, 1], size
    if bx.size:
        m = float(np.max(bs)) if bs.size else 0.0
        ax.set_xlim(bx.min() - m, bx.max() + m)
        ax.set_ylim(by.min() - m, by.max() + m)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel(ylabel)
    view = " (side view x-z, fluid)" if is3d else ""
    ax.set_title(f"t = {d['time']:.4f} s  (step {d['step']}, {os.path.basename(path)}){view}")
    if mappable is not None:
        unit = " [Pa]" if a.field == "pressure" else ""
        fig.colorbar(mappable, ax=ax, label=a.field + unit, shrink=0.8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out)
    plt.close(fig)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
