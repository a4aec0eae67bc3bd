#!/usr/bin/python3
"""The validation page as a product of the code: `scripts/validate --report DIR`.

usage: validation_report.py --report DIR [--np N] [--validation DATA] [--skip-long] [--cases A,B]
                            [--analyse-only]

Reruns the validation cases that fit in about an hour on 2 cores, in DIR/runs/:
- the checks of the test suite's `validation` label (hydrostatic tanks, probes, gauges,
  bodies, momentum, the 2D dam break's front, energy and outline; about 7 min). Their
  commands are ctest's own (`ctest --show-only=json-v1 -L validation`), with the build's
  test_runs/ directory moved to DIR/runs/ctest/; each check's output is in
  DIR/runs/ctest/NAME.out, and the numbers of the tables are parsed from it;
- unless --skip-long, the longer scripts: the 2D dam break's outline at four times
  (cases/dambreak_2d.yaml to 0.4 s), scripts/validate_obstacle_2d (Uni-Fine, Uni-Coarse,
  Multi), scripts/validate_water_entry, validate_dambreak_3d and
  validate_dambreak_obstacle_3d on the coarse case of each; their numbers come from the
  analysis scripts' tables (.md) and records (.json).
Then writes DIR/figures/ (the page's figures, under the names of docs/figures/),
DIR/tables/NAME.md (one table per result), DIR/validation.md (docs/validation.md with every
marked table and the Summary rows that were rerun replaced: mrmps_post.docpage says how they
are marked), DIR/other/ (figures and tables of runs the page has no place for) and
DIR/report.md, the list printed at the end: each case's result against its target, wall time,
and what was written; what was not rerun.

--np N: ranks of the longer runs (default: those of the page's numbers, 1 for the outline,
obstacle and water-entry cases, 2 for the 3D dam break). The test suite's runs keep their own.
Fields are bitwise reproducible on the same rank count only: with another N the numbers differ
at round-off, and more where the flow is sensitive; the report says so. The cost of Multi in the
2D obstacle case is a ratio of 1-rank CPU times and goes into the Summary from a 1-rank run only.
--cases A,B: only these (ctest, shape, obstacle_2d, water_entry, dambreak_3d, obstacle_3d).
--analyse-only: no solver runs; the checks and analyses of the runs an earlier report left in
DIR/runs, and the page again (after an edit of docs/validation.md's prose, say).
The four-run ensemble of cases/dambreak_3d/multi.yaml, multi_front.yaml and the paper-
resolution water entry take 0.4 to several hours each and are not rerun.
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

from mrmps_post import docpage, summary as run_summary, validation
from mrmps_post.paths import PROJECT_ROOT

ROOT = PROJECT_ROOT
PAGE = os.path.join(ROOT, "docs", "validation.md")
SUMMARY = "validation"  # the page's summary block
M = "\u2212"  # the page's minus sign


# ---------------------------------------------------------------- formatting

def pct(x, digits=2, sign=True):
    """A fraction as the page writes it: -0.0018 -> '−0.18%'."""
    return docpage.page_minus(f"{100 * x:{'+' if sign else ''}.{digits}f}%")


def sci(x):
    """'2.0e-4' (the page's short exponent); '0' for exactly 0."""
    if x == 0:
        return "0"
    m, e = f"{x:.1e}".split("e")
    return f"{m}e{int(e)}"


def speed(v):
    return f"{v:.4f}" if v >= 1e-3 else sci(v)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return docpage.page_minus("\n".join(out))


# ---------------------------------------------------------------- running

class Runner:
    def __init__(self, out, np_long, vdir, analyse_only=False):
        self.out, self.np_long, self.vdir, self.analyse_only = out, np_long, vdir, analyse_only
        self.runs = os.path.join(out, "runs")
        self.build = os.path.realpath(os.environ.get("MRMPS_BUILD", os.path.join(ROOT, "build")))
        for d in ("runs", "figures", "tables", "other"):
            os.makedirs(os.path.join(out, d), exist_ok=True)

    def sh(self, cmd, log, cwd=ROOT, env=None):
        """Run cmd with its output in log; (exit code, seconds)."""
        t = time.time()
        with open(log, "w") as f:
            rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=cwd, env=env)
        return rc, time.time() - t

    def fresh(self, path):
        """Remove what an earlier report left at path (a run directory and its logs)."""
        if self.analyse_only:
            return path
        if os.path.isdir(path):
            shutil.rmtree(path)
        for f in glob.glob(path + ".*log"):
            os.remove(f)
        return path

    def validate(self, cmd, log, outs):
        """A validation script (or solver run) whose run directories are outs; with --analyse-only
        its analysis alone (validate_* --analyse-only; nothing for a bare run), when every run
        finished. (exit code, seconds)."""
        if not self.analyse_only:
            return self.sh(cmd, log)
        for o in outs:
            try:
                with open(os.path.join(o, "status")) as f:
                    if f.read().strip() != "finished":
                        return 3, 0.0
            except OSError:
                return 2, 0.0
        if not os.path.basename(cmd[0]).startswith("validate_"):
            return 0, 0.0
        return self.sh(cmd + ["--analyse-only"], log + ".analyse")

    def failure(self, out, rc):
        """What a failed validation script says: the solver's error line and its step and time."""
        said = []
        for log in [out + ".log", out + ".validate.log"] + sorted(glob.glob(os.path.join(out, "*.log"))):
            if os.path.exists(log):
                with open(log, errors="replace") as f:
                    text = f.read()
                said += re.findall(r"^error: .*$", text, re.M)[:1]
                said += re.findall(r"^steps \d+, simulated [0-9.]+ s.*$", text, re.M)[-1:]
        return f"the run failed (exit {rc}): " + ("; ".join(said[:2]) or f"see {out}.validate.log")

    def np_for(self, documented):
        return self.np_long if self.np_long else documented


def ctest_tests(build):
    """Tests of the `validation` label with their fixtures, as ctest would run them."""
    out = subprocess.run(["ctest", "--test-dir", build, "-L", "validation", "--show-only=json-v1"],
                         check=True, capture_output=True, text=True).stdout
    tests = []
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        tests.append({"name": t["name"], "command": t["command"], "props": props})
    return tests


