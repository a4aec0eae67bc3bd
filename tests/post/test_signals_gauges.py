"""mrmps_post.signals (peaks, running means) and mrmps_post.gauges (the level from a field file)."""
import math
import unittest

import numpy as np

from mrmps_post.gauges import gauge_level
from mrmps_post.signals import peak, running_mean


class SignalsTest(unittest.TestCase):
    def test_peak_in_a_window_first_of_equal_peaks(self):
        t = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
        p = np.array([5.0, 1.0, 3.0, 3.0, 9.0])
        self.assertEqual(peak(t, p), (9.0, 4.0))
        self.assertEqual(peak(t, p, 1.0, 3.5), (3.0, 2.0))
        value, when = peak(t, p, 10, 11)
        self.assertTrue(math.isnan(value) and math.isnan(when))

    def test_running_mean_on_uneven_times(self):
        t = np.array([0.0, 0.1, 0.15, 0.4])
        p = np.array([1.0, 2.0, 4.0, 8.0])
        m = running_mean(t, p, 0.2)  # window +-0.1 s
        np.testing.assert_allclose(m, [(1 + 2) / 2, (1 + 2 + 4) / 3, (2 + 4) / 2, 8.0])


class GaugeLevelTest(unittest.TestCase):
    def column(self, zs, x=0.5, size=0.1, kind=0):
        pos = np.zeros((len(zs), 3))
        pos[:, 0], pos[:, 2] = x, zs
        return pos, np.full(len(zs), kind), np.full(len(zs), size)

    def test_a_connected_column_ends_half_a_size_above_its_top(self):
        pos, kind, size = self.column([0.05, 0.15, 0.25])
        self.assertAlmostEqual(gauge_level(pos, kind, size, (0.5, 0.0), 0.0), 0.30)

    def test_a_gap_ends_the_column(self):
        pos, kind, size = self.column([0.05, 0.15, 0.55])
        self.assertAlmostEqual(gauge_level(pos, kind, size, (0.5, 0.0), 0.0), 0.20)

    def test_only_fluid_near_the_line_counts(self):
        pos, kind, size = self.column([0.05, 0.15])
        far, kf, sf = self.column([0.25, 0.35], x=0.7)
        wall, kw, sw = self.column([0.25], kind=1)
        level = gauge_level(np.vstack([pos, far, wall]), np.concatenate([kind, kf, kw]),
                            np.concatenate([size, sf, sw]), (0.5, 0.0), 0.0)
        self.assertAlmostEqual(level, 0.20)

    def test_dry_line_stays_at_the_floor(self):
        pos, kind, size = self.column([0.5])
        self.assertEqual(gauge_level(pos, kind, size, (0.5, 0.0), 0.0), 0.0)

    def test_2d_uses_y_as_the_vertical(self):
        pos = np.array([[0.3, 0.05, 0.0], [0.3, 0.15, 0.0]])
        self.assertAlmostEqual(gauge_level(pos, np.zeros(2), np.full(2, 0.1), (0.3,), 0.0, dim=2), 0.20)
