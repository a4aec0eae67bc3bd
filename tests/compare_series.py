#!/usr/bin/python3
"""Compare the series.h5 of two runs dataset by dataset (restart tests): same shapes, and
max |a - b| <= --atol (0: bitwise)."""
import argparse
import sys

import h5py
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--atol", type=float, default=0.0)
a = ap.parse_args()
fa, fb = h5py.File(a.a + "/series.h5", "r"), h5py.File(a.b + "/series.h5", "r")
ok, n = True, 0
for kind in ("probes", "gauges", "bodies"):
    for name in fa.get(kind, {}):
        for d in fa[kind][name]:
            x, y = fa[kind][name][d][:], fb[kind][name][d][:]
            n += 1
            if x.shape != y.shape:
                print(f"FAIL {kind}/{name}/{d}: shapes {x.shape} vs {y.shape}"); ok = False
            elif np.abs(x - y).max(initial=0) > a.atol:
                print(f"FAIL {kind}/{name}/{d}: max difference {np.abs(x - y).max():.3e}"); ok = False
print(f"{n} datasets compared: " + ("PASS" if ok and n > 0 else "FAIL"))
sys.exit(0 if ok and n > 0 else 1)