def run_ctest(r):
    """Every test of the label in ctest's order, with test_runs/ moved to DIR/runs/ctest.
    {name: {"ok", "seconds", "out" (text), "rc"}}."""
    here = os.path.join(r.runs, "ctest")
    os.makedirs(here, exist_ok=True)
    old = os.path.join(r.build, "test_runs")
    res = {}
    tests = ctest_tests(r.build)
    for k, t in enumerate(tests):
        p = t["props"]
        need = p.get("FIXTURES_REQUIRED", [])
        failed = [n for n in need if n in res and not res[n]["ok"]]
        log = os.path.join(here, t["name"] + ".out")
        if failed:
            res[t["name"]] = {"ok": False, "seconds": 0.0, "rc": None, "out": f"not run: {', '.join(failed)} failed"}
            continue
        if p.get("FIXTURES_SETUP"):
            r.fresh(os.path.join(here, t["name"]))
            if r.analyse_only:  # the run of an earlier report: its status file
                try:
                    with open(os.path.join(here, t["name"], "status")) as f:
                        ok = f.read().strip() == "finished"
                except OSError:
                    ok = False
                res[t["name"]] = {"ok": ok, "seconds": 0.0, "rc": 0 if ok else 1,
                                  "out": "(the run of an earlier report)" if ok else "no finished run of an earlier report"}
                continue
        cmd = [a.replace(old, here) for a in t["command"]]
        for i in range(1, len(cmd)):  # the experimental data of --validation DATA
            if cmd[i - 1] == "--validation":
                cmd[i] = r.vdir
        env = dict(os.environ)
        for e in p.get("ENVIRONMENT", []):
            key, _, value = e.partition("=")
            env[key] = value
        rc, sec = r.sh(cmd, log, cwd=p.get("WORKING_DIRECTORY", ROOT), env=env)
        with open(log, errors="replace") as f:
            text = f.read()
        ok = rc == 0
        if "PASS_REGULAR_EXPRESSION" in p:
            ok = any(re.search(x, text) for x in p["PASS_REGULAR_EXPRESSION"])
        if p.get("WILL_FAIL"):
            ok = not ok
        res[t["name"]] = {"ok": ok, "seconds": sec, "rc": rc, "out": text}
        print(f"  [{k + 1}/{len(tests)}] {t['name']}: {'pass' if ok else 'FAIL'} ({sec:.0f} s)", flush=True)
    return res


def find(pattern, text, what, conv=float):
    """The groups of the first match of pattern in a check's output (ValueError naming it)."""
    m = re.search(pattern, text, re.M)
    if not m:
        raise ValueError(f"{what}: '{pattern}' not in its output (has the check's output changed?)")
    g = m.groups()
    return conv(g[0]) if len(g) == 1 else tuple(conv(x) for x in g)


# ---------------------------------------------------------------- the cases

class Case:
    """One validation case of the report: runs, its results, tables, figures and summary rows."""
    name = ""
    key = ""
    long = False
    target = ""

    def __init__(self):
        self.ok = None        # True / False / None (no target)
        self.result = ""      # one line against the target
        self.seconds = 0.0
        self.tables = {}      # page table name -> markdown
        self.extra_tables = {}  # written to DIR/tables, no place on the page
        self.figures = []     # file names in DIR/figures
        self.other = []       # files in DIR/other
        self.rows = {}        # summary row key -> {"today": ..., "status": ...}
        self.error = ""
        self.ranks = None     # (ranks used, ranks of the page's numbers) of a long case
        self.notes = []       # findings for the report


CHECK_TARGETS = {  # the checks' tolerances (tests/CMakeLists.txt), for the report's list
    "hydrostatic": "bottom pressure 2%, fastest particle 1% of √(gH)",
    "hydrostatic_multires": "bottom pressure 2%, fastest particle 1% of √(gH), crossing 1 coarse spacing",
    "check_probes_2d": "mean within 2% of ρg × depth",
    "check_gauges_3d": "every sample within l0/2 = 5 mm",
    "check_body_fall_2d": "1e-12 relative",
    "check_body_fixed_2d": "3% of ρgV",
    "check_body_neutral_2d": "0.5 l0 = 2.5 mm",
    "momentum": "1e-12 M g",
    "check_dambreak_2d_front": "5% against Koshizuka & Oka (1996)",
    "check_dambreak_2d_energy": "0.5% up to 0.1 s",
    "check_dambreak_2d_shape": "mean distance 5% of H at 0.1 and 0.2 s",
    "periodic": "lines straight to 1e-6 spacings",
}


def check_target(name):
    for key in (name, "hydrostatic_multires" if "multires" in name else "", "hydrostatic" if "hydrostatic" in name else "",
                "momentum" if "momentum" in name else "", "periodic" if "periodic" in name else ""):
        if key in CHECK_TARGETS:
            return CHECK_TARGETS[key]
    return "its own"


