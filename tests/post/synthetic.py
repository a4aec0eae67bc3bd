"""Small run-directory files written for the tests of mrmps_post (docs/output.md layouts)."""
import json
import os
import tempfile
import unittest

import h5py
import numpy as np


class TempDirTest(unittest.TestCase):
    """A test with a fresh directory self.dir, removed afterwards."""

    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory()
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, *parts):
        return os.path.join(self.dir, *parts)


def write_h5(path, datasets, attrs):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with h5py.File(path, "w") as h:
        for name, value in datasets.items():
            h[name] = value
        for name, value in attrs.items():
            h.attrs[name] = value


def frame_datasets(n, shift=0.0, seed=0):
    """Datasets of a field file with n particles (rows in a shuffled id order)."""
    rng = np.random.default_rng(seed)
    ids = rng.permutation(n).astype(np.int64)
    pos = np.zeros((n, 3))
    pos[:, 0] = ids * 0.01 + shift
    pos[:, 1] = 0.5 * ids * 0.01
    kind = np.where(ids % 4 == 0, 1, 0).astype(np.int32)
    return {"position": pos, "velocity": np.ones((n, 3)) * shift, "pressure": ids * 10.0,
            "number_density": np.full(n, 7.0), "kind": kind, "size": np.full(n, 0.01), "id": ids,
            "free_surface": np.zeros(n, np.int32)}


def write_fields(outdir, times, n=8):
    """OUTDIR/fields/NNNNNN.h5 at the given times (step k*10), particles shifted by k."""
    for k, t in enumerate(times):
        write_h5(os.path.join(outdir, "fields", f"{k:06d}.h5"), frame_datasets(n, shift=float(k), seed=k),
                 {"time": float(t), "step": np.int64(10 * k)})


def write_series(outdir):
    """OUTDIR/series.h5 with probe P1, gauges G1 and G2, body B; returns the arrays written."""
    t = np.array([0.0, 0.1, 0.2, 0.3])
    data = {"P1": {"time": t, "pressure": np.array([0.0, 10.0, 30.0, 20.0])},
            "G1": {"time": t, "height": np.array([0.1, 0.11, 0.12, 0.13])},
            "G2": {"time": t[:2], "height": np.array([0.05, 0.06])},
            "B": {"time": t, "position": np.arange(12.0).reshape(4, 3), "velocity": -np.ones((4, 3)),
                  "force": np.zeros((4, 3))}}
    with h5py.File(os.path.join(outdir, "series.h5"), "w") as h:
        for kind, names in (("probes", ["P1"]), ("gauges", ["G1", "G2"]), ("bodies", ["B"])):
            for name in names:
                g = h.create_group(f"{kind}/{name}")
                for d, v in data[name].items():
                    g[d] = v
        h["probes/P1"].attrs["position"] = [0.5, 0.1, 0.0]
        h["probes/P1"].attrs["reference_pressure"] = [2864.52]
        h["probes/P1"].attrs["reference_height"] = [0.292]
        h["gauges/G1"].attrs["position"] = [0.2, 0.0, 0.0]
        h["gauges/G2"].attrs["position"] = [0.4, 0.0, 0.0]
        h["bodies/B"].attrs["mass"] = [2.5]
    return data


def phase(name, mn, avg, mx, share, ms):
    return {"name": name, "min_s": mn, "avg_s": avg, "max_s": mx, "share": share, "ms_per_step": ms}


def summary_record(**changes):
    """A run summary in the solver's summary.json schema."""
    s = {"format": "mrmps run summary", "version": 1, "mrmps_version": "0.1.0", "git_commit": "unknown",
         "case_file": "cases/dambreak_2d.yaml", "case_name": "dambreak_2d", "output_dir": "runs/x",
         "dimension": 2, "ranks": 2, "status": "finished",
         "particles": {"total": 13304, "fluid": 10658, "wall_layer": 878, "dummy": 1768}, "levels": [0.002],
         "restart": None, "steps": 60, "steps_run": 40, "start_time": 0.0, "simulated_time": 0.05,
         "wall_seconds": 3.2, "cpu_core_seconds": 6.4, "seconds_per_step": 0.05,
         "particle_steps_per_second_per_core": 4.2e5,
         "phases": {"neighbours": phase("Neighbour search", 0.3, 0.4, 0.5, 0.11, 10.0),
                    "halo": phase("Halo and migration", 0.1, 0.2, 0.3, 0.05, 5.0),
                    "operators": phase("Operators", 0.2, 0.2, 0.2, 0.05, 5.0),
                    "ppe_assembly": phase("PPE assembly", 0.4, 0.5, 0.6, 0.15, 12.5),
                    "ppe_solve": phase("PPE solve", 1.0, 1.2, 1.4, 0.4, 30.0),
                    "output": phase("Output", 0.1, 0.15, 0.2, 0.05, 3.75),
                    "other": phase("Other", 0.05, 0.1, 0.15, 0.03, 2.5)},
         "ppe": {"iterations_per_step": 6.9, "iterations": 414, "rows_last": 10000},
         "memory": {"peak_mb_max_per_rank": 80.1, "bytes_per_particle": 5000, "bytes_per_particle_above_startup": 1900},
         "balance": {"max_imbalance": 1.03, "rebalances": 0, "last_imbalance": 1.01},
         "halo": {"ghosts_sent": 1200, "ghosts_sent_max_per_rank": 600, "periodic_images": 0},
         "neighbours": {"per_particle": 40.1, "candidates_per_particle": 86.0},
         "collisions": {"corrected": 120, "kinetic_energy_change": -0.01, "solid_contacts_energy": -0.002},
         "wall_guard": 0, "field_files": 21}
    s.update(changes)
    return s


