"""mrmps_post.sweeps, balance and rundir: sweep tasks, balance.csv, status and checkpoints."""
import os

import numpy as np

from mrmps_post import balance, rundir, sweeps
from synthetic import TempDirTest, write_h5


class SweepsTest(TempDirTest):
    def test_combinations_first_key_slowest(self):
        self.assertEqual(sweeps.combos("a=1,2 b=x,y,z"),
                         ["a=1 b=x", "a=1 b=y", "a=1 b=z", "a=2 b=x", "a=2 b=y", "a=2 b=z"])
        self.assertEqual(sweeps.combos(""), [])
        for bad in ("a", "=1", "a="):
            with self.assertRaises(ValueError):
                sweeps.combos(bad)

    def test_task_directories(self):
        for i, combo in enumerate(["a=1", "a=2"]):
            task = self.path(f"task_{i:03d}")
            os.makedirs(task)
            with open(os.path.join(task, "sweep.txt"), "w") as f:
                f.write(combo + "\n")
        with open(self.path("task_001", "rc"), "w") as f:
            f.write("3\n")
        tasks = sweeps.tasks(self.dir)
        self.assertEqual([os.path.basename(t) for t in tasks], ["task_000", "task_001"])
        self.assertEqual([sweeps.swept(t) for t in tasks], [{"a": "1"}, {"a": "2"}])
        self.assertEqual([sweeps.exit_code(t) for t in tasks], ["", "3"])
        self.assertEqual(sweeps.run_dir(tasks[0]), os.path.join(tasks[0], "out"))


class RunDirTest(TempDirTest):
    def test_balance_rows(self):
        with open(self.path("balance.csv"), "w") as f:
            f.write("step,time,imbalance,rebalanced\n20,0.01,1.6,1\n40,0.02,1.05,0\n")
        rows = balance.read_balance(self.dir)
        self.assertEqual([r["step"] for r in rows], ["20", "40"])
        self.assertEqual(rows[0]["rebalanced"], "1")

    def test_status_and_checkpoints(self):
        with open(self.path("status"), "w") as f:
            f.write("interrupted\n")
        self.assertEqual(rundir.status(self.dir), "interrupted")
        ck = self.path("checkpoints", "000020.h5")
        write_h5(ck, {"id": np.arange(3)}, {"format": "mrmps checkpoint"})
        open(self.path("checkpoints", "000030.h5.tmp"), "w").close()
        with open(self.path("checkpoints", "latest"), "w") as f:
            f.write(ck + "\n")
        self.assertEqual(rundir.checkpoints(self.dir), [ck])
        self.assertEqual(rundir.latest_checkpoint(self.dir), ck)
        self.assertEqual(len(rundir.unfinished(self.dir)), 1)

    def test_checkpoint_format_attribute(self):
        self.assertTrue(rundir.is_checkpoint({"format": b"mrmps checkpoint"}))
        self.assertTrue(rundir.is_checkpoint({"format": "mrmps checkpoint"}))
        self.assertFalse(rundir.is_checkpoint({"format": "mrmps fields"}))
        self.assertFalse(rundir.is_checkpoint({}))

    def test_no_status(self):
        with self.assertRaises(OSError):
            rundir.status(self.dir)