class CtestCase(Case):
    key = "ctest"
    name = "test suite, label validation"
    target = "each check's own"

    def run(self, r):
        t = time.time()
        res = run_ctest(r)
        self.seconds = time.time() - t
        self.res = res
        self.said = {}  # check -> its numbers, one line
        bad = [n for n, v in res.items() if not v["ok"]]
        self.ok = not bad
        checks = [n for n in res if not n.startswith("run_")]
        self.result = (f"{len(res) - len(bad)} of {len(res)} tests pass ({len(checks)} checks)" +
                       (f"; FAIL: {', '.join(bad)}" if bad else ""))
        for what in (self.hydrostatic, self.probes_gauges, self.bodies, self.momentum, self.dambreak_2d, self.periodic):
            try:
                what(r)
            except (ValueError, OSError, KeyError) as e:
                self.error += f"{what.__name__}: {e}\n"
        # One line per check: its result, its time with the runs it needs (each run counted once).
        counted, self.sub = set(), []
        tests = {t["name"]: t for t in ctest_tests(r.build)}
        for n in checks:
            need = [f for f in tests[n]["props"].get("FIXTURES_REQUIRED", []) if f not in counted]
            counted.update(need)
            sec = res[n]["seconds"] + sum(res[f]["seconds"] for f in need if f in res)
            last = [l.strip() for l in res[n]["out"].split("\n") if l.strip()][-1:] or [""]
            said = self.said.get(n) if res[n]["ok"] else f"{self.said.get(n, '')} ({last[0][:200]})"
            self.sub.append({"name": n, "ok": res[n]["ok"], "seconds": sec, "result": said,
                             "target": check_target(n)})

    def out(self, name):
        return self.res[name]["out"]

    def status(self, *names):
        return "pass" if all(self.res[n]["ok"] for n in names) else "**fail**"

    def hydro(self, name):
        text = self.out(name)
        h = {"bottom": find(r"error ([-+0-9.]+)% \(tolerance", text, name) / 100,
             "speed": find(r"largest speed ([-+0-9.e]+) m/s", text, name),
             "limit": find(r"limit ([-+0-9.e]+) m/s", text, name)}
        if "deepest crossing" in text:
            h["crossing"] = find(r"deepest crossing ([-+0-9.]+) coarse", text, name)
        return h

    def hydrostatic(self, r):
        names = [("2D, walled (`hydrostatic_2d.yaml`, l0 = 0.005, H = 60 l0)", "check_hydrostatic_2d", True),
                 ("3D, walled (`hydrostatic_3d.yaml`, l0 = 0.01, H = 10 l0)", "check_hydrostatic_3d", True),
                 ("multi-resolution, fine bottom", "check_hydrostatic_multires_2d", True),
                 ("multi-resolution, coarse bottom", "check_hydrostatic_multires_2d_reverse", True),
                 ("2D, periodic", "check_hydrostatic_2d_periodic", False),
                 ("multi-resolution, fine bottom, periodic", "check_hydrostatic_multires_2d_periodic", False),
                 ("3D, periodic", "check_hydrostatic_3d_periodic", False)]
        h = {n: self.hydro(n) for _, n, _ in names}
        for n, v in h.items():
            self.said[n] = docpage.page_minus(
                f"bottom {pct(v['bottom'])}, fastest particle {speed(v['speed'])} m/s (limit {v['limit']:.4f})" +
                (f", crossing {v['crossing']:+.2f} coarse spacings" if "crossing" in v else ""))
        rows = []
        for label, n, walled in names:
            v = h[n]
            sp = f"{speed(v['speed'])} m/s" + (f" ({v['limit']:.4f})" if walled else "")
            cross = f"{v['crossing']:+.2f}".replace("+", "") if walled and "crossing" in v else "–"
            rows.append([label, pct(v["bottom"]), sp, cross])
        self.tables["hydrostatic"] = table(
            ["tank (1 s)", "bottom pressure", "fastest particle (limit)", "interface crossing (limit 1 coarse spacing)"],
            rows)

        def cross(n):
            return docpage.page_minus(f"{h[n]['crossing']:.2f}")
        a, b = h["check_hydrostatic_2d"], h["check_hydrostatic_3d"]
        c, d = h["check_hydrostatic_multires_2d"], h["check_hydrostatic_multires_2d_reverse"]
        self.rows["Hydrostatic tank 2D, 1 s | ρgH at the bottom; fluid at rest"] = {
            "today": f"bottom {pct(a['bottom'])}, fastest particle {speed(a['speed'])} m/s",
            "status": self.status("check_hydrostatic_2d")}
        self.rows["Hydrostatic tank 3D, 1 s | the same"] = {
            "today": f"{pct(b['bottom'])}, {speed(b['speed'])} m/s", "status": self.status("check_hydrostatic_3d")}
        self.rows["Multi-resolution tank, fine bottom, 1 s | the same; no crossing of the interface"] = {
            "today": f"{pct(c['bottom'])}, {speed(c['speed'])} m/s, crossing {cross('check_hydrostatic_multires_2d')} "
                     "coarse spacings",
            "status": self.status("check_hydrostatic_multires_2d")}
        self.rows["Multi-resolution tank, coarse bottom, 1 s | the same"] = {
            "today": f"{pct(d['bottom'])}, {speed(d['speed'])} m/s, "
                     f"crossing {cross('check_hydrostatic_multires_2d_reverse')}",
            "status": self.status("check_hydrostatic_multires_2d_reverse")}
        per = ["check_hydrostatic_2d_periodic", "check_hydrostatic_multires_2d_periodic", "check_hydrostatic_3d_periodic"]
        self.rows["Layers without side walls (periodic), 1 s: 2D / multi-resolution / 3D | the same"] = {
            "today": " / ".join(f"{pct(h[n]['bottom'])}, {speed(h[n]['speed'])} m/s" for n in per),
            "status": self.status(*per)}

    def probes_gauges(self, r):
        text = self.out("check_probes_2d")
        p = {}
        for name in ("mid", "bottom"):
            ref, err = find(rf"^{name}\s+\d+ samples; mean over t >= [0-9.]+: [-0-9.]+ Pa, rho g depth ([0-9.]+) Pa, "
                            r"error ([-+0-9.]+)%", text, "check_probes_2d")
            p[name] = (ref, err / 100)
        self.said["check_probes_2d"] = f"mid {pct(p['mid'][1])}, bottom {pct(p['bottom'][1])}"
        self.tables["probes"] = table(["probe", "ρg × depth", "mean over 0.1–0.2 s", "target"],
                                      [[n, f"{p[n][0]:.1f} Pa", pct(p[n][1]), "2%"] for n in ("mid", "bottom")])
        self.rows["Pressure probes in the 2D tank | ρg × depth"] = {
            "today": f"mid depth {pct(p['mid'][1])}, near the bottom {pct(p['bottom'][1])}",
            "status": self.status("check_probes_2d")}
        text = self.out("check_gauges_3d")
        ranges = re.findall(r"height ([0-9.]+) \.\. ([0-9.]+) m", text)
        if not ranges:
            raise ValueError("check_gauges_3d: no 'height A .. B m' in its output")
        lo, hi = min(float(a) for a, _ in ranges), max(float(b) for _, b in ranges)
        self.said["check_gauges_3d"] = f"{lo:.4f}–{hi:.4f} m against 0.1 m"
        self.rows["Water-height gauges in the 3D tank | depth 0.1 m"] = {
            "today": f"{lo:.4f}–{hi:.4f} m", "status": self.status("check_gauges_3d")}

    def bodies(self, r):
        steps, rec, closed = find(r"^(\d+) steps, drop [0-9.]+ m; relative error of z against the recurrence "
                                  r"([-+0-9.e]+), closed form ([-+0-9.e]+)", self.out("check_body_fall_2d"),
                                  "check_body_fall_2d")
        buoy = find(r"error ([-+0-9.]+)% \(limit", self.out("check_body_fixed_2d"), "check_body_fixed_2d") / 100
        drift = find(r"largest displacement over [0-9.]+ s: ([0-9.]+) m", self.out("check_body_neutral_2d"),
                     "check_body_neutral_2d")
        self.said["check_body_fall_2d"] = f"{sci(rec)} against the recurrence, {sci(closed)} against the closed form"
        self.said["check_body_fixed_2d"] = f"{pct(buoy)} of ρgV"
        self.said["check_body_neutral_2d"] = f"moves {1000 * drift:.2f} mm"
        self.tables["bodies"] = table(["case", "today", "target"], [
            ["fixed, mean force 0.1–0.2 s (`body_force.method: surface`)", f"{pct(buoy)} of ρgV", "3%"],
            ["density 1000, released at rest, 0.5 s", f"moves {1000 * drift:.2f} mm", "0.5 l0 = 2.5 mm"],
            [f"free fall in air, dt 1 ms, {int(steps)} steps",
             f"{sci(rec)} against the recurrence, {sci(closed)} against the closed form", "1e-12"]])
        self.rows["Body in free fall | the integrator's discrete solution"] = {
            "today": f"{sci(rec)} (recurrence), {sci(closed)} (closed form)", "status": self.status("check_body_fall_2d")}
        self.rows["Fixed box in the tank | ρgV"] = {"today": pct(buoy), "status": self.status("check_body_fixed_2d")}
        self.rows["Neutrally buoyant box, 0.5 s | no drift"] = {
            "today": f"{1000 * drift:.2f} mm", "status": self.status("check_body_neutral_2d")}

    def momentum(self, r):
        m = [find(r"= ([0-9.e+-]+) M g \(tolerance", self.out(f"check_momentum_cup_np_{n}"), "check_momentum")
             for n in (1, 2)]
        for n, v in zip((1, 2), m):
            self.said[f"check_momentum_cup_np_{n}"] = f"{sci(v)} M g"
        self.rows["Momentum of fluid + body + walls (`ppe.gradient: symmetric`, `body_force.method: reaction`) | "
                  "gravity and the reported forces"] = {
            "today": f"{sci(m[0])} M g (np 1), {sci(m[1])} (np 2)",
            "status": self.status("check_momentum_cup_np_1", "check_momentum_cup_np_2")}

    def dambreak_2d(self, r):
        run = os.path.join(r.runs, "ctest", "run_dambreak_2d")
        with open(os.path.join(run, "front.json")) as f:
            front = {s["key"]: s for s in json.load(f)["sets"]}
        with open(os.path.join(run, "front.md")) as f:
            self.tables["dambreak_2d_front"] = docpage.page_minus(docpage.table_lines(f.read()))
        ko = front["ko96"]
        self.said["check_dambreak_2d_front"] = f"largest error {100 * ko['max_abs']:.2f}%, RMS {100 * ko['rms']:.2f}%"
        self.rows["2D dam break, surge front | Koshizuka & Oka (1996) MPS result"] = {
            "today": f"largest error {100 * ko['max_abs']:.2f}%, RMS {100 * ko['rms']:.2f}%",
            "status": self.status("check_dambreak_2d_front")}
        exp = [front[k] for k in ("mm225", "mm1125", "k95") if k in front]
        means = [100 * s["mean"] for s in exp]
        worst = max(100 * s["max_abs"] for s in exp)
        self.rows["2D dam break, surge front | Martin & Moyce (1952), Koshizuka et al. (1995) experiments"] = {
            "today": f"{min(means):.0f}–{max(means):.0f}% {'ahead' if min(means) > 0 else 'off'} on average, "
                     f"{worst:.0f}% at most",
            "status": (f"**fail by {worst - 5:.0f} points**; the published MPS result is as far ahead"
                       if worst > 5 else "pass")}
        self.exp_front = (min(means), max(means), worst)
        text = self.out("check_dambreak_2d_shape")
        shape = {}
        for line in text.split("\n"):
            c = docpage.cells(line)
            if c and re.fullmatch(r"[0-9.]+", c[0]):
                shape[c[0]] = float(c[4].split("/")[0])
        if "0.1" not in shape or "0.2" not in shape:
            raise ValueError("check_dambreak_2d_shape: no rows for 0.1 and 0.2 s in its output")
        self.said["check_dambreak_2d_shape"] = f"mean distance {shape['0.1']:.1f}% / {shape['0.2']:.1f}% of H"
        self.rows["2D dam break, outline at 0.1 / 0.2 s | Koshizuka & Oka (1996) profiles"] = {
            "today": f"mean distance {shape['0.1']:.1f}% / {shape['0.2']:.1f}% of H",
            "status": self.status("check_dambreak_2d_shape")}
        e = find(r"largest energy change ([-+0-9.]+)% at t", self.out("check_dambreak_2d_energy"),
                 "check_dambreak_2d_energy")
        tol = find(r"\(tolerance ([0-9.]+)%\)", self.out("check_dambreak_2d_energy"), "check_dambreak_2d_energy")
        st = self.status("check_dambreak_2d_energy")
        self.said["check_dambreak_2d_energy"] = docpage.page_minus(f"{e:+.2f}% (largest change up to 0.1 s)")
        if st == "pass" and abs(e) > 0.9 * tol:
            st = "pass, narrowly"
        self.rows["2D dam break, energy to 0.1 s | an inviscid collapse keeps its energy"] = {
            "today": docpage.page_minus(f"{e:+.2f}%"), "status": st}
        # Figures of the same run: the front, and the particles at 0.25 s.
        shutil.copyfile(os.path.join(run, "front.png"), os.path.join(r.out, "figures", "dambreak_2d_front.png"))
        self.figures.append("dambreak_2d_front.png")
        from mrmps_post import fields
        frame = fields.nearest(fields.frames(run), 0.25)
        rc, _ = r.sh([sys.executable, os.path.join(ROOT, "scripts", "plot_fields.py"), frame.path, "--out",
                      os.path.join(r.out, "figures", "dambreak_2d_pressure_t025.png")],
                     os.path.join(r.runs, "plot_fields.log"))
        if rc == 0:
            self.figures.append("dambreak_2d_pressure_t025.png")


    def periodic(self, r):
        for n in self.res:
            if n.startswith("check_periodic"):
                self.said[n] = f"spread of a line {find(r'spread of a line ([0-9.e+-]+) spacings', self.out(n), n, str)} " \
                               "spacings"


