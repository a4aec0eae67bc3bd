#!/usr/bin/python3
"""CSV and plot of a scaling series (called by scripts/scaling; reads its runs' summaries).

  scaling_report.py --mode strong|weak --cores C --base PATH/NAME LOG...
Each LOG is named ..._np<R>_rep<K>.log (R ranks, repeat K), the solver log of the run directory
of the same path without '.log', whose summary.json is read (the log itself for a run
without one; mrmps_post.records). Writes NAME.csv (one row per run)
and NAME.png; prints a table. Speed-up and efficiency are ratios to the lowest rank count of
the same repeat, i.e. measured minutes apart in one invocation (the machine may be shared):
  strong: speed-up S = R0 t(R0) / t(R), efficiency E = S / R
  weak:   E = rate(R) / rate(R0) with rate = particles / (t x R) (particle-steps/s/core), S = E R (scaled)
where t is the wall time per step of the time loop (the summary's seconds_per_step).
"""
import argparse
import csv
import os
import re
import statistics
import sys

from mrmps_post import plotting, records

STEP_PHASES = [k for k in records.STEM_NAMES if k != "output"]  # output is off during the steps
COLUMNS = ["ranks", "repeat", "particles", "dim", "l0", "steps", "s_per_step"] + \
    [f"{k}_{s}_s_per_step" for k in STEP_PHASES for s in ("avg", "max")] + \
    ["ppe_it", "speedup", "efficiency", "rate", "b_per_particle", "b_per_particle_above", "halo_sent",
     "halo_sent_max", "oversubscribed", "load", "command"]


def read_runs(logs):
    runs = []
    for log in logs:
        m = re.search(r"_np(\d+)_rep(\d+)\.log$", log)
        if not m:
            sys.exit(f"scaling_report: log name must end in _np<R>_rep<K>.log: {log}")
        try:
            r = records.for_log(log)
        except (ValueError, OSError) as e:  # still running (another job of a --collect series) or failed
            print(f"scaling_report: skipped: {e}", file=sys.stderr)
            continue
        r["repeat"] = int(m.group(2))
        runs.append(r)
    return runs


def add_ratios(runs, mode):
    for rep in {r["repeat"] for r in runs}:
        group = [r for r in runs if r["repeat"] == rep]
        base = min(group, key=lambda r: r["ranks"])
        for r in group:
            if mode == "strong":
                r["speedup"] = base["ranks"] * base["s_per_step"] / r["s_per_step"]
                r["efficiency"] = r["speedup"] / r["ranks"]
            else:
                rate = lambda x: x["particles"] / (x["s_per_step"] * x["ranks"])  # noqa: E731
                r["efficiency"] = rate(r) / rate(base)
                r["speedup"] = r["efficiency"] * r["ranks"]


def write_csv(runs, path, cores):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in sorted(runs, key=lambda r: (r["repeat"], r["ranks"])):
            row = {k: r.get(k, "") for k in COLUMNS}
            for k in STEP_PHASES:
                for s in ("avg", "max"):
                    row[f"{k}_{s}_s_per_step"] = f"{r[f'{k}_{s}_s'] / r['steps']:.6g}"
            for k in ("s_per_step", "speedup", "efficiency", "rate"):
                row[k] = f"{r[k]:.6g}"
            row["oversubscribed"] = int(r["ranks"] > cores)
            w.writerow(row)


def by_ranks(runs):
    out = {}
    for r in runs:
        out.setdefault(r["ranks"], []).append(r)
    return dict(sorted(out.items()))


def spread(values, fmt):
    """median [min-max] of a list, as text."""
    med = statistics.median(values)
    if len(values) == 1:
        return fmt.format(med)
    return (fmt + " [" + fmt + "–" + fmt + "]").format(med, min(values), max(values))


