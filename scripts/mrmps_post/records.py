"""One flat row per run for the timing tables of scripts/bench, scripts/scaling and sweeps.

`flatten(summary)` turns a run summary (mrmps_post.summary) into a dict with the keys below
(the CSV columns of those tables); `for_log(log)` does it for the run of a solver log, adding
the '# command:' and '# load:' lines the run helpers write at its top. Phase times are totals
over the run's steps in <stem>_min_s, <stem>_avg_s, <stem>_max_s; a summary phase without a
column of its own is added to "other" (a solver log of a version before the "Operators" phase
has its operators in "other" and nan for "ops"). The row keeps the whole summary
under "summary" (not a CSV column) for the numbers without a column.
"""
import os

from . import solver_log, summary

# Column stem of each summary phase, and the phase's name in tables and figures.
STEMS = {"neighbours": "neigh", "halo": "halo", "operators": "ops", "ppe_assembly": "assembly",
         "ppe_solve": "solve", "output": "output", "other": "other"}
STEM_NAMES = {"neigh": "Neighbour search", "halo": "Halo and migration", "ops": "Operators",
              "assembly": "PPE assembly", "solve": "PPE solve", "output": "Output", "other": "Other"}
STAT = ("min", "avg", "max")
COLUMNS = ["ranks", "particles", "dim", "l0", "steps", "s_per_step"] + \
    [f"{k}_{s}_s_per_step" for k in STEM_NAMES for s in STAT] + \
    ["ppe_it", "rate", "b_per_particle", "b_per_particle_above", "peak_mb_rank", "halo_sent", "halo_sent_max",
     "load", "log", "command"]


def _num(x, cast=float):
    return None if x is None else cast(x)


def _phase_totals(phases):
    """{stem_stat_s: seconds} with nan for a phase the run lacks (0 for "other")."""
    r = {f"{k}_{s}_s": (0.0 if k == "other" else float("nan")) for k in STEM_NAMES for s in STAT}
    for key, p in (phases or {}).items():
        k = STEMS.get(key, "other")
        for s in STAT:
            value = float(p[f"{s}_s"])
            r[f"{k}_{s}_s"] = r[f"{k}_{s}_s"] + value if k == "other" else value
    return r


def flatten(s, log="", head=None):
    """Flat row of a run summary; `head` is the log header (solver_log.header)."""
    head = head or {"command": "", "load": ""}
    parts, mem, halo = s.get("particles") or {}, s.get("memory") or {}, s.get("halo") or {}
    r = {"log": log, "case": s.get("case_file"), "dim": _num(s.get("dimension"), int),
         "particles": _num(parts.get("total"), int), "ranks": _num(s.get("ranks"), int),
         "l0": _num((s.get("levels") or [None])[0]), "steps": _num(s.get("steps_run"), int),
         "fluid": _num(parts.get("fluid"), int), "wall_s": _num(s.get("wall_seconds")),
         "rate": _num(s.get("particle_steps_per_second_per_core")),
         "ppe_it": _num((s.get("ppe") or {}).get("iterations_per_step")),
         "peak_mb_rank": _num(mem.get("peak_mb_max_per_rank")),
         "b_per_particle": _num(mem.get("bytes_per_particle")),
         "b_per_particle_above": _num(mem.get("bytes_per_particle_above_startup")),
         "halo_sent": _num(halo.get("ghosts_sent"), int), "halo_sent_max": _num(halo.get("ghosts_sent_max_per_rank"), int),
         "command": head.get("command", ""), "load": head.get("load", ""),
         "s_per_step": _num(s.get("seconds_per_step"))}
    r.update(_phase_totals(s.get("phases")))
    r["summary"] = s  # the whole record, for numbers without a column
    r["load1"] = float(r["load"].split()[0].rstrip(",")) if r["load"] else float("nan")
    return r


def for_run(outdir, log=None):
    """Flat row of run directory OUTDIR (its summary.json, else its solver log)."""
    log = log or summary.default_log(outdir)
    head = solver_log.header(log) if os.path.isfile(log) else None
    return flatten(summary.run_summary(outdir, log), log if os.path.isfile(log) else "", head)


def for_log(log):
    """Flat row of the run whose solver log is `log` (summary.for_log) with the log's header."""
    return flatten(summary.for_log(log), log, solver_log.header(log))


def ms_per_step(r, stem, stat="avg"):
    """Milliseconds per step of one phase (column stem), from the min/avg/max totals."""
    return 1e3 * r[f"{stem}_{stat}_s"] / r["steps"] if r["steps"] else float("nan")


def csv_row(r):
    """One CSV row (COLUMNS) of a flat row: phase totals become seconds per step."""
    row = {k: r.get(k, "") for k in COLUMNS}
    for k in STEM_NAMES:
        for s in STAT:
            row[f"{k}_{s}_s_per_step"] = f"{r[f'{k}_{s}_s'] / r['steps']:.6g}" if r["steps"] else ""
    row["s_per_step"] = f"{r['s_per_step']:.6g}"
    return row