class ShapeCase(Case):
    key = "shape"
    name = "2D dam break, outline at 0.1-0.4 s (cases/dambreak_2d.yaml to 0.4 s)"
    long = True
    target = "mean distance 5% of H (the test's, at 0.1 and 0.2 s)"

    def run(self, r):
        out = r.fresh(os.path.join(r.runs, "dambreak_2d_shape"))
        np_ = r.np_for(1)
        self.ranks = (np_, 1)
        rc, self.seconds = r.validate(["bash", "-c", 'source scripts/common.sh; ensure_deps; ensure_build; mpi_env; '
                                       f'mrmps_validation_run {np_} cases/dambreak_2d.yaml "$0" output.interval=0.05', out],
                                      out + ".validate.log", [out])
        if rc != 0:
            self.ok, self.result = False, r.failure(out, rc)
            return
        fig = os.path.join(r.out, "figures", "dambreak_2d_shape.png")
        md = os.path.join(out, "dambreak_2d_shape.md")
        rc, s2 = r.sh([sys.executable, os.path.join(ROOT, "scripts", "dambreak_shape.py"), out, "--validation", r.vdir,
                       "--plot", fig, "--out", md, "--check", "0.05"], out + ".analysis.log")
        self.seconds += s2
        with open(md) as f:
            text = f.read()
        self.tables["dambreak_2d_shape"] = docpage.page_minus(docpage.table_lines(text))
        self.figures.append("dambreak_2d_shape.png")
        worst = max(float(docpage.cells(l)[4].split("/")[0]) for l in text.split("\n")
                    if docpage.cells(l) and re.fullmatch(r"[0-9.]+", docpage.cells(l)[0]))
        self.ok = rc == 0
        self.result = f"largest mean distance {worst:.1f}% of H over 0.1-0.4 s ({np_} rank(s))"


