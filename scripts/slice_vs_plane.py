#!/usr/bin/python3
"""The MARIN dam break as a 2D plane against periodic 3D slices of it at the same spacing.

usage: slice_vs_plane.py PLANE SLICE [SLICE ...] [--labels A,B,...] [--out-prefix PATH]

A periodic slice of a flow that is two-dimensional in the mean must give the plane's answer.
For each SLICE against PLANE (run directories of scripts/validate_slice_vs_plane):
- the front (the furthest fluid particle along the floor, within 3 spacings of it): its
  arrival at the far wall, and its largest difference from the plane's before that, in % of
  the plane's travel from the column;
- the mechanical energy per metre of span (kinetic + potential of the fluid; a slice's divided
  by its width), as E(t) / E(0), at the plane's first impact on the far wall;
- the 10 ms running-mean peaks at P1 and P2 (P / rho g H), whole run, and the 50 ms ones; and the
  noise of each signal: the RMS of its 10 ms mean about its 100 ms mean while the probe is wet.
  MPS pressure oscillates on a few tens of ms, more in 2D (fewer neighbours), so the 10 ms peak
  of a noisier signal is higher for the same load; the 50 ms peak shows the load.
Targets: front and 10 ms peaks within 5%, energy within 2 points of E(0). Prints a markdown table
(also <prefix>.md) and plots front, energy and both probes (<prefix>.png; default prefix
PLANE/slice_vs_plane).
"""
import argparse
import os
import sys

import numpy as np

from mrmps_post import case, fields, plotting, series
from mrmps_post.signals import running_mean

SMOOTH = 0.010   # s: running mean of the probe pressures
LOAD = 0.050     # s: the longer mean that shows the load under the oscillations
NOISE_REF = 0.100  # s: the mean the noise is measured about
FRONT_TOL = 5.0  # % of the travel
PEAK_TOL = 5.0   # %
ENERGY_TOL = 2.0  # points of E(0)


def run_history(outdir):
    """Per field output: time, front x, mechanical energy per metre of span."""
    c = case.read_case(outdir)
    dim, L, rho = c.dimension, min(c.levels), c.density
    g = np.linalg.norm(c.gravity)
    v = dim - 1
    width = c.tank.max[1] - c.tank.min[1] if dim == 3 else 1.0
    floor = c.tank.min[v]
    t, front, energy = [], [], []
    for f in fields.frames(outdir):
        d = fields.read_frame(f.path, ["position", "velocity", "kind", "size"])
        fl = d["kind"] == fields.FLUID
        x, u, s = d["position"][fl], d["velocity"][fl], d["size"][fl]
        m = rho * s ** dim
        low = x[:, v] < floor + 3 * L
        t.append(f.time)
        front.append(x[low, 0].max() if low.any() else np.nan)
        energy.append(np.sum(0.5 * m * np.sum(u * u, axis=1) + m * g * (x[:, v] - floor)) / width)
    return {"t": np.array(t), "front": np.array(front), "energy": np.array(energy), "case": c, "L": L}


def probe_peaks(outdir, H, rho, g):
    s = series.read_series(outdir)
    out = {}
    for name in ("P1", "P2"):
        p = s.probe(name)
        t, scale = p["time"], rho * g * H
        mean = running_mean(t, p["pressure"], SMOOTH) / scale
        load = running_mean(t, p["pressure"], LOAD) / scale
        ref = running_mean(t, p["pressure"], NOISE_REF) / scale
        wet = ref > 0.02
        noise = float(np.sqrt(np.mean((mean[wet] - ref[wet]) ** 2))) if wet.any() else float("nan")
        out[name] = (t, mean, float(mean.max()), float(load.max()), noise)
    return out


def impact_time(h, wall):
    """First output time at which the front is within 2 spacings of the far wall."""
    reached = h["front"] >= wall - 2 * h["L"]
    return float(h["t"][np.argmax(reached)]) if reached.any() else float("nan")


