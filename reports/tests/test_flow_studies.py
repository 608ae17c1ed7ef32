#!/usr/bin/python3
"""The report's study helpers: the theta-beta-M relation of the wedge sweep against NACA Report
1135's values, the self-convergence of flow ladders on hand-made grids, and the grouping of
runs that differ in one --set override.

    /usr/bin/python3 reports/tests/test_flow_studies.py
"""

import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from shockbench_reports import flow_ladder, oblique_sweep, override_study  # noqa: E402


class FakeRun:
    def __init__(self, variant, resolution, overrides=(), metrics=None, folder=None, ok=True):
        self.case, self.dim, self.variant, self.resolution = "sod", 1, variant, resolution
        self.overrides = list(overrides)
        self.metrics = metrics or {}
        self.folder = folder
        self.ok = ok
        self.errors = []
        self.n_label = f"{resolution:g}"
        self.anchor = f"run-{variant}-{resolution}-{len(self.overrides)}"


class ObliqueSweep(unittest.TestCase):
    def test_theta_of_beta_and_theta_max_against_naca_1135(self):
        # gamma = 1.4: M = 3, beta = 37.7636 deg gives theta = 20 deg (the wedge gates' beta
        # exact); theta_max is 34.07 deg at M = 3 and 22.97 deg at M = 2 (NACA 1135 chart 2).
        theta = math.degrees(float(oblique_sweep.theta_of_beta(3.0, math.radians(37.763634))))
        self.assertAlmostEqual(theta, 20.0, delta=1e-4)
        for mach, theta_max in ((3.0, 34.07), (2.0, 22.97)):
            t, b, i = oblique_sweep.curve(mach)
            self.assertAlmostEqual(t[i], theta_max, delta=0.01)
            self.assertAlmostEqual(t[0], 0.0, delta=1e-9)  # the Mach angle: no deflection
            self.assertAlmostEqual(b[0], math.degrees(math.asin(1 / mach)), delta=1e-9)
        # Below the Mach angle there is no shock.
        self.assertTrue(math.isnan(float(oblique_sweep.theta_of_beta(3.0, math.radians(10.0)))))

    def test_points_keep_detached_runs_apart(self):
        attached = FakeRun("standard", 50, metrics={"mach": 3, "theta_deg": 20, "beta_deg": 37.9,
                                                    "beta_exact_deg": 37.76, "beta_error_deg": 0.14})
        detached = FakeRun("standard", 50, ["Case:theta_deg=25"],
                           {"mach": 2, "theta_deg": 25, "detached": True, "standoff": 0.1})
        pts = oblique_sweep.sweep_points([detached, attached, FakeRun("x", 50, ok=False)])
        self.assertEqual([p["mach"] for p in pts], [3.0, 2.0])
        self.assertIsNone(pts[1]["beta"])
        self.assertEqual(pts[1]["standoff"], 0.1)


def write_grid(path, rho):
    ny, nx = rho.shape
    with open(path, "w") as f:
        f.write(f"nx,ny,x0,x1,y0,y1\n{nx},{ny},0,{nx / 100},0,{ny / 100}\n")
        for row in rho:
            f.write(",".join("nan" if math.isnan(v) else repr(float(v)) for v in row) + "\n")


class FlowLadder(unittest.TestCase):
    def test_grid_differences_and_the_observed_order(self):
        # Three rungs at ratio 2 whose grids differ from the limit by 0.4 / n: successive
        # differences 0.4 (1/40 - 1/80) and 0.2 (1/80 - 1/160) per cell, order 1. A NaN cell (a
        # body) is left out.
        with tempfile.TemporaryDirectory() as d:
            ladder = []
            for n in (40, 80, 160):
                folder = os.path.join(d, f"n{n}")
                os.makedirs(folder)
                rho = np.full((2, 3), 1.0 + 16.0 / n)
                rho[0, 0] = math.nan
                write_grid(os.path.join(folder, "density_grid.csv"), rho)
                ladder.append(FakeRun("standard", n, metrics={"bow_shock_standoff": 0.3 + 1.0 / n},
                                      folder=folder))
            features, grid, order = flow_ladder.ladder_rows(ladder, "windtunnel-step")
            self.assertEqual([g[:2] for g in grid], [("40", "80"), ("80", "160")])
            self.assertAlmostEqual(grid[0][2], 16 / 40 - 16 / 80, places=12)
            self.assertAlmostEqual(grid[1][2], 16 / 80 - 16 / 160, places=12)
            self.assertEqual(grid[0][3], 5)
            self.assertAlmostEqual(order, 1.0, places=9)
            label, values, diffs, feature_order = features[0]
            self.assertIn("stand-off", label)
            self.assertAlmostEqual(diffs[0], 1 / 40 - 1 / 80, places=12)
            self.assertAlmostEqual(feature_order, 1.0, places=9)

    def test_grids_of_different_shape_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            write_grid(a, np.ones((2, 3)))
            write_grid(b, np.ones((3, 3)))
            with self.assertRaises(ValueError):
                flow_ladder.grid_l1(a, b)


class OverrideStudy(unittest.TestCase):
    def test_groups_runs_by_their_single_numeric_override(self):
        runs = [FakeRun("rsph", 400, [f"Regularization:interval={n}"]) for n in (20, 1, 5)]
        runs += [FakeRun("rsph", 400), FakeRun("standard", 400), FakeRun("rsph", 800, ["Regularization:interval=2"])]
        runs.append(FakeRun("rsph", 400, ["Scheme:cfl=0.2", "Regularization:interval=3"]))  # two: no study
        studies = override_study.studies(runs)
        self.assertEqual(list(studies), [("sod", 1, "rsph", "400", "Regularization:interval")])
        self.assertEqual([v for v, _ in studies[list(studies)[0]]], [1.0, 5.0, 20.0])
        refs = override_study.references(runs, "sod", 1, "rsph", "400")
        self.assertEqual([label for label, _ in refs], ["rsph (no override)", "standard (no override)"])


if __name__ == "__main__":
    unittest.main()