class Obstacle2DCase(Case):
    key = "obstacle_2d"
    name = "2D dam break with obstacle (scripts/validate_obstacle_2d)"
    long = True
    target = "Multi's CPU ≤ 25% of Uni-Fine's; Multi's front within 2% of Uni-Fine"

    def run(self, r):
        out = r.fresh(os.path.join(r.runs, "obstacle_2d"))
        np_ = r.np_for(1)
        self.ranks = (np_, 1)
        figs = os.path.join(r.out, "figures")
        rc, self.seconds = r.validate([os.path.join(ROOT, "scripts", "validate_obstacle_2d"), "--np", str(np_),
                                       "--out", out, "--docs", figs], out + ".validate.log",
                                      [os.path.join(out, c) for c in ("uni_fine", "uni_coarse", "multi")])
        if rc != 0:
            self.ok, self.result = False, r.failure(out, rc)
            return
        with open(os.path.join(out, "obstacle_2d.json")) as f:
            d = json.load(f)
        cases = {c["case"]: c for c in d["cases"]}
        fine, coarse, multi = cases["uni_fine"], cases["uni_coarse"], cases["multi"]
        labels = {"uni_fine": "Uni-Fine 0.002", "uni_coarse": "Uni-Coarse 0.008",
                  "multi": "**Multi** 0.002/0.004/0.008"}

        def rel(c, t):
            return c["measures"][f"front_{t}"] / fine["measures"][f"front_{t}"] - 1
        rows = []
        for key in ("uni_fine", "uni_coarse", "multi"):
            c = cases[key]
            m, cost = c["measures"], c["cost"]
            ratio = f"{cost['cpu'] / fine['cost']['cpu']:.2f}"
            fronts = [f"{m['front_0.1']:.4f}", f"{m['front_0.2']:.4f}"]
            if key != "uni_fine":
                b = "**" if key == "multi" else ""
                fronts = [f"{m[f'front_{t}']:.4f} ({b}{100 * rel(c, t):+.1f}%{b})" for t in (0.1, 0.2)]
            if key == "multi":
                ratio = f"**{ratio}**"
            rows.append([labels[key], f"{cost['particles']:,}", f"{cost['steps']:,}", f"{cost['cpu']:.0f}", ratio,
                         *fronts, f"{m['height_0.2']:.4f}", f"{m['height_0.3']:.4f}"])
        self.tables["dambreak_obstacle_2d"] = table(
            ["case", "particles", "steps", "CPU (core-s)", "CPU / Uni-Fine", "front 0.1 s (m)", "front 0.2 s (m)",
             "height at obstacle 0.2 s (m)", "height at obstacle 0.3 s (m)"], rows)
        self.figures += ["dambreak_obstacle_2d_sizes.png", "dambreak_obstacle_2d_snapshots.png",
                         "dambreak_obstacle_2d_front.png", "dambreak_obstacle_2d_table.md"]
        cost = multi["cost"]["cpu"] / fine["cost"]["cpu"]
        h = d["front_vs_uni_fine"]
        rm, rc_ = h["multi"]["rms"], h["uni_coarse"]["rms"]
        m1, m2, c1, c2 = (100 * rel(multi, 0.1), 100 * rel(multi, 0.2), 100 * rel(coarse, 0.1), 100 * rel(coarse, 0.2))
        if np_ == 1:  # the target is a ratio of 1-rank CPU times: at 2 ranks they hold the time spent waiting in MPI
            self.rows["2D dam break with obstacle: cost of Multi | CPU time of Uni-Fine"] = {
                "today": f"{100 * cost:.0f}%", "status": "pass" if cost <= 0.25 else "**fail**"}
        else:
            self.notes.append(f"the cost of Multi ({100 * cost:.0f}% of Uni-Fine's CPU time at {np_} ranks) is not put in "
                              "the Summary: its target is on 1-rank CPU times, and at 2 ranks on a shared machine the CPU "
                              "time holds the waiting in MPI")
        within = max(abs(m1), abs(m2), rm) <= 2.0
        closer = {"at 0.1 s": abs(m1) <= 0.5 * abs(c1), "at 0.2 s": abs(m2) <= 0.5 * abs(c2), "over the run": rm <= 0.5 * rc_}
        good = [k for k, v in closer.items() if v]
        bad = [k for k, v in closer.items() if not v]
        if not within:
            st = "**fail**: Multi is more than 2% from Uni-Fine"
        elif not bad:
            st = "pass"
        elif good:
            st = f"pass {' and '.join(good)}; {' and '.join(bad)} Uni-Coarse is as close"
        else:
            st = "pass within 2%, but Uni-Coarse is as close at 0.1 s, at 0.2 s and over the run"
        self.rows["2D dam break with obstacle: front of Multi | Uni-Fine, at 0.1 / 0.2 s and over the run"] = {
            "today": docpage.page_minus(f"{m1:+.1f}% / {m2:+.1f}%; RMS {rm:.1f}% over the run (Uni-Coarse: "
                                        f"{c1:+.1f}% / {c2:+.1f}%, RMS {rc_:.1f}%)"),
            "status": st}
        self.ok = (cost <= 0.25 or np_ != 1) and within
        self.result = docpage.page_minus(f"CPU of Multi {100 * cost:.0f}% of Uni-Fine; front {m1:+.1f}% / {m2:+.1f}%, "
                                         f"RMS {rm:.1f}% (Uni-Coarse {c1:+.1f}% / {c2:+.1f}%, RMS {rc_:.1f}%); "
                                         f"{np_} rank(s)")


