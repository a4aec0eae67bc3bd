"""mrmps_post.summary, solver_log and records: the end-of-run record and its flat rows."""
import math
import os

from mrmps_post import records, solver_log, summary
from synthetic import LOG, TempDirTest, summary_record, write_summary


class SummaryFileTest(TempDirTest):
    def test_read_summary_returns_the_phases(self):
        write_summary(self.dir, summary_record())
        s = summary.read_summary(self.dir)
        self.assertEqual(set(s["phases"]), {"neighbours", "halo", "operators", "ppe_assembly", "ppe_solve",
                                            "output", "other"})
        self.assertEqual(s["phases"]["ppe_solve"]["avg_s"], 1.2)
        self.assertEqual(s["source"], self.path("summary.json"))

    def test_another_format_or_version_is_refused(self):
        for change in ({"format": "something else"}, {"version": 2}):
            write_summary(self.dir, summary_record(**change))
            with self.assertRaises(ValueError):
                summary.read_summary(self.dir)

    def test_summary_json_wins_over_the_log(self):
        run = self.path("run")
        write_summary(run, summary_record())
        with open(run + ".log", "w") as f:
            f.write(LOG)
        self.assertEqual(summary.run_summary(run)["particles"]["total"], 13304)
        self.assertEqual(summary.for_log(run + ".log")["particles"]["total"], 13304)
        os.remove(os.path.join(run, "summary.json"))
        self.assertEqual(summary.run_summary(run)["particles"]["total"], 3576)
        self.assertEqual(summary.for_log(run + ".log")["particles"]["total"], 3576)

    def test_the_output_line_of_a_log_names_its_run_directory(self):
        run = self.path("elsewhere", "o1")
        write_summary(run, summary_record(ranks=4))
        log = self.path("y1_1.log")
        with open(log, "w") as f:
            f.write(f"# output: {run}\n" + LOG)
        self.assertEqual(summary.run_dir_of_log(log), run)
        self.assertEqual(summary.for_log(log)["ranks"], 4)
        self.assertEqual(summary.run_dir_of_log(self.path("plain.log")), self.path("plain"))

    def test_neither_summary_nor_log(self):
        with self.assertRaises(FileNotFoundError):
            summary.run_summary(self.path("nothing"))


class SolverLogTest(TempDirTest):
    def setUp(self):
        super().setUp()
        self.log = self.path("run.log")
        with open(self.log, "w") as f:
            f.write(LOG)
        self.s = solver_log.summary_from_log(self.log)

    def test_run_and_particles(self):
        s = self.s
        self.assertEqual((s["dimension"], s["ranks"], s["case_name"]), (2, 2, "multi"))
        self.assertEqual(s["particles"], {"total": 3576, "fluid": 2000, "wall_layer": 576, "dummy": 1000})
        self.assertEqual(s["levels"], [0.002, 0.004, 0.008])
        self.assertEqual((s["field_files"], s["output_dir"]), (11, "runs/x"))

    def test_steps_of_a_restarted_run(self):
        self.assertEqual((self.s["steps"], self.s["steps_run"]), (100, 80))
        self.assertEqual(self.s["restart"]["step"], 20)

    def test_seconds_per_step_leaves_out_the_output(self):
        self.assertAlmostEqual(self.s["seconds_per_step"], (1.26 - 0.060) / 80, places=15)

    def test_phases_and_the_other_numbers(self):
        p = self.s["phases"]
        self.assertEqual(list(p), ["neighbours", "halo", "operators", "ppe_assembly", "ppe_solve", "output", "other"])
        self.assertEqual((p["ppe_solve"]["min_s"], p["ppe_solve"]["avg_s"], p["ppe_solve"]["max_s"]), (0.4, 0.42, 0.44))
        self.assertAlmostEqual(p["neighbours"]["share"], 0.10)
        s = self.s
        self.assertEqual((s["wall_seconds"], s["cpu_core_seconds"]), (1.26, 2.5))
        self.assertEqual(s["ppe"]["iterations_per_step"], 10.5)
        self.assertEqual(s["memory"], {"peak_mb_max_per_rank": 49.4, "bytes_per_particle": 76654.0,
                                       "bytes_per_particle_above_startup": 5923.0})
        self.assertEqual((s["balance"]["max_imbalance"], s["balance"]["rebalances"]), (1.095, 5))
        self.assertEqual((s["halo"]["ghosts_sent"], s["halo"]["ghosts_sent_max_per_rank"]), (376, 212))
        self.assertEqual(s["collisions"], {"corrected": 12, "kinetic_energy_change": -0.5,
                                           "solid_contacts_energy": -0.1})

    def test_header(self):
        h = solver_log.header(self.log)
        self.assertTrue(h["command"].startswith("mpirun -np 2 build/mrmps"))
        self.assertEqual(h["load"], "1.50 1.20 0.90")

    def test_a_log_without_summary(self):
        with open(self.log, "w") as f:
            f.write(LOG.split("Wall time per phase")[0].replace("mrmps 0.1.0:", "started:"))
        with self.assertRaises(ValueError):
            solver_log.summary_from_log(self.log)


class RecordsTest(TempDirTest):
    def test_flat_row_of_a_summary(self):
        r = records.flatten(summary_record())
        self.assertEqual((r["particles"], r["ranks"], r["dim"], r["steps"], r["l0"]), (13304, 2, 2, 40, 0.002))
        self.assertEqual(r["s_per_step"], 0.05)  # the summary's number, not wall / steps
        self.assertEqual((r["ppe_it"], r["b_per_particle_above"], r["halo_sent_max"]), (6.9, 1900.0, 600))
        self.assertEqual((r["neigh_min_s"], r["neigh_avg_s"], r["neigh_max_s"]), (0.3, 0.4, 0.5))
        self.assertAlmostEqual(r["other_avg_s"], 0.1)  # "operators" has a column of its own
        self.assertAlmostEqual(r["ops_avg_s"], 0.2)
        self.assertAlmostEqual(records.ms_per_step(r, "solve"), 1e3 * 1.2 / 40)
        self.assertTrue(math.isnan(r["load1"]))
        self.assertEqual(r["summary"]["neighbours"]["per_particle"], 40.1)
        self.assertNotIn("summary", records.csv_row(r))

    def test_a_missing_phase_is_nan_and_other_zero(self):
        s = summary_record()
        s["phases"] = {"ppe_solve": s["phases"]["ppe_solve"]}
        r = records.flatten(s)
        self.assertTrue(math.isnan(r["halo_avg_s"]))
        self.assertEqual(r["other_max_s"], 0.0)

    def test_csv_row_per_step(self):
        row = records.csv_row(records.flatten(summary_record()))
        self.assertEqual(list(row), records.COLUMNS)
        self.assertEqual((row["s_per_step"], row["solve_avg_s_per_step"], row["particles"]), ("0.05", "0.03", 13304))

    def test_row_of_a_log_has_its_header(self):
        log = self.path("r.log")
        with open(log, "w") as f:
            f.write(LOG)
        r = records.for_log(log)
        self.assertEqual((r["load"], r["load1"], r["log"]), ("1.50 1.20 0.90", 1.5, log))
        self.assertAlmostEqual(r["other_avg_s"], 0.31)
        self.assertAlmostEqual(r["ops_avg_s"], 0.06)

    def test_row_of_a_run_directory_reads_its_summary(self):
        run = self.path("run")
        write_summary(run, summary_record(seconds_per_step=0.125))
        self.assertEqual(records.for_run(run)["s_per_step"], 0.125)
        self.assertEqual(records.for_run(run)["log"], "")  # no log beside it
