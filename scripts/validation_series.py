"""Shared reading for the validation scripts (dambreak_3d.py, dambreak_obstacle_3d.py):
probe and gauge series of OUTDIR/series.h5, field frames, experimental CSV files, peaks, and
the water level of a gauge computed from a field file (the solver's definition, gauges.hpp)."""
import os

import h5py
import numpy as np

from plot_fields import field_files

G = 9.81
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_VALIDATION = os.path.join(ROOT, "..", "shared", "validation")


def probe(series, name):
    """(time, pressure) of /probes/<name>."""
    with h5py.File(series, "r") as h:
        g = h["probes"][name]
        return g["time"][:], g["pressure"][:]


def probe_position(series, name):
    """Position (3,) of probe <name> in series.h5; exits with the probes it has when there is none."""
    with h5py.File(series, "r") as h:
        if "probes" not in h or name not in h["probes"]:
            have = ", ".join(h["probes"].keys()) if "probes" in h else "none"
            raise SystemExit(f"{series}: no probe '{name}' (has: {have})")
        return np.asarray(h["probes"][name].attrs["position"], dtype=float)


def gauge(series, name):
    """(time, height) of /gauges/<name>, or None when series.h5 has no such gauge."""
    with h5py.File(series, "r") as h:
        if "gauges" not in h or name not in h["gauges"]:
            return None
        g = h["gauges"][name]
        return g["time"][:], g["height"][:]


def read_csv(path):
    """(column names, rows as a 2-D array) of a CSV file with a one-line header."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    return names, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def nearest_frame(outdir, t, names=("position", "kind", "size", "pressure")):
    """The field file nearest to time t, as a dict of its datasets and its time."""
    best = min(field_files(outdir), key=lambda f: abs(h5py.File(f, "r").attrs["time"] - t))
    with h5py.File(best, "r") as h:
        return {k: h[k][:] for k in names} | {"time": float(h.attrs["time"])}


def peak(t, p, t0=-np.inf, t1=np.inf):
    """(peak value, its time) of p over t0 <= t <= t1; (nan, nan) when the window is empty."""
    w = (t >= t0) & (t <= t1)
    if not w.any():
        return float("nan"), float("nan")
    i = np.nonzero(w)[0][int(np.argmax(p[w]))]
    return float(p[i]), float(t[i])


def running_mean(t, p, width):
    """Mean of p over the centred window of `width` seconds at every sample (uneven times)."""
    c = np.concatenate([[0.0], np.cumsum(p)])
    lo = np.searchsorted(t, t - width / 2, side="left")
    hi = np.searchsorted(t, t + width / 2, side="right")
    return (c[hi] - c[lo]) / np.maximum(hi - lo, 1)


def gauge_level(pos, kind, size, point, floor, dim=3):
    """Water level on the vertical line through `point` (horizontal components), as in
    src/gauges.cpp: fluid particles within their own size L of the line, in order of reach
    z - L; a particle with reach <= the current level lifts it to z + L/2; the first one with
    a larger reach ends the column. Returns the level (a z coordinate)."""
    v = dim - 1
    fluid = kind == 0
    d2 = np.zeros(len(kind))
    for d in range(v):
        d2 += (pos[:, d] - point[d]) ** 2
    col = fluid & (d2 < size ** 2)
    reach, top = pos[col, v] - size[col], pos[col, v] + 0.5 * size[col]
    h = floor
    for i in np.argsort(reach, kind="stable"):
        if reach[i] > h:
            break
        h = max(h, top[i])
    return h