class WaterEntryCase(Case):
    key = "water_entry"
    name = "3D water entry, coarse (scripts/validate_water_entry coarse.yaml)"
    long = True
    target = "depth to 1 D within 10% of SPH and BEM; impact as the free fall"

    def run(self, r):
        out = r.fresh(os.path.join(r.runs, "water_entry_coarse"))
        np_ = r.np_for(1)
        self.ranks = (np_, 1)
        rc, self.seconds = r.validate([os.path.join(ROOT, "scripts", "validate_water_entry"),
                                 os.path.join(ROOT, "cases", "water_entry_3d", "coarse.yaml"), "--np", str(np_),
                                 "--out", out, "--validation", r.vdir], out + ".validate.log", [out])
        if rc != 0:
            self.ok, self.result = False, r.failure(out, rc)
            return
        with open(os.path.join(out, "water_entry.json")) as f:
            d = json.load(f)
        shutil.copyfile(os.path.join(out, "water_entry.png"), os.path.join(r.out, "figures", "water_entry_coarse.png"))
        self.figures.append("water_entry_coarse.png")
        rows = [[f"{p['tau']:.3f}", f"{p['exp']:.3f}", f"{p['sim']:.3f}", f"{100 * (p['sim'] / p['exp'] - 1):+.1f}%"]
                for p in d["points"] if p["sim"] is not None]  # the points the run reached
        self.tables["water_entry_coarse"] = table(["τ = (t − t0) √(g/D)", "Greenhow & Lin depth / D", "mrmps", "error"],
                                                  rows)
        matches = abs(d["t0"] - d["paper_t0"]) <= 0.002 and abs(d["v0"] / d["paper_v0"] - 1) <= 0.01
        self.rows["3D water entry, coarse: impact | free fall: 0.301 s, 2.955 m/s"] = {
            "today": f"{d['t0']:.4f} s, {d['v0']:.3f} m/s", "status": "matches" if matches else "**differs**"}
        sph, bem = 100 * d["SPH"]["largest"], 100 * d["BEM"]["largest"]
        ok = max(sph, bem) <= 10
        self.rows["3D water entry, coarse: depth to 1 D | SPH and BEM curves (Sun et al. 2018)"] = {
            "today": f"within {sph:.1f}% of SPH, {bem:.1f}% of BEM",
            "status": "pass" if ok else f"**fail against {'BEM' if bem > 10 else 'SPH'} by {max(sph, bem) - 10:.0f} points**"}
        self.ok = ok and matches
        self.result = (f"impact {d['t0']:.4f} s at {d['v0']:.3f} m/s; depth within {sph:.1f}% of SPH, {bem:.1f}% of BEM; "
                       f"{np_} rank(s)")


