#!/usr/bin/python3
"""Compare OUTDIR/balance.csv of two runs row by row: every column but `ms` (a wall time) must
be equal. Used on an uninterrupted run against one restarted from a checkpoint in its own
directory: the restart must keep the rows before the checkpoint and make its balance checks
(METIS attempts included) at the same steps with the same outcome (docs/output.md).
"""
import argparse
import sys

from mrmps_post.balance import read_balance

ap = argparse.ArgumentParser()
ap.add_argument("a")
ap.add_argument("b")
args = ap.parse_args()


def rows(outdir):
    return [{k: v for k, v in r.items() if k != "ms"} for r in read_balance(outdir)]


ra, rb = rows(args.a), rows(args.b)
ok = len(ra) == len(rb) and len(ra) > 0
if not ok:
    print(f"FAIL: {len(ra)} checks in {args.a}/balance.csv, {len(rb)} in {args.b}/balance.csv")
for x, y in zip(ra, rb):
    if x != y:
        print(f"FAIL: check at step {x['step']} differs:\n  {x}\n  {y}")
        ok = False
        break
attempts = sum(r.get("attempted") == "1" for r in ra)
print(f"{len(ra)} checks, {attempts} METIS attempt(s), {sum(r['rebalanced'] == '1' for r in ra)} rebalance(s)")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
