#!/usr/bin/python3
"""PROJECTION of mrmps' time per step to 64-1024 ranks from a model fitted to measured costs.

  scaling_model.py --strong CSV [--strong CSV ...] --ppe SWEEP_CSV [--ppe ...] [--png FILE]
                   [--ppe-png FILE] [--scenario NAME:LATENCY:BANDWIDTH:ALLREDUCE ...]

Inputs: scripts/scaling CSVs (the 1-rank rows give the per-particle cost of every phase; the
multi-rank rows give the ghost counts) and slurm/sweep.sbatch CSVs of PPE iterations against
N (scripts/sweep.py collect; column petsc.pressure_pc_type). Model of one step on R ranks
with N particles in D dimensions (n = N/R particles per rank):

  T = sum_phases c_phase n                                  local work, perfectly divided
    + it(N) * (c_it n + L(N) * m * alpha + 2 * a(R))          PPE: CG iterations x (local work,
                                                              one halo exchange per AMG level,
                                                              2 global reductions)
    + L(N) * k_setup * m * alpha                              AMG set-up (each step): messages per level
    + E * m * alpha + E * G(n) * b / beta                     particle halo: E exchanges of G ghosts
  G(n) = g n^((D-1)/D)     ghosts per rank (surface of a compact partition), g fitted to the
                           measured ghosts sent at 2 and 4 ranks
  it(N) = it0 (N / N0)^p   fitted to the PPE iterations of the sweep (per preconditioner)
  L(N) = log2(N / 100) / 1.5 + 1   AMG levels (coarsening ~2.8x per level, to ~100 rows)
  a(R) = allreduce * log2(R)       global reduction
  m = 2D neighbour ranks per rank (4 in 2D, 6 in 3D: face neighbours of a compact partition)
Constants fitted (from the CSVs): c_phase (s per particle per step, at 1 rank: the fastest repeat, since a
shared machine only adds time), c_it = solve time / (N it) at 1 rank, g. Assumed (not
measurable on a 2-core shared machine): alpha (message latency), beta (bandwidth), the
allreduce latency (two scenarios, SCENARIOS: fast 2 us / 5 GB/s / 5 us, slow 20 us / 1 GB/s /
30 us), E = 6 exchanges per step of b = 200 B per ghost (build_halo records plus
velocity and pressure refreshes, src/solver/simulation.cpp), k_setup = 10 messages per AMG level.
Not in the model: load imbalance (balance.threshold keeps it below 1.10: multiply by that),
memory bandwidth shared by the cores of a node, the growth of AMG set-up and operator
complexity with R, the coarse-grid solve, OS noise. It is a PROJECTION, not a measurement.
"""
import argparse
import csv
import math
import os
import sys

from mrmps_post import plotting

PHASES = ["neigh", "halo", "assembly", "other"]  # local work; the solve is modelled per iteration
EXCHANGES, GHOST_BYTES, SETUP_MESSAGES = 6, 200.0, 10


def rows(path):
    return list(csv.DictReader(open(path)))


def fit_case(path):
    """Per-particle costs (1-rank rows, fastest repeat) and the ghost factor g of one scaling CSV."""
    rs = rows(path)
    one = [r for r in rs if int(r["ranks"]) == 1]
    if not one:
        sys.exit(f"scaling_model: {path} has no 1-rank row")
    best = min(one, key=lambda r: float(r["s_per_step"]))
    n, dim = int(best["particles"]), int(best["dim"]) if "dim" in best else 2
    c = {p: float(best[f"{p}_avg_s_per_step"]) / n for p in PHASES}
    c_it = float(best["solve_avg_s_per_step"]) / (n * float(best["ppe_it"]))
    gs = []
    for r in rs:
        R = int(r["ranks"])
        if R > 1 and r["halo_sent_max"]:
            gs.append(float(r["halo_sent_max"]) / (n / R) ** ((dim - 1) / dim))
    g = sum(gs) / len(gs) if gs else float("nan")
    return {"path": path, "N": n, "dim": dim, "c": c, "c_it": c_it, "it": float(best["ppe_it"]), "g": g,
            "t1": float(best["s_per_step"]), "load": best["load"]}


