#!/usr/bin/python3
"""Tests of shockbench.judge: on a snapshot it returns the rows and metrics `shockbench judge`
writes into errors.json and metrics.json, bit for bit; arrays give what the same particles in a
file give; the exact Sod solution plus known offsets gives those offsets as every norm (to 1e-12,
as the C++ judge tests of text columns and SWIFT initial conditions do); bad input raises the
program's one-line message as a ValueError.

Run by ctest with the module's folder on PYTHONPATH and the program in SHOCKBENCH_EXE."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py
import numpy as np

import shockbench

EXE = os.environ.get("SHOCKBENCH_EXE", "shockbench")

# The offsets of density, velocity, pressure and internal energy per unit delta
# (testing/shockbench/testing/shock_fixtures.hpp).
OFFSETS = {"rho": 1.0, "u": 3.0, "p": 2.0, "e": 4.0}
DELTA = 1e-3


def program(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True)


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def sod_particles(t, delta, per_unit=400, x0=0.0):
    """Sod's tube of verification/cases/sod.yaml at time t plus delta * OFFSETS, as
    shock_fixtures.hpp's sod_particles: per_unit particles per unit length left of the diaphragm
    at x0, per_unit / 8 right of it (equal masses), h = 1.2348 dx."""
    left, right = 1.0 / per_unit, 8.0 / per_unit
    x = np.concatenate([x0 - 0.5 + (np.arange(per_unit // 2) + 0.5) * left,
                        x0 + (np.arange(per_unit // 16) + 0.5) * right])
    dx = np.where(x < x0, left, right)
    s = shockbench.riemann(gamma=1.4, left=(1, 0, 1), right=(0.125, 0, 0.1), x0=x0, t=t,
                           x=x)["samples"]
    return {"x": x, "vx": s["u"] + OFFSETS["u"] * delta, "m": np.full(x.size, 1.0 / per_unit),
            "rho": s["rho"] + OFFSETS["rho"] * delta, "p": s["p"] + OFFSETS["p"] * delta,
            "u": s["e"] + OFFSETS["e"] * delta, "h": 1.2348 * dx}


def write_columns(path, columns):
    """A text-columns file of the arrays, 17 significant digits so that each reads back exactly."""
    names = list(columns)
    with open(path, "w", encoding="utf-8") as f:
        f.write(",".join(names) + "\n")
        for row in zip(*(columns[n] for n in names)):
            f.write(",".join("%.17g" % v for v in row) + "\n")


class Fixtures(unittest.TestCase):
    """Snapshots made once: `shockbench run`'s own (Sod 1D, Sedov 2D) and a text-columns Sod."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="shockbench_judge_py_")
        for args, folder in ((["sod", "--resolution", "50"], "sod-1d-standard-n50"),
                             (["sedov", "--dim", "2", "--resolution", "16"],
                              "sedov-2d-standard-n16")):
            r = program("run", *args, "--quiet", "--threads", "1", "--out", cls.dir)
            assert r.returncode == 0, r.stderr
        cls.sod = os.path.join(cls.dir, "sod-1d-standard-n50", "snapshot_0002.h5")
        cls.sedov = os.path.join(cls.dir, "sedov-2d-standard-n16", "snapshot_0002.h5")
        cls.particles = sod_particles(0.2, DELTA)
        cls.columns = os.path.join(cls.dir, "sod.csv")
        write_columns(cls.columns, cls.particles)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def judged_by_program(self, name, *args):
        """errors.json and metrics.json of `shockbench judge ARGS --out DIR/name`."""
        out = os.path.join(self.dir, name)
        r = program("judge", *args, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        return read_json(os.path.join(out, "errors.json")), read_json(
            os.path.join(out, "metrics.json"))[0]


class SameAsProgram(Fixtures):
    def assert_same(self, ours, rows, metrics):
        # Lists of dicts compare every key and every float exactly.
        self.assertEqual(ours["errors"], rows)
        self.assertEqual(ours["metrics"], metrics["metrics"])
        self.assertEqual(ours["format"], metrics["format"])
        self.assertEqual(ours["resolution"], metrics["resolution"])
        self.assertEqual(ours["time"], metrics["time"])
        self.assertEqual(ours["units"], metrics["units"])

    def test_runs_snapshots(self):
        for name, path, case in (("sod", self.sod, "sod"), ("sedov", self.sedov, "sedov")):
            rows, metrics = self.judged_by_program(name, path, "--case", case)
            ours = shockbench.judge(path, case=case)
            self.assert_same(ours, rows, metrics)
            self.assertEqual(ours["snapshot"], path)
            self.assertEqual(len(ours["errors"]), 8 if case == "sod" else 12)

    def test_text_columns_with_sets_and_a_resolution_label(self):
        sets = ["Snapshot:time=0.2", "Metrics:x_window=[-0.3,0.3]"]
        rows, metrics = self.judged_by_program(
            "columns", self.columns, "--case", "sod", "--format", "columns", "--resolution",
            "400", *("--set=" + s for s in sets))
        ours = shockbench.judge(self.columns, case="sod", format="columns", sets=sets,
                                resolution=400)
        self.assert_same(ours, rows, metrics)
        self.assertEqual({r["mask"] for r in ours["errors"]}, {"x in [-0.3, 0.3]"})


class ArraysSameAsFile(Fixtures):
    def test_columns_as_arrays(self):
        from_file = shockbench.judge(self.columns, case="sod", sets=["Snapshot:time=0.2"])
        p = self.particles
        by_name = shockbench.judge(case="sod", time=0.2, variant="columns", **p)
        self.assertEqual(by_name["errors"], from_file["errors"])
        self.assertEqual(by_name["metrics"], from_file["metrics"])
        self.assertEqual((by_name["format"], by_name["snapshot"]), ("arrays", None))
        # SWIFT's three coordinate columns, of which dim counts.
        zeros = np.zeros(p["x"].size)
        as_positions = shockbench.judge(
            case="sod", dim=1, time=0.2, variant="columns",
            positions=np.column_stack([p["x"], zeros, zeros]),
            velocities=np.column_stack([p["vx"], zeros, zeros]),
            m=p["m"], rho=p["rho"], p=p["p"], u=p["u"], h=p["h"])
        self.assertEqual(as_positions["errors"], from_file["errors"])

    def test_run_snapshot_as_arrays(self):
        # A 2D snapshot's datasets (Coordinates and Velocities N x 3) passed as arrays: every row
        # as judged from the file but steps, which a file records and arrays do not.
        from_file = shockbench.judge(self.sedov, case="sedov")
        with h5py.File(self.sedov, "r") as f:
            g = f["PartType0"]
            arrays = {name: g[dataset][()] for name, dataset in (
                ("positions", "Coordinates"), ("velocities", "Velocities"), ("m", "Masses"),
                ("rho", "Densities"), ("p", "Pressures"), ("u", "InternalEnergies"),
                ("h", "SmoothingLengths"))}
            time = float(f["Header"].attrs["Time"])
        ours = shockbench.judge(case="sedov", dim=2, time=time, gamma=1.4, variant="standard",
                                resolution=16, **arrays)
        self.assertEqual(ours["particles"], from_file["particles"])
        self.assertGreater(from_file["errors"][0]["steps"], 0)
        for row in from_file["errors"]:
            row["steps"] = 0
        self.assertEqual(ours["errors"], from_file["errors"])
        self.assertEqual(ours["metrics"], from_file["metrics"])


class KnownError(unittest.TestCase):
    """judge_test.cpp's Sod tube of the exact solution plus delta (1, 3, 2, 4) in rho, v, p, e:
    every norm of every field and weighting is its offset, to 1e-12 relative in doubles."""

    def assert_offsets(self, result):
        self.assertEqual(len(result["errors"]), 8)  # 1D: rho, u, p, e with both weightings
        for row in result["errors"]:
            offset = OFFSETS[row["field"]] * DELTA
            for norm in ("L1", "L2", "Linf"):
                error = abs(row[norm] - offset) / offset
                self.assertLessEqual(error, 1e-12, "%s %s %s = %.17g, offset %g, error %.3g"
                                     % (row["field"], row["weighting"], norm, row[norm], offset,
                                        error))

    def test_sod_offsets(self):
        r = shockbench.judge(case="sod", time=0.2, **sod_particles(0.2, DELTA))
        self.assert_offsets(r)
        self.assertEqual((r["variant"], r["resolution"], r["particles"]), ("arrays", 225, 225))
        self.assertEqual({row["mask"] for row in r["errors"]}, {"x in [-0.4, 0.4]"})
        self.assertEqual((r["time"], r["gamma"], r["units"]), (0.2, 1.4, None))
        self.assertIn("star_density", r["metrics"])

    def test_tube_in_zero_to_one_by_sets(self):
        # SWIFT's Sod example lies in [0, 1]: the diaphragm and window moved, or the origin.
        p = sod_particles(0.2, DELTA, x0=0.5)
        for sets in (["InitialConditions:x_diaphragm=0.5", "Metrics:x_window=[0.1,0.9]"],
                     ["Snapshot:origin=[0.5,0,0]"]):
            self.assert_offsets(shockbench.judge(case="sod", time=0.2, sets=sets, **p))

    def test_exact_particles_give_zero(self):
        r = shockbench.judge(case="sod", time=0.2, **sod_particles(0.2, 0.0))
        self.assertEqual({row["L1"] for row in r["errors"]}, {0.0})


class BadInput(Fixtures):
    """A bad snapshot or option is the program's one line (exit status 2), as a ValueError."""

    def assert_same_message(self, cli_args, **kwargs):
        out = os.path.join(self.dir, "never")
        r = program("judge", *cli_args, "--out", out)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertFalse(os.path.exists(out))
        prefix = "shockbench judge: "
        self.assertTrue(r.stderr.startswith(prefix) and r.stderr.count("\n") == 1, r.stderr)
        with self.assertRaises(ValueError) as caught:
            shockbench.judge(**kwargs)
        self.assertEqual(str(caught.exception), "shockbench.judge: " + r.stderr[len(prefix):-1])
        return str(caught.exception)

    def test_bad_files_and_options(self):
        missing = os.path.join(self.dir, "nosuch.h5")
        text = os.path.join(self.dir, "notes.txt")
        with open(text, "w", encoding="utf-8") as f:
            f.write("a regular file\n")
        truncated = os.path.join(self.dir, "truncated.h5")
        shutil.copyfile(self.sod, truncated)
        os.truncate(truncated, os.path.getsize(self.sod) // 2)
        cases = (
            ([missing, "--case", "sod"], dict(path=missing, case="sod"), "no such file"),
            ([text, "--case", "sod"], dict(path=text, case="sod"), "unknown layout"),
            ([truncated, "--case", "sod"], dict(path=truncated, case="sod"),
             "truncated or corrupt HDF5 file"),
            ([self.columns, "--case", "sod"], dict(path=self.columns, case="sod"),
             "holds no time (give --set Snapshot:time=T)"),
            ([self.sod, "--case", "sod", "--set", "Snapshot:tme=1"],
             dict(path=self.sod, case="sod", sets=["Snapshot:tme=1"]), "unknown key Snapshot:tme"),
            ([self.sod, "--case", "sod", "--format", "hdf5"],
             dict(path=self.sod, case="sod", format="hdf5"), "--format: 'hdf5' is not allowed"),
            ([self.sod, "--case", "sedov"], dict(path=self.sod, case="sedov"),
             "a 1D snapshot, but --case sedov runs in 2, 3"),
            ([self.sod, "--case", "tube"], dict(path=self.sod, case="tube"), "tube"),
        )
        for cli_args, kwargs, words in cases:
            with self.subTest(words=words):
                self.assertIn(words, self.assert_same_message(cli_args, **kwargs))

    def test_bad_arrays(self):
        p = sod_particles(0.2, DELTA, per_unit=80)

        def refused(*words, **changes):
            kwargs = dict(case="sod", time=0.2, **p)
            kwargs.update(changes)
            kwargs = {k: v for k, v in kwargs.items() if v is not None}
            with self.assertRaises(ValueError) as caught:
                shockbench.judge(**kwargs)
            message = str(caught.exception)
            self.assertTrue(message.startswith("shockbench.judge: "), message)
            self.assertNotIn("\n", message)
            for w in words:
                self.assertIn(w, message)

        nan = p["rho"].copy()
        nan[7] = np.nan
        refused("arrays: the density of particle 7 is nan", rho=nan)
        refused("arrays: column rho has 44 values, column h 45", rho=p["rho"][1:])
        refused("arrays: adiabatic index 1.66667 (the gamma argument) differs from case sod's",
                gamma=5 / 3)
        refused("arrays: holds no time (give --set Snapshot:time=T)", time=None)
        refused("time = -1", "> 0", time=-1)
        refused("arrays: has no masses", m=None)
        refused("arrays: has neither pressure nor internal energy", p=None, u=None)
        refused("arrays: a 1D file needs column vx", vx=None)
        refused("rho.shape = (5, 9)", "(N,)", rho=np.ones((5, 9)))
        refused("positions = given with x, y or z", positions=p["x"])
        refused("positions.shape = (45, 4)", positions=np.ones((45, 4)), x=None)
        refused("path = given with arrays", path=self.columns)
        refused("format = 'swift'", "'auto' with arrays", format="swift")
        refused("dim = 4", dim=4)
        refused("resolution = 0", resolution=0)
        with self.assertRaises(ValueError) as caught:
            shockbench.judge(case="sod")
        self.assertIn("path = None without arrays", str(caught.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
