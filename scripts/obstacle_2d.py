#!/usr/bin/python3
"""Analysis of the runs of scripts/validate_obstacle_2d (Uni-Fine, Uni-Coarse, Multi, Adaptive).

usage: obstacle_2d.py RUNS_DIR [--docs DIR]

RUNS_DIR holds uni_fine/, uni_coarse/, multi/, adaptive/ (outputs; the ones present are used) and <case>.log (solver logs); steps,
wall and CPU time come from each run's summary.json, or from its log. The tank and the
obstacle are each run's (resolved.yaml).

Measures, per run:
- surge front at 0.1 s and 0.2 s: the largest x of the fluid connected to the bulk, i.e. of
  the connected component (particles closer than 1.5 x their mean size) that holds the
  particle nearest the bottom-left corner; drops and splashes that separated are ignored;
- water height at the obstacle (x over its top): the highest particle of that component
  above the obstacle, at 0.2 s and 0.3 s;
- CPU time: the solver's CPU time (user + system of all ranks, core-seconds), and
  relative to Uni-Fine; wall time x ranks is in the table too;
- the front at every output from 0.05 s to 0.3 s, and its RMS and largest difference from
  Uni-Fine's over that window, printed under the table: after 0.15 s the front is the tip of
  the jet thrown over the obstacle, and a single time can catch a crossing of two curves.
Writes DOCS/dambreak_obstacle_2d_snapshots.png (pressure, sizes to scale, 0.2 s and 0.3 s),
DOCS/dambreak_obstacle_2d_front.png (front against time, and its difference from Uni-Fine),
DOCS/dambreak_obstacle_2d_sizes.png (initial sizes of Multi, as the paper's Fig. 3) and
DOCS/dambreak_obstacle_2d_table.md, and prints the table; the numbers also go to
RUNS_DIR/obstacle_2d.json.
"""
import argparse
import json
import os
from collections import deque

import numpy as np

from mrmps_post import case, fields, plotting, summary

CASES = [("uni_fine", "Uni-Fine 0.002"), ("uni_coarse", "Uni-Coarse 0.008"), ("multi", "Multi 0.002/0.004/0.008"),
         ("adaptive", "Adaptive 0.002/0.004/0.008")]
MARGIN = 0.03  # m: the views extend this far past the tank's inner faces (walls included)
VIEW_TOP = 0.35  # m: top of the views


def frame_at(outdir, t):
    """The field file whose time is nearest t, and its data."""
    try:
        return fields.read_nearest(outdir, t, ("position", "pressure", "kind", "size"))
    except FileNotFoundError:
        raise SystemExit(f"no output in {outdir}")


def view(geo):
    """(x limits, y limits) of the figures."""
    return (geo.tank.min[0] - MARGIN, geo.tank.max[0] + MARGIN), (geo.tank.min[1] - MARGIN, VIEW_TOP)


def bulk(x, s):
    """Indices of the fluid connected to the particle nearest the bottom-left corner."""
    h = 1.5 * s.max()
    cells = {}
    keys = np.floor(x / h).astype(int)
    for i, (a, b) in enumerate(keys):
        cells.setdefault((a, b), []).append(i)
    seen = np.zeros(len(x), bool)
    start = int(np.argmin(x[:, 0] + x[:, 1]))
    seen[start] = True
    q = deque([start])
    while q:
        i = q.popleft()
        a, b = keys[i]
        for da in (-1, 0, 1):
            for db in (-1, 0, 1):
                for j in cells.get((a + da, b + db), ()):
                    if not seen[j] and np.sum((x[j] - x[i]) ** 2) < (0.75 * (s[i] + s[j])) ** 2:
                        seen[j] = True
                        q.append(j)
    return np.nonzero(seen)[0]


def measures(outdir):
    m = {}
    obstacle = case.read_case_or_exit(outdir, "obstacle_2d").obstacles[0]
    for t in (0.1, 0.2, 0.3):
        fr = frame_at(outdir, t)
        fl = fr["kind"] == fields.FLUID
        x, s = fr["position"][fl][:, :2], fr["size"][fl]
        b = bulk(x, s)
        m[f"front_{t}"] = front(x, b)
        over = b[(x[b, 0] >= obstacle.min[0]) & (x[b, 0] <= obstacle.max[0])]
        m[f"height_{t}"] = x[over, 1].max() if len(over) else float("nan")
    return m


