"""scripts/bench_report.py: the targets it reads from a bench's run directories."""
import os
import sys
import unittest

from synthetic import TempDirTest, summary_record, write_summary

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import bench_report  # noqa: E402


class BenchTargetsTest(TempDirTest):
    def run_dir(self, name, l0, ranks, rep, particles, s_per_step, ppe_it, bytes_above, dim=2, **changes):
        """A run directory with its summary.json and an empty log beside it, as scripts/bench leaves them."""
        run = self.path(f"{name}_l0{l0}_np{ranks}_r{rep}")
        write_summary(run, summary_record(
            ranks=ranks, dimension=dim, seconds_per_step=s_per_step,
            particles={"total": particles, "fluid": particles, "wall_layer": 0, "dummy": 0},
            levels=[l0], ppe={"iterations_per_step": ppe_it, "iterations": 1, "rows_last": particles},
            memory={"peak_mb_max_per_rank": 1.0, "bytes_per_particle": bytes_above,
                    "bytes_per_particle_above_startup": bytes_above}, **changes))
        open(run + ".log", "w").close()

    def test_the_size_exponent_rank_efficiency_and_memory_are_judged(self):
        # 4x the particles in 4.4x the time: N^1.069, met; 1 -> 2 ranks 4.4 / (2 * 2.9) = 76%, missed.
        self.run_dir("case", 0.002, 1, 1, 10000, 0.010, 10.0, 1500)
        self.run_dir("case", 0.001, 1, 1, 40000, 0.044, 11.0, 1500)
        self.run_dir("case", 0.001, 2, 1, 40000, 0.029, 11.0, 2100)
        lines = "\n".join(bench_report.targets(self.dir))
        self.assertIn("N^1.069 (target <= 1.15, met)", lines)
        self.assertIn("x1.10, target <= 1.5, met", lines)
        self.assertIn("efficiency 76% (target >= 85%, MISSED)", lines)
        self.assertIn("at most 2100 B per particle above start-up (target <= 2048 B, MISSED)", lines)

    def test_the_fastest_repeat_counts(self):
        self.run_dir("case", 0.002, 1, 1, 10000, 0.010, 10.0, 1500)
        self.run_dir("case", 0.001, 1, 1, 40000, 0.090, 11.0, 1500)  # a disturbed repeat
        self.run_dir("case", 0.001, 1, 2, 40000, 0.044, 11.0, 1500)
        lines = "\n".join(bench_report.targets(self.dir))
        self.assertIn("10.0 -> 44.0 ms", lines)
        self.assertIn("slowest 2.05x the fastest", lines)


    def test_time_to_solution_and_the_marin_rate_are_judged(self):
        # 13,304 particles to tau 1.5 in 16 s at 1 rank: 16 / 1.5 / 1.3304 = 8.02 core-s, missed;
        # in 15.9 s (the fastest repeat): 7.97, met. The MARIN slice at 0.01 m at 2.9e5: missed.
        self.run_dir("dambreak_2d_tau1.5", 0.002, 1, 1, 13304, 0.02, 12.0, 1500, wall_seconds=16.0)
        self.run_dir("dambreak_2d_tau1.5", 0.002, 1, 2, 13304, 0.0199, 12.0, 1500, wall_seconds=15.9)
        self.run_dir("dambreak_3d_marin", 0.01, 1, 1, 140064, 0.48, 8.0, 3000, dim=3,
                     particle_steps_per_second_per_core=2.9e5)
        lines = "\n".join(bench_report.targets(self.dir))
        self.assertIn("7.97 core-s per unit tau per 10,000 particles (target <= 8, met)", lines)
        self.assertNotIn("8.02 core-s", lines)
        self.assertIn("2.9e+05 particle-steps/s/core (target >= 3e5, MISSED)", lines)


if __name__ == "__main__":
    unittest.main()
