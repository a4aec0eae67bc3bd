#!/usr/bin/python3
"""Compare the last field outputs of two runs by particle id (rank invariance).

Pressure: max |p_a - p_b| / max |p_a|; position: max |x_a - x_b| / max |x_a|. Both below --rtol.
With series.h5 in both runs, also every probe pressure and body position, velocity and
force series: max |a - b| / max |a| below --rtol, with the same times.
"""
import argparse
import glob
import sys

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--rtol", type=float, default=1e-6)
args = ap.parse_args()


def load(d):
    files = sorted(glob.glob(d + "/fields/[0-9]*.h5"))
    if not files:
        sys.exit("FAIL: no output in " + d)
    with h5py.File(files[-1], "r") as f:
        ids = f["id"][:]
        o = np.argsort(ids)
        return f.attrs["step"], ids[o], f["position"][:][o], f["pressure"][:][o], f["velocity"][:][o]


sa, ia, xa, pa, va = load(args.a)
sb, ib, xb, pb, vb = load(args.b)
ok = True
if sa != sb or not np.array_equal(ia, ib):
    print(f"FAIL: different steps ({sa}, {sb}) or particle sets ({len(ia)}, {len(ib)})")
    sys.exit(1)
ep = np.abs(pa - pb).max() / np.abs(pa).max()
ex = np.abs(xa - xb).max() / np.abs(xa).max()
ev = np.abs(va - vb).max() / max(np.abs(va).max(), 1e-30)
print(f"step {sa}, {len(ia)} particles: pressure {ep:.3e}, position {ex:.3e}, velocity {ev:.3e} "
      f"(relative, tolerance {args.rtol:g})")
if ep > args.rtol or ex > args.rtol:
    ok = False


def compare_series(a, b):
    import os
    pa, pb = a + "/series.h5", b + "/series.h5"
    if not (os.path.exists(pa) or os.path.exists(pb)):
        return True
    good = True
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        for top, names in (("probes", ["pressure"]), ("bodies", ["position", "velocity", "force"])):
            for g in fa.get(top, {}):
                ta, tb = fa[top][g]["time"][:], fb[top][g]["time"][:]
                if len(ta) != len(tb) or np.abs(ta - tb).max(initial=0) > 1e-12 * max(1.0, ta.max(initial=0)):
                    print(f"FAIL: {top}/{g}: different times")
                    good = False
                    continue
                for n in names:
                    xa, xb = fa[top][g][n][:], fb[top][g][n][:]
                    e = np.abs(xa - xb).max(initial=0) / max(np.abs(xa).max(initial=0), 1e-30)
                    print(f"series {top}/{g}/{n}: {len(ta)} rows, relative difference {e:.3e}")
                    good = good and e <= args.rtol
    return good


ok = compare_series(args.a, args.b) and ok
if not ok:
    print("FAIL")
    sys.exit(1)
print("PASS")
