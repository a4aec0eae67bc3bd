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
import os
import sys

from mrmps_post import fields, plotting


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("target", help="output directory or a single .h5 file")
    ap.add_argument("--out", help="PNG to write (default OUTDIR/last.png)")
    ap.add_argument("--field", default="pressure", help="dataset used to colour fluid particles")
    a = ap.parse_args(argv)

    if os.path.isdir(a.target):
        outdir = a.target
        files = fields.field_files(outdir)
        if not files:
            sys.exit(f"plot_fields: no fields/NNNNNN.h5 files in {outdir}")
        path = files[-1]
    else:
        path = a.target
        outdir = os.path.dirname(os.path.dirname(os.path.abspath(path)))
    out = a.out or os.path.join(outdir, "last.png")

    try:
        d = fields.read_frame(path, ("position", "kind", "size", a.field))
    except KeyError as e:
        sys.exit(f"plot_fields: {e.args[0]}")
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(10, 6), dpi=150)
    mappable = plotting.draw_frame(ax, d, a.field)
    three = plotting.is_3d(d["position"])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]" if three else "y [m]")
    view = " (side view x-z, fluid)" if three else ""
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
