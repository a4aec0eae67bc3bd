"""The end-of-run record of a solver log, for run directories written before summary.json.

`summary_from_log(path)` returns the numbers of OUTDIR/summary.json (mrmps_post.summary) that
the log prints, in the same structure; what the log does not print is None. The solver prints
(src/solver.cpp Simulation::summary, src/timers.cpp PhaseTimers::report):

  mrmps 0.1.0: case C, 2D, 13304 particles on 2 rank(s), l0 0.002000 m, n0 ..., end time ... s
  particles by kind: 10658 fluid, 878 wall layer, 1768 dummy
  Wall time per phase over 2 rank(s), 40 steps:   (one row per phase: min/avg/max [s], share, avg ms/step)
  CPU time: 6.4 core-seconds (...)
  steps 40, simulated 0.01891 s, wall 3.21 s
  particle-steps per second per core: ...
  PPE iterations per step: ...
  peak memory: M MB max per rank; A B per particle (all ranks), B B per particle above start-up
  load balance: max imbalance 1.000 (max/mean work), 0 rebalance(s), 0.0 ms each
  halo of the last step: H ghost particles sent (all ranks), Hm max per rank
  restarted at step S: ... (after a restart)
  output: DIR (N field files; ...)

The run helpers of scripts/common.sh put '# command: ...', '# load: ...', '# host: ...' and
'# output: OUTDIR' lines at the top of the log (`header`).
"""
import os
import re

NUM = r"([-+0-9.eE]+|nan|inf)"
# Phase rows of the log's table -> summary.json phase keys.
PHASE_KEYS = {"Neighbour search": "neighbours", "Halo and migration": "halo", "Operators": "operators",
              "PPE assembly": "ppe_assembly", "PPE solve": "ppe_solve", "Output": "output", "Other": "other"}


def _text(path):
    with open(path, errors="replace") as f:
        return f.read()


def _find(pattern, text, cast=float, default=None):
    m = re.search(pattern, text, re.M)
    return cast(m.group(1)) if m else default


def _phase_key(name):
    return PHASE_KEYS.get(name, re.sub(r"\W+", "_", name.strip().lower()))


def _phases(text):
    """{key: {name, min_s, avg_s, max_s, share, ms_per_step}} of every row of the phase table."""
    table = text[text.find("Wall time per phase"):]
    row = r"^  (\S.*?)\s+" + r"\s+".join([NUM] * 3) + r"\s+" + NUM + r"%\s+" + NUM
    out = {}
    for m in re.finditer(row, table, re.M):
        mn, avg, mx, share, ms = (float(m.group(k)) for k in range(2, 7))
        out[_phase_key(m.group(1))] = {"name": m.group(1), "min_s": mn, "avg_s": avg, "max_s": mx,
                                       "share": share / 100, "ms_per_step": ms}
    return out


def _kinds(text):
    m = re.search(r"^particles by kind: (.*)$", text, re.M)
    counts = dict((k.strip().replace(" ", "_"), int(n)) for n, k in re.findall(r"(\d+) ([a-z ]+?)(?:,|$)",
                                                                                m.group(1))) if m else {}
    return {"fluid": counts.get("fluid"), "wall_layer": counts.get("wall_layer"), "dummy": counts.get("dummy")}


def seconds_per_step(wall, output_max, steps):
    """Seconds per step of the time loop: wall (which starts after set-up) minus the initial and
    final field output, over the steps (outputs are off in between in timing runs)."""
    out = output_max if output_max == output_max else 0.0
    return (wall - out) / steps if steps > 0 else float("nan")


def summary_from_log(path):
    """The summary.json structure of one log; raises ValueError when the log has no summary."""
    text = _text(path)
    head = re.search(r"^mrmps (\S+): case (\S+), (\d)D, (\d+) particles on (\d+) rank\(s\), l0 (\S+) m", text, re.M)
    # Steps of this run: the phase table's count (after a restart the "steps N" line is the
    # absolute step; the wall time and the phases cover only this run's steps).
    steps_run = _find(r"^Wall time per phase over \d+ rank\(s\), (\d+) steps", text, int)
    steps = _find(r"^steps (\d+), simulated", text, int)
    if steps_run is None:
        steps_run = steps
    if not head or steps_run is None:
        raise ValueError(f"{path}: no mrmps summary (did the run fail? see the log)")
    wall = _find(r"^steps \d+, simulated \S+ s, wall " + NUM + " s", text)
    phases = _phases(text)
    out_max = phases.get("output", {}).get("max_s", float("nan"))
    restart = _find(r"^restarted at step (\d+):", text, int)
    case_file = head.group(2)
    return {
        "format": "mrmps run summary", "version": 1, "source": path,
        "mrmps_version": head.group(1), "git_commit": None,
        "case_file": case_file, "case_name": os.path.splitext(os.path.basename(case_file))[0],
        "output_dir": _find(r"^output: (\S+) \(", text, str), "dimension": int(head.group(3)),
        "ranks": int(head.group(5)), "status": None,
        "particles": {"total": int(head.group(4)), **_kinds(text)},
        "levels": [float(x) for x in head.group(6).split("/")],
        "restart": None if restart is None else {"from": None, "step": restart},
        "steps": steps, "steps_run": steps_run, "start_time": None,
        "simulated_time": _find(r"^steps \d+, simulated " + NUM + " s", text),
        "wall_seconds": wall, "cpu_core_seconds": _find(r"^CPU time: " + NUM + " core-seconds", text),
        "seconds_per_step": seconds_per_step(wall, out_max, steps_run),
        "particle_steps_per_second_per_core": _find(r"particle-steps per second per core: " + NUM, text),
        "phases": phases,
        "ppe": {"iterations_per_step": _find(r"PPE iterations per step: " + NUM, text)},
        "memory": {"peak_mb_max_per_rank": _find(r"peak memory: " + NUM + " MB max per rank", text),
                   "bytes_per_particle": _find(r"MB max per rank; " + NUM + " B per particle", text),
                   "bytes_per_particle_above_startup": _find(NUM + r" B per particle above start-up", text)},
        "balance": {"max_imbalance": _find(r"^load balance: max imbalance " + NUM, text),
                    "rebalances": _find(r"^load balance: .*?, (\d+) rebalance", text, int)},
        "halo": {"ghosts_sent": _find(r"halo of the last step: (\d+) ghost", text, int),
                 "ghosts_sent_max_per_rank": _find(r"sent \(all ranks\), (\d+) max per rank", text, int),
                 "periodic_images": _find(r"^periodic images of the last step: (\d+)", text, int, 0)},
        "neighbours": {"per_particle": _find(r"^neighbour search: " + NUM + " neighbours", text),
                       "candidates_per_particle": _find(r"neighbours, " + NUM + " candidates", text)},
        "collisions": {"corrected": _find(r"^collisions: (\d+) fluid", text, int, 0),
                       "kinetic_energy_change": _find(r"corrected, kinetic energy " + NUM, text),
                       "solid_contacts_energy": _find(r"contacts with solids " + NUM, text)},
        "wall_guard": _find(r"^wall guard: (\d+)", text, int, 0),
        "field_files": _find(r"^output: \S+ \((\d+) field files", text, int),
    }


HEADER = ("command", "load", "host", "output")


def header(path):
    """{command, load, host, output} of the '# ...' lines that scripts/common.sh writes at the
    top of a log ("" for each one that is missing)."""
    text = _text(path)
    return {k: _find(rf"^# {k}: (.*)$", text, str, "") for k in HEADER}
