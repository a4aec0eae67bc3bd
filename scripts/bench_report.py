#!/usr/bin/python3
"""Tables of scripts/bench: one row per run, and the targets over all runs of a bench.

usage: bench_report.py row LOG NAME REPEAT     the markdown row of one run
       bench_report.py targets LOGDIR          time per step per run (fastest repeat), then the targets

LOG is the solver log of a run whose directory is LOG without '.log' (its summary.json is
read; the log itself for a run without one). LOGDIR holds the logs NAME_l0<L>_np<R>_r<K>.log.
The targets are a list of functions (TARGETS), each giving its lines from the runs; a new
target is one more function in that list.
"""
import glob
import math
import os
import sys

from mrmps_post import paths, records

ROW_PHASES = ["neigh", "halo", "ops", "assembly", "solve", "other"]


def ms(r):
    """Wall time per step (ms) of the time loop, output excluded."""
    return 1e3 * r["s_per_step"]


def row(log, name, rep):
    r = records.for_log(log)
    phases = " / ".join(f"{records.ms_per_step(r, k):.1f}" for k in ROW_PHASES)
    cmd = paths.relative_to_root(r["command"])
    return (f"| {name} | {r['l0']:g} | {r['particles']} | {r['ranks']} | {rep} | {r['rate']:.3g} | {r['ppe_it']:.2f} | "
            f"{phases} | {r['b_per_particle_above']:.0f} | {r['load']} | `{cmd}` |")


def read_repeats(logdir):
    """{(name, ranks, particles): [every repeat's row]} of the logs in LOGDIR."""
    repeats = {}
    for log in sorted(glob.glob(os.path.join(logdir, "*.log"))):
        r = records.for_log(log)
        name = os.path.basename(log).split("_l0")[0]
        repeats.setdefault((name, r["ranks"], r["particles"]), []).append(r)
    return repeats


def fastest(repeats):
    """{(name, ranks): the fastest repeat of each size, by particle count}."""
    runs = {}
    for (name, ranks, n), rs in sorted(repeats.items()):
        runs.setdefault((name, ranks), []).append(min(rs, key=ms))
    return {k: sorted(rs, key=lambda r: r["particles"]) for k, rs in runs.items()}


def spread(repeats):
    """Time per step of each run, fastest repeat and the range of the repeats."""
    k = max(len(rs) for rs in repeats.values())
    lines = [f"time per step, fastest of {k} interleaved repeat(s):" if k > 1 else "time per step (one run each):"]
    out = []
    for (name, ranks, n), rs in sorted(repeats.items()):
        if len(rs) > 1:
            best = min(rs, key=ms)
            out.append(f"  {name}, {n} particles, {ranks} rank(s): {ms(best):.1f} ms per step "
                       f"(repeats {min(ms(r) for r in rs):.1f}-{max(ms(r) for r in rs):.1f}, "
                       f"slowest {max(ms(r) for r in rs) / ms(best):.2f}x the fastest)")
    return lines + (out or ["  (one repeat: no spread)"])


def size_exponents(runs, repeats):
    """Every pair of sizes about 4x apart (an "N to ~4N"): time per step exponent, PPE growth."""
    lines = []
    for (name, ranks), rs in sorted(runs.items()):
        for a, b in ((a, b) for i, a in enumerate(rs) for b in rs[i + 1:] if 3 <= b["particles"] / a["particles"] <= 5):
            e = math.log(ms(b) / ms(a)) / math.log(b["particles"] / a["particles"])
            lines.append(f"  {name}, {ranks} rank(s): time per step {ms(a):.1f} -> {ms(b):.1f} ms for "
                         f"{b['particles'] / a['particles']:.2f}x the particles ({a['particles']} -> {b['particles']}): "
                         f"N^{e:.3f} (target <= 1.15, {verdict(e <= 1.15)}); PPE iterations "
                         f"{a['ppe_it']:.2f} -> {b['ppe_it']:.2f} (x{b['ppe_it'] / a['ppe_it']:.2f}, target <= 1.5, "
                         f"{verdict(b['ppe_it'] / a['ppe_it'] <= 1.5)})")
            if a["fluid"] and b["fluid"]:  # the walls' 3 layers are a smaller share of the finer run
                ef = math.log(ms(b) / ms(a)) / math.log(b["fluid"] / a["fluid"])
                lines.append(f"    per fluid particle: {b['fluid'] / a['fluid']:.2f}x the fluid particles: "
                             f"N_fluid^{ef:.3f}")
    return lines


