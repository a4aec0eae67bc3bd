#!/usr/bin/python3
"""Where the water at a probe started: trace fluid particles back by id.

usage: probe_sources.py OUTDIR PROBE [--t0 T] [--t1 T] [--half DX DY DZ]

For every field output of OUTDIR between --t0 and --t1 (s), takes the fluid particles inside
the box centred on probe PROBE's position (read from OUTDIR/series.h5) with half-widths
--half (m; default 0.08 0.08 0.06, clipped by the wall the probe sits on), and prints how
many there are, how many of each particle size, the share of their volume (size^D) per size,
and the range and median of their starting positions (from the first output, by `id`; in 3D
x and z only: y runs across the tank).
Used in docs/validation.md (the 3D dam break: "P2 and the zones") to find which part of the
column runs up to P2.
"""
import argparse
import sys

import numpy as np

from mrmps_post import fields, series

NAMES = ("position", "kind", "size", "id")


def probe_position(outdir, name):
    """Position (3,) of probe `name` in OUTDIR/series.h5; exits naming the probes it has."""
    try:
        return series.read_series(outdir).probe(name).point()
    except (FileNotFoundError, KeyError) as e:
        raise SystemExit(e.args[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("outdir")
    ap.add_argument("probe")
    ap.add_argument("--t0", type=float, default=0.0)
    ap.add_argument("--t1", type=float, default=np.inf)
    ap.add_argument("--half", type=float, nargs=3, default=[0.08, 0.08, 0.06], metavar=("DX", "DY", "DZ"))
    a = ap.parse_args()
    frames = fields.frames(a.outdir)
    if not frames:
        sys.exit(f"probe_sources.py: no field outputs in {a.outdir}/fields")
    centre, half = probe_position(a.outdir, a.probe), np.asarray(a.half)
    start = fields.read_frame(frames[0].path, NAMES)
    row_of = {i: k for k, i in enumerate(start["id"])}
    dim = 3 if np.any(start["position"][:, 2] != 0.0) else 2
    if dim == 2:
        half[2] = np.inf  # z = 0 in 2D: the box is DX x DY
    print(f"{a.outdir}: fluid within +-{half[0]:g} / {half[1]:g} / {half[2]:g} m of {a.probe} at {centre.tolist()}")
    for frame in frames:
        if not a.t0 <= frame.time <= a.t1:  # only the outputs in the window are read
            continue
        f = fields.read_frame(frame.path, NAMES)
        inside = (f["kind"] == fields.FLUID) & np.all(np.abs(f["position"] - centre) < half, axis=1)
        rows = np.array([row_of[i] for i in f["id"][inside]], dtype=int)
        if rows.size == 0:
            print(f"  t {f['time']:.3f} s: none")
            continue
        x0, size = start["position"][rows], f["size"][inside]
        sizes, counts = np.unique(size, return_counts=True)
        volume = np.array([np.sum(size[size == s] ** dim) for s in sizes])
        by_size = ", ".join(f"{s:g} m: {c} ({100 * v / volume.sum():.0f}% of the volume)"
                            for s, c, v in zip(sizes, counts, volume))
        ranges = "; ".join(f"{ax} {x0[:, k].min():.2f}-{x0[:, k].max():.2f} (median {np.median(x0[:, k]):.2f})"
                           for k, ax in enumerate("xyz"[:dim]) if ax != "y" or dim == 2)
        print(f"  t {f['time']:.3f} s: {rows.size} fluid particles; {by_size}; started at {ranges}")


if __name__ == "__main__":
    main()
