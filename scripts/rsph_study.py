#!/usr/bin/env python3
"""Regularized SPH against standard SPH: the figures of the regularization study.

Runs `shockbench run` one at a time, single-threaded (measurements), reads each run folder
(errors.csv, run.json, the last snapshot) and writes plots and a JSON summary.

  python3 scripts/rsph_study.py ladder --bin build/release/bin/shockbench --out out/rsph
      Sod 1D L1(rho) over the resolution ladder for standard and rsph, fitted orders.
  python3 scripts/rsph_study.py nreg --bin ... --out out/rsph [--resolution 400]
      Sod 1D L1(rho) and contact width against N_reg = 1, 2, 5, 10, 20 (variant rsph, with the
      M4' and the SPH-kernel transfer).
  python3 scripts/rsph_study.py sedov --bin ... --out out/rsph [--resolutions 64 128]
      Sedov 2D L1(rho) against particle count and wall time: rsph-levels, rsph, standard.

Contact width: the distance between the points where the particle density profile crosses
90% and 10% of the way from the exact post-contact left state to the right one, searched
within +-0.1 of the exact contact position (Sod: rho*_L = 0.42632, rho*_R = 0.26557,
x_c = 0.92745 t).
"""

import argparse
import json
import math
import pathlib
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RHO_L_STAR, RHO_R_STAR, CONTACT_SPEED = 0.42632, 0.26557, 0.92745


def run(binary, case, dim, variant, resolution, out, sets=(), tag=None):
    name = f"{case}-{dim}d-{variant}-n{resolution:g}"
    folder_root = pathlib.Path(out) / (tag or "runs")
    folder = folder_root / name
    if not (folder / "run.json").exists():
        cmd = [binary, "run", case, "--dim", str(dim), "--resolution", str(resolution),
               "--variant", variant, "--threads", "1", "--quiet", "--no-snapshots",
               "--out", str(folder_root)]
        for s in sets:
            cmd += ["--set", s]
        print(" ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    info = json.loads((folder / "run.json").read_text())
    if info.get("status") != "ok":
        return {"status": info.get("status"), "error": info.get("error"), "folder": str(folder)}
    l1 = None
    # errors.json (errors.csv leaves the mask text, which holds a comma, unquoted)
    for row in json.loads((folder / "errors.json").read_text()):
        if row["field"] == "rho" and row["weighting"] == "particle" and l1 is None:
            l1 = float(row["L1"])
    return {"status": "ok", "L1_rho": l1, "wall_s": info["wall_s"],
            "particles": info.get("final_particles", info["particles"]),
            "particles_initial": info["particles"], "steps": info["steps"],
            "regularization": info.get("regularization"), "folder": str(folder)}


def last_snapshot(folder):
    snaps = sorted(pathlib.Path(folder).glob("snapshot_*.h5"))
    return snaps[-1]


def contact_width(folder, t):
    with h5py.File(last_snapshot(folder), "r") as f:
        x = np.asarray(f["PartType0/Coordinates"]).reshape(-1)
        rho = np.asarray(f["PartType0/Densities"])
        if x.size != rho.size:
            x = np.asarray(f["PartType0/Coordinates"])[:, 0]
    xc = CONTACT_SPEED * t
    keep = np.abs(x - xc) < 0.1
    order = np.argsort(x[keep])
    xs, rs = x[keep][order], rho[keep][order]
    hi = RHO_L_STAR - 0.1 * (RHO_L_STAR - RHO_R_STAR)
    lo = RHO_R_STAR + 0.1 * (RHO_L_STAR - RHO_R_STAR)

    def crossing(level):
        # the crossing nearest the exact contact
        best = None
        for i in range(len(xs) - 1):
            a, b = rs[i] - level, rs[i + 1] - level
            if a == 0 or a * b < 0:
                xi = xs[i] + (xs[i + 1] - xs[i]) * (a / (a - b) if a != b else 0.0)
                if best is None or abs(xi - xc) < abs(best - xc):
                    best = xi
        return best

    x_hi, x_lo = crossing(hi), crossing(lo)
    if x_hi is None or x_lo is None:
        return float("nan")
    return abs(x_lo - x_hi)


def fit_order(ns, errors):
    slope, _ = np.polyfit(np.log(ns), np.log(errors), 1)
    return -slope


def ladder(args):
    ns = [100, 200, 400, 800, 1600]
    out = {}
    for v in ("standard", "rsph"):
        rows = [run(args.bin, "sod", 1, v, n, args.out, tag="ladder") for n in ns]
        errs = [r["L1_rho"] for r in rows]
        out[v] = {"resolutions": ns, "L1_rho": errs, "order": fit_order(ns, errs),
                  "pair_orders": [math.log(errs[i] / errs[i + 1]) / math.log(ns[i + 1] / ns[i])
                                  for i in range(len(ns) - 1)],
                  "wall_s": [r["wall_s"] for r in rows], "particles": [r["particles"] for r in rows]}
    plt.figure(figsize=(5, 4))
    for v, d in out.items():
        plt.loglog(d["resolutions"], d["L1_rho"], "o-", label=f"{v} (order {d['order']:.2f})")
    plt.xlabel("resolution (particles per unit length, left state)")
    plt.ylabel("L1(rho), |x| < 0.4")
    plt.title("Sod 1D, t = 0.2")
    plt.legend()
    plt.grid(True, which="both", alpha=0.3)
    plt.tight_layout()
    plt.savefig(pathlib.Path(args.out) / "sod1d_ladder.png", dpi=120)
    return out


def nreg(args):
    res = args.resolution
    out = {"resolution": res}
    for kernel in ("m4prime", "particle"):
        d = {"N_reg": [], "L1_rho": [], "contact_width": [], "wall_s": []}
        for n in (1, 2, 5, 10, 20):
            r = run(args.bin, "sod", 1, "rsph", res, args.out,
                    sets=[f"Regularization:interval={n}", f"Regularization:transfer_kernel={kernel}"],
                    tag=f"nreg-{kernel}-{n}")
            d["N_reg"].append(n)
            d["L1_rho"].append(r["L1_rho"])
            d["contact_width"].append(contact_width(r["folder"], 0.2))  # last snapshot: always
            d["wall_s"].append(r["wall_s"])
        out[kernel] = d
    std = run(args.bin, "sod", 1, "standard", res, args.out, tag="nreg-standard")
    out["standard"] = {"L1_rho": std["L1_rho"], "contact_width": contact_width(std["folder"], 0.2),
                       "wall_s": std["wall_s"]}
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.8))
    for kernel, style in (("m4prime", "o-"), ("particle", "s--")):
        d = out[kernel]
        ax[0].semilogx(d["N_reg"], d["L1_rho"], style, label=f"rsph, {kernel} transfer")
        ax[1].semilogx(d["N_reg"], np.array(d["contact_width"]) * res, style,
                       label=f"rsph, {kernel} transfer")
    ax[0].axhline(out["standard"]["L1_rho"], color="k", ls=":", label="standard")
    ax[1].axhline(out["standard"]["contact_width"] * res, color="k", ls=":", label="standard")
    ax[0].set_xlabel("N_reg")
    ax[0].set_ylabel("L1(rho)")
    ax[1].set_xlabel("N_reg")
    ax[1].set_ylabel("contact width (10-90%) x resolution")
    for a in ax:
        a.legend(fontsize=8)
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle(f"Sod 1D, resolution {res:g}, t = 0.2")
    fig.tight_layout()
    fig.savefig(pathlib.Path(args.out) / "sod1d_nreg.png", dpi=120)
    return out


