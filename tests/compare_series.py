#!/usr/bin/python3
"""Compare the series.h5 of two runs dataset by dataset (restart tests): same shapes, and
max |a - b| <= --atol (0: bitwise)."""
import argparse
import sys

import numpy as np

from mrmps_post import series

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
ap.add_argument("--atol", type=float, default=0.0)
a = ap.parse_args()
sa, sb = series.read_series(a.a), series.read_series(a.b)
ok, n = True, 0
for g in sa.all_groups():
    other = sb.get(g.kind, g.name)
    for d, x in g.data.items():
        n += 1
        y = other.data.get(d) if other is not None else None
        where = f"{g.kind}/{g.name}/{d}"
        if y is None:
            print(f"FAIL {where}: not in {sb.path}"); ok = False
        elif x.shape != y.shape:
            print(f"FAIL {where}: shapes {x.shape} vs {y.shape}"); ok = False
        elif np.abs(x - y).max(initial=0) > a.atol:
            print(f"FAIL {where}: max difference {np.abs(x - y).max():.3e}"); ok = False
print(f"{n} datasets compared: " + ("PASS" if ok and n > 0 else "FAIL"))
sys.exit(0 if ok and n > 0 else 1)
