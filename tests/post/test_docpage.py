"""Marker replacement of mrmps_post.docpage on a small synthetic page."""
import unittest

from mrmps_post import docpage

PAGE = """# Page

Hand-written text | with a pipe.

<!-- summary: main -->
| case | compared with | today | target | status |
|---|---|---|---|---|
| Tank | rho g H | -0.1% | 2% | pass |
| Front | `a|b` data | 3% | 5% | pass |
| Long run | experiment | 9% | 5% | **fail** |
<!-- end summary -->

## One

<!-- table: one -->
| x | y |
|---|---|
| 1 | 2 |
<!-- end table -->

Text between.

<!-- table: mystery -->
| old |
|---|
<!-- end table -->

The end.
"""


class TestTables(unittest.TestCase):
    def test_marked_block_replaced_rest_untouched(self):
        r = docpage.replace_tables(PAGE, {"one": "| x | y |\n|---|---|\n| 3 | 4 |\n| 5 | 6 |\n"})
        self.assertEqual(r.replaced, ["one"])
        self.assertEqual(list(r.changed), ["one"])
        self.assertEqual(r.before["one"], "## One")
        self.assertIn("<!-- table: one -->\n| x | y |\n|---|---|\n| 3 | 4 |\n| 5 | 6 |\n<!-- end table -->", r.text)
        self.assertNotIn("| 1 | 2 |", r.text)
        # Every line outside the block is as it was.
        old, new = PAGE.split("\n"), r.text.split("\n")
        i = old.index("<!-- table: one -->")
        self.assertEqual(old[:i + 1], new[:i + 1])
        j = old.index("<!-- end table -->")
        self.assertEqual(old[j:], new[i + 5:])

    def test_unknown_marker_reported_and_kept(self):
        r = docpage.replace_tables(PAGE, {"one": "| x |\n|---|\n", "nowhere": "| z |\n"})
        self.assertEqual(r.unknown, ["mystery"])
        self.assertEqual(r.unused, ["nowhere"])
        self.assertIn("<!-- table: mystery -->\n| old |\n|---|\n<!-- end table -->", r.text)

    def test_no_tables_no_change(self):
        r = docpage.replace_tables(PAGE, {})
        self.assertEqual(r.text, PAGE)
        self.assertEqual(r.unknown, ["one", "mystery"])

    def test_broken_markers(self):
        with self.assertRaises(docpage.MarkerError):
            docpage.blocks("<!-- table: a -->\n| x |\n")
        with self.assertRaises(docpage.MarkerError):
            docpage.blocks("| x |\n<!-- end table -->\n")
        with self.assertRaises(docpage.MarkerError):
            docpage.blocks("<!-- table: a -->\n<!-- end table -->\n<!-- table: a -->\n<!-- end table -->\n")
        with self.assertRaises(docpage.MarkerError):
            docpage.blocks("<!-- table: a -->\n<!-- table: b -->\n<!-- end table -->\n<!-- end table -->\n")


class TestSummary(unittest.TestCase):
    def test_rows_replaced_by_key_others_kept(self):
        rows = {"Tank | rho g H": {"today": "-0.2%", "status": "pass"},
                "Front | `a|b` data": {"today": "6%", "status": "**fail**"},
                "Gone | nothing": {"today": "1"}}
        r = docpage.replace_rows(PAGE, "main", rows)
        self.assertEqual(r.replaced, ["Tank | rho g H", "Front | `a|b` data"])
        self.assertEqual(r.unknown, ["Long run | experiment"])
        self.assertEqual(r.unused, ["Gone | nothing"])
        self.assertEqual(r.changed, {"Tank | rho g H: today": ("-0.1%", "-0.2%"),
                                     "Front | `a|b` data: today": ("3%", "6%"),
                                     "Front | `a|b` data: status": ("pass", "**fail**")})
        self.assertIn("| Tank | rho g H | -0.2% | 2% | pass |", r.text)
        self.assertIn("| Front | `a|b` data | 6% | 5% | **fail** |", r.text)
        self.assertIn("| Long run | experiment | 9% | 5% | **fail** |", r.text)
        self.assertEqual(PAGE.replace("| Tank | rho g H | -0.1% |", "| Tank | rho g H | -0.2% |")
                         .replace("| Front | `a|b` data | 3% | 5% | pass |", "| Front | `a|b` data | 6% | 5% | **fail** |"),
                         r.text)

    def test_unchanged_values_leave_the_page_as_it_is(self):
        r = docpage.replace_rows(PAGE, "main", {"Tank | rho g H": {"today": "-0.1%", "status": "pass"}})
        self.assertEqual(r.text, PAGE)
        self.assertEqual(r.changed, {})
        t = docpage.replace_tables(PAGE, {"mystery": "| old |\n|---|"})
        self.assertEqual(t.text, PAGE)
        self.assertEqual(t.changed, {})
        self.assertEqual(t.before["mystery"].split("\n")[0], "## One")
        self.assertIn("Text between.", t.before["mystery"])

    def test_unknown_column_and_block(self):
        with self.assertRaises(docpage.MarkerError):
            docpage.replace_rows(PAGE, "main", {"Tank | rho g H": {"result": "x"}})
        with self.assertRaises(docpage.MarkerError):
            docpage.replace_rows(PAGE, "other", {})


class TestHelpers(unittest.TestCase):
    def test_page_minus(self):
        self.assertEqual(docpage.page_minus("| -4.1% | 1e-12 | 0.05-0.29 s | +0.2% | -.5 |"),
                         "| \u22124.1% | 1e-12 | 0.05-0.29 s | +0.2% | \u2212.5 |")

    def test_table_lines(self):
        self.assertEqual(docpage.table_lines("title\n\n| a |\n|---|\n| 1 |\n\nnotes | x\n"), "| a |\n|---|\n| 1 |")


if __name__ == "__main__":
    unittest.main()
