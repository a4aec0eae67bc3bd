#!/usr/bin/python3
"""Momentum balance of a closed run (docs/numerics.md "Rigid bodies"; tests/data/momentum_cup_2d.yaml).

  check_momentum.py OUTDIR --free B --fixed F1 F2 ... [--rho R] [--tol T]

Fields every step (output.every_steps: 1) and body series every step. Between outputs k and
k + 1 (dt = t_{k+1} - t_k) the momentum of the fluid (rho L^D v summed over kind 0) and of
the free body B (mass x velocity) changes by

    (P_{k+1} - P_k) / dt = M g - sum_fixed F_{k+1} - F_{B,k+1} (horizontal part only)

where F are the body forces of the step (series force rows): the fluid exerts F on each body,
the fixed bodies hold it, and the free body moves vertically only, so its horizontal force
is held by its guide. Fails when the largest |residual| exceeds T times M |g| (the fluid must
not touch the tank walls, whose reaction is not reported; the particle count must not change).
"""
import argparse
import sys

import numpy as np

from mrmps_post import fields, series


def fail(msg):
    sys.exit("FAIL: " + msg)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--free", required=True)
    ap.add_argument("--fixed", nargs="+", required=True)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--dim", type=int, default=2)
    ap.add_argument("--tol", type=float, default=1e-12)
    a = ap.parse_args()
    v = a.dim - 1
    files = fields.field_files(a.outdir)
    if len(files) < 3:
        fail("need fields at every step, found %d files" % len(files))
    t, mom, mass, count = [], [], [], []
    for path in files:
        f = fields.read_frame(path, ("kind", "size", "velocity"))
        fluid = f["kind"] == fields.FLUID
        m = a.rho * f["size"][fluid] ** a.dim
        t.append(f["time"])
        mom.append((m[:, None] * f["velocity"][fluid]).sum(axis=0))
        mass.append(m.sum())
        count.append(int(fluid.sum()))
    if len(set(count)) != 1:
        fail("fluid particle count changed: %s" % sorted(set(count)))
    t, mom = np.array(t), np.array(mom)
    s = series.read_series(a.outdir)
    g = s.body(a.free)
    tb, vb, fb, mb = g["time"], g["velocity"], g["force"], g.scalar("mass")
    fixed = sum(s.body(n)["force"] for n in a.fixed)
    if len(tb) != len(t) or np.max(np.abs(tb - t)) > 1e-12:
        fail("series rows and field outputs differ in time (series.interval must be 0)")
    total = mom + mb * vb
    M = mass[0] + mb
    gravity = np.zeros(3)
    gravity[v] = -a.g
    dt = np.diff(t)
    rate = np.diff(total, axis=0) / dt[:, None]
    guide = fb[1:].copy()
    guide[:, v] = 0  # the free body's horizontal force is taken by its guide
    external = M * gravity - fixed[1:] - guide
    residual = rate - external
    worst = np.max(np.abs(residual))
    scale = M * a.g
    print("steps %d, fluid %d particles, M g = %.6g N, cup force (step 1) %s N" %
          (len(dt), count[0], scale, np.array2string(fixed[1][:a.dim], precision=6)))
    print("dP/dt vertical: first %.6g N, last %.6g N; free-body force: first %s N" %
          (rate[0, v], rate[-1, v], np.array2string(fb[1][:a.dim], precision=6)))
    print("largest |dP/dt - M g + F_cup + F_guide| = %.3e N = %.3e M g (tolerance %.1e M g)" %
          (worst, worst / scale, a.tol))
    if not worst <= a.tol * scale:
        fail("momentum balance off by %.3e M g" % (worst / scale))
    print("OK")


if __name__ == "__main__":
    main()
