"""Parameters and geometry of a run from OUTDIR/resolved.yaml (every parameter with its value).

resolved.yaml writes list entries as maps keyed by their index (0, 1, ...); `read_resolved`
turns those back into lists. `read_case(outdir)` gives a Case with the geometry as numpy
arrays of `dimension` components (x, y[, z]; the last axis is vertical, against gravity):

  case.tank (Box, .layers), case.fluid / case.obstacles ([Box]), case.zones ([Zone]),
  case.spacing, case.levels (particle sizes, finest first), case.density, case.gravity, case.g,
  case.probes / case.gauges ({name: position}), case.bodies ([dict]), case.periodic (axes),
  case.reference_height, case.end_time; case.params is the whole nested dict.
"""
import os
from dataclasses import dataclass

import numpy as np
import yaml

FILE = "resolved.yaml"
AXES = "xyz"


@dataclass
class Box:
    min: np.ndarray
    max: np.ndarray

    @property
    def size(self):
        return self.max - self.min

    @property
    def centre(self):
        return 0.5 * (self.min + self.max)


@dataclass
class Zone:
    box: Box
    spacing: float


def _as_list(node):
    """A map keyed 0..n-1 (ints or digit strings) as a list; anything else unchanged."""
    if isinstance(node, dict) and node and sorted(str(k) for k in node) == sorted(str(i) for i in range(len(node))) \
            and all(str(k).isdigit() for k in node):
        return [node[k] for k in sorted(node, key=lambda k: int(k))]
    return node


def _lists(node):
    node = _as_list(node)
    if isinstance(node, dict):
        return {k: _lists(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_lists(v) for v in node]
    return node


def resolved_path(outdir):
    return os.path.join(outdir, FILE)


def read_resolved(outdir):
    """The nested dict of OUTDIR/resolved.yaml with indexed maps as lists."""
    path = resolved_path(outdir)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path} does not exist (not an mrmps run directory?)")
    with open(path) as f:
        return _lists(yaml.safe_load(f) or {})


def _vec(v):
    return np.asarray(v, dtype=float)


def _box(d):
    return Box(_vec(d["min"]), _vec(d["max"]))


class Case:
    """The parameters of one run (see the module docstring)."""

    def __init__(self, params):
        self.params = params
        geo = params.get("geometry", {})
        fluid = params.get("fluid", {})
        self.dimension = int(params["dimension"])
        self.vertical = self.dimension - 1
        self.tank = _box(geo["tank"])
        self.tank_layers = int(geo["tank"].get("layers", 0))
        self.fluid = [_box(b) for b in geo.get("fluid") or []]
        self.obstacles = [_box(b) for b in geo.get("obstacles") or []]
        self.periodic = tuple(AXES.index(a) for a in geo.get("periodic") or [])
        self.spacing = float(params["particles"]["spacing"])
        self.zones = [Zone(_box(z), float(z["spacing"])) for z in (params.get("resolution") or {}).get("zones") or []]
        self.levels = sorted({self.spacing} | {z.spacing for z in self.zones})
        self.density = float(fluid.get("density", np.nan))
        self.gravity = _vec(fluid.get("gravity", [0.0] * self.dimension))
        self.g = float(np.linalg.norm(self.gravity))
        self.probes = {p["name"]: _vec(p["position"]) for p in params.get("probes") or []}
        self.gauges = {p["name"]: _vec(p["position"]) for p in params.get("gauges") or []}
        self.bodies = list(params.get("bodies") or [])
        self.reference_height = float((params.get("series") or {}).get("reference_height", np.nan))
        self.end_time = float((params.get("time") or {}).get("end", np.nan))

    def body(self, name):
        """The body entry `name`; KeyError naming the bodies of the case when it has none."""
        for b in self.bodies:
            if b.get("name") == name:
                return b
        raise KeyError(f"no body '{name}' in the case (has: {', '.join(b.get('name', '?') for b in self.bodies) or 'none'})")

    def fluid_top(self):
        """Highest vertical coordinate of the initial fluid boxes."""
        return max(float(b.max[self.vertical]) for b in self.fluid)

    def fluid_height(self):
        """Height of the initial water above the tank floor."""
        return self.fluid_top() - float(self.tank.min[self.vertical])

    def column(self, k=0):
        """Fluid box k (the water column of a dam break)."""
        return self.fluid[k]


def read_case(outdir):
    """Case of OUTDIR/resolved.yaml."""
    return Case(read_resolved(outdir))


def read_case_or_exit(outdir, prog, instead=""):
    """read_case for a command-line program: exits with its name and the message (and what to
    give instead, e.g. an option) when OUTDIR has no resolved.yaml."""
    try:
        return read_case(outdir)
    except FileNotFoundError as e:
        raise SystemExit(f"{prog}: {e}" + (f"; give {instead}" if instead else ""))
