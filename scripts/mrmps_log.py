#!/usr/bin/python3
"""Read the end-of-run summary of an mrmps log (shared by scripts/bench, scripts/scaling, slurm/).

The solver prints (src/solver.cpp Simulation::summary, src/timers.cpp PhaseTimers::report):
  mrmps 0.1.0: case C, 2D, 13304 particles on 2 rank(s), l0 0.002 m, ...
  particles by kind: 10658 fluid, 878 wall layer, 1768 dummy   (since session 11)
  Wall time per phase over 2 rank(s), 40 steps:  (then one row per phase: min/avg/max [s], share, avg ms/step)
  steps 40, simulated ... s, wall 3.21 s
  particle-steps per second per core: ...
  PPE iterations per step: ...
  peak memory: M MB max per rank; A B per particle (all ranks), B B per particle above start-up
  halo of the last step: H ghost particles sent (all ranks), Hm max per rank
The run helpers of scripts/common.sh (mrmps_bench_run) put '# command: ...' and
'# load: ...' (uptime load averages before the run) lines at the top of the log.

Usage as a program:  mrmps_log.py LOG... [--csv FILE]   (one row per log; to stdout without --csv)
"""
import csv
import re
import sys

PHASES = ["Neighbour search", "Halo and migration", "PPE assembly", "PPE solve", "Output", "Other"]
# Column stem of each phase in CSV files.
PHASE_KEYS = {"Neighbour search": "neigh", "Halo and migration": "halo", "PPE assembly": "assembly",
              "PPE solve": "solve", "Output": "output", "Other": "other"}
NUM = r"([-+0-9.eE]+)"


def _find(pattern, text, cast=float, default=None):
    m = re.search(pattern, text, re.M)
    return cast(m.group(1)) if m else default


def parse_log(path):
    """Dict of the summary of one run; raises ValueError when the log has no summary."""
    text = open(path, errors="replace").read()
    head = re.search(r"^mrmps \S+: case (\S+), (\d)D, (\d+) particles on (\d+) rank\(s\), l0 " + NUM, text, re.M)
    # Steps of this run: the phase table's count (after a restart the "steps N" line is the
    # absolute step, the wall time and phases cover only this run's steps).
    steps = _find(r"^Wall time per phase over \d+ rank\(s\), (\d+) steps", text, int)
    if steps is None:
        steps = _find(r"^steps (\d+), simulated", text, int)
    if not head or steps is None:
        raise ValueError(f"{path}: no mrmps summary (did the run fail? see the log)")
    r = {"log": path, "case": head.group(1), "dim": int(head.group(2)), "particles": int(head.group(3)),
         "ranks": int(head.group(4)), "l0": float(head.group(5)), "steps": steps,
         "fluid": _find(r"^particles by kind: (\d+) fluid", text, int),
         "wall_s": _find(r"^steps \d+, simulated \S+ s, wall " + NUM + " s", text),
         "rate": _find(r"particle-steps per second per core: " + NUM, text),
         "ppe_it": _find(r"PPE iterations per step: " + NUM, text),
         "peak_mb_rank": _find(r"peak memory: " + NUM + " MB max per rank", text),
         "b_per_particle": _find(r"MB max per rank; " + NUM + " B per particle", text),
         "b_per_particle_above": _find(NUM + r" B per particle above start-up", text),
         "halo_sent": _find(r"halo of the last step: (\d+) ghost", text, int),
         "halo_sent_max": _find(r"sent \(all ranks\), (\d+) max per rank", text, int),
         "command": _find(r"^# command: (.*)$", text, str, ""),
         "load": _find(r"^# load: (.*)$", text, str, "")}
    for name in PHASES:
        k = PHASE_KEYS[name]
        r[k + "_min_s"], r[k + "_avg_s"], r[k + "_max_s"] = (float("nan") if name != "Other" else 0.0,) * 3
    # Every row of the phase table; a phase this parser does not know (added by a later solver)
    # is counted in "other" (its min and max then bound the sum loosely).
    table = text[text.find("Wall time per phase"):]
    for m in re.finditer(r"^  (\S.*?)\s+" + r"\s+".join([NUM] * 3) + r"\s+" + NUM + r"%\s+" + NUM, table, re.M):
        name, mn, avg, mx = m.group(1), float(m.group(2)), float(m.group(3)), float(m.group(4))
        k = PHASE_KEYS.get(name, "other")
        if k == "other":
            r["other_min_s"] += mn
            r["other_avg_s"] += avg
            r["other_max_s"] += mx
        else:
            r[k + "_min_s"], r[k + "_avg_s"], r[k + "_max_s"] = mn, avg, mx
    # Seconds per time step of the loop: wall (which starts after set-up) minus the initial and
    # final field output, over the steps (outputs are off in between).
    out = r["output_max_s"] if r["output_max_s"] == r["output_max_s"] else 0.0
    r["s_per_step"] = (r["wall_s"] - out) / steps if steps > 0 else float("nan")
    r["load1"] = float(r["load"].split()[0].rstrip(",")) if r["load"] else float("nan")
    return r


def ms_per_step(r, key, stat="avg"):
    """Milliseconds per step of one phase (CSV key stem), from the min/avg/max totals."""
    return 1e3 * r[f"{key}_{stat}_s"] / r["steps"] if r["steps"] else float("nan")


COLUMNS = ["ranks", "particles", "dim", "l0", "steps", "s_per_step"] + \
    [f"{PHASE_KEYS[p]}_{s}_s_per_step" for p in PHASES for s in ("min", "avg", "max")] + \
    ["ppe_it", "rate", "b_per_particle", "b_per_particle_above", "peak_mb_rank", "halo_sent", "halo_sent_max",
     "load", "log", "command"]


def csv_row(r):
    """One CSV row (COLUMNS) of a parsed run: phase totals become seconds per step."""
    row = {k: r.get(k, "") for k in COLUMNS}
    for p in PHASES:
        for s in ("min", "avg", "max"):
            k = PHASE_KEYS[p]
            row[f"{k}_{s}_s_per_step"] = f"{r[f'{k}_{s}_s'] / r['steps']:.6g}" if r["steps"] else ""
    row["s_per_step"] = f"{r['s_per_step']:.6g}"
    return row


def main(argv):
    out = None
    if "--csv" in argv:
        i = argv.index("--csv")
        out = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if not argv:
        sys.exit("usage: mrmps_log.py LOG... [--csv FILE]")
    f = open(out, "w", newline="") if out else sys.stdout
    w = csv.DictWriter(f, fieldnames=COLUMNS)
    w.writeheader()
    for log in argv:
        w.writerow(csv_row(parse_log(log)))


if __name__ == "__main__":
    main(sys.argv[1:])