class Dambreak3DCase(Case):
    key = "dambreak_3d"
    name = "3D dam break, coarse (scripts/validate_dambreak_3d coarse.yaml)"
    long = True
    target = "P1 and P2 10 ms peaks within 20% (the target of multi.yaml; the page has no row for coarse.yaml)"

    def run(self, r):
        out = r.fresh(os.path.join(r.runs, "dambreak_3d_coarse"))
        np_ = r.np_for(2)
        self.ranks = (np_, 2)
        rc, self.seconds = r.validate([os.path.join(ROOT, "scripts", "validate_dambreak_3d"),
                                 os.path.join(ROOT, "cases", "dambreak_3d", "coarse.yaml"), "--np", str(np_),
                                 "--out", out, "--validation", r.vdir], out + ".validate.log", [out])
        if rc != 0:
            self.ok, self.result = False, r.failure(out, rc)
            return
        with open(os.path.join(out, "dambreak_3d.md")) as f:
            text = f.read()
        self.extra_tables["dambreak_3d_coarse"] = docpage.page_minus(text.rstrip("\n"))
        for png in ("dambreak_3d_pressure.png", "dambreak_3d_snapshots.png"):
            if os.path.exists(os.path.join(out, png)):
                name = png.replace("dambreak_3d_", "dambreak_3d_coarse_")
                shutil.copyfile(os.path.join(out, png), os.path.join(r.out, "other", name))
                self.other.append(name)
        err = {}
        for line in text.split("\n"):
            c = docpage.cells(line)
            if c and c[0] in ("P1", "P2"):
                err[c[0]] = c[5]
        if len(err) < 2 or not all(e.endswith("%") for e in err.values()):
            self.ok, self.result = False, f"no 10 ms peaks of P1 and P2 in {out}/dambreak_3d.md"
            return
        self.ok = all(abs(float(e.rstrip("%"))) <= 20 for e in err.values())
        self.result = docpage.page_minus(f"P1 {err['P1']}, P2 {err['P2']} (10 ms peaks); {np_} rank(s)")


class Obstacle3DCase(Case):
    key = "obstacle_3d"
    name = "3D dam break with a box, coarse (scripts/validate_dambreak_obstacle_3d coarse.yaml)"
    long = True
    target = "none set"

    def run(self, r):
        out = r.fresh(os.path.join(r.runs, "dambreak_obstacle_3d_coarse"))
        np_ = r.np_for(1)
        self.ranks = (np_, 1)
        figs = os.path.join(r.out, "figures")
        rc, self.seconds = r.validate([os.path.join(ROOT, "scripts", "validate_dambreak_obstacle_3d"),
                                 os.path.join(ROOT, "cases", "dambreak_obstacle_3d", "coarse.yaml"), "--np", str(np_),
                                 "--out", out, "--validation", r.vdir, "--figures", figs], out + ".validate.log", [out])
        if rc != 0:
            self.ok, self.result = False, r.failure(out, rc)
            return
        md = os.path.join(figs, "dambreak_obstacle_3d_coarse.md")
        with open(md) as f:
            text = f.read()
        parts = text.split("Water heights")
        self.tables["dambreak_obstacle_3d_coarse_pressure"] = docpage.page_minus(docpage.table_lines(parts[0]))
        self.tables["dambreak_obstacle_3d_coarse_heights"] = docpage.page_minus(docpage.table_lines(parts[1]))
        self.figures += [f"dambreak_obstacle_3d_coarse_{k}.png" for k in ("pressure", "heights", "snapshots")]
        self.figures.append("dambreak_obstacle_3d_coarse.md")
        peaks, late = {}, []
        for line in parts[0].split("\n"):
            c = docpage.cells(line)
            if c and re.fullmatch(r"P[1-4]", c[0]):
                peaks[c[0]] = c[9]
                late.append(float(c[6].split(" s")[0]))
        self.rows["3D dam break with a box (SPHERIC Test 2), coarse | Kleefsman et al. (2005)"] = {
            "today": docpage.page_minus(", ".join(f"{p} {e}" for p, e in peaks.items()) +
                                        f" (10 ms peaks); the peaks of P1–P4 {min(late):+.3f} to {max(late):+.3f} s "
                                        "from the experiment's"),
            "status": "–"}
        self.result = docpage.page_minus(", ".join(f"{p} {e}" for p, e in peaks.items()) +
                                         f" (10 ms peaks), P1–P4 peak times {min(late):+.3f} to {max(late):+.3f} s; "
                                         f"{np_} rank(s)")


CASES = [CtestCase, ShapeCase, Obstacle2DCase, WaterEntryCase, Dambreak3DCase, Obstacle3DCase]

NOT_RERUN = [  # (what on the page, why not)
    ("3D dam break, `multi.yaml`, four runs: the Summary's P1, P2 and energy rows, the tables of \"P1 and P2 over an "
     "ensemble\" and \"Energy\", figure dambreak_3d_multi_ensemble_pressure.png, dambreak_3d_multi_snapshots.png",
     "about 1 hour on 2 cores by itself (13-15 min wall a run, 2 ranks): with the cases above it does not fit"),
    ("3D dam break, `multi_front.yaml`: its Summary row and table, figure dambreak_3d_multi_front_pressure.png",
     "one run takes about 38 min wall on 2 ranks (4,495 core-s)"),
    ("3D dam break, \"P2 and the zones\", \"The first impact at P1\", \"Periodic sides\": their tables and figures",
     "studies of settings and zones, 9 runs of 2 to 35 min each, most with earlier defaults"),
    ("3D water entry, paper resolution (`multi.yaml`): its Summary row and table, figure water_entry_multi.png",
     "about 24 min wall on 2 ranks (1,948 core-s)"),
    ("3D dam break with a box, `multi.yaml`", "never run to the end: projected 1.5-2 h on 2 ranks"),
    ("\"What each default does in the tanks\", the calm-tank keys, \"Force on a body\", \"Evidence for the other "
     "departures\", the options of the 2D outline", "measurements with other settings than today's defaults"),
    ("\"Unit and parallel checks\"", "the `unit` and `mpi` labels of the test suite (`scripts/test`), not `validation`"),
]


# ---------------------------------------------------------------- the page

def write_page(r, cases):
    with open(PAGE) as f:
        page = f.read()
    tables = {}
    rows = {}
    for c in cases:
        tables.update(c.tables)
        rows.update(c.rows)
    for name, md in list(tables.items()) + [(n, m) for c in cases for n, m in c.extra_tables.items()]:
        with open(os.path.join(r.out, "tables", name + ".md"), "w") as f:
            f.write(md.rstrip("\n") + "\n")
    t = docpage.replace_tables(page, tables)
    s = docpage.replace_rows(t.text, SUMMARY, rows)
    with open(os.path.join(r.out, "validation.md"), "w") as f:
        f.write(s.text)
    return t, s


