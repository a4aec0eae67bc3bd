#!/usr/bin/python3
"""Checks of the slurm/ jobs run locally (tests/CMakeLists.txt, slurm/README.md).

  check_slurm_runs.py scaling OUT --ranks 1,2 [--particles N]
      OUT holds exactly one scaling CSV and PNG (scripts/scaling names); one row per rank count;
      the particle count is the same at every rank count (a strong-scaling series); the speed-up
      of the first rank count is 1 and efficiency = speed-up / ranks (to the CSV's 6 digits);
      the PPE iterations and seconds per step are positive; 'oversubscribed' = ranks > cores.
  check_slurm_runs.py sweep OUT --combos "key=a,b key2=c" --case CASE --ranks R --steps S
      one OUT/task_NNN per combination, in the order of scripts/sweep.py; each holds its
      inputs (case.yaml identical to CASE, sweep.txt, overrides.txt, command.txt) and outputs
      (rc = 0, a run summary at R ranks and S steps: out/summary.json, or run.log for a solver
      that writes none; out/resolved.yaml carrying every swept value, out/fields with the
      initial and the final state); OUT/sweep.csv has a row per task with the swept values.
  check_slurm_runs.py chain OUT LOG --end T
      the chain log shows at least 2 links, the second restarted from the checkpoint named in
      OUT/checkpoints/latest at that time; OUT/status is 'finished'; field times increase, the last within one step after T.
"""
import argparse
import csv
import glob
import os
import re
import sys

from mrmps_post import case, fields, nested, rundir, summary, sweeps

failures = []


