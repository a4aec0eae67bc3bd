#!/usr/bin/python3
"""Checks of OUTDIR/series.h5 (probe, gauge and body time series).

  probes OUTDIR --expect NAME:DEPTH ... --from T --tol R
      time-averaged probe pressure over t >= T within R of rho g DEPTH; times start at 0
      and increase.
  gauges OUTDIR --expect NAME:DEPTH ... --tol D [--fields]
      every sample of each gauge within D [m] of the water depth DEPTH; times start at 0
      and increase. With --fields, also: at every field output, the level computed from the
      field file by mrmps_post.gauges (the post-processing definition) equals the
      gauge's row at that time to 1e-12 m (tank floor at z = 0, no obstacle under the line).
  failed OUTDIR --times T0 T1 ... | --interval DT
      the file opens and every probe holds exactly the rows at these times (a failed run); with
      --interval, the multiples of DT before the time of OUTDIR/crash.h5 (the steps completed).
  fall OUTDIR --body B --dt DT
      the body follows the discrete free fall of its integrator (semi-implicit Euler):
      v_{n+1} = v_n + dt g, z_{n+1} = z_n + dt v_{n+1}, i.e.
      z_n = z_0 + n dt v_0 + g dt^2 n (n + 1) / 2, to a relative 1e-12; the force is 0.
  buoyancy OUTDIR --body B --volume V --from T --tol R
      time-averaged vertical force over t >= T within R of rho |g| V.
  drift OUTDIR --body B --max D
      the body centre moves by less than D from its start.
"""
import argparse
import sys

import numpy as np

from mrmps_post import fields, series
from mrmps_post.gauges import gauge_level


def fail(msg):
    sys.exit("FAIL: " + msg)


def body(f, name):
    g = f.get("bodies", name)
    if g is None:
        fail("no body " + name)
    return g["time"], g["position"], g["velocity"], g["force"], g.scalar("mass")


def expected(f, kind, item, dataset):
    """(name, expected value, times, values) of one NAME:VALUE of --expect; fails unless the
    times start at 0 and increase."""
    name, value = item.split(":")
    g = f.group(kind, name)
    t = g["time"]
    if len(t) == 0 or t[0] != 0 or np.any(np.diff(t) <= 0):
        fail(name + ": times do not start at 0 and increase")
    return name, float(value), t, g[dataset]


