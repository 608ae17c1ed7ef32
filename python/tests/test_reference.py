#!/usr/bin/python3
"""Tests of the shockbench Python module: the published values the C++ reference tests hold
(Toro, NACA 1135, Kamm & Timmes, Noh) with the same tolerances, every key and sample against
`shockbench reference ... --format json` bit for bit, shapes, and bad arguments.

Run by ctest with the module's folder on PYTHONPATH and the program in SHOCKBENCH_EXE."""
import json
import math
import os
import subprocess
import unittest

import numpy as np

import shockbench

EXE = os.environ.get("SHOCKBENCH_EXE", "shockbench")


def cli(*args):
    """The program's JSON for `shockbench reference ARGS --format json`."""
    out = subprocess.run([EXE, "reference", *args, "--format", "json"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def columns(samples, coordinate):
    """The CLI's list of sample records as one numpy array per column."""
    return {key: np.array([s[key] for s in samples], dtype=float)
            for key in (coordinate, "rho", "u", "p", "e")}


class SameAsProgram(unittest.TestCase):
    """Every key of the program's JSON, and every value equal to the last bit."""

    def assert_same(self, ours, theirs, coordinate=None):
        self.assertEqual(set(ours), set(theirs))
        for key, value in theirs.items():
            if key == "samples":
                expected = columns(value, coordinate)
                self.assertEqual(set(ours["samples"]), set(expected))
                for column, array in expected.items():
                    np.testing.assert_array_equal(ours["samples"][column], array, err_msg=column)
            else:
                self.assertEqual(ours[key], value, key)

    def test_riemann(self):
        theirs = cli("riemann", "--gamma", "1.4", "--left", "1,0,1", "--right", "0.125,0,0.1",
                     "--x0", "0.1", "--t", "0.2", "--xmin", "-0.5", "--xmax", "0.5",
                     "--points", "400")
        x = np.array([s["x"] for s in theirs["samples"]])
        ours = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0.1, t=0.2,
                                  x=x)
        self.assert_same(ours, theirs, "x")

    def test_oblique_from_theta_both_branches(self):
        for branch in ("weak", "strong"):
            theirs = cli("oblique", "--mach", "3", "--theta", "20", "--branch", branch)
            ours = shockbench.oblique(mach=3, theta_deg=20, branch=branch)
            self.assert_same(ours, theirs)

    def test_oblique_from_beta(self):
        theirs = cli("oblique", "--mach", "2.5", "--beta", "40", "--gamma", "1.3")
        self.assert_same(shockbench.oblique(mach=2.5, beta_deg=40, gamma=1.3), theirs)

    def test_sedov(self):
        for geometry in ("planar", "cylindrical", "spherical"):
            theirs = cli("sedov", "--geometry", geometry, "--gamma", "1.4", "--energy", "2",
                         "--rho0", "1.5", "--t", "0.3", "--rmax", "1.2", "--points", "300")
            r = np.array([s["r"] for s in theirs["samples"]])
            ours = shockbench.sedov(geometry=geometry, gamma=1.4, energy=2, rho0=1.5, t=0.3, r=r)
            self.assert_same(ours, theirs, "r")

    def test_noh(self):
        for geometry in ("planar", "cylindrical", "spherical"):
            theirs = cli("noh", "--geometry", geometry, "--gamma", "1.4", "--t", "0.6", "--rmax",
                         "1", "--points", "200", "--rho0", "2", "--u0=-0.5")
            r = np.array([s["r"] for s in theirs["samples"]])
            ours = shockbench.noh(geometry=geometry, gamma=1.4, t=0.6, r=r, rho0=2, u0=-0.5)
            self.assert_same(ours, theirs, "r")


class PublishedValues(unittest.TestCase):
    def test_sod_star_state_toro_table_4_3(self):
        # Toro (2009) Table 4.3, test 1, as printed: half a unit in the last digit.
        s = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0, t=0.2,
                               x=[0.0])
        for key, printed in (("p_star", 0.30313), ("u_star", 0.92745),
                             ("rho_star_left", 0.42632), ("rho_star_right", 0.26557)):
            self.assertLessEqual(abs(s[key] - printed), 5e-6, key)
        self.assertEqual((s["left_wave"], s["right_wave"], s["vacuum"]),
                         ("rarefaction", "shock", False))

    def test_sod_profile_regions(self):
        # Between the contact (u* t = 0.185) and the shock (1.75216 t = 0.350) the density is
        # rho*_R; left of the rarefaction head (-1.18322 t) the left state.
        s = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0, t=0.2,
                               x=[-0.3, 0.25, 0.45])["samples"]
        self.assertEqual(s["rho"][0], 1.0)
        self.assertLessEqual(abs(s["rho"][1] - 0.26557), 5e-6)
        self.assertEqual(s["rho"][2], 0.125)

    def test_oblique_naca_1135_chart_2(self):
        # M = 3, theta = 20 deg: beta = 37.76 deg; M = 2: theta_max = 22.97 deg (0.005 deg, the
        # printed rounding).
        self.assertLessEqual(abs(shockbench.oblique(mach=3, theta_deg=20)["beta_deg"] - 37.76),
                             0.005)
        self.assertLessEqual(abs(shockbench.oblique(mach=2, theta_deg=10)["theta_max_deg"]
                                 - 22.97), 0.005)

    def test_sedov_alpha_kamm_timmes_table_4(self):
        # gamma = 1.4: K&T's alpha is low by 3.6e-4, 3.4e-5, 1.4e-5 (their J2; see the C++ test),
        # hence the tolerances; the standard spherical energy 0.851072 gives r_s(1) = 1 to 1e-6.
        for geometry, alpha, tol in (("planar", 0.538548, 4e-4), ("cylindrical", 0.984041, 4e-5),
                                     ("spherical", 0.851060, 2e-5)):
            s = shockbench.sedov(geometry=geometry, gamma=1.4, energy=1, rho0=1, t=1, r=[])
            self.assertLessEqual(abs(s["alpha"] / alpha - 1), tol, geometry)
        s = shockbench.sedov(geometry="spherical", gamma=1.4, energy=0.851072, rho0=1, t=1, r=[])
        self.assertLessEqual(abs(s["r_shock"] - 1), 1e-6)
        self.assertLessEqual(abs(s["rho_shock"] - 6), 1e-12)

    def test_noh_post_shock_density(self):
        # Noh (1987), gamma = 5/3, u0 = -1: rho2 = ((gamma+1)/(gamma-1))^j = 4, 16, 64; the shock
        # moves at 1/3.
        for geometry, rho in (("planar", 4), ("cylindrical", 16), ("spherical", 64)):
            s = shockbench.noh(geometry=geometry, gamma=5 / 3, t=0.6, r=[0.1, 0.5])
            self.assertLessEqual(abs(s["rho_shock"] - rho), 1e-12 * rho, geometry)
            self.assertLessEqual(abs(s["samples"]["rho"][0] - rho), 1e-12 * rho, geometry)
            self.assertLessEqual(abs(s["r_shock"] - 0.2), 1e-15)
            # Ahead of the shock rho0 (1 + |u0| t / r)^(j-1): (1 + 0.6 / 0.5)^(j-1).
            j = {"planar": 1, "cylindrical": 2, "spherical": 3}[geometry]
            self.assertLessEqual(abs(s["samples"]["rho"][1] - 2.2 ** (j - 1)), 1e-14)