def print_table(runs, mode, cores):
    print(f"\n{mode} scaling, median [min–max] over repeats; ratios within each repeat:")
    print("| ranks | particles | ms/step | PPE it/step | speed-up | efficiency | "
          "ms/step neigh / halo / operators / assembly / solve / other | B/particle | ghosts sent | load (1 min) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for ranks, rs in by_ranks(runs).items():
        ph = " / ".join(f"{statistics.median(records.ms_per_step(r, k) for r in rs):.1f}" for k in STEP_PHASES)
        note = " (oversubscribed)" if ranks > cores else ""
        print(f"| {ranks}{note} | {rs[0]['particles']} | {spread([1e3 * r['s_per_step'] for r in rs], '{:.1f}')} | "
              f"{spread([r['ppe_it'] for r in rs], '{:.2f}')} | {spread([r['speedup'] for r in rs], '{:.2f}')} | "
              f"{spread([100 * r['efficiency'] for r in rs], '{:.0f}')}% | {ph} | "
              f"{statistics.median(r['b_per_particle_above'] for r in rs):.0f} | {rs[0]['halo_sent']} | "
              f"{', '.join('%.2f' % r['load1'] for r in rs)} |")
    if max(r["ranks"] for r in runs) > cores:
        print(f"note: this machine has {cores} cores: runs with more ranks are oversubscribed "
              "(ranks share cores; their efficiency measures the machine, not the code)")


def plot(runs, mode, cores, path, title):
    plt = plotting.pyplot()
    import matplotlib.ticker
    groups = by_ranks(runs)
    ranks = list(groups)
    r0 = ranks[0]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    for a in ax[:2]:
        a.set_xscale("log", base=2)
        a.set_xlim(r0 / 1.3, ranks[-1] * 1.3)
        if ranks[-1] > cores:
            a.axvspan(cores * 2 ** 0.5, ranks[-1] * 1.3, color="0.9")
        a.set_xticks(ranks)
        a.set_xticklabels([str(r) for r in ranks])
        a.set_xlabel("MPI ranks")
    sp = {k: [r["speedup"] for r in v] for k, v in groups.items()}
    ef = {k: [100 * r["efficiency"] for r in v] for k, v in groups.items()}
    for k in ranks:
        ax[0].plot([k] * len(sp[k]), sp[k], "o", color="C0", alpha=0.5)
        ax[1].plot([k] * len(ef[k]), ef[k], "o", color="C1", alpha=0.5)
    ax[0].plot(ranks, [statistics.median(sp[k]) for k in ranks], "-", color="C0", label="measured (median)")
    ax[0].plot(ranks, ranks, "k--", label="ideal")
    ax[0].set_yscale("log", base=2)
    ax[0].yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax[0].set_ylabel("speed-up" if mode == "strong" else "scaled speed-up (E x ranks)")
    ax[1].plot(ranks, [statistics.median(ef[k]) for k in ranks], "-", color="C1", label="measured (median)")
    ax[1].axhline(100, color="k", ls="--", label="ideal")
    ax[1].set_ylim(0, max(120, max(max(v) for v in ef.values()) * 1.1))
    ax[1].set_ylabel(f"{mode} efficiency [%]")
    for a in ax[:2]:
        if ranks[-1] > cores:
            a.text(0.98, 0.04, f"shaded: oversubscribed\n(ranks > {cores} cores)", transform=a.transAxes,
                   ha="right", va="bottom", fontsize=9)
        a.legend(loc="upper left", fontsize=9)
        a.grid(alpha=0.3)
    bottom = [0.0] * len(ranks)
    labels = [f"{k}*" if k > cores else str(k) for k in ranks]
    for i, key in enumerate(STEP_PHASES):
        h = [statistics.median(records.ms_per_step(r, key) for r in groups[k]) for k in ranks]
        ax[2].bar(labels, h, bottom=bottom, label=records.STEM_NAMES[key], color=f"C{i}")
        bottom = [b + x for b, x in zip(bottom, h)]
    ax[2].set_xlabel("MPI ranks" + (" (* oversubscribed)" if ranks[-1] > cores else ""))
    ax[2].set_ylabel("ms per step (average over ranks, median of repeats)")
    ax[2].legend(fontsize=8)
    over = f"; OVERSUBSCRIBED above {cores} ranks ({cores} cores)" if ranks[-1] > cores else ""
    loads = [r["load1"] for r in runs if r["load1"] == r["load1"]]
    load = f"\nload average (1 min) before the runs {min(loads):.1f}-{max(loads):.1f}; {len(runs)} runs, " \
        "speed-up and efficiency within each repeat" if loads else ""
    fig.suptitle(title + over + load, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mode", choices=["strong", "weak"], default="strong")
    ap.add_argument("--cores", type=int, default=os.cpu_count())
    ap.add_argument("--base", required=True, help="output path without extension")
    ap.add_argument("--title", default="")
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("logs", nargs="+")
    a = ap.parse_args()
    runs = read_runs(a.logs)
    if not runs:
        sys.exit("scaling_report: no complete run")
    add_ratios(runs, a.mode)
    write_csv(runs, a.base + ".csv", a.cores)
    print_table(runs, a.mode, a.cores)
    print(f"CSV: {a.base}.csv")
    if not a.no_plot:
        plot(runs, a.mode, a.cores, a.base + ".png", a.title or os.path.basename(a.base))
        print(f"plot: {a.base}.png")


if __name__ == "__main__":
    main()
