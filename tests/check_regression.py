#!/usr/bin/python3
"""Compare a run's last field output with a stored regression reference (tests/data/*.npz).

The reference holds the particle ids, positions and pressures of the last field file of a
short run, with its step and time. The run passes when it has the same particles, step and
time, and max |x - x_ref| / max |x_ref| and max |p - p_ref| / max |p_ref| are below --rtol.
The default 1e-9 is about 1000 times the summation-order noise of the reference runs (KSP
rtol 1e-12): 100 steps of the coarse dam break at np 1 and np 2 differ by 3e-14 in position
and 3e-12 in pressure), and far below the effect of any change to the scheme.

Regenerate a reference after a deliberate change of results:
  ctest --test-dir build -R regression_run_dambreak_2d   (and regression_run_body_2d)
  PYTHONPATH=scripts /usr/bin/python3 tests/check_regression.py build/test_runs/regression_run_dambreak_2d \\
      tests/data/regression_dambreak_2d.npz --write
"""
import argparse
import sys

import numpy as np

from mrmps_post.fields import field_files, read_frame


def last_state(run):
    files = field_files(run)
    if not files:
        sys.exit(f"FAIL: no field files in {run}/fields")
    f = read_frame(files[-1], ["id", "position", "pressure"])
    order = np.argsort(f["id"], kind="stable")
    return {"id": f["id"][order], "position": f["position"][order], "pressure": f["pressure"][order],
            "step": np.int64(f["step"]), "time": np.float64(f["time"])}


def relative(a, b):
    scale = np.abs(b).max()
    return float(np.abs(a - b).max() / scale) if scale > 0 else float(np.abs(a - b).max())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("reference")
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--write", action="store_true", help="store the run as the new reference")
    a = ap.parse_args()
    run = last_state(a.run)
    if a.write:
        np.savez_compressed(a.reference, **run)
        print(f"wrote {a.reference}: {len(run['id'])} particles, step {run['step']}, t {run['time']}")
        return
    ref = np.load(a.reference)
    if not np.array_equal(run["id"], ref["id"]) or run["step"] != ref["step"]:
        sys.exit(f"FAIL: {len(run['id'])} particles at step {run['step']}, the reference has "
                 f"{len(ref['id'])} at step {ref['step']}")
    errors = {"time": abs(float(run["time"] - ref["time"])) / max(float(ref["time"]), 1e-300),
              "position": relative(run["position"], ref["position"]),
              "pressure": relative(run["pressure"], ref["pressure"])}
    ok = all(e <= a.rtol for e in errors.values())
    for k, e in errors.items():
        print(f"{k}: relative difference {e:.3e} (limit {a.rtol:g})")
    print(f"{'PASS' if ok else 'FAIL'}: {len(run['id'])} particles at step {run['step']} against {a.reference}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
