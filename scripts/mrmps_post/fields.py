"""Field files of a run: OUTDIR/fields/NNNNNN.h5, OUTDIR/crash.h5 and checkpoints (docs/output.md).

A frame is one field file. `frames(outdir)` lists them in file order with their times;
`nearest(frames, t)` picks the frame nearest to a time, the one rule every script uses;
`read_frame(path)` reads datasets into a dict of numpy arrays plus its "time" and "step".
"""
import glob
import os
import re
from typing import NamedTuple

import h5py
import numpy as np

FRAME_NAME = re.compile(r"\d{6}\.h5")
DATASETS = ("position", "velocity", "pressure", "number_density", "kind", "size", "id", "free_surface")
FLUID, WALL, DUMMY, BODY, BODY_DUMMY = 0, 1, 2, 3, 4  # values of the `kind` dataset


class FrameInfo(NamedTuple):
    index: int   # position in the run's list of field files (0: the initial state)
    time: float  # root attribute `time` [s]
    step: int    # root attribute `step`
    path: str


def field_files(outdir):
    """Sorted paths of the complete field files OUTDIR/fields/NNNNNN.h5 (*.tmp ignored)."""
    names = glob.glob(os.path.join(outdir, "fields", "*.h5"))
    return sorted(f for f in names if FRAME_NAME.fullmatch(os.path.basename(f)))


def _time_step(attrs):
    return float(attrs.get("time", np.nan)), int(attrs.get("step", -1))


def frames(outdir):
    """Every field file of OUTDIR as a FrameInfo, in file order (times do not decrease)."""
    out = []
    for k, path in enumerate(field_files(outdir)):
        with h5py.File(path, "r") as h:
            t, step = _time_step(h.attrs)
        out.append(FrameInfo(k, t, step, path))
    return out


def nearest(frame_list, t):
    """The frame of `frame_list` whose time is nearest to t; of two equally near, the earlier
    one in the list (the lower file number). Raises ValueError on an empty list."""
    if not frame_list:
        raise ValueError("no field files")
    return min(frame_list, key=lambda f: abs(f.time - t))


def nearest_frame(outdir, t):
    """FrameInfo of OUTDIR's field file nearest to time t (rule of `nearest`); raises
    FileNotFoundError when the run has no field file."""
    found = frames(outdir)
    if not found:
        raise FileNotFoundError(f"no field files in {os.path.join(outdir, 'fields')}")
    return nearest(found, t)


def frames_between(outdir, t0, t1, slack=1e-9):
    """The frames with t0 - slack <= time <= t1 + slack."""
    return [f for f in frames(outdir) if t0 - slack <= f.time <= t1 + slack]


def read_frame(path, names=None):
    """Datasets `names` (default: every dataset) of one field, crash or checkpoint file, as a
    dict of numpy arrays, with "time" (nan when absent) and "step" (-1 when absent).
    Raises KeyError naming the datasets the file has when one is missing."""
    with h5py.File(path, "r") as h:
        wanted = list(h.keys()) if names is None else list(names)
        missing = [n for n in wanted if n not in h]
        if missing:
            raise KeyError(f"{path}: no dataset {', '.join(missing)} (has: {', '.join(h.keys())})")
        out = {n: h[n][()] for n in wanted}
        out["time"], out["step"] = _time_step(h.attrs)
    return out


def read_nearest(outdir, t, names=None):
    """read_frame of the field file nearest to time t (nearest_frame)."""
    return read_frame(nearest_frame(outdir, t).path, names)


def read_first(outdir, names=None):
    """read_frame of the first field file (the initial state of a fresh run)."""
    return read_frame(_only(outdir, 0), names)


def read_last(outdir, names=None):
    """read_frame of the last field file."""
    return read_frame(_only(outdir, -1), names)


def _only(outdir, k):
    files = field_files(outdir)
    if not files:
        raise FileNotFoundError(f"no field files in {os.path.join(outdir, 'fields')}")
    return files[k]


def crash_path(outdir):
    return os.path.join(outdir, "crash.h5")


def read_crash(outdir, names=None):
    """read_frame of OUTDIR/crash.h5 (the state at a failure), or None when there is none."""
    path = crash_path(outdir)
    return read_frame(path, names) if os.path.exists(path) else None


def dataset_rows(path):
    """({dataset: number of rows}, {attribute: value}) of an HDF5 file, reading every dataset
    completely (a file cut short fails here). Exceptions of h5py propagate."""
    with h5py.File(path, "r") as h:
        rows = {k: h[k][()].shape[0] if h[k].shape else 1 for k in h.keys()}
        attrs = dict(h.attrs)
    return rows, attrs


def by_id(frame, names):
    """The datasets `names` of a frame dict reordered by particle id (field rows are in rank order)."""
    order = np.argsort(frame["id"], kind="stable")
    return {n: frame[n][order] for n in names}
