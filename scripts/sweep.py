#!/usr/bin/python3
"""Parameter sweeps (slurm/sweep.sbatch): the combinations of a SWEEP string, and their results.

  sweep.py combos "particles.spacing=0.004,0.002 ppe.gamma=0.01,0.001"
      one line per combination of the cartesian product (the first key varies slowest):
      "particles.spacing=0.004 ppe.gamma=0.01", ... ; task i of the job array runs line i
  sweep.py collect OUTDIR [--csv FILE]
      one CSV row per OUTDIR/task_NNN (default FILE: OUTDIR/sweep.csv): task, status, the swept
      keys, then the summary of its run.log (scripts/mrmps_log.py columns)
A value list is split at commas, so a value cannot contain one (vector-valued keys: one
override per component, e.g. geometry.fluid.0.max.1=0.2,0.3).
"""
import csv
import glob
import itertools
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mrmps_log  # noqa: E402


def combos(sweep):
    axes = []
    for item in sweep.split():
        key, sep, values = item.partition("=")
        if not sep or not key or not values:
            sys.exit(f"sweep.py: '{item}' is not key=value[,value...]")
        axes.append([f"{key}={v}" for v in values.split(",")])
    return [" ".join(c) for c in itertools.product(*axes)] if axes else []


def collect(outdir, path):
    rows, keys = [], []
    for task in sorted(glob.glob(os.path.join(outdir, "task_*"))):
        swept = open(os.path.join(task, "sweep.txt")).read().split() if os.path.exists(
            os.path.join(task, "sweep.txt")) else []
        kv = dict(s.split("=", 1) for s in swept)
        keys += [k for k in kv if k not in keys]
        status = open(os.path.join(task, "rc")).read().strip() if os.path.exists(os.path.join(task, "rc")) else ""
        row = {"task": os.path.basename(task), "exit_code": status, **kv}
        try:
            row.update(mrmps_log.csv_row(mrmps_log.parse_log(os.path.join(task, "run.log"))))
        except (ValueError, OSError) as e:
            print(f"sweep.py: {task}: no summary ({e})", file=sys.stderr)
        rows.append(row)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["task", "exit_code"] + keys + mrmps_log.COLUMNS)
        w.writeheader()
        w.writerows(rows)
    print(f"sweep.py: {len(rows)} task(s) in {path}")


def main(argv):
    if len(argv) == 2 and argv[0] == "combos":
        print("\n".join(combos(argv[1])))
    elif len(argv) in (2, 4) and argv[0] == "collect":
        path = argv[3] if len(argv) == 4 and argv[2] == "--csv" else os.path.join(argv[1], "sweep.csv")
        collect(argv[1], path)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
