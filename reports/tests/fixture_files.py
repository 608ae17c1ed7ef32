"""Writers for the fixture: the files of one run, in the layout of docs/output-files.md and of the
solver's snapshot writer (solver/include/shockbench/solver/io/snapshot.hpp, snapshot_reference.hpp)."""

import csv
import json
import os

import h5py
import numpy as np


def write_json(path, data):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(data, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([f"{v:.17g}" if isinstance(v, float) else v for v in r])


def _attrs(group, items):
    for k, v in items.items():
        if isinstance(v, str):
            group.attrs[k] = np.bytes_(v)  # fixed-length ASCII, as SWIFT writes strings
        elif isinstance(v, bool):
            group.attrs[k] = np.int64(v)
        elif isinstance(v, int):
            group.attrs[k] = np.int64(v)
        elif isinstance(v, float):
            group.attrs[k] = np.float64(v)


def write_snapshot(path, dim, time, step, part, box_lo, box_hi, meta, reference=None, jumps=None):
    """part: dict x (N x dim), v (N x dim), m, h, rho, e, p, alpha (N). reference: dict of columns;
    jumps: list of (position, kind, left, right) with states (rho, u, p)."""
    n = len(part["m"])
    pad = lambda a: np.hstack([a, np.zeros((n, 3 - dim))])  # noqa: E731 (N x 3, zero-padded)
    with h5py.File(path, "w") as f:
        hd = f.create_group("Header")
        count = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint64)
        hd.attrs["NumPart_ThisFile"] = count
        hd.attrs["NumPart_Total"] = count
        hd.attrs["NumPart_Total_HighWord"] = np.zeros(6, dtype=np.uint32)
        hd.attrs["MassTable"] = np.zeros(6)
        hd.attrs["Time"] = np.float64(time)
        hd.attrs["Redshift"] = 0.0
        hd.attrs["Scale-factor"] = 1.0
        size = np.ones(3)
        size[:dim] = np.asarray(box_hi) - np.asarray(box_lo)
        hd.attrs["BoxSize"] = size
        hd.attrs["Dimension"] = np.int32(dim)
        hd.attrs["Code"] = np.bytes_("ShockBench")
        hd.attrs["NumFilesPerSnapshot"] = np.int32(1)
        hd.attrs["ThisFile"] = np.int32(0)
        hd.attrs["BoxLo"] = np.asarray(box_lo, dtype=float)
        hd.attrs["BoxHi"] = np.asarray(box_hi, dtype=float)
        hd.attrs["Periodic"] = np.zeros(dim, dtype=np.int64)
        units = f.create_group("Units")
        for u in ("mass", "length", "time", "current", "temperature"):
            units.attrs[f"Unit {u} in cgs (U_{u[0].upper()})"] = 1.0
        _attrs(f.create_group("Parameters"), meta["parameters"])
        hs = f.create_group("HydroScheme")
        sch = meta["scheme"]
        _attrs(
            hs,
            {
                "Scheme": sch["name"],
                "Paper": sch["paper"],
                "Kernel function": sch["kernel"],
                "Kernel eta": sch["eta"],
                "CFL parameter": sch["cfl"],
            },
        )
        _attrs(hs, {k: v for k, v in sch["viscosity"].items()})
        _attrs(
            f.create_group("Code"),
            {
                "Code": "ShockBench",
                "Code Version": "0.1.0",
                "Git Revision": meta["git_commit"],
                "Build flags": "-O3",
            },
        )
        _attrs(
            f.create_group("RunState"), {"Step": step, "Time": time, "TimeStep": 1e-4, "NextOutputIndex": 2}
        )
        pt = f.create_group("PartType0")
        pt["Coordinates"] = pad(part["x"])
        pt["Velocities"] = pad(part["v"])
        pt["Masses"] = part["m"]
        pt["SmoothingLengths"] = part["h"]
        pt["Densities"] = part["rho"]
        pt["InternalEnergies"] = part["e"]
        pt["Pressures"] = part["p"]
        pt["ViscosityParameters"] = part["alpha"]
        pt["ParticleIDs"] = np.arange(n, dtype=np.int64)
        pt["Levels"] = np.zeros(n, dtype=np.uint8)
        if reference is not None:
            ref = f.create_group("Reference")
            for k in ("rho", "u", "p", "e"):
                ref[k] = np.asarray(reference[k], dtype=float)
            jg = ref.create_group("Jumps")
            jg.attrs["StateNames"] = np.array([b"rho", b"u", b"p"], dtype="S3")
            jg["Position"] = np.array([j[0] for j in jumps], dtype=float)
            width = max(len(j[1]) for j in jumps)
            jg["Kind"] = np.array([j[1].encode() for j in jumps], dtype=f"S{width}")
            jg["LeftStates"] = np.array([j[2] for j in jumps], dtype=float)
            jg["RightStates"] = np.array([j[3] for j in jumps], dtype=float)


def conservation_rows(
    dim, steps, t_end, mass, energy0, kinetic_final, drift, rng, quadratic=False, blowup=False
):
    """Per-step totals with round-off mass and momentum errors and a slowly drifting energy."""
    rows = []
    walk = np.cumsum(rng.standard_normal(steps + 1)) / np.sqrt(steps)
    for i in range(steps + 1):
        frac = i / steps
        t = t_end * (frac**2 if quadratic else frac)
        t_prev = t_end * (((i - 1) / steps) ** 2 if quadratic else (i - 1) / steps) if i else 0.0
        err_e = drift * (0.6 * frac + 0.4 * walk[i]) if i else 0.0
        if blowup:
            err_e += 1e-2 * frac**12
        kin = kinetic_final * min(1.0, frac * 1.2)
        total = energy0 * (1 + err_e)
        err_m = 0.0 if i == 0 else 1.1e-16 * rng.integers(-2, 3)
        err_p = 0.0 if i == 0 else 4e-16 * rng.standard_normal()
        mom = [err_p * mass] * dim
        rows.append(
            [i, t, t - t_prev, mass * (1 + err_m)] + mom + [kin, total - kin, total, err_m, err_p, err_e]
        )
    header = ["step", "time", "dt", "mass"] + ["momentum_" + "xyz"[k] for k in range(dim)]
    header += ["kinetic", "thermal", "total", "err_mass", "err_momentum", "err_energy"]
    return header, rows


ERROR_COLUMNS = [
    "case",
    "variant",
    "dim",
    "resolution",
    "field",
    "weighting",
    "profile",
    "mask",
    "n",
    "h_mean",
    "L1",
    "L2",
    "Linf",
    "time",
    "steps",
    "wall_s",
]


def write_errors(folder, rows):
    write_json(os.path.join(folder, "errors.json"), rows)
    write_csv(
        os.path.join(folder, "errors.csv"), ERROR_COLUMNS, [[r[c] for c in ERROR_COLUMNS] for r in rows]
    )