def report(r, cases, t, s, total, skip_long):
    L = ["# Validation report", "",
         f"`scripts/validate {' '.join(sys.argv[1:])}`: {time.strftime('%Y-%m-%d %H:%M')}, "
         f"{total / 60:.1f} min wall in all, load now {open('/proc/loadavg').read().split()[0]}.", "",
         "| case | result | target | wall | tables | figures |", "|---|---|---|---|---|---|"]
    for c in cases:
        status = {True: "PASS", False: "FAIL", None: "no target"}[c.ok] if not c.error else "ERROR"
        if getattr(c, "skipped", False):
            status = "not run (--skip-long or --cases)"
        tabs = ", ".join(list(c.tables) + [f"{n} (not on the page)" for n in c.extra_tables])
        figs = ", ".join(c.figures + [f"other/{n}" for n in c.other])
        L.append(f"| {c.name} | **{status}**: {c.result}{' ' + c.error.strip() if c.error else ''} | {c.target} | "
                 f"{c.seconds / 60:.1f} min | {tabs or '–'} | {figs or '–'} |")
        for sub in getattr(c, "sub", []):
            L.append(f"| — `{sub['name']}` | **{'PASS' if sub['ok'] else 'FAIL'}**: {sub['result']} | {sub['target']} | "
                     f"{sub['seconds'] / 60:.1f} min | | |")
    if r.analyse_only:
        L += ["", "(--analyse-only: the checks and analyses of the runs in DIR/runs; the wall times are theirs, "
              "not the runs'.)"]
    L += ["", "Summary rows regenerated: %d; kept as they were (not rerun): %d" % (len(s.replaced), len(s.unknown))]
    L += [f"- not rerun: {k}" for k in s.unknown]
    L += [f"- **generated but not on the page**: {k}" for k in s.unused]
    L += ["", f"Tables replaced on the page: {', '.join(t.replaced) or 'none'}"]
    if t.unknown:
        L.append(f"Marked tables not regenerated (kept as they were): {', '.join(t.unknown)}")
    if t.unused:
        L.append(f"**Tables without a marker on the page**: {', '.join(t.unused)}")
    notes = [f"{c.name}: {n}" for c in cases for n in c.notes]
    notes += [f"{c.name}: run at {c.ranks[0]} rank(s), the page's numbers are from {c.ranks[1]}; fields are bitwise "
              "reproducible only on the same rank count, so its numbers differ at round-off and more where the flow is "
              "sensitive (a jet tip, an impact peak)" for c in cases if c.ranks and c.ranks[0] != c.ranks[1]]
    if notes:
        L += ["", "Notes:"] + [f"- {n}" for n in notes]
    L += ["", "What changed against docs/validation.md (old → new):"]
    if not s.changed and not t.changed:
        L.append("- nothing: every regenerated row and table equals the page's")
    for k, (a, b) in s.changed.items():
        L.append(f"- Summary, {k}: {a} → {b}")
    for k, (a, b) in t.changed.items():
        old, new = a.split("\n"), b.split("\n")
        diff = [f"`{x}` → `{y}`" for x, y in zip(old, new) if x != y]
        more = f"; {len(new) - len(old):+d} lines" if len(new) != len(old) else ""
        L.append(f"- table {k}: {len(diff)} of {len(old)} lines differ{more}")
        L += [f"  - {d}" for d in diff]
    dating = r"earlier defaults|defaults of|dates from|20\d\d-\d\d-\d\d"
    said = {k: [x for x in re.split(r"(?<=[.:])\s+", " ".join(v.split())) if re.search(dating, x)]
            for k, v in t.before.items()}
    dated = [k for k in t.replaced if said.get(k)]
    stale = [k for k, (a, _) in s.changed.items() if re.search(r"earlier defaults|defaults of", a)]
    if dated or stale:
        L += ["", "The page dated these as made with earlier defaults; they are today's now, and the text that "
              "says so needs a hand:"]
        L += [f"- table {k}: \"{said[k][0][:240]}\"" for k in dated]
        L += [f"- Summary, {k}" for k in stale]
    L += ["", "Not rerun by the report (their tables and text stay as the page has them):"] + [f"- {a}: {b}" for a, b in NOT_RERUN]
    L += ["", f"Compare (in {ROOT}): `diff docs/validation.md {os.path.join(r.out, 'validation.md')}`"]
    text = "\n".join(L) + "\n"
    with open(os.path.join(r.out, "report.md"), "w") as f:
        f.write(text)
    print("\n" + text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--report", required=True, metavar="DIR")
    ap.add_argument("--np", type=int, help="ranks of the longer runs (default: the page's)")
    validation.add_option(ap)
    ap.add_argument("--skip-long", action="store_true", help="the test suite's checks only")
    ap.add_argument("--cases", help="comma-separated subset of: " + ", ".join(C.key for C in CASES))
    ap.add_argument("--analyse-only", action="store_true",
                    help="no solver runs: the checks and analyses of the runs an earlier report left in DIR/runs")
    a = ap.parse_args()
    only = set(a.cases.split(",")) if a.cases else None
    if only and only - {C.key for C in CASES}:
        ap.error("unknown --cases: " + ", ".join(sorted(only - {C.key for C in CASES})))
    r = Runner(os.path.abspath(a.report), a.np, os.path.abspath(a.validation), a.analyse_only)
    t0 = time.time()
    cases = [C() for C in CASES]
    for c in cases:
        if (c.long and a.skip_long) or (only and c.key not in only):
            c.skipped = True
            continue
        print(f"== {c.name}", flush=True)
        try:
            c.run(r)
        except (ValueError, OSError, KeyError, subprocess.CalledProcessError) as e:
            c.error += f"{type(e).__name__}: {e}"
        print(f"   {c.result} ({c.seconds / 60:.1f} min){' ERROR ' + c.error if c.error else ''}", flush=True)
    t, s = write_page(r, cases)
    report(r, cases, t, s, time.time() - t0, a.skip_long)
    return 0 if all(c.ok is not False and not c.error for c in cases) else 1


if __name__ == "__main__":
    sys.exit(main())