def compare(plane, slice_, wall, x0):
    t_imp = impact_time(plane, wall)
    before = plane["t"] < t_imp - 1e-9
    travel = plane["front"][before] - x0
    sl = np.interp(plane["t"][before], slice_["t"], slice_["front"])
    ok = travel > 0.1 * (wall - x0)  # the front has left the column
    front = 100 * np.max(np.abs(sl[ok] - plane["front"][before][ok]) / travel[ok]) if ok.any() else float("nan")
    e_p = np.interp(t_imp, plane["t"], plane["energy"]) / plane["energy"][0]
    e_s = np.interp(t_imp, slice_["t"], slice_["energy"]) / slice_["energy"][0]
    return {"t_impact": t_imp, "t_impact_slice": impact_time(slice_, wall), "front": front,
            "energy_plane": e_p, "energy_slice": e_s}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("plane")
    ap.add_argument("slices", nargs="+")
    ap.add_argument("--labels", default="")
    ap.add_argument("--out-prefix", default="")
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [os.path.basename(s.rstrip("/")) for s in a.slices]
    if len(labels) != len(a.slices):
        sys.exit("slice_vs_plane.py: --labels needs one label per SLICE")
    plane = run_history(a.plane)
    c = plane["case"]
    H = c.fluid[0].max[c.dimension - 1] - c.tank.min[c.dimension - 1]
    rho, g = c.density, float(np.linalg.norm(c.gravity))
    wall, x0 = c.tank.max[0], c.fluid[0].max[0]
    pp = probe_peaks(a.plane, H, rho, g)
    def probes(sp, ref=None):
        cells = []
        for n in ("P1", "P2"):
            d10 = "" if ref is None else f" ({100 * (sp[n][2] - ref[n][2]) / ref[n][2]:+.1f}%)"
            d50 = "" if ref is None else f" ({100 * (sp[n][3] - ref[n][3]) / ref[n][3]:+.1f}%)"
            cells.append(f"{sp[n][2]:.3f}{d10} | {sp[n][3]:.3f}{d50} | {sp[n][4]:.3f}")
        return " | ".join(cells)

    rows = ["| run | far wall reached (s) | front, largest difference (% of travel) | E/E(0) at the plane's impact "
            "| P1 10 ms peak | P1 50 ms peak | P1 noise | P2 10 ms peak | P2 50 ms peak | P2 noise "
            "| within the targets |", "|" + "---|" * 11,
            f"| plane (2D) | {impact_time(plane, wall):.3f} | – | {compare(plane, plane, wall, x0)['energy_plane']:.4f} "
            f"| {probes(pp)} | – |"]
    histories = []
    for label, d in zip(labels, a.slices):
        h = run_history(d)
        sp = probe_peaks(d, H, rho, g)
        r = compare(plane, h, wall, x0)
        dp = {n: 100 * (sp[n][2] - pp[n][2]) / pp[n][2] for n in ("P1", "P2")}
        de = 100 * (r["energy_slice"] - r["energy_plane"])
        ok = r["front"] <= FRONT_TOL and abs(de) <= ENERGY_TOL and all(abs(x) <= PEAK_TOL for x in dp.values())
        rows.append(f"| {label} | {r['t_impact_slice']:.3f} | {r['front']:.1f} | {r['energy_slice']:.4f} "
                    f"({de:+.1f} points) | {probes(sp, pp)} | {'yes' if ok else 'no'} |")
        histories.append((label, h, sp))
    text = "\n".join(rows)
    print(text)
    prefix = a.out_prefix or os.path.join(a.plane, "slice_vs_plane")
    with open(prefix + ".md", "w") as f:
        f.write(text + "\n")
    plt = plotting.pyplot()
    fig, ax = plt.subplots(2, 2, figsize=(11, 7))
    for label, h, sp in [("plane (2D)", plane, pp)] + histories:
        ax[0, 0].plot(h["t"], h["front"], label=label)
        ax[0, 1].plot(h["t"], h["energy"] / h["energy"][0], label=label)
        for k, n in enumerate(("P1", "P2")):
            ax[1, k].plot(sp[n][0], sp[n][1], label=label, lw=1)
    ax[0, 0].set(xlabel="t (s)", ylabel="front x (m)")
    ax[0, 1].set(xlabel="t (s)", ylabel="E / E(0)")
    for k, n in enumerate(("P1", "P2")):
        ax[1, k].set(xlabel="t (s)", ylabel=f"{n}: P / rho g H (10 ms mean)")
    ax[0, 0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)
    print(f"wrote {prefix}.md and {prefix}.png")


if __name__ == "__main__":
    main()
