"""mrmps_post.validation: the experimental CSV reader and its default directory."""
import argparse
import os

import numpy as np

from mrmps_post import paths, validation
from synthetic import TempDirTest


class TableTest(TempDirTest):
    def write(self, name, text):
        with open(self.path(name), "w") as f:
            f.write(text)

    def test_columns_by_header_name(self):
        self.write("front.csv", "T_t_sqrt_2g_over_L,Z_x_over_L\n0.5,1.25\n1.0,1.75\n2.0,2.5\n")
        t = validation.read_table(self.dir, "front.csv")
        self.assertEqual(t.names, ["T_t_sqrt_2g_over_L", "Z_x_over_L"])
        np.testing.assert_array_equal(t.column("Z_x_over_L"), [1.25, 1.75, 2.5])
        self.assertEqual(t.rows.shape, (3, 2))

    def test_names_with_dots_and_brackets_are_kept(self):
        self.write("h.csv", "t_s,H_x0.496_m(file_H3)\n0,0.0\n0.01,0.002\n")
        t = validation.read_table(self.dir, "h.csv")
        np.testing.assert_array_equal(t.column("H_x0.496_m(file_H3)"), [0.0, 0.002])

    def test_one_row_is_still_a_table(self):
        self.write("one.csv", "a,b\n1,2\n")
        self.assertEqual(validation.read_table(self.dir, "one.csv").rows.shape, (1, 2))

    def test_missing_column_and_file(self):
        self.write("front.csv", "a,b\n1,2\n")
        with self.assertRaises(KeyError) as e:
            validation.read_table(self.dir, "front.csv").column("c")
        self.assertIn("has: a, b", e.exception.args[0])
        with self.assertRaises(FileNotFoundError) as e:
            validation.read_table(self.dir, "absent.csv")
        self.assertIn("--validation", e.exception.args[0])


class DefaultDirectoryTest(TempDirTest):
    def test_beside_the_project_root(self):
        self.assertEqual(validation.default_dir(),
                         os.path.normpath(os.path.join(paths.PROJECT_ROOT, "..", "shared", "validation")))
        self.assertTrue(os.path.isdir(os.path.join(paths.PROJECT_ROOT, "scripts", "mrmps_post")))

    def test_option(self):
        ap = argparse.ArgumentParser()
        validation.add_option(ap)
        self.assertEqual(ap.parse_args([]).validation, validation.default_dir())
        self.assertEqual(ap.parse_args(["--validation", self.dir]).validation, self.dir)