def fit_iterations(path, pc):
    """it(N) = it0 (N/N0)^p by least squares in log-log over the sweep rows of one preconditioner."""
    pts = [(int(r["particles"]), float(r["ppe_it"])) for r in rows(path)
           if r.get("petsc.pressure_pc_type") == pc and r["particles"]]
    pts.sort()
    x = [math.log(n / pts[0][0]) for n, _ in pts]
    y = [math.log(i) for _, i in pts]
    xm, ym = sum(x) / len(x), sum(y) / len(y)
    p = sum((a - xm) * (b - ym) for a, b in zip(x, y)) / max(1e-30, sum((a - xm) ** 2 for a in x))
    it0 = math.exp(ym - p * xm)
    return {"N0": pts[0][0], "it0": it0, "p": p, "points": pts}


def levels(N):
    return math.log2(max(N, 200) / 100) / 1.5 + 1


def step_time(f, itfit, N, R, net):
    d = f["dim"]
    n = N / R
    m = 2 * d if R > 1 else 0
    it = itfit["it0"] * (N / itfit["N0"]) ** itfit["p"]
    ghosts = f["g"] * n ** ((d - 1) / d) if R > 1 else 0.0
    local = sum(f["c"].values()) * n
    allred = net["allreduce"] * math.log2(R) if R > 1 else 0.0
    solve = it * (f["c_it"] * n + levels(N) * m * net["latency"] + 2 * allred)
    setup = levels(N) * SETUP_MESSAGES * m * net["latency"]
    halo = EXCHANGES * m * net["latency"] + EXCHANGES * ghosts * GHOST_BYTES / net["bandwidth"]
    return {"T": local + solve + setup + halo, "comm": solve - it * f["c_it"] * n + setup + halo, "it": it,
            "ghosts": ghosts}


def project(f, itfit, net, N_strong, n_weak, ranks):
    out = []
    t1s = step_time(f, itfit, N_strong, 1, net)["T"]
    t1w = step_time(f, itfit, n_weak, 1, net)["T"]
    for R in ranks:
        s = step_time(f, itfit, N_strong, R, net)
        w = step_time(f, itfit, n_weak * R, R, net)
        out.append({"R": R, "strong_T": s["T"], "strong_E": t1s / (R * s["T"]), "strong_comm": s["comm"] / s["T"],
                    "weak_T": w["T"], "weak_E": t1w / w["T"], "weak_it": w["it"], "weak_comm": w["comm"] / w["T"]})
    return out


