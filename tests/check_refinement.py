#!/usr/bin/python3
"""Adaptive resolution in a run (docs/numerics.md, "Adaptive resolution").

Asserts, for run OUTDIR:
- the fluid mass, rho sum L^D over the fluid particles, is the same in every field output to
  1e-12 (a split or a merge moves mass between sizes, never makes or loses it);
- ids are unique in every output;
- the run split and merged (summary.json: splits > 0 and merges > 0): particles crossed a
  region's boundary both ways;
- the momentum the splits and merges changed (summary.json) is round-off: below 1e-12 of
  M sqrt(g H), M the fluid mass, H --depth;
- new children's pressure in their first step: the mean |p - neighbours' weighted mean| at
  most --noise-ratio times the same mean over every interior fluid particle of those steps,
  and the largest below --max-deviation rho g H.
"""
import argparse
import json
import os
import sys

import numpy as np

from mrmps_post import fields

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--depth", type=float, required=True, help="water depth H: the pressure and speed scales")
ap.add_argument("--noise-ratio", type=float, default=10.0)
ap.add_argument("--max-deviation", type=float, default=1.0, help="a fraction of rho g H")
a = ap.parse_args()

files = fields.field_files(a.outdir)
if not files:
    sys.exit("FAIL: no output in " + a.outdir)
with open(os.path.join(a.outdir, "summary.json")) as f:
    s = json.load(f)
rho, g, dim = 1000.0, 9.81, s["dimension"]
ok = True
masses = []
for path in files:
    fr = fields.read_frame(path, ("kind", "size", "id"))
    fl = fr["kind"] == fields.FLUID
    masses.append(rho * np.sum(fr["size"][fl] ** dim))
    if len(np.unique(fr["id"])) != len(fr["id"]):
        print(f"FAIL: {os.path.basename(path)}: ids not unique"); ok = False
m0 = masses[0]
worst = max(abs(m - m0) / m0 for m in masses)
print(f"fluid mass {m0:.12g} {'kg' if dim == 3 else 'kg/m'} in {len(masses)} outputs: largest change {worst:.2e} "
      "(limit 1e-12)")
ok = ok and worst <= 1e-12
r = s.get("refinement")
if not r:
    sys.exit("FAIL: summary.json has no refinement block (no refinement regions?)")
print(f"splits {r['splits']}, merges {r['merges']}, splits waiting for room {r['postponed']} (particle-steps), "
      f"merge kinetic energy change {r['merge_energy_change']:.3g}")
if r["splits"] <= 0 or r["merges"] <= 0:
    print("FAIL: the run must split and merge"); ok = False
if r["merge_energy_change"] > 0:
    print("FAIL: merges gained kinetic energy"); ok = False
scale = m0 * np.sqrt(g * a.depth)
dp = np.linalg.norm(r["momentum_change"])
print(f"momentum changed by splits and merges: {dp:.2e} (limit {1e-12 * scale:.2e} = 1e-12 M sqrt(gH))")
ok = ok and dp <= 1e-12 * scale
d = r["new_pressure_deviation"]
pgh = rho * g * a.depth
print(f"new children in their first step: {d['children']}, mean |deviation| {d['mean_pa']:.1f} Pa against "
      f"{d['all_interior_mean_pa']:.1f} Pa over every interior particle (ratio "
      f"{d['mean_pa'] / max(d['all_interior_mean_pa'], 1e-300):.1f}, limit {a.noise_ratio:g}); largest "
      f"{d['max_pa']:.0f} Pa = {d['max_pa'] / pgh:.2f} rho g H (limit {a.max_deviation:g})")
if d["children"] <= 0:
    print("FAIL: no child measured"); ok = False
elif d["mean_pa"] > a.noise_ratio * d["all_interior_mean_pa"] or d["max_pa"] > a.max_deviation * pgh:
    print("FAIL: the children's first pressure"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
