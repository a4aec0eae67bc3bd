#!/usr/bin/python3
"""Check OUTDIR/balance.csv of a run started on a bad partition (balance.initial=slabs_skewed).

The first check (at step --first-check) must find the imbalance above --threshold, rebalance,
and leave it below the threshold; every later check must end below the threshold too.
"""
import argparse
import sys

from mrmps_post.balance import balance_path, read_balance

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--threshold", type=float, default=1.10)
ap.add_argument("--first-check", type=int, default=20)
args = ap.parse_args()

rows = read_balance(args.outdir)
if not rows:
    sys.exit("FAIL: no balance check in " + balance_path(args.outdir))
ok = True
first = rows[0]
print(f"first check at step {first['step']}: imbalance {float(first['imbalance']):.3f} -> "
      f"{float(first['imbalance_after']):.3f}, {100 * float(first['cells_moved']):.1f}% of occupied cells moved "
      f"(threshold {args.threshold})")
if int(first["step"]) != args.first_check:
    print(f"FAIL: first check at step {first['step']}, expected {args.first_check}")
    ok = False
if not (float(first["imbalance"]) > args.threshold and first["rebalanced"] == "1"):
    print("FAIL: the bad start did not trigger a rebalance at the first check")
    ok = False
for r in rows:
    if float(r["imbalance_after"]) > args.threshold:
        print(f"FAIL: imbalance {float(r['imbalance_after']):.3f} above the threshold after the check at step {r['step']}")
        ok = False
print(f"{len(rows)} checks, {sum(r['rebalanced'] == '1' for r in rows)} rebalance(s)")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