def sedov(args):
    out = {}
    for v in ("standard", "rsph", "rsph-levels"):
        rows = [run(args.bin, "sedov", 2, v, n, args.out, tag="sedov") for n in args.resolutions]
        for r in rows:
            if r["status"] == "ok":
                m = json.loads((pathlib.Path(r["folder"]) / "metrics.json").read_text())
                r["shock_radius_error"] = m.get("shock_radius_error")
        out[v] = rows
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.8))
    for v, rows in out.items():
        ok = [r for r in rows if r["status"] == "ok"]
        ax[0].loglog([r["particles"] for r in ok], [r["L1_rho"] for r in ok], "o-", label=v)
        ax[1].loglog([r["wall_s"] for r in ok], [r["L1_rho"] for r in ok], "o-", label=v)
    ax[0].set_xlabel("particles (at the end)")
    ax[1].set_xlabel("wall time, 1 thread (s)")
    for a in ax:
        a.set_ylabel("L1(rho)")
        a.legend()
        a.grid(True, which="both", alpha=0.3)
    fig.suptitle("Sedov 2D, t = 0.1")
    fig.tight_layout()
    fig.savefig(pathlib.Path(args.out) / "sedov2d_efficiency.png", dpi=120)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", choices=["ladder", "nreg", "sedov"])
    parser.add_argument("--bin", default="build/release/bin/shockbench")
    parser.add_argument("--out", default="out/rsph")
    parser.add_argument("--resolution", type=float, default=400)
    parser.add_argument("--resolutions", type=float, nargs="+", default=[64, 128])
    args = parser.parse_args()
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    result = {"ladder": ladder, "nreg": nreg, "sedov": sedov}[args.study](args)
    text = json.dumps(result, indent=1)
    (pathlib.Path(args.out) / f"{args.study}.json").write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
