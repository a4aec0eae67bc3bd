#!/usr/bin/python3
"""Compare the last field outputs of two runs by particle id (rank invariance).

Pressure: max |p_a - p_b| / max |p_a|; position: max |x_a - x_b| / max |x_a|. Both below --rtol.
With series.h5 in both runs, also every probe pressure, gauge height and body position, velocity and
force series: max |a - b| / max |a| below --rtol, with the same times.
--exact (restart on the same rank count): every field output of both runs, every dataset and
the time and step attributes, bitwise equal after ordering by id; the same number of outputs.
"""
import argparse
import os
import sys

import numpy as np

from mrmps_post import fields, series

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--rtol", type=float, default=1e-6)
ap.add_argument("--exact", action="store_true", help="all outputs, all datasets, bitwise")
args = ap.parse_args()


ATTRS = ("time", "step")


def different(f, g):
    """Datasets of two frames (every dataset, by id) that differ in presence, type or any bit."""
    names = sorted((set(f) | set(g)) - set(ATTRS))
    oa, ob = np.argsort(f["id"], kind="stable"), np.argsort(g["id"], kind="stable")
    return [k for k in names if k not in f or k not in g or f[k].dtype != g[k].dtype
            or not np.array_equal(f[k][oa], g[k][ob])]


def exact(a, b):
    fa, fb = fields.field_files(a), fields.field_files(b)
    if not fa or len(fa) != len(fb):
        print(f"FAIL: {len(fa)} outputs in {a}, {len(fb)} in {b}")
        return False
    ok = True
    for pa, pb in zip(fa, fb):
        f, g = fields.read_frame(pa), fields.read_frame(pb)
        bad = different(f, g)
        if f["step"] != g["step"] or f["time"] != g["time"]:
            bad.append("step/time attributes")
        print(f"{os.path.basename(pa)}: step {f['step']}, t {f['time']:.6f}, {len(f['id'])} particles: "
              + ("bitwise equal" if not bad else "DIFFERENT: " + ", ".join(bad)))
        ok = ok and not bad
    return ok


if args.exact:
    good = exact(args.a, args.b)
    print("PASS" if good else "FAIL")
    sys.exit(0 if good else 1)


def load(d):
    if not fields.field_files(d):
        sys.exit("FAIL: no output in " + d)
    f = fields.read_last(d, ("id", "position", "pressure", "velocity"))
    s = fields.by_id(f, ("id", "position", "pressure", "velocity"))
    return f["step"], s["id"], s["position"], s["pressure"], s["velocity"]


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


VALUES = {"probes": ["pressure"], "gauges": ["height"], "bodies": ["position", "velocity", "force"]}


def compare_series(a, b):
    if not (series.has_series(a) or series.has_series(b)):
        return True
    sa, sb = series.read_series(a), series.read_series(b)
    good = True
    for ga in sa.all_groups():
        top, g = ga.kind, ga.name
        gb = sb.group(top, g)
        ta, tb = ga.time, gb.time
        if len(ta) != len(tb) or np.abs(ta - tb).max(initial=0) > 1e-12 * max(1.0, ta.max(initial=0)):
            print(f"FAIL: {top}/{g}: different times")
            good = False
            continue
        for n in VALUES[top]:
            xa, xb = ga[n], gb[n]
            e = np.abs(xa - xb).max(initial=0) / max(np.abs(xa).max(initial=0), 1e-30)
            print(f"series {top}/{g}/{n}: {len(ta)} rows, relative difference {e:.3e}")
            good = good and e <= args.rtol
    return good


ok = compare_series(args.a, args.b) and ok
if not ok:
    print("FAIL")
    sys.exit(1)
print("PASS")