def rank_efficiency(runs, repeats):
    """1 -> 2 ranks efficiency on the largest size of each case."""
    large = {k: rs[-1] for k, rs in runs.items() if rs}
    lines = []
    for name in sorted({n for n, _ in large}):
        if (name, 1) in large and (name, 2) in large:
            one, two = large[(name, 1)], large[(name, 2)]
            lines.append(f"  {name}, {two['particles']} particles: 1 -> 2 ranks efficiency "
                         f"{100 * ms(one) / (2 * ms(two)):.0f}% (target >= 85%, {verdict(ms(one) / (2 * ms(two)) >= 0.85)})")
    return lines


def verdict(ok):
    return "met" if ok else "MISSED"


def memory(runs, repeats):
    """The largest memory per particle above start-up, over every repeat, by dimension."""
    lines = []
    for dim, limit in ((2, 2048), (3, 5120)):
        per_particle = [r["b_per_particle_above"] for rs in repeats.values() for r in rs if r["dim"] == dim]
        if per_particle:
            lines.append(f"  {dim}D: at most {max(per_particle):.0f} B per particle above start-up "
                         f"(target <= {limit} B, {verdict(max(per_particle) <= limit)})")
    return lines


# The time-to-solution run of scripts/bench: the 2D dam break from rest to tau = t sqrt(g/L) =
# 1.5 (L = 0.146 m, the column's width), 1 rank.
TTS_NAME, TTS_TAU = "dambreak_2d_tau1.5", 1.5


def time_to_solution(runs, repeats):
    """Core-seconds per unit tau per 10,000 particles of the 2D dam break (target <= 8)."""
    lines = []
    for (name, ranks), rs in sorted(runs.items()):
        if name != TTS_NAME:
            continue
        for r in rs:
            value = r["wall_s"] * ranks / TTS_TAU / (r["particles"] / 1e4)
            lines.append(f"  2D dam break to tau {TTS_TAU}, {r['particles']} particles, {ranks} rank(s): "
                         f"{r['wall_s']:.1f} s, {r['steps']} steps, {r['ppe_it']:.2f} PPE it/step: "
                         f"{value:.2f} core-s per unit tau per 10,000 particles (target <= 8, {verdict(value <= 8)})")
    return lines


def marin_rate(runs, repeats):
    """Particle-steps per second per core of the MARIN slice at 0.01 m, 1 rank (target >= 3e5)."""
    lines = []
    for r in runs.get(("dambreak_3d_marin", 1), []):
        if r["l0"] is not None and abs(r["l0"] - 0.01) < 1e-9:
            lines.append(f"  MARIN 3D slice, {r['particles']} particles, 1 rank: {r['rate']:.3g} particle-steps/s/core "
                         f"(target >= 3e5, {verdict(r['rate'] >= 3e5)})")
    return lines


TARGETS = [size_exponents, rank_efficiency, memory, time_to_solution, marin_rate]


def targets(logdir):
    repeats = read_repeats(logdir)
    if not repeats:
        sys.exit(f"bench_report.py: no logs in {logdir}")
    runs = fastest(repeats)
    lines = spread(repeats) + ["against the targets (docs/performance.md):"]
    for target in TARGETS:
        lines += target(runs, repeats)
    return lines


def main(argv):
    if len(argv) == 4 and argv[0] == "row":
        print(row(*argv[1:]))
    elif len(argv) == 2 and argv[0] == "targets":
        print("\n".join(targets(argv[1])))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