def write_summary(outdir, record):
    os.makedirs(outdir, exist_ok=True)
    with open(os.path.join(outdir, "summary.json"), "w") as f:
        json.dump(record, f)


# A solver log of a restarted run (the lines src/solver.cpp prints), with the run helpers' header.
LOG = """# command: mpirun -np 2 build/mrmps cases/dambreak_obstacle_2d/multi.yaml time.max_steps=100
# load: 1.50 1.20 0.90
# host: vm, 2 cores
output directory: runs/x
mrmps 0.1.0: case cases/dambreak_obstacle_2d/multi.yaml, 2D, 3576 particles on 2 rank(s), l0 0.002000/0.004000/0.008000 m, n0 7.2, end time 0.3 s
particles by kind: 2000 fluid, 576 wall layer, 1000 dummy
restart: from runs/x/checkpoints/000020.h5, step 20, t 0.01 s

Wall time per phase over 2 rank(s), 80 steps:
  phase                   min [s]    avg [s]    max [s]    share  avg ms/step
  Neighbour search          0.100      0.120      0.140    10.0%        1.500
  Halo and migration        0.010      0.020      0.030     2.0%        0.250
  Operators                 0.050      0.060      0.070     5.0%        0.750
  PPE assembly              0.200      0.210      0.220    17.0%        2.625
  PPE solve                 0.400      0.420      0.440    35.0%        5.250
  Output                    0.040      0.050      0.060     4.0%        0.625
  Other                     0.300      0.310      0.320    27.0%        3.875
  total                                1.190
CPU time: 2.5 core-seconds (user + system, all ranks, start-up included)
collisions: 12 fluid particle-steps corrected, kinetic energy -0.5 J/m, of it contacts with solids -0.1 J/m (scripts/energy gives the fluid's total)
neighbour search: 33.5 neighbours, 60.25 candidates visited per particle

steps 100, simulated 0.05000 s, wall 1.26 s
particle-steps per second per core: 1.135e+05
PPE iterations per step: 10.50
peak memory: 49.4 MB max per rank; 76654 B per particle (all ranks), 5923 B per particle above start-up
load balance: max imbalance 1.095 (max/mean work), 5 rebalance(s), 4.2 ms each
halo of the last step: 376 ghost particles sent (all ranks), 212 max per rank
restarted at step 20: 80 steps in this run (the times and rates above are over these)
output: runs/x (11 field files; open runs/x/fields.xmf in ParaView)
"""


# resolved.yaml as the solver writes it: list entries as maps keyed by their index.
RESOLVED = """# resolved parameters (case file + overrides + defaults)
bodies:
  0:
    centre: [0.5, 0.06, 0.4]
    density: 1000
    motion: vertical
    name: cylinder
    radius: 0.055
    shape: cylinder
dimension: 3
fluid:
  density: 998
  gravity: [0, 0, -9.8]
  viscosity: 1e-06
gauges:
  0:
    interval: 0
    name: H1
    position: [0.496, 0.5]
geometry:
  fluid:
    0:
      max: [1.2, 1, 0.55]
      min: [0, 0, 0]
    1:
      max: [3.0, 1, 0.1]
      min: [1.2, 0, 0]
  headroom: 1
  obstacles:
    0:
      max: [0.82, 0.7, 0.16]
      min: [0.66, 0.3, 0]
  periodic:
    0: y
  tank:
    layers: 3
    max: [3.24, 1, 1]
    min: [0, 0, -0.05]
kernel:
  re: 2.4
  re_lap: 3.1
particles:
  spacing: 0.04
probes:
  0:
    interval: 0
    name: P1
    position: [0.82, 0.471, 0.021]
  1:
    interval: 0
    name: P2
    position: [0.82, 0.471, 0.061]
resolution:
  zones:
    0:
      max: [1.04, 0.84, 0.32]
      min: [0.48, 0.16, 0]
      spacing: 0.01
    1:
      max: [2, 1, 0.4]
      min: [0, 0, 0]
      spacing: 0.02
series:
  interval: 0
  reference_height: 0.55
time:
  end: 2
"""