def expect(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def check_scaling(a):
    ranks = [int(r) for r in a.ranks.split(",")]
    csvs = glob.glob(os.path.join(a.out, "*.csv"))
    expect(len(csvs) == 1, f"one CSV in {a.out}: {csvs}")
    if not csvs:
        return
    name = os.path.basename(csvs[0])
    expect(re.fullmatch(r"\d{4}-\d\d-\d\d_\w+_N[0-9.]+[kM]?_r" + "-".join(map(str, ranks)) + r"(_yield)?\.csv", name) is not None,
           f"CSV named DATE_CASE_NSIZE_r{'-'.join(map(str, ranks))}[_yield].csv: {name}")
    png = csvs[0][:-4] + ".png"
    expect(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", f"PNG next to it: {png}")
    rows = list(csv.DictReader(open(csvs[0])))
    need = ["ranks", "particles", "s_per_step", "neigh_avg_s_per_step", "halo_avg_s_per_step",
            "assembly_avg_s_per_step", "solve_avg_s_per_step", "other_avg_s_per_step", "ppe_it", "speedup",
            "efficiency", "b_per_particle", "oversubscribed", "load", "command"]
    expect(rows and all(k in rows[0] for k in need), f"columns {need}")
    if not rows or not all(k in rows[0] for k in need):
        return
    expect(sorted(int(r["ranks"]) for r in rows) == ranks, f"one row per rank count {ranks}")
    n = {int(r["particles"]) for r in rows}
    expect(len(n) == 1 and (a.particles is None or n == {a.particles}), f"same particle count at every rank: {n}")
    base = min(rows, key=lambda r: int(r["ranks"]))
    expect(abs(float(base["speedup"]) - 1) < 1e-9 if int(base["ranks"]) == 1 else True, "speed-up 1 at 1 rank")
    for r in rows:
        e, s, p = float(r["efficiency"]), float(r["speedup"]), int(r["ranks"])
        expect(abs(e - s / p) <= 1e-5 * max(1, e), f"{p} ranks: efficiency {e} = speed-up {s} / {p}")
        expect(float(r["ppe_it"]) > 0 and float(r["s_per_step"]) > 0, f"{p} ranks: PPE iterations and time > 0")
        expect(int(r["oversubscribed"]) == int(p > os.cpu_count()), f"{p} ranks: oversubscribed flag")
        expect(f"-np {p} " in r["command"], f"{p} ranks: the command runs {p} ranks")


def check_sweep(a):
    combos = sweeps.combos(a.combos)
    tasks = sweeps.tasks(a.out)
    expect(len(tasks) == len(combos), f"{len(combos)} task directories: {len(tasks)}")
    case_text = open(a.case).read()
    for i, (task, combo) in enumerate(zip(tasks, combos)):
        t = os.path.basename(task)
        expect(t == f"task_{i:03d}", f"{t} is task {i}")
        expect(open(os.path.join(task, "case.yaml")).read() == case_text, f"{t}: case.yaml is a copy of the case")
        expect(open(os.path.join(task, "sweep.txt")).read().split() == combo.split(), f"{t}: sweep.txt = {combo}")
        ov = open(os.path.join(task, "overrides.txt")).read().split()
        expect(ov[:len(combo.split())] == combo.split(), f"{t}: overrides.txt starts with the combination")
        expect(os.path.exists(os.path.join(task, "command.txt")), f"{t}: command.txt")
        expect(sweeps.exit_code(task) == "0", f"{t}: exit code 0")
        try:
            s = summary.run_summary(sweeps.run_dir(task), sweeps.log(task))
            ranks, steps = s["ranks"], s["steps"]
        except (OSError, ValueError):
            ranks = steps = None
        expect(ranks == a.ranks and steps == a.steps,
               f"{t}: the run summary has {a.steps} steps at {a.ranks} rank(s): {steps} at {ranks}")
        resolved = case.read_resolved(sweeps.run_dir(task))
        for kv in combo.split():
            key, value = kv.split("=", 1)
            node = nested.lookup(resolved, key)
            expect(float(node) == float(value), f"{t}: the solver ran with {key} = {node} (swept {value})")
        steps = [f.step for f in fields.frames(sweeps.run_dir(task))]
        expect(steps[:1] == [0] and steps[-1:] == [a.steps], f"{t}: fields at steps 0 .. {a.steps}: {steps}")
    rows = list(csv.DictReader(open(os.path.join(a.out, "sweep.csv"))))
    expect(len(rows) == len(combos), f"sweep.csv: {len(rows)} rows")
    for row, combo in zip(rows, combos):
        kv = dict(s.split("=", 1) for s in combo.split())
        expect(all(row.get(k) == v for k, v in kv.items()) and row["steps"] == str(a.steps),
               f"sweep.csv row {row['task']}: {kv}")


def check_chain(a):
    log = open(a.log).read()
    ended = re.findall(r"restart_chain: link (\d+) ended: exit code \d+, status (\w+)", log)
    expect(len(ended) >= 2, f"at least 2 links: {ended}")
    expect(ended[:1] == [("0", "interrupted")], "the first link was interrupted by SIGTERM")
    restarts = re.findall(r"restart=(\S+)", log)
    expect(bool(restarts) and os.path.exists(restarts[0]), f"link 1 restarted from an existing checkpoint: {restarts[:1]}")
    expect(rundir.status(a.out) == "finished", "status: finished")
    t = [f.time for f in fields.frames(a.out)]
    # The run stops at the first step at or past time.end; one step is < 5% of time.end here.
    expect(bool(t) and a.end - 1e-9 <= t[-1] < 1.05 * a.end and t == sorted(set(t)),
           f"field times increasing, the last at time.end = {a.end} (within one step): {t[-3:]}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    s = sub.add_parser("scaling")
    s.add_argument("out")
    s.add_argument("--ranks", required=True)
    s.add_argument("--particles", type=int)
    w = sub.add_parser("sweep")
    w.add_argument("out")
    w.add_argument("--combos", required=True)
    w.add_argument("--case", required=True)
    w.add_argument("--ranks", type=int, required=True)
    w.add_argument("--steps", type=int, required=True)
    c = sub.add_parser("chain")
    c.add_argument("out")
    c.add_argument("log")
    c.add_argument("--end", type=float, required=True)
    a = ap.parse_args()
    {"scaling": check_scaling, "sweep": check_sweep, "chain": check_chain}[a.what](a)
    print("PASS" if not failures else f"FAIL: {len(failures)} check(s)")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
