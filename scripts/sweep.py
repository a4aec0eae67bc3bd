#!/usr/bin/python3
"""Parameter sweeps (slurm/sweep.sbatch): the combinations of a SWEEP string, and their results.

  sweep.py combos "particles.spacing=0.004,0.002 ppe.gamma=0.01,0.001"
      one line per combination of the cartesian product (the first key varies slowest):
      "particles.spacing=0.004 ppe.gamma=0.01", ... ; task i of the job array runs line i
  sweep.py collect OUTDIR [--csv FILE]
      one CSV row per OUTDIR/task_NNN (default FILE: OUTDIR/sweep.csv): task, status, the swept
      keys, then the summary of its run (task_NNN/out/summary.json, or task_NNN/run.log for a
      run without one; columns of mrmps_post.records)
A value list is split at commas, so a value cannot contain one (vector-valued keys: one
override per component, e.g. geometry.fluid.0.max.1=0.2,0.3).
"""
import csv
import os
import sys

from mrmps_post import records, sweeps


def combos(sweep):
    try:
        return sweeps.combos(sweep)
    except ValueError as e:
        sys.exit(f"sweep.py: {e}")


def collect(outdir, path):
    rows, keys = [], []
    for task in sweeps.tasks(outdir):
        kv = sweeps.swept(task)
        keys += [k for k in kv if k not in keys]
        row = {"task": os.path.basename(task), "exit_code": sweeps.exit_code(task), **kv}
        try:
            row.update(records.csv_row(records.for_run(sweeps.run_dir(task), sweeps.log(task))))
        except (ValueError, OSError) as e:
            print(f"sweep.py: {task}: no summary ({e})", file=sys.stderr)
        rows.append(row)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["task", "exit_code"] + keys + records.COLUMNS)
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
