#!/usr/bin/python3
"""Compare the last field outputs of two runs by particle id (rank invariance).

Pressure: max |p_a - p_b| / max |p_a|; position: max |x_a - x_b| / max |x_a|. Both below --rtol.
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
    print("FAIL")
    sys.exit(1)
print("PASS")
