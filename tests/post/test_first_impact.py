"""The first-impact measure of scripts/dambreak_3d.py on made-up signals."""
import unittest

import numpy as np

import dambreak_3d


class FirstImpact(unittest.TestCase):
    def setUp(self):
        self.te = np.linspace(0.0, 8.0, 321)
        self.pe = np.where(self.te > 2.6, 0.7, 0.0)  # a jump to 0.7 at tau 2.6

    def test_a_late_slow_rise(self):
        tau = np.linspace(0.0, 8.0, 801)
        p = np.clip((tau - 2.805) * 0.2, 0.0, 0.6)  # passes 0.3 at tau 4.305
        imp = dambreak_3d.first_impact(tau, p, self.te, self.pe)
        self.assertAlmostEqual(imp["rise"], 4.31, places=6)
        self.assertAlmostEqual(imp["rise_exp"], 2.625, places=6)
        self.assertAlmostEqual(imp["peak"], 0.079, places=9)  # at tau 3.2, the window's end
        self.assertAlmostEqual(imp["peak_exp"], 0.7)
        self.assertIn("never", dambreak_3d.impact_line("r", dambreak_3d.first_impact(tau, 0 * p, self.te, self.pe)))

    def test_the_experiment_against_itself(self):
        imp = dambreak_3d.first_impact(self.te, self.pe, self.te, self.pe)
        self.assertEqual(imp["rise"], imp["rise_exp"])
        self.assertIn("(+0.00)", dambreak_3d.impact_line("exp", imp))
        self.assertIn("(+0.0%)", dambreak_3d.impact_line("exp", imp))


if __name__ == "__main__":
    unittest.main()