class Shapes(unittest.TestCase):
    def test_arrays_keep_their_shape(self):
        for x in (np.linspace(-0.4, 0.4, 12).reshape(3, 4), np.zeros((2, 1, 3)), np.array([]),
                  np.array(0.3), [0.1, 0.2]):
            shape = np.shape(x)
            s = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0, t=0.2,
                                   x=x)["samples"]
            for key in ("x", "rho", "u", "p", "e"):
                self.assertEqual(s[key].shape, shape, key)
                self.assertEqual(s[key].dtype, np.float64, key)
            r = np.abs(np.asarray(x, dtype=float))
            for f in (lambda: shockbench.sedov(geometry="cylindrical", gamma=1.4, energy=1,
                                               rho0=1, t=0.1, r=r),
                      lambda: shockbench.noh(geometry="spherical", gamma=5 / 3, t=0.1, r=r)):
                for key, array in f()["samples"].items():
                    self.assertEqual(array.shape, shape, key)

    def test_strided_and_integer_input(self):
        base = np.linspace(0, 1, 20)
        s = shockbench.noh(geometry="planar", gamma=1.4, t=0.5, r=base[::4])["samples"]
        np.testing.assert_array_equal(s["r"], base[::4])
        s = shockbench.noh(geometry="planar", gamma=1.4, t=0.5, r=np.arange(3))["samples"]
        np.testing.assert_array_equal(s["r"], [0.0, 1.0, 2.0])

    def test_samples_are_copies(self):
        x = np.array([0.1, 0.2])
        s = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0, t=0.2,
                               x=x)["samples"]
        s["x"][0] = 5.0
        self.assertEqual(x[0], 0.1)


