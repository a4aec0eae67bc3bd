"""mrmps_post.series: probes, gauges and bodies of series.h5."""
import numpy as np

from mrmps_post import series
from synthetic import TempDirTest, write_series


class SeriesTest(TempDirTest):
    def setUp(self):
        super().setUp()
        self.data = write_series(self.dir)
        self.s = series.read_series(self.dir)

    def test_names_by_kind(self):
        self.assertEqual(self.s.names("probes"), ["P1"])
        self.assertEqual(self.s.names("gauges"), ["G1", "G2"])
        self.assertEqual(self.s.names("bodies"), ["B"])

    def test_rows_are_the_written_ones(self):
        np.testing.assert_array_equal(self.s.probe("P1")["pressure"], self.data["P1"]["pressure"])
        np.testing.assert_array_equal(self.s.gauge("G2").time, [0.0, 0.1])
        np.testing.assert_array_equal(self.s.body("B")["position"], np.arange(12.0).reshape(4, 3))

    def test_attributes(self):
        self.assertEqual(self.s.probe("P1").scalar("reference_pressure"), 2864.52)
        self.assertEqual(self.s.body("B").scalar("mass"), 2.5)
        np.testing.assert_array_equal(self.s.gauge("G2").point(), [0.4, 0.0, 0.0])
        self.assertTrue(np.isnan(self.s.gauge("G1").scalar("reference_pressure")))

    def test_a_missing_group_names_the_ones_there(self):
        self.assertIsNone(self.s.get("probes", "P9"))
        with self.assertRaises(KeyError) as e:
            self.s.probe("P9")
        self.assertIn("no probe 'P9'", e.exception.args[0])
        self.assertIn("has: P1", e.exception.args[0])
        with self.assertRaises(KeyError) as e:
            self.s.body("X")
        self.assertIn("has: B", e.exception.args[0])

    def test_all_groups_kind_by_kind(self):
        self.assertEqual([(g.kind, g.name) for g in self.s.all_groups()],
                         [("probes", "P1"), ("gauges", "G1"), ("gauges", "G2"), ("bodies", "B")])

    def test_a_run_without_series(self):
        self.assertTrue(series.has_series(self.dir))
        other = self.path("other")
        self.assertFalse(series.has_series(other))
        with self.assertRaises(FileNotFoundError):
            series.read_series(other)
