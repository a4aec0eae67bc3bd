#!/usr/bin/python3
"""Compare the last field outputs of two runs by particle id (rank invariance).

Pressure: max |p_a - p_b| / max |p_a|; position: max |x_a - x_b| / max |x_a|. Both below --rtol.
With series.h5 in both runs, also every probe pressure, gauge height and body position, velocity and
force series: max |a - b| / max |a| below --rtol, with the same times.
--exact (restart on the same rank count): every field output of both runs, every dataset and
the time and step attributes, bitwise equal after ordering by id; the same number of outputs.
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
ap.add_argument("--exact", action="store_true", help="all outputs, all datasets, bitwise")
args = ap.parse_args()


def exact(a, b):
    fa, fb = (sorted(glob.glob(d + "/fields/[0-9]*.h5")) for d in (a, b))
    if not fa or len(fa) != len(fb):
        print(f"FAIL: {len(fa)} outputs in {a}, {len(fb)} in {b}")
        return False
    ok = True
    for pa, pb in zip(fa, fb):
        with h5py.File(pa, "r") as f, h5py.File(pb, "r") as g:
            oa, ob = np.argsort(f["id"][:], kind="stable"), np.argsort(g["id"][:], kind="stable")
            bad = [k for k in sorted(set(f) | set(g)) if k not in f or k not in g or f[k].dtype != g[k].dtype
                   or not np.array_equal(f[k][:][oa], g[k][:][ob])]
            if f.attrs["step"] != g.attrs["step"] or f.attrs["time"] != g.attrs["time"]:
                bad.append("step/time attributes")
            print(f"{pa.split('/')[-1]}: step {f.attrs['step']}, t {f.attrs['time']:.6f}, {len(oa)} particles: "
                  + ("bitwise equal" if not bad else "DIFFERENT: " + ", ".join(bad)))
            ok = ok and not bad
    return ok


if args.exact:
    good = exact(args.a, args.b)
    print("PASS" if good else "FAIL")
    sys.exit(0 if good else 1)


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
        for top, names in (("probes", ["pressure"]), ("gauges", ["height"]), ("bodies", ["position", "velocity", "force"])):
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
