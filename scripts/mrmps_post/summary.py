"""OUTDIR/summary.json, the machine-readable end-of-run record of the solver.

  {"format": "mrmps run summary", "version": 1, "case_file": ..., "dimension": 2, "ranks": 2,
   "status": "finished" | "failed" | "interrupted",
   "particles": {"total", "fluid", "wall_layer", "dummy"}, "levels": [finest, ...],
   "restart": null | {"from", "step"}, "steps", "steps_run", "start_time", "simulated_time",
   "wall_seconds", "cpu_core_seconds", "seconds_per_step", "particle_steps_per_second_per_core",
   "phases": {key: {"name", "min_s", "avg_s", "max_s", "share", "ms_per_step"}},
   "ppe": {"iterations_per_step", ...}, "memory": {"peak_mb_max_per_rank", "bytes_per_particle",
   "bytes_per_particle_above_startup"}, "balance", "halo": {"ghosts_sent",
   "ghosts_sent_max_per_rank", "periodic_images"}, "neighbours", "collisions", "wall_guard",
   "field_files"}

seconds_per_step is the time loop's wall time per step (wall minus the output phase, over
steps_run). A run directory without summary.json (written by an older solver) gives the same
structure from its solver log (mrmps_post.solver_log). The run directory of a log is named by
its '# output: DIR' line (scripts/common.sh, mrmps_bench_run), else it is the log's path
without '.log' (the log of run directory D is D.log, as mrmps_validation_run writes it).
"""
import json
import os

from . import solver_log

FILE = "summary.json"
FORMAT, VERSION = "mrmps run summary", 1


def summary_path(outdir):
    return os.path.join(outdir, FILE)


def read_summary(path):
    """The record of a summary.json file (or of the run directory holding one); ValueError when
    it is not an mrmps run summary of a version this reader knows."""
    if os.path.isdir(path):
        path = summary_path(path)
    with open(path) as f:
        s = json.load(f)
    if s.get("format") != FORMAT or s.get("version") != VERSION:
        raise ValueError(f"{path}: not an '{FORMAT}' of version {VERSION} "
                         f"(format {s.get('format')!r}, version {s.get('version')!r})")
    s["source"] = path
    return s


def default_log(outdir):
    """OUTDIR.log, the log the run helpers write beside a run directory."""
    return os.path.normpath(outdir) + ".log"


def run_summary(outdir, log=None):
    """OUTDIR/summary.json when it exists, else the same record from the solver log `log`
    (default OUTDIR.log). Raises FileNotFoundError when there is neither, ValueError when the
    log has no summary."""
    if outdir and os.path.isfile(summary_path(outdir)):
        return read_summary(summary_path(outdir))
    log = log or (default_log(outdir) if outdir else None)
    if not log or not os.path.isfile(log):
        raise FileNotFoundError(f"no {summary_path(outdir) if outdir else FILE} and no solver log {log}")
    return solver_log.summary_from_log(log)


def run_dir_of_log(log):
    """The run directory of a solver log: its '# output:' line, else its path without '.log'
    (None when neither applies)."""
    named = solver_log.header(log)["output"] if os.path.isfile(log) else ""
    if named:
        return named
    return log[:-len(".log")] if log.endswith(".log") else None


def for_log(log):
    """The record of the run whose solver log is `log`: the summary.json of its run directory
    (run_dir_of_log) when there is one, else the log's own summary."""
    return run_summary(run_dir_of_log(log), log)


def phase(record, key):
    """The phase entry `key` of a record ({} when the run has no such phase)."""
    return (record.get("phases") or {}).get(key, {})
