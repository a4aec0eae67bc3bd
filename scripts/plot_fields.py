#!/usr/bin/python3
"""Plot one mrmps output file (default: the last OUTDIR/fields/NNNNNN.h5).

usage: plot_fields.py OUTDIR_or_FILE [--out PNG] [--field pressure]

Fluid particles (kind 0) are drawn as squares of side `size` (to scale),
coloured by the field; walls/dummies (kind 1, 2) grey; body (kind 3, 4) dark.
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


def draw_particles(ax, pos, kind, size, val, clim=None, cmap="viridis", limits=True):
    """Draw particles as squares of side `size` (to scale) on ax; fluid coloured by val.

    2D (all z == 0): walls/dummies grey, bodies dark, in x-y. 3D: x-z side view, fluid and
    bodies, far (large y) first so that near particles end on top. clim: (lo, hi), default
    the 0.5-99.5 percentiles. limits: set the axis limits to the drawn particles.
    Returns the fluid PolyCollection (for a colorbar), or None.
    """
    pos = np.asarray(pos, dtype=float).reshape(-1, 3)
    kind = np.asarray(kind).astype(int)
    size = np.asarray(size, dtype=float)
    val = np.asarray(val, dtype=float)
    is3d = pos.size > 0 and np.any(np.abs(pos[:, 2]) > 0)
    v = 2 if is3d else 1
    fluid = kind == 0
    if is3d:
        layers = [((kind == 3) | (kind == 4), "0.15")]
    else:
        layers = [((kind == 1) | (kind == 2), "0.65"), ((kind == 3) | (kind == 4), "0.15")]
    for mask, colour in layers:
        if np.any(mask):
            ax.add_collection(PolyCollection(squares(pos[mask, 0], pos[mask, v], size[mask]),
                                             facecolors=colour, edgecolors="none"))
    mappable = None
    idx = np.nonzero(fluid)[0]
    if is3d:
        idx = idx[np.argsort(-pos[idx, 1], kind="stable")]
    if idx.size:
        pc = PolyCollection(squares(pos[idx, 0], pos[idx, v], size[idx]), array=val[idx],
                            cmap=cmap, edgecolors="none")
        finite = val[idx][np.isfinite(val[idx])]
        if clim is None and finite.size:
            clim = np.percentile(finite, [0.5, 99.5]) if finite.size > 100 else (finite.min(), finite.max())
        if clim is not None:
            pc.set_clim(clim[0], max(clim[1], clim[0] + 1e-12))
        ax.add_collection(pc)
        mappable = pc
    drawn = np.ones(len(kind), bool) if not is3d else (fluid | (kind == 3) | (kind == 4))
    if limits and drawn.any():
        m = float(size[drawn].max())
        ax.set_xlim(pos[drawn, 0].min() - m, pos[drawn, 0].max() + m)
        ax.set_ylim(pos[drawn, v].min() - m, pos[drawn, v].max() + m)
    ax.set_aspect("equal")
    return mappable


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
    mappable = draw_particles(ax, pos, kind, size, val)
    ylabel = "z [m]" if is3d else "y [m]"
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
