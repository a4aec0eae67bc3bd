#!/usr/bin/python3
"""A restart into another output directory (EARLIER's checkpoint, MOVED the new directory): its
series.h5 holds the earlier run's rows up to the checkpoint's time (the restart's start_time in
MOVED/summary.json), bit for bit, then goes on; its status is finished."""
import json
import sys

import numpy as np

from mrmps_post import series

earlier, moved = sys.argv[1], sys.argv[2]
t_ckpt = json.load(open(moved + "/summary.json"))["start_time"]
a, b = series.read_series(earlier), series.read_series(moved)
errors = []
for name in a.names("probes"):
    ta, tb = a.probe(name)["time"], b.probe(name)["time"]
    pa, pb = a.probe(name)["pressure"], b.probe(name)["pressure"]
    k = int(np.sum(ta <= t_ckpt + 1e-12))
    if not (np.array_equal(ta[:k], tb[:k]) and np.array_equal(pa[:k], pb[:k])):
        errors.append(f"probe {name}: the rows up to t = {t_ckpt} differ from the earlier run's")
    if len(tb) <= k:
        errors.append(f"probe {name}: no rows after the restart")
    print(f"probe {name}: {k} rows kept from {earlier}, {len(tb) - k} after the restart")
status = open(moved + "/status").read().strip()
if status != "finished":
    errors.append("status " + status)
print("FAIL: " + "; ".join(errors) if errors else "PASS")
sys.exit(1 if errors else 0)