def plot_iterations(paths, dims, png):
    plt = plotting.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, (path, dim) in enumerate(zip(paths, dims)):
        for j, (pc, label) in enumerate((("hypre", "BoomerAMG"), ("gamg", "GAMG"))):
            fit = fit_iterations(path, pc)
            n = [p[0] for p in fit["points"]]
            ax.plot(n, [p[1] for p in fit["points"]], "os"[j] + "-", color=f"C{2 * k + j}",
                    label=f"{dim}D {label}: it ~ N^{fit['p']:.3f}")
    ax.set_xscale("log")
    ax.set_xlabel("particles N")
    ax.set_ylabel("PPE iterations per step (CG, rtol 1e-8)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    r0 = rows(paths[0])[0]
    ax.set_title(f"PPE iterations against N (measured: first {r0['steps']} steps of the dam break, "
                 f"{r0['ranks']} rank)", fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"plot: {png}")


SCENARIOS = {"fast": (2e-6, 5e9, 5e-6), "slow": (2e-5, 1e9, 3e-5)}  # latency [s], bandwidth [B/s], allreduce [s]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strong", action="append", required=True, help="scripts/scaling CSV (1-rank rows needed)")
    ap.add_argument("--ppe", action="append", required=True, help="sweep CSV of PPE iterations, same order")
    ap.add_argument("--scenario", action="append", metavar="NAME:LATENCY:BANDWIDTH:ALLREDUCE",
                    help="network assumptions (default: fast:2e-6:5e9:5e-6 and slow:2e-5:1e9:3e-5)")
    ap.add_argument("--strong-n", type=float, action="append", help="particles of the strong projection, per case")
    ap.add_argument("--weak-n", type=float, default=5e4, help="particles per rank of the weak projection")
    ap.add_argument("--png", help="plot of the projected efficiencies")
    ap.add_argument("--ppe-png", help="plot of the measured PPE iterations against N, with the fits")
    a = ap.parse_args()
    scen = SCENARIOS if not a.scenario else {
        x.split(":")[0]: tuple(float(v) for v in x.split(":")[1:]) for x in a.scenario}
    ranks = [1, 64, 128, 256, 512, 1024]
    fits = []
    print("PROJECTION (model of scripts/scaling_model.py; network scenarios: "
          + "; ".join(f"{k}: latency {v[0]:g} s, bandwidth {v[1]:g} B/s, allreduce {v[2]:g} s x log2 R"
                      for k, v in scen.items()) + ")\n")
    for k, (sc, pp) in enumerate(zip(a.strong, a.ppe)):
        f = fit_case(sc)
        N = a.strong_n[k] if a.strong_n and k < len(a.strong_n) else (1e6 if f["dim"] == 2 else 1e7)
        print(f"{f['dim']}D, fitted to {os.path.basename(sc)} (1 rank, {f['N']} particles, {1e3 * f['t1']:.1f} ms/step, "
              f"load {f['load']}): " + ", ".join(f"c_{p} {1e9 * v:.0f} ns" for p, v in f["c"].items())
              + f", c_it {1e9 * f['c_it']:.0f} ns per particle per iteration; ghosts per rank G = {f['g']:.2f} "
              f"n^({f['dim'] - 1}/{f['dim']})")
        for pc in ("hypre", "gamg"):
            fit = fit_iterations(pp, pc)
            print(f"  it(N), {pc}: {fit['it0']:.2f} (N/{fit['N0']})^{fit['p']:.3f}  from "
                  + ", ".join(f"{n}: {i:.2f}" for n, i in fit["points"]))
        itfit = fit_iterations(pp, "hypre")
        fits.append((f, N, itfit))
        print(f"\n| ranks | network | strong N = {N:.0e}: ms/step | efficiency | comm share | weak {a.weak_n:.0e}/rank: "
              "ms/step | efficiency | PPE it | comm share |")
        print("|---|---|---|---|---|---|---|---|---|")
        for R in ranks:
            for name, (lat, bw, ar) in scen.items():
                p = project(f, itfit, {"latency": lat, "bandwidth": bw, "allreduce": ar}, N, a.weak_n, [R])[0]
                print(f"| {R} | {name if R > 1 else '(none)'} | {1e3 * p['strong_T']:.2f} | {100 * p['strong_E']:.0f}% | "
                      f"{100 * p['strong_comm']:.0f}% | {1e3 * p['weak_T']:.1f} | {100 * p['weak_E']:.0f}% | "
                      f"{p['weak_it']:.1f} | {100 * p['weak_comm']:.0f}% |")
                if R == 1:
                    break  # no network at 1 rank
        print()
    if a.ppe_png:
        plot_iterations(a.ppe, [f["dim"] for f, _, _ in fits], a.ppe_png)
    if a.png:
        plt = plotting.pyplot()
        import matplotlib.ticker
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        R = [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024]
        for k, (f, N, itfit) in enumerate(fits):
            for name, (lat, bw, ar), ls in zip(scen, scen.values(), ["-", "--", ":", "-."]):
                proj = project(f, itfit, {"latency": lat, "bandwidth": bw, "allreduce": ar}, N, a.weak_n, R)
                ax[0].plot(R, [100 * p["strong_E"] for p in proj], "o" + ls, color=f"C{k}", ms=4,
                           label=f"{f['dim']}D, N = {N:.0e}, {name} network")
                ax[1].plot(R, [100 * p["weak_E"] for p in proj], "s" + ls, color=f"C{k}", ms=4,
                           label=f"{f['dim']}D, {a.weak_n:.0e} per rank, {name} network")
        for x, t in zip(ax, ["strong", "weak"]):
            x.set_xscale("log", base=2)
            x.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
            x.set_xticks(R[::2])
            x.set_xlabel("MPI ranks")
            x.set_ylabel(f"projected {t} efficiency [%]")
            x.axvspan(64, 1024, color="0.93")
            x.set_ylim(0, 105)
            x.grid(alpha=0.3)
            x.legend(fontsize=7, loc="lower left")
        fig.suptitle("PROJECTION (not measured): model fitted to 1-4 rank runs on a shared 2-core machine, "
                     "assumed networks (scripts/scaling_model.py)", fontsize=9)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"plot: {a.png}")


if __name__ == "__main__":
    main()
