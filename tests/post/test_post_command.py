"""scripts/post: the list of analyses and the dispatch to their scripts."""
import os
import subprocess
import sys

from mrmps_post import paths
from synthetic import TempDirTest, write_series

POST = os.path.join(paths.PROJECT_ROOT, "scripts", "post")


def run(*args):
    return subprocess.run([sys.executable, POST, *args], capture_output=True, text=True, timeout=60)


class PostCommandTest(TempDirTest):
    def test_list_names_every_analysis_with_its_script(self):
        out = run("list")
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = out.stdout.splitlines()
        for name, script in (("front", "dambreak_front.py"), ("energy", "energy"), ("series-csv", "series_to_csv")):
            line = next(l for l in lines if l.split()[0] == name)
            self.assertTrue(line.endswith(f"[{script}]"), line)
            self.assertGreater(len(line.split("  ", 1)[1].strip()), len(script) + 10)  # a description
        for line in lines:  # every listed script exists
            script = line.rsplit("[", 1)[1].rstrip("]")
            self.assertTrue(os.path.isfile(os.path.join(paths.PROJECT_ROOT, "scripts", script)), line)

    def test_unknown_analysis(self):
        out = run("no-such-analysis")
        self.assertEqual(out.returncode, 2)
        self.assertIn("unknown analysis", out.stderr)

    def test_runs_the_script_with_its_arguments(self):
        write_series(self.dir)
        out = run("series-csv", self.dir, "--out", self.path("csv"))
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("gauge_G2.csv: 2 rows", out.stdout)
        with open(self.path("csv", "body_B.csv")) as f:
            self.assertEqual(f.readline().strip(), "time,x,y,z,vx,vy,vz,fx,fy,fz")
            self.assertEqual(len(f.readlines()), 4)

    def test_exit_code_of_the_script(self):
        out = run("series-csv", self.path("no_run"))
        self.assertEqual(out.returncode, 1)
        self.assertIn("series.h5 does not exist", out.stderr)
