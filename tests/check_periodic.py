#!/usr/bin/python3
"""A flow that starts uniform along a periodic axis stays uniform along it (geometry.periodic):
particles that started on one line along the axis keep the same other coordinates and no
velocity along it, to a tolerance far below the particle spacing.

  check_periodic.py OUTDIR [--axis 1] [--tol 1e-6] [--compare OTHER]

With --compare, OTHER is the same flow with another period: the fluid of the first layer
along the axis must end where OTHER's does (x and z to --tol spacings): the flow does not
depend on the period, which checks the images where a pair meets both directly and through
an image (a period under twice the pair radius).
Reads the first and last field files of OUTDIR; exits non-zero on failure."""
import argparse
import sys

import numpy as np

from mrmps_post import fields

NAMES = ("id", "position", "velocity", "kind", "size")


def load(path):
    f = fields.read_frame(path, NAMES)
    return fields.by_id(f, NAMES), f["time"]


def first_layer(outdir, axis):
    """Final position of the fluid that started in the first layer along `axis`, sorted by start."""
    files = fields.field_files(outdir)
    first, _ = load(files[0])
    last, _ = load(files[-1])
    x0 = first["position"]
    lo = x0[first["kind"] == 0, axis].min()
    sel = (first["kind"] == 0) & (np.abs(x0[:, axis] - lo) < 1e-9)
    others = [d for d in range(3) if d != axis]
    order = np.lexsort(tuple(x0[sel][:, d] for d in reversed(others)))
    return last["position"][sel][order][:, others], first["size"][sel][order]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--axis", type=int, default=1, help="periodic axis (0 x, 1 y)")
    ap.add_argument("--tol", type=float, default=1e-6, help="tolerance, in particle spacings")
    ap.add_argument("--compare", help="the same flow with another period")
    a = ap.parse_args(argv)
    files = fields.field_files(a.outdir)
    if len(files) < 2:
        print(f"FAIL: need two field files in {a.outdir}/fields")
        return 1
    first, t0 = load(files[0])
    last, t1 = load(files[-1])
    if not np.array_equal(first["id"], last["id"]):
        print("FAIL: the particles of the first and last outputs differ")
        return 1
    fluid = last["kind"] == 0
    L = last["size"]
    others = [d for d in range(3) if d != a.axis]
    # Lines along the axis: the same other coordinates at the start.
    key = np.round(first["position"][:, others] / L[:, None] * 2).astype(np.int64)
    _, line = np.unique(np.column_stack([key, np.round(L * 1e9).astype(np.int64)]), axis=0, return_inverse=True)
    worst = 0.0
    for d in others:
        x = last["position"][:, d] / L
        mean = np.bincount(line, weights=x) / np.bincount(line)
        worst = max(worst, np.abs(x - mean[line])[fluid].max())
    moved = np.abs(last["position"][:, others] - first["position"][:, others]).max()
    v_axis = np.abs(last["velocity"][fluid, a.axis]).max()
    speed = np.linalg.norm(last["velocity"][fluid], axis=1).max()
    print(f"t = {t0:.4f} -> {t1:.4f} s, {fluid.sum()} fluid particles on {line.max() + 1} lines along axis {a.axis}")
    print(f"largest motion across the axis {moved:.4g} m; spread of a line {worst:.3g} spacings "
          f"(tolerance {a.tol:g}); largest |v| along the axis {v_axis:.3g} m/s of {speed:.3g} m/s")
    ok = worst < a.tol and v_axis < a.tol * speed and moved > 0
    if a.compare:
        mine, L1 = first_layer(a.outdir, a.axis)
        theirs, _ = first_layer(a.compare, a.axis)
        if mine.shape != theirs.shape:
            print(f"FAIL: {len(mine)} particles in the first layer here, {len(theirs)} in {a.compare}")
            return 1
        diff = (np.abs(mine - theirs) / L1[:, None]).max()
        print(f"against {a.compare}: first layer ends within {diff:.3g} spacings (tolerance {a.tol:g})")
        ok = ok and diff < a.tol
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