class BadArguments(unittest.TestCase):
    """Each bad argument is one ValueError naming the function, the argument and what is
    allowed."""

    def assert_refused(self, call, *words):
        with self.assertRaises(ValueError) as caught:
            call()
        message = str(caught.exception)
        for word in ("allowed", *words):
            self.assertIn(word, message)

    def riemann(self, **changes):
        kwargs = dict(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=0, t=0.2, x=[0.0])
        kwargs.update(changes)
        return lambda: shockbench.riemann(**kwargs)

    def test_riemann(self):
        self.assert_refused(self.riemann(gamma=1.0), "shockbench.riemann", "gamma = 1", "> 1")
        self.assert_refused(self.riemann(gamma=math.nan), "gamma = nan")
        self.assert_refused(self.riemann(left=(-1, 0, 1)), "left[0] (rho) = -1", ">= 0")
        self.assert_refused(self.riemann(right=(1, 0, -2)), "right[2] (p) = -2", ">= 0")
        self.assert_refused(self.riemann(left=(0, 0, 1)), "left[2] (p) = 1", "vacuum")
        self.assert_refused(self.riemann(left=(0, 0, 0), right=(0, 0, 0)), "at most one side")
        self.assert_refused(self.riemann(left=(1, 0)), "left = 2 values", "(rho, u, p)")
        self.assert_refused(self.riemann(left=(1, math.inf, 1)), "left[1] (u) = inf")
        self.assert_refused(self.riemann(x0=math.inf), "x0 = inf", "finite")
        self.assert_refused(self.riemann(t=-1), "t = -1", ">= 0")
        self.assert_refused(self.riemann(x=[0.0, 1.0, math.nan]), "x.flat[2] = nan", "not NaN")

    def test_oblique(self):
        o = shockbench.oblique
        self.assert_refused(lambda: o(mach=0.8, theta_deg=5), "shockbench.oblique", "mach = 0.8")
        self.assert_refused(lambda: o(mach=3, theta_deg=5, gamma=0.9), "gamma = 0.9")
        self.assert_refused(lambda: o(mach=3), "theta_deg, beta_deg", "neither")
        self.assert_refused(lambda: o(mach=3, theta_deg=5, beta_deg=30), "both")
        self.assert_refused(lambda: o(mach=3, theta_deg=5, branch="medium"), "branch = 'medium'")
        # theta_max(M = 3) = 34.07 deg: beyond it the shock is detached.
        self.assert_refused(lambda: o(mach=3, theta_deg=40), "theta_deg = 40", "theta_max_deg",
                            "detached")
        self.assert_refused(lambda: o(mach=3, theta_deg=-1), "theta_deg = -1")
        # The Mach angle of M = 3 is 19.47 deg.
        self.assert_refused(lambda: o(mach=3, beta_deg=10), "beta_deg = 10", "Mach angle 19.47")
        self.assert_refused(lambda: o(mach=3, beta_deg=91), "beta_deg = 91", "to 90")

    def test_sedov(self):
        def sedov(**changes):
            kwargs = dict(geometry="spherical", gamma=1.4, energy=1, rho0=1, t=1, r=[0.5])
            kwargs.update(changes)
            return lambda: shockbench.sedov(**kwargs)
        self.assert_refused(sedov(geometry="square"), "shockbench.sedov", "geometry = 'square'",
                            "'planar', 'cylindrical', 'spherical'")
        self.assert_refused(sedov(gamma=1), "gamma = 1")
        self.assert_refused(sedov(energy=0), "energy = 0", "> 0")
        self.assert_refused(sedov(rho0=-1), "rho0 = -1", "> 0")
        self.assert_refused(sedov(t=0), "t = 0", "> 0")
        self.assert_refused(sedov(r=[[0.5, -0.1]]), "r.flat[1] = -0.1", ">= 0")
        self.assert_refused(sedov(r=[math.inf]), "r.flat[0] = inf", "finite")

    def test_noh(self):
        def noh(**changes):
            kwargs = dict(geometry="cylindrical", gamma=5 / 3, t=0.5, r=[0.5])
            kwargs.update(changes)
            return lambda: shockbench.noh(**kwargs)
        self.assert_refused(noh(geometry="Planar"), "shockbench.noh", "geometry = 'Planar'")
        self.assert_refused(noh(gamma=0.5), "gamma = 0.5")
        self.assert_refused(noh(t=-0.5), "t = -0.5", ">= 0")
        self.assert_refused(noh(u0=1), "u0 = 1", "< 0")
        self.assert_refused(noh(rho0=0), "rho0 = 0", "> 0")
        self.assert_refused(noh(r=[math.nan]), "r.flat[0] = nan")

    def test_wrong_types_are_type_errors(self):
        with self.assertRaises(TypeError):
            shockbench.noh(geometry="planar", gamma="fast", t=0.5, r=[0.5])
        with self.assertRaises(TypeError):  # keyword-only: positions are not guessed
            shockbench.noh("planar", 1.4, 0.5, [0.5])


if __name__ == "__main__":
    unittest.main(verbosity=2)
