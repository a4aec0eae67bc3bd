"""mrmps_post.fields: the list of frames, the nearest frame, reading frames and crash.h5."""
import os

import numpy as np

from mrmps_post import fields
from synthetic import TempDirTest, frame_datasets, write_fields, write_h5

TIMES = [0.0, 0.25, 0.5, 0.75]  # exactly representable: 0.375 is a true tie


class FrameListTest(TempDirTest):
    def setUp(self):
        super().setUp()
        write_fields(self.dir, TIMES)
        # Not outputs: an unfinished write and a file of another name.
        open(self.path("fields", "000004.h5.tmp"), "w").close()
        write_h5(self.path("fields", "notes.h5"), {"x": [1]}, {"time": 9.0})

    def test_field_files_are_the_numbered_files_in_order(self):
        names = [os.path.basename(f) for f in fields.field_files(self.dir)]
        self.assertEqual(names, ["000000.h5", "000001.h5", "000002.h5", "000003.h5"])

    def test_frames_carry_time_step_and_index(self):
        found = fields.frames(self.dir)
        self.assertEqual([f.time for f in found], TIMES)
        self.assertEqual([f.step for f in found], [0, 10, 20, 30])
        self.assertEqual([f.index for f in found], [0, 1, 2, 3])

    def test_nearest_frame_picks_the_closest_time(self):
        self.assertEqual(fields.nearest_frame(self.dir, 0.3).index, 1)
        self.assertEqual(fields.nearest_frame(self.dir, 0.6).index, 2)
        self.assertEqual(fields.nearest_frame(self.dir, 5.0).index, 3)
        self.assertEqual(fields.nearest_frame(self.dir, -1.0).index, 0)

    def test_a_tie_goes_to_the_earlier_frame(self):
        self.assertEqual(fields.nearest_frame(self.dir, 0.375).index, 1)
        self.assertEqual(fields.nearest_frame(self.dir, 0.625).index, 2)

    def test_nearest_of_a_list_is_independent_of_the_run(self):
        found = fields.frames(self.dir)
        self.assertIs(fields.nearest(found[2:], 0.0), found[2])
        with self.assertRaises(ValueError):
            fields.nearest([], 0.0)

    def test_read_nearest_reads_that_file(self):
        f = fields.read_nearest(self.dir, 0.49, ("velocity",))
        self.assertEqual((f["time"], f["step"]), (0.5, 20))
        np.testing.assert_array_equal(f["velocity"], np.full((8, 3), 2.0))

    def test_frames_between_keeps_the_window(self):
        self.assertEqual([f.time for f in fields.frames_between(self.dir, 0.25, 0.5)], [0.25, 0.5])

    def test_first_and_last(self):
        self.assertEqual(fields.read_first(self.dir, ("id",))["time"], 0.0)
        self.assertEqual(fields.read_last(self.dir, ("id",))["step"], 30)


class ReadFrameTest(TempDirTest):
    def test_every_dataset_by_default_with_types_kept(self):
        d = frame_datasets(5, shift=1.0, seed=3)
        write_h5(self.path("fields", "000000.h5"), d, {"time": 0.5, "step": np.int64(7)})
        f = fields.read_frame(self.path("fields", "000000.h5"))
        self.assertEqual(set(f) - {"time", "step"}, set(d))
        self.assertEqual(f["kind"].dtype, np.int32)
        np.testing.assert_array_equal(f["position"], d["position"])
        self.assertEqual((f["time"], f["step"]), (0.5, 7))

    def test_a_missing_dataset_is_named(self):
        write_h5(self.path("a.h5"), {"position": np.zeros((2, 3))}, {"time": 0.0})
        with self.assertRaises(KeyError) as e:
            fields.read_frame(self.path("a.h5"), ("position", "pressure"))
        self.assertIn("pressure", e.exception.args[0])
        self.assertIn("has: position", e.exception.args[0])

    def test_without_attributes_time_is_nan_and_step_minus_one(self):
        write_h5(self.path("a.h5"), {"id": np.arange(3)}, {})
        f = fields.read_frame(self.path("a.h5"))
        self.assertTrue(np.isnan(f["time"]))
        self.assertEqual(f["step"], -1)

    def test_by_id_orders_the_rows(self):
        write_h5(self.path("a.h5"), frame_datasets(6, seed=1), {"time": 0.0})
        f = fields.by_id(fields.read_frame(self.path("a.h5")), ("id", "pressure"))
        np.testing.assert_array_equal(f["id"], np.arange(6))
        np.testing.assert_array_equal(f["pressure"], np.arange(6) * 10.0)

    def test_no_field_files(self):
        self.assertEqual(fields.frames(self.dir), [])
        with self.assertRaises(FileNotFoundError):
            fields.nearest_frame(self.dir, 0.0)
        with self.assertRaises(FileNotFoundError):
            fields.read_last(self.dir)

    def test_crash_file(self):
        self.assertIsNone(fields.read_crash(self.dir))
        write_h5(self.path("crash.h5"), frame_datasets(4), {"time": 0.3, "step": np.int64(16)})
        c = fields.read_crash(self.dir, ("kind",))
        self.assertEqual((c["time"], c["step"], len(c["kind"])), (0.3, 16, 4))

    def test_dataset_rows(self):
        write_h5(self.path("a.h5"), {"position": np.zeros((4, 3)), "id": np.arange(4), "scalar": 1.0},
                 {"step": 3})
        rows, attrs = fields.dataset_rows(self.path("a.h5"))
        self.assertEqual(rows, {"position": 4, "id": 4, "scalar": 1})
        self.assertEqual(attrs["step"], 3)