def fields_match_gauges(outdir, f):
    files = fields.field_files(outdir)
    if not files:
        fail("no field files in " + outdir)
    n = 0
    for path in files:
        d = fields.read_frame(path, ("position", "kind", "size"))
        t, pos, kind, size = d["time"], d["position"].reshape(-1, 3), d["kind"], d["size"]
        dim = 3 if np.any(pos[:, 2] != 0) else 2
        for name in f.names("gauges"):
            g = f.gauge(name)
            times = g["time"]
            k = np.nonzero(np.abs(times - t) <= 1e-12 * max(1.0, t))[0]
            if len(k) == 0:
                continue
            level = gauge_level(pos, kind, size, g.point(), 0.0, dim)
            h_series = g["height"][k[0]]
            print("%s t %.6f: series %.12f m, from the field file %.12f m" % (name, t, h_series, level))
            if abs(level - h_series) > 1e-12:
                fail("gauge %s at t %g: series.h5 and the field file disagree" % (name, t))
            n += 1
    if n == 0:
        fail("no gauge row at a field output time")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["probes", "gauges", "failed", "fall", "buoyancy", "drift"])
    ap.add_argument("outdir")
    ap.add_argument("--expect", nargs="*", default=[])
    ap.add_argument("--times", nargs="*", type=float, default=[])
    ap.add_argument("--interval", type=float, default=0.0)
    ap.add_argument("--from", dest="t_from", type=float, default=0.0)
    ap.add_argument("--tol", type=float, default=0.02)
    ap.add_argument("--body", default="")
    ap.add_argument("--dt", type=float, default=0.0)
    ap.add_argument("--volume", type=float, default=0.0)
    ap.add_argument("--max", type=float, default=0.0)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--vertical", type=int, default=1, help="vertical axis (1 in 2D, 2 in 3D)")
    ap.add_argument("--fields", action="store_true")
    a = ap.parse_args()
    f = series.read_series(a.outdir)
    if a.what == "probes":
        ok = True
        for e in a.expect:
            name, depth, t, p = expected(f, "probes", e, "pressure")
            late = t >= a.t_from
            ref = a.rho * a.g * depth
            mean, std = p[late].mean(), p[late].std()
            err = mean / ref - 1
            good = abs(err) <= a.tol
            ok = ok and good
            print("%-8s %d samples; mean over t >= %g: %.2f Pa, rho g depth %.2f Pa, error %+.3f%% "
                  "(limit %.1f%%), std %.2f Pa (%.2f%%), range %.1f .. %.1f  %s" %
                  (name, late.sum(), a.t_from, mean, ref, 100 * err, 100 * a.tol, std, 100 * std / ref,
                   p[late].min(), p[late].max(), "ok" if good else "FAIL"))
        if not ok:
            fail("probe pressure off")
    elif a.what == "gauges":
        ok = True
        for e in a.expect:
            name, depth, t, h = expected(f, "gauges", e, "height")
            err = np.abs(h - depth).max()
            good = err <= a.tol
            ok = ok and good
            print("%-8s %d samples; height %.5f .. %.5f m, depth %.5f m, largest error %.5f m (limit %.5f)  %s" %
                  (name, len(t), h.min(), h.max(), depth, err, a.tol, "ok" if good else "FAIL"))
        if not ok:
            fail("gauge height off")
        if a.fields:
            fields_match_gauges(a.outdir, f)
    elif a.what == "failed":
        if a.interval > 0:
            t_fail = fields.read_frame(a.outdir + "/crash.h5", [])["time"]
            a.times = [k * a.interval for k in range(int(t_fail / a.interval + 1)) if k * a.interval < t_fail - 1e-12]
            print("crash.h5 at t = %.6f s: expected rows at %d multiples of %g s" % (t_fail, len(a.times), a.interval))
        if not f.names("probes"):
            fail("no probes in " + f.path)
        for name in f.names("probes"):
            g = f.probe(name)
            t = g["time"]
            if len(t) != len(a.times) or not np.allclose(t, a.times, rtol=0, atol=1e-12):
                fail("probe %s has times %s, expected %s" % (name, t.tolist(), a.times))
            if len(g["pressure"]) != len(t) or not np.all(np.isfinite(g["pressure"])):
                fail("probe %s: pressure rows missing or not finite" % name)
            print("%s: %d rows at %s" % (name, len(t), t.tolist()))
    elif a.what == "fall":
        t, x, v, F, _ = body(f, a.body)
        k = a.vertical
        n = np.rint(t / a.dt)
        if np.any(np.abs(n * a.dt - t) > 1e-9 * a.dt) or np.any(np.diff(n) != 1):
            fail("rows are not every step of dt %g" % a.dt)
        # The recurrence itself, in the solver's order of operations.
        z, w = x[0, k], v[0, k]
        zs, ws = [z], [w]
        for _ in range(len(t) - 1):
            w = w + a.dt * (-a.g + 0.0)
            z = z + a.dt * w
            zs.append(z)
            ws.append(w)
        zs, ws = np.array(zs), np.array(ws)
        closed = x[0, k] + n * a.dt * v[0, k] - a.g * a.dt ** 2 * n * (n + 1) / 2
        drop = x[0, k] - zs[-1]
        err_z = np.max(np.abs(x[:, k] - zs)) / drop
        err_v = np.max(np.abs(v[:, k] - ws)) / max(1e-30, np.max(np.abs(ws)))
        err_closed = np.max(np.abs(x[:, k] - closed)) / drop
        cont = x[0, k] + t * v[0, k] - a.g * t ** 2 / 2
        print("%d steps, drop %.6f m; relative error of z against the recurrence %.2e, closed form %.2e, "
              "of v %.2e; largest |F| %.3e N; z - (z0 + v0 t - g t^2/2) at the end %.3e m "
              "(first-order term -g dt t/2 = %.3e m)" %
              (len(t) - 1, drop, err_z, err_closed, err_v, np.abs(F).max(), x[-1, k] - cont[-1],
               -a.g * a.dt * t[-1] / 2))
        if max(err_z, err_closed, err_v) > 1e-12 or np.abs(F).max() != 0:
            fail("the body does not follow its discrete free fall")
    elif a.what == "buoyancy":
        t, x, v, F, M = body(f, a.body)
        late = t >= a.t_from
        fz = F[late, a.vertical]
        ref = a.rho * a.g * a.volume
        err = fz.mean() / ref - 1
        print("force over t >= %g (%d samples): mean %.3f N, rho g V %.3f N, error %+.2f%% (limit %.0f%%), "
              "std %.3f N, range %.2f .. %.2f; horizontal mean %.3f N" %
              (a.t_from, late.sum(), fz.mean(), ref, 100 * err, 100 * a.tol, fz.std(), fz.min(), fz.max(),
               F[late, 0].mean()))
        if abs(err) > a.tol:
            fail("force is not rho g V")
    elif a.what == "drift":
        t, x, v, F, M = body(f, a.body)
        d = np.abs(x[:, a.vertical] - x[0, a.vertical])
        print("largest displacement over %.3f s: %.5f m (limit %.5f m); final velocity %.4f m/s" %
              (t[-1], d.max(), a.max, v[-1, a.vertical]))
        if d.max() >= a.max:
            fail("the body drifted")
    print("PASS")


main()
