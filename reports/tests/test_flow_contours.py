#!/usr/bin/python3
"""flow_contours: the density grid reader against a hand-written file, the contour levels, and a
rendered figure from a run folder holding only density_grid.csv.

    /usr/bin/python3 reports/tests/test_flow_contours.py
"""

import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from shockbench_reports import flow_contours  # noqa: E402

GRID = "nx,ny,x0,x1,y0,y1\n3,2,0,3,0,1\n1,2,nan\n4,5,6\n"


class FlowContours(unittest.TestCase):
    def test_reads_the_grid_with_its_extent_and_nan_cells(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "density_grid.csv")
            with open(path, "w") as f:
                f.write(GRID)
            xe, ye, rho = flow_contours.read_density_grid(path)
            self.assertEqual(rho.shape, (2, 3))
            self.assertEqual(list(xe), [0.0, 1.0, 2.0, 3.0])
            self.assertEqual(list(ye), [0.0, 0.5, 1.0])
            self.assertTrue(math.isnan(rho[0, 2]))
            self.assertEqual(rho[1, 0], 4.0)
            levels = flow_contours.contour_levels(rho, 6)
            self.assertEqual(list(levels), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0])

    def test_renders_a_run_without_snapshots(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "density_grid.csv"), "w") as f:
                f.write(GRID)
            out = flow_contours.render([d], os.path.join(d, "c.png"))
            self.assertGreater(os.path.getsize(out), 1000)

    def test_rejects_a_file_that_is_not_a_grid(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "density_grid.csv")
            with open(path, "w") as f:
                f.write("x,rho\n1,2\n")
            with self.assertRaises(ValueError):
                flow_contours.read_density_grid(path)


if __name__ == "__main__":
    unittest.main()
