#!/usr/bin/python3
"""Check that a run directory holds only valid outputs (after a finished, interrupted or killed run).

- every fields/NNNNNN.h5 is numbered without gaps from 000000, opens with h5py, and every
  dataset reads completely with the same number of rows; times do not decrease; *.tmp files
  (writes cut short) are not outputs and are only reported;
- fields.xmf lists the field files in order: all of them, or (--killed) all but the newest,
  which a kill can catch between the rename of a field file and the rewrite of the index;
- checkpoints/*.h5 open and read completely; --checkpoint: checkpoints/latest names one;
- --status S: OUTDIR/status holds S.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET

from mrmps_post import fields, rundir

ap = argparse.ArgumentParser()
ap.add_argument("dir")
ap.add_argument("--status")
ap.add_argument("--checkpoint", action="store_true", help="checkpoints/latest must name a valid checkpoint")
ap.add_argument("--killed", action="store_true", help="fields.xmf may lag one file behind")
ap.add_argument("--min-fields", type=int, default=1)
args = ap.parse_args()
errors = []


def read_all(path):
    """Open an HDF5 file and read every dataset; returns {name: rows} or None (error recorded)."""
    try:
        return fields.dataset_rows(path)
    except Exception as e:  # noqa: BLE001 - any failure to read is the finding
        errors.append(f"{path}: cannot be read: {e}")
        return None, None


# Every *.h5 in fields/, whatever its name: a misnamed file is a finding.
outputs = sorted(glob.glob(os.path.join(args.dir, "fields", "*.h5")))
tmps = rundir.unfinished(args.dir)
names = [os.path.basename(f) for f in outputs]
if names != [f"{k:06d}.h5" for k in range(len(names))]:
    errors.append(f"field files are not numbered 000000.. without gaps: {names}")
if len(outputs) < args.min_fields:
    errors.append(f"{len(outputs)} field files, expected at least {args.min_fields}")
last_time = -1.0
for f in outputs:
    rows, attrs = read_all(f)
    if rows is None:
        continue
    particle_rows = {k: n for k, n in rows.items()}
    if len(set(particle_rows.values())) != 1:
        errors.append(f"{f}: datasets of different lengths {particle_rows}")
    t = float(attrs.get("time", -1))
    if t < last_time:
        errors.append(f"{f}: time {t} before the previous output's {last_time}")
    last_time = t
print(f"{len(outputs)} field files read completely; {len(tmps)} unfinished .tmp file(s) ignored")

xmf = os.path.join(args.dir, "fields.xmf")
if outputs:
    try:
        listed = [d.text.split(":")[0] for d in ET.parse(xmf).iter("DataItem") if d.text.endswith(":/position")]
        expected = [f"fields/{n}" for n in names]
        ok = listed == expected or (args.killed and listed == expected[:-1])
        if not ok:
            errors.append(f"fields.xmf lists {listed}, the directory holds {expected}")
        print(f"fields.xmf lists {len(listed)} outputs")
    except Exception as e:  # noqa: BLE001
        errors.append(f"{xmf}: cannot be parsed: {e}")

for c in rundir.checkpoints(args.dir):
    rows, attrs = read_all(c)
    if rows is not None and not rundir.is_checkpoint(attrs):
        errors.append(f"{c}: no format attribute 'mrmps checkpoint'")
if args.checkpoint:
    latest = os.path.join(args.dir, "checkpoints", "latest")
    try:
        path = rundir.latest_checkpoint(args.dir)
        rows, attrs = read_all(path)
        if rows is not None:
            print(f"latest checkpoint {path}: step {attrs['step']}, {rows['id']} particles")
    except OSError as e:
        errors.append(f"{latest}: {e}")
if args.status:
    try:
        status = rundir.status(args.dir)
    except OSError as e:
        status = f"unreadable ({e})"
    if status != args.status:
        errors.append(f"status is '{status}', expected '{args.status}'")
    print(f"status: {status}")

for e in errors:
    print("FAIL:", e)
print("PASS" if not errors else "FAIL")
sys.exit(1 if errors else 0)
