"""mrmps_post.case: parameters and geometry from resolved.yaml; mrmps_post.nested."""
import numpy as np

from mrmps_post import case, nested
from synthetic import RESOLVED, TempDirTest


class CaseTest(TempDirTest):
    def setUp(self):
        super().setUp()
        with open(self.path("resolved.yaml"), "w") as f:
            f.write(RESOLVED)
        self.c = case.read_case(self.dir)

    def test_indexed_maps_become_lists(self):
        p = case.read_resolved(self.dir)
        self.assertIsInstance(p["geometry"]["fluid"], list)
        self.assertEqual(len(p["geometry"]["fluid"]), 2)
        self.assertEqual(p["geometry"]["periodic"], ["y"])
        self.assertIsInstance(p["kernel"], dict)  # a map of names stays a map

    def test_tank_and_boxes(self):
        np.testing.assert_array_equal(self.c.tank.min, [0, 0, -0.05])
        np.testing.assert_array_equal(self.c.tank.max, [3.24, 1, 1])
        self.assertEqual(self.c.tank_layers, 3)
        np.testing.assert_allclose(self.c.tank.centre, [1.62, 0.5, 0.475])
        self.assertEqual(len(self.c.fluid), 2)
        np.testing.assert_allclose(self.c.column().size, [1.2, 1, 0.55])
        np.testing.assert_array_equal(self.c.obstacles[0].min, [0.66, 0.3, 0])

    def test_water_height_above_the_floor(self):
        self.assertEqual(self.c.fluid_top(), 0.55)
        self.assertAlmostEqual(self.c.fluid_height(), 0.60)

    def test_resolution(self):
        self.assertEqual(self.c.spacing, 0.04)
        self.assertEqual([z.spacing for z in self.c.zones], [0.01, 0.02])
        self.assertEqual(self.c.levels, [0.01, 0.02, 0.04])

    def test_fluid_and_dimension(self):
        self.assertEqual((self.c.dimension, self.c.vertical), (3, 2))
        self.assertEqual((self.c.density, self.c.g), (998.0, 9.8))
        self.assertEqual(self.c.periodic, (1,))
        self.assertEqual(self.c.reference_height, 0.55)
        self.assertEqual(self.c.end_time, 2.0)

    def test_probes_gauges_bodies(self):
        self.assertEqual(list(self.c.probes), ["P1", "P2"])
        np.testing.assert_array_equal(self.c.probes["P2"], [0.82, 0.471, 0.061])
        np.testing.assert_array_equal(self.c.gauges["H1"], [0.496, 0.5])
        self.assertEqual(self.c.body("cylinder")["radius"], 0.055)
        with self.assertRaises(KeyError):
            self.c.body("box")

    def test_missing_file(self):
        with self.assertRaises(FileNotFoundError):
            case.read_case(self.path("nowhere"))
        with self.assertRaises(SystemExit) as e:
            case.read_case_or_exit(self.path("nowhere"), "front", "--column-width")
        self.assertRegex(str(e.exception.code), r"^front: .*resolved.yaml does not exist.*; give --column-width$")
        self.assertEqual(case.read_case_or_exit(self.dir, "front").dimension, 3)

    def test_nested_lookup_through_lists(self):
        p = case.read_resolved(self.dir)
        self.assertEqual(nested.lookup(p, "geometry.fluid.1.max.0"), 3.0)
        self.assertEqual(nested.lookup(p, "particles.spacing"), 0.04)
        with self.assertRaises(KeyError):
            nested.lookup(p, "particles.size")
        with self.assertRaises(IndexError):
            nested.lookup(p, "geometry.fluid.5")
