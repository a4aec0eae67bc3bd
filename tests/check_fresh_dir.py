#!/usr/bin/python3
"""A fresh run into a directory that held an earlier (failed) run: none of the earlier run's
files survive beside the new ones. OUTDIR has no crash.h5, its status and summary.json say
finished, series.h5 starts at t = 0 with rows no later than the run's end, every field file
belongs to this run (its step <= the run's steps), and LOG names the files it removed."""
import json
import os
import re
import sys

from mrmps_post import fields, series

outdir, log = sys.argv[1:3]
errors = []
if os.path.exists(os.path.join(outdir, "crash.h5")):
    errors.append("crash.h5 of the earlier run is still there")
status = open(os.path.join(outdir, "status")).read().strip()
summary = json.load(open(os.path.join(outdir, "summary.json")))
if status != "finished" or summary["status"] != "finished":
    errors.append(f"status {status}, summary.json {summary['status']}")
steps, t_end = summary["steps"], summary["simulated_time"]
for f in fields.frames(outdir):
    if f.step > steps:
        errors.append(f"{f.path} is of step {f.step}, after this run's {steps} steps")
s = series.read_series(outdir)
for name in s.names("probes"):
    t = s.probe(name)["time"]
    if len(t) == 0 or t[0] != 0 or t[-1] > t_end + 1e-12:
        errors.append(f"probe {name}: rows from {t[0]} to {t[-1]}, this run ran to {t_end}")
removed = re.search(r"removed the earlier run's (.*)", open(log).read())
if not removed or "crash.h5" not in removed.group(1):
    errors.append("the log does not name the earlier run's files it removed (crash.h5 among them)")
else:
    print("log:", removed.group(0))
print("FAIL: " + "; ".join(errors) if errors else f"PASS: only this run's files in {outdir}")
sys.exit(1 if errors else 0)
