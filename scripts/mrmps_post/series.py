"""OUTDIR/series.h5: probe, gauge and body time series (docs/output.md, "Time series").

`read_series(outdir)` reads the whole file (it is small) into a Series: for each kind
("probes", "gauges", "bodies") the groups by name, each a Group of its datasets and attributes:

  probes/<name>  time, pressure;            attrs position (3), reference_pressure, reference_height
  gauges/<name>  time, height;              attrs position (3)
  bodies/<name>  time, position, velocity, force (n x 3);  attr mass
"""
import os
from dataclasses import dataclass, field

import h5py
import numpy as np

KINDS = ("probes", "gauges", "bodies")
SINGULAR = {"probes": "probe", "gauges": "gauge", "bodies": "body"}


@dataclass
class Group:
    kind: str   # "probes", "gauges" or "bodies"
    name: str
    data: dict  # dataset name -> numpy array, in the file's order
    attrs: dict = field(default_factory=dict)

    def __getitem__(self, dataset):
        return self.data[dataset]

    @property
    def time(self):
        return self.data["time"]

    def scalar(self, attr, default=float("nan")):
        """A one-number attribute (stored as an array of length 1) as a float."""
        if attr not in self.attrs:
            return default
        return float(np.asarray(self.attrs[attr]).ravel()[0])

    def point(self):
        """The `position` attribute (probes, gauges) as a float array of 3."""
        return np.asarray(self.attrs["position"], dtype=float)


@dataclass
class Series:
    path: str
    groups: dict  # kind -> {name: Group}

    def names(self, kind):
        return list(self.groups.get(kind, {}))

    def get(self, kind, name):
        """The group, or None when the file has no such one."""
        return self.groups.get(kind, {}).get(name)

    def group(self, kind, name):
        """The group; KeyError naming the groups of that kind the file has when it is missing."""
        g = self.get(kind, name)
        if g is None:
            have = ", ".join(self.names(kind)) or "none"
            raise KeyError(f"{self.path}: no {SINGULAR[kind]} '{name}' (has: {have})")
        return g

    def probe(self, name):
        return self.group("probes", name)

    def gauge(self, name):
        return self.group("gauges", name)

    def body(self, name):
        return self.group("bodies", name)

    def all_groups(self):
        """Every group, kind by kind in the order of KINDS."""
        return [g for kind in KINDS for g in self.groups.get(kind, {}).values()]


def series_path(outdir):
    return os.path.join(outdir, "series.h5")


def has_series(outdir):
    return os.path.isfile(series_path(outdir))


def _read_group(kind, name, g):
    return Group(kind, name, {d: g[d][()] for d in g}, dict(g.attrs))


def read_series(outdir):
    """Series of OUTDIR/series.h5 (FileNotFoundError when the run has none)."""
    path = series_path(outdir)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path} does not exist")
    with h5py.File(path, "r") as h:
        groups = {kind: {name: _read_group(kind, name, g) for name, g in h[kind].items()}
                  for kind in KINDS if kind in h}
    return Series(path, groups)
