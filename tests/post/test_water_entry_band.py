"""The SPH-BEM band check of scripts/water_entry.py on curves made up for the test."""
import unittest

import numpy as np

import water_entry


class BandCheck(unittest.TestCase):
    def setUp(self):
        self.tau = np.linspace(0.0, 2.0, 201)
        self.sph = np.column_stack([self.tau, 1.5 * self.tau])  # depth 1.5 tau
        self.bem = np.column_stack([self.tau, 1.4 * self.tau])

    def test_inside_the_band_is_zero(self):
        b = water_entry.band_check(1.45 * self.tau, self.tau, self.sph, self.bem)
        self.assertEqual(b["to_1D"], 0.0)
        self.assertEqual(b["to_2D"], 0.0)

    def test_distance_below_the_band(self):
        depth = 1.4 * self.tau - 0.05  # 0.05 D below the lower (BEM) edge everywhere
        b = water_entry.band_check(depth, self.tau, self.sph, self.bem)
        self.assertAlmostEqual(b["to_1D"], 0.05, places=12)
        # beyond 1 D the largest relative distance is at the shallowest deep sample
        deep = depth > 1.0
        self.assertAlmostEqual(b["to_2D"], np.max(0.05 / (1.4 * self.tau[deep])), places=12)
        self.assertLessEqual(b["deepest"], 2.0)

    def test_above_the_band_is_measured_from_the_upper_edge(self):
        b = water_entry.band_check(1.6 * self.tau, self.tau, self.sph, self.bem)
        deep = (1.6 * self.tau > 1.0) & (1.6 * self.tau <= 2.0)
        self.assertAlmostEqual(b["to_2D"], np.max(0.1 / 1.5 * np.ones(deep.sum())), places=12)

    def test_no_overlap_gives_none(self):
        self.assertIsNone(water_entry.band_check(self.tau, self.tau + 5.0, self.sph, self.bem))


if __name__ == "__main__":
    unittest.main()
