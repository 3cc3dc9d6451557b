"""The study page's tooling (scripts/page_regions.py, study-tables.py, reading-study.py), without runs:
regions are rewritten and nothing else, a page asking for a table nobody makes is refused untouched,
and every region of docs/reproduction.md is one that the scripts make, so scripts/study.sh regenerates
all of the page's tables.

    python3 tests/scripts/study_page_test.py [SOURCE_DIR]
"""
import csv
import importlib.util
import os
import re
import sys
import tempfile
import unittest

ROOT = os.path.abspath(sys.argv.pop(1)) if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from page_regions import fill_regions, slug  # noqa: E402


def load_script(name):
    spec = importlib.util.spec_from_file_location(name.replace("-", "_"), os.path.join(ROOT, "scripts", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


PAGE = """# A page

Prose that stays.

<!-- t one -->
old one
<!-- end t -->

<!-- t other/two -->
old two
<!-- end t -->

<!-- u one -->
another writer's
<!-- end u -->
"""


class FillRegions(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.page = os.path.join(self.dir.name, "page.md")
        with open(self.page, "w") as f:
            f.write(PAGE)

    def tearDown(self):
        self.dir.cleanup()

    def text(self):
        with open(self.page) as f:
            return f.read()

    def test_replaces_only_the_owned_regions_of_its_tag_and_keeps_the_prose(self):
        count = fill_regions(self.page, "t", {"one": "new one\n\n", "other/two": lambda: "new two"})
        self.assertEqual(count, 2)
        expected = (PAGE.replace("old one", "new one").replace("old two", "new two"))
        self.assertEqual(self.text(), expected)
        self.assertFalse(os.path.exists(self.page + ".partial"))
        # A writer owning a prefix leaves the other regions of the tag as they are.
        fill_regions(self.page, "t", {"other/two": "third"}, owns=lambda name: name.startswith("other/"))
        self.assertIn("new one", self.text())
        self.assertIn("third", self.text())
        self.assertIn("another writer's", self.text())

    def test_a_region_nobody_makes_is_refused_before_anything_is_written(self):
        with self.assertRaises(ValueError) as raised:
            fill_regions(self.page, "t", {"one": "new one"})
        self.assertIn("other/two", str(raised.exception))
        self.assertEqual(self.text(), PAGE)

    def test_slug(self):
        self.assertEqual(slug("parade, swarm 0.7-1.3 km east"), "parade-swarm-0-7-1-3-km-east")
        self.assertEqual(slug("parade 150/50 Mbps"), "parade-150-50-mbps")


class ThePagesRegions(unittest.TestCase):
    def setUp(self):
        with open(os.path.join(ROOT, "docs", "reproduction.md")) as f:
            self.page = f.read()

    def test_every_reading_study_region_is_made_by_a_study_that_study_sh_runs(self):
        reading = load_script("reading-study")
        with open(os.path.join(ROOT, "scripts", "study.sh")) as f:
            study_sh = f.read()
        asked = re.findall(r"<!-- reading-study (\S+) -->\n", self.page)
        self.assertTrue(asked)
        for name in asked:
            study = name.split("/")[0]
            self.assertIn(name, reading.region_names(study), name)
            self.assertRegex(study_sh, r"\n\s*reading " + study + r"\b", f"study.sh does not run {study}")
        self.assertEqual(len(re.findall(r"<!-- end reading-study -->", self.page)), len(asked))

    def test_every_study_table_region_is_made_by_study_tables(self):
        tables = load_script("study-tables").make_tables("/nonexistent")
        asked = re.findall(r"<!-- study-table (\S+) -->\n", self.page)
        self.assertTrue(asked)
        for name in asked:
            self.assertIn(name, tables, name)
        self.assertEqual(len(re.findall(r"<!-- end study-table -->", self.page)), len(asked))


class StudyTables(unittest.TestCase):
    """A table cell from a sweep.csv row: mean ± ci95, "–" without values, and the count where some runs
    have none."""

    def test_cells(self):
        tables = load_script("study-tables")
        row = {"runs_complete": "5", "x_mean": "0.123", "x_ci95": "0.04", "x_n": "5",
               "y_mean": "", "y_ci95": "", "y_n": "0", "z_mean": "12.0", "z_ci95": "3.0", "z_n": "2"}
        self.assertEqual(tables.cell(row, "x", 2), "0.12 ± 0.04")
        self.assertEqual(tables.cell(row, "y", 1), "–")
        self.assertEqual(tables.cell(row, "z", 1), "12.0 ± 3.0 (2 of 5)")


class AnticipationTable(unittest.TestCase):
    """The anticipation study's own numbers, computed from each run's recorded outputs: a class's
    satisfied fraction averaged over a window of time after the swarm starts, and the worst recovery."""

    def setUp(self):
        self.tables = load_script("study-tables")
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def test_the_window_counts_only_its_steps_with_users_of_the_class(self):
        path = os.path.join(self.dir.name, "timeseries.csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["time_s", "users_premium", "users_regular", "satisfied_frac_premium", "satisfied_frac_regular"])
            # The swarm starts at t = 1800 s (a warm-up): the window [1, 3] s is t = 1801-1803 s.
            w.writerows([[1800.0, 5, 5, 0.0, 0.0], [1801.0, 5, 0, 1.0, 0.0], [1802.0, 5, 4, 0.5, 0.25],
                         [1803.0, 0, 4, 0.0, 0.75], [1804.0, 5, 5, 0.0, 0.0]])
        got = self.tables.window_satisfied(path, 1800.0, (1.0, 3.0))
        self.assertAlmostEqual(got["premium"], 0.75)
        self.assertAlmostEqual(got["regular"], 0.5)
        self.assertEqual(self.tables.window_satisfied(path, 1800.0, (10.0, 20.0)), {"premium": None, "regular": None})

    def test_mean_ci95_is_collects(self):
        mean, ci = self.tables.mean_ci95([0.5, 0.7, 0.6, 0.9, 0.8])
        self.assertAlmostEqual(mean, 0.7)
        self.assertAlmostEqual(ci, 2.776445 * 0.158113883 / 5 ** 0.5, places=6)
        self.assertEqual(self.tables.mean_ci95([0.3]), (0.3, 0.0))
        self.assertEqual(self.tables.window_cell([0.5, None, 0.7]), "0.60 ± 1.27 (2 of 3)")
        self.assertEqual(self.tables.window_cell([None]), "–")

    def test_worst_recovery(self):
        def run(before, recovery_s):
            return {"recovery": [{"time_s": 150.0, "premium": {"before_satisfied_frac": before, "recovery_s": recovery_s},
                                  "regular": {"before_satisfied_frac": None, "recovery_s": None}}]}
        cell = self.tables.worst_recovery_cell
        self.assertEqual(cell([run(1.0, 3.0), run(0.9, 12.5), run(1.0, 0.0)], "premium"), "12.5")
        self.assertEqual(cell([run(1.0, 3.0), run(0.9, None)], "premium"), "3.0; not back in 1 of 2")
        self.assertEqual(cell([run(0.9, None)], "premium"), "not back in 1 of 1")
        self.assertEqual(cell([run(1.0, 3.0)], "regular"), "–")  # nobody satisfied before: nothing to recover
        self.assertEqual(cell([run(1.0, 3.0), run(None, None)], "premium"), "3.0 (1 of 2)")
        self.assertEqual(cell([{"recovery": []}], "premium"), "–")  # no failure

    def test_every_crowd_of_the_table_is_a_shipped_sweep_that_study_sh_runs(self):
        with open(os.path.join(ROOT, "scripts", "study.sh")) as f:
            study_sh = f.read()
        for name, _, window_s in self.tables.ANTICIPATION_CROWDS:
            self.assertTrue(os.path.exists(os.path.join(ROOT, "routes", "study", name + ".sweep.toml")), name)
            self.assertRegex(study_sh, r"routes/study/" + name + r"\b", f"study.sh does not run {name}")
            self.assertLess(window_s[0], window_s[1], name)

    def test_the_anticipation_crowds_are_what_their_script_writes(self):
        import subprocess
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "make-anticipation-crowds.py"),
                        "--root", self.dir.name], check=True, stdout=subprocess.DEVNULL)
        for name in ("fast-turn", "stop-go"):
            relative = os.path.join("routes", "anticipation", name + ".rou.xml")
            with open(os.path.join(self.dir.name, relative)) as a, open(os.path.join(ROOT, relative)) as b:
                self.assertEqual(a.read(), b.read(), relative)


if __name__ == "__main__":
    unittest.main(verbosity=2)