def front(x, b):
    """Surge front: the largest x of the bulk b (indices from bulk())."""
    return x[b, 0].max()


def front_history(outdir, t0=0.05, t1=0.3):
    """(times, front x) of every output in [t0, t1], the front as in measures()."""
    out = []
    for f in fields.frames_between(outdir, t0, t1):
        d = fields.read_frame(f.path, ("position", "kind", "size"))
        fl = d["kind"] == fields.FLUID
        x, s = d["position"][fl][:, :2], d["size"][fl]
        out.append((f.time, front(x, bulk(x, s))))
    return np.array(out).reshape(-1, 2)


def cpu_seconds(runs, name):
    """Steps, wall and CPU time, ranks and particles of run RUNS/NAME (None without a summary)."""
    try:
        r = summary.run_summary(os.path.join(runs, name), os.path.join(runs, name + ".log"))
    except (OSError, ValueError):
        return None
    # CPU time of the processes (user + system): on a shared machine less distorted by other
    # jobs than wall x ranks; wall x ranks when an older log lacks it.
    cpu = r["cpu_core_seconds"]
    if cpu is None:
        cpu = r["wall_seconds"] * r["ranks"]
    return {"steps": r["steps"], "wall": r["wall_seconds"], "ranks": r["ranks"], "cpu": cpu,
            "particles": r["particles"]["total"], "t": r["simulated_time"]}


