#!/usr/bin/python3
"""Hydrostatic check: after the run, fluid pressure against rho g (H - y).

Asserts: bottom pressure (fluid particles of the lowest row) within 2% of rho g (H - y);
largest fluid speed below 1% of sqrt(g H). Prints the least-squares slope of p(y) too.
With --interface Y (multi-resolution tanks): no fluid particle ends more than one coarse
spacing on the other side of the height Y that separated the sizes at t = 0.
With --jump X (a refinement region's vertical face at x = X): the mean of p - rho g (H - y)
over the fluid within one coarse spacing on either side of the face (below the top three
coarse rows) differs by at most --jump-tol rho g H between the sides.
"""
import argparse
import sys

import numpy as np

from mrmps_post import fields

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--depth", type=float, required=True, help="water depth H above the floor at 0")
ap.add_argument("--time", type=float, required=True, help="the last output must reach this time")
ap.add_argument("--rho", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--pressure-tol", type=float, default=0.02)
ap.add_argument("--speed-tol", type=float, default=0.01)
ap.add_argument("--interface", type=float, help="height of the resolution interface at t = 0")
ap.add_argument("--jump", type=float, action="append", default=[], help="x of a vertical region face")
ap.add_argument("--jump-tol", type=float, default=0.02, help="largest pressure jump, a fraction of rho g H")
a = ap.parse_args()

if not fields.field_files(a.outdir):
    sys.exit("FAIL: no output in " + a.outdir)
last = fields.read_last(a.outdir, ("position", "velocity", "pressure", "kind", "size", "id"))
t, x, v, p, kind, size, ids = (last[k] for k in ("time", "position", "velocity", "pressure", "kind", "size", "id"))
fluid = kind == fields.FLUID
vert = 2 if np.ptp(x[:, 2]) > 0 else 1
y = x[fluid, vert]
pf = p[fluid]
l0 = float(np.median(size[fluid]))
H, rho, g = a.depth, a.rho, a.g
bottom = y < y.min() + 0.5 * size[fluid][np.argmin(y)]  # the lowest row
p_bottom = pf[bottom].mean()
p_expect = rho * g * (H - y[bottom].mean())
err_bottom = (p_bottom - p_expect) / p_expect
speed = np.linalg.norm(v[fluid], axis=1).max()
limit = a.speed_tol * np.sqrt(g * H)
slope = np.polyfit(y[y < H - 3 * l0], pf[y < H - 3 * l0], 1)[0]
print(f"t = {t:.4f} s, {fluid.sum()} fluid particles")
print(f"bottom pressure {p_bottom:.1f} Pa, expected {p_expect:.1f} Pa: error {100 * err_bottom:+.2f}% "
      f"(tolerance {100 * a.pressure_tol:.0f}%)")
print(f"pressure slope {-slope:.1f} Pa/m = {-slope / (rho * g):.4f} rho g")
print(f"largest speed {speed:.4g} m/s, limit {limit:.4g} m/s ({100 * a.speed_tol:.0f}% of sqrt(gH))")
ok = True
if a.interface is not None:
    f0 = fields.by_id(fields.read_first(a.outdir, ("id", "position", "kind")), ("position", "kind"))
    below0 = (f0["position"][:, vert] < a.interface)[f0["kind"] == fields.FLUID]
    o = np.argsort(ids[fluid])
    yf, sf = y[o], size[fluid][o]
    coarse = size[fluid].max()
    across = np.where(below0, yf - a.interface, a.interface - yf)  # > 0: on the other side
    worst = across.max() / coarse
    print(f"interface y = {a.interface}: deepest crossing {worst:+.2f} coarse spacings "
          f"(sizes {sorted(set(np.round(size[fluid], 9)))}; limit 1)")
    if worst > 1:
        print("FAIL: particles drifted across the resolution interface"); ok = False
coarse = size[fluid].max()
for X in a.jump:
    xf = x[fluid, 0]
    deep = y < H - 3 * coarse
    residual = pf - rho * g * (H - y)
    left = deep & (xf >= X - coarse) & (xf < X)
    right = deep & (xf >= X) & (xf < X + coarse)
    if not left.any() or not right.any():
        print(f"FAIL: no fluid beside x = {X}"); ok = False
        continue
    jump = (residual[right].mean() - residual[left].mean()) / (rho * g * H)
    print(f"face x = {X}: mean p - rho g (H - y) {residual[left].mean():+.1f} Pa on the left "
          f"({left.sum()} particles, sizes {sorted(set(np.round(size[fluid][left], 9)))}), "
          f"{residual[right].mean():+.1f} Pa on the right ({right.sum()}, sizes "
          f"{sorted(set(np.round(size[fluid][right], 9)))}): jump {100 * jump:+.2f}% of rho g H "
          f"(limit {100 * a.jump_tol:.0f}%)")
    if abs(jump) > a.jump_tol:
        print("FAIL: pressure jump at the region face"); ok = False
if t < a.time - 1e-9:
    print(f"FAIL: the run reached only t = {t}"); ok = False
if abs(err_bottom) > a.pressure_tol:
    print("FAIL: bottom pressure"); ok = False
if speed > limit:
    print("FAIL: particles are not calm"); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
