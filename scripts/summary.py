#!/usr/bin/python3
"""End-of-run summaries of runs: one CSV row per run, or one value per run.

usage: summary.py RUN... [--csv FILE]       one row per run (columns of mrmps_post.records), to
                                            stdout without --csv
       summary.py RUN... --value KEY        the value of a dotted key of each run's summary, one
                                            per line (e.g. particles.total, phases.ppe_solve.avg_s)

RUN is a run directory (its summary.json; else the solver log RUN.log) or a solver log X.log
(the summary.json of the run directory X, else the log itself).
"""
import argparse
import csv
import os
import sys

from mrmps_post import nested, records, summary


def run_summary(run):
    """The summary of a run directory or of the run of a solver log."""
    return summary.run_summary(run) if os.path.isdir(run) else summary.for_log(run)


def row(run):
    """The flat row of a run directory or of the run of a solver log."""
    return records.for_run(run) if os.path.isdir(run) else records.for_log(run)


def print_values(runs, key):
    for run in runs:
        try:
            print(nested.lookup(run_summary(run), key))
        except (KeyError, IndexError, TypeError):
            sys.exit(f"summary.py: no value '{key}' in the summary of {run}")


def write_rows(runs, out):
    rows = [row(r) for r in runs]
    f = open(out, "w", newline="") if out else sys.stdout
    w = csv.DictWriter(f, fieldnames=records.COLUMNS)
    w.writeheader()
    for r in rows:
        w.writerow(records.csv_row(r))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN")
    ap.add_argument("--csv", help="write the rows to this file")
    ap.add_argument("--value", metavar="KEY", help="print this value of each summary instead of rows")
    a = ap.parse_args(argv)
    try:
        if a.value:
            print_values(a.runs, a.value)
        else:
            write_rows(a.runs, a.csv)
    except (OSError, ValueError) as e:
        sys.exit(f"summary.py: {e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