def draw(ax, fr, title, vmax, lims):
    """Particles as squares of their own size, coloured by pressure (solids grey)."""
    pc = plotting.draw_frame(ax, fr, clim=(0, vmax), cmap="jet", limits=False)
    ax.set_xlim(*lims[0])
    ax.set_ylim(*lims[1])
    ax.set_title(f"{title}, t = {fr['time']:.2f} s", fontsize=9)
    ax.tick_params(labelsize=7)
    return pc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("--docs", default=os.path.join(os.path.dirname(__file__), "..", "docs"))
    a = ap.parse_args()
    present = [(c, lab) for c, lab in CASES if fields.field_files(os.path.join(a.runs, c))]
    if not present:
        raise SystemExit(f"no runs in {a.runs}")
    geo = case.read_case_or_exit(os.path.join(a.runs, present[0][0]), "obstacle_2d")
    lims = view(geo)
    plt = plotting.pyplot()

    # Snapshots at 0.2 s and 0.3 s.
    fig, axes = plt.subplots(2, len(present), figsize=(4.2 * len(present), 5.2), squeeze=False)
    sc = None
    for col, (c, lab) in enumerate(present):
        for row, t in enumerate((0.2, 0.3)):
            sc = draw(axes[row][col], frame_at(os.path.join(a.runs, c), t), lab, 3000, lims)
    fig.colorbar(sc, ax=axes, shrink=0.8, label="pressure (Pa)")
    snap = os.path.join(a.docs, "dambreak_obstacle_2d_snapshots.png")
    fig.savefig(snap, dpi=130)
    plt.close(fig)

    if any(c == "multi" for c, _ in present):
        from matplotlib.collections import PolyCollection
        fr = frame_at(os.path.join(a.runs, "multi"), 0.0)
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.set_xlim(*lims[0])
        ax.set_ylim(*lims[1])
        ax.set_aspect("equal")
        x, s = fr["position"], fr["size"]
        for L, col in ((0.002, "tab:red"), (0.004, "tab:green"), (0.008, "tab:blue")):
            sel = np.isclose(s, L)
            ax.add_collection(PolyCollection(plotting.squares(x[sel, 0], x[sel, 1], s[sel]), facecolors=col,
                                             edgecolors="none", label=f"L = {L} m ({sel.sum()} particles)"))
        ax.legend(fontsize=8, loc="upper right")
        ax.set_title("Multi: initial particle sizes (fluid, walls, obstacle)", fontsize=9)
        fig.savefig(os.path.join(a.docs, "dambreak_obstacle_2d_sizes.png"), dpi=130)
        plt.close(fig)

    rows = []
    ref = None
    for c, lab in present:
        m = measures(os.path.join(a.runs, c))
        cost = cpu_seconds(a.runs, c)
        if c == "uni_fine":
            ref = (m, cost)
        rows.append((c, lab, m, cost))
    head = ("| case | particles | steps | CPU (core-s) | CPU / Uni-Fine | front 0.1 s (m) | front 0.2 s (m) "
            "| height at obstacle 0.2 s (m) | height at obstacle 0.3 s (m) | wall x ranks (s) |")
    lines = [head, "|" + "---|" * 10]
    for c, lab, m, cost in rows:
        rel = ""
        if ref and ref[1] and cost:
            rel = f"{cost['cpu'] / ref[1]['cpu']:.2f}"
        fr = ""
        if ref and c != "uni_fine":
            fr = " ({:+.1f}%, {:+.1f}%)".format(*(100 * (m[f"front_{t}"] / ref[0][f"front_{t}"] - 1) for t in (0.1, 0.2)))
        lines.append(f"| {lab} | {cost['particles'] if cost else '?'} | {cost['steps'] if cost else '?'} | "
                     f"{cost['cpu']:.0f} | {rel} | {m['front_0.1']:.4f} | {m['front_0.2']:.4f}{fr} | "
                     f"{m['height_0.2']:.4f} | {m['height_0.3']:.4f} | {cost['wall'] * cost['ranks']:.0f} |" if cost else
                     f"| {lab} | ? | ? | ? | | {m['front_0.1']:.4f} | {m['front_0.2']:.4f}{fr} | "
                     f"{m['height_0.2']:.4f} | {m['height_0.3']:.4f} | |")
    # The front over the whole run, against Uni-Fine at the same output times.
    hist = {c: front_history(os.path.join(a.runs, c)) for c, _ in present}
    notes = []
    hist_stats = {}
    if "uni_fine" in hist and len(hist["uni_fine"]):
        tf, xf = hist["uni_fine"].T
        fig, (ax, ad) = plt.subplots(2, 1, figsize=(6, 5.5), sharex=True)
        for c, lab in present:
            t, x = hist[c].T
            ax.plot(t, x, "o-" if c != "uni_fine" else "k-", ms=3, label=lab)
            if c == "uni_fine":
                continue
            ref_x = np.interp(t, tf, xf)
            rel = 100 * (x / ref_x - 1)
            ad.plot(t, rel, "o-", ms=3, label=lab)
            hist_stats[c] = {"outputs": len(t), "t0": float(t[0]), "t1": float(t[-1]),
                             "rms": float(np.sqrt(np.mean(rel ** 2))), "largest": float(np.abs(rel).max())}
            notes.append(f"{lab}: front against Uni-Fine at {len(t)} outputs, {t[0]:.2f}-{t[-1]:.2f} s: "
                         f"RMS {np.sqrt(np.mean(rel ** 2)):.1f}%, largest {np.abs(rel).max():.1f}%")
        ax.axhline(geo.obstacles[0].min[0], color="grey", lw=0.8, ls=":")
        ax.set_ylabel("front x (m)")
        ax.legend(fontsize=8)
        ax.set_title("Surge front (largest x of the connected fluid); dotted: obstacle face", fontsize=9)
        ad.axhline(0, color="k", lw=0.8)
        ad.set_ylabel("difference from Uni-Fine (%)")
        ad.set_xlabel("t (s)")
        fig.tight_layout()
        fig.savefig(os.path.join(a.docs, "dambreak_obstacle_2d_front.png"), dpi=130)
        plt.close(fig)
    table = "\n".join(lines + [""] + notes)
    with open(os.path.join(a.runs, "obstacle_2d.json"), "w") as f:  # the numbers, for scripts/validate --report
        json.dump({"cases": [{"case": c, "label": lab, "measures": m, "cost": cost} for c, lab, m, cost in rows],
                   "front_vs_uni_fine": hist_stats}, f, indent=1)
    print(table)
    with open(os.path.join(a.docs, "dambreak_obstacle_2d_table.md"), "w") as f:
        f.write(table + "\n\nFront differences in brackets: relative to Uni-Fine at 0.1 s and 0.2 s.\n")
    print(f"figures: {snap}, {os.path.join(a.docs, 'dambreak_obstacle_2d_sizes.png')}, "
          f"{os.path.join(a.docs, 'dambreak_obstacle_2d_front.png')}")


if __name__ == "__main__":
    main()
