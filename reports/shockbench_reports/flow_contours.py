"""Density contours of the flow cases past bodies (wind tunnel with a step, wedge), as in
Woodward & Colella's (1984) figure: 30 equally spaced contours of the density on the run's uniform
grid (density_grid.csv, SPH-interpolated by the harness), beside a scatter of the particles of
the final snapshot coloured by density, one row per run folder.

    python3 -m shockbench_reports.flow_contours RUN_DIR [RUN_DIR ...] --out contours.png
"""

import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .snapshot import Snapshot, find_snapshots, read_json  # noqa: E402

LEVELS = 30


def read_density_grid(path):
    """(x_edges, y_edges, rho[ny, nx]) of a density_grid.csv; NaN where no value."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0] != ["nx", "ny", "x0", "x1", "y0", "y1"]:
        raise ValueError(f"{path}: not a density grid")
    nx, ny = int(rows[1][0]), int(rows[1][1])
    x0, x1, y0, y1 = (float(v) for v in rows[1][2:6])
    rho = np.array([[float(v) for v in r] for r in rows[2:]], dtype=float)
    if rho.shape != (ny, nx):
        raise ValueError(f"{path}: {rho.shape} values, header says {(ny, nx)}")
    return np.linspace(x0, x1, nx + 1), np.linspace(y0, y1, ny + 1), rho


def contour_levels(rho, count=LEVELS):
    """count equally spaced levels between the grid's finite minimum and maximum."""
    finite = rho[np.isfinite(rho)]
    return np.linspace(finite.min(), finite.max(), count)


def draw_run(run_dir, ax_contour, ax_scatter):
    xe, ye, rho = read_density_grid(os.path.join(run_dir, "density_grid.csv"))
    xc, yc = 0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1])
    ax_contour.contour(xc, yc, np.ma.masked_invalid(rho), levels=contour_levels(rho),
                       colors="k", linewidths=0.5)
    run = read_json(os.path.join(run_dir, "run.json")) if os.path.exists(
        os.path.join(run_dir, "run.json")) else {}
    resolution = run.get("resolution", "?")
    if isinstance(resolution, (int, float)):
        resolution = f"{resolution:g}"  # 80, not 80.0
    label = f"{run.get('case', os.path.basename(run_dir))}, resolution {resolution}"
    ax_contour.set_title(f"{label}: {LEVELS} density contours", fontsize=9)
    snapshots = find_snapshots(run_dir)
    if snapshots:
        s = Snapshot(snapshots[-1])
        inside = (s.x[:, 0] >= xe[0]) & (s.x[:, 0] <= xe[-1])
        sc = ax_scatter.scatter(s.x[inside, 0], s.x[inside, 1], c=s.fields["rho"][inside], s=0.3,
                                cmap="viridis", linewidths=0)
        plt.colorbar(sc, ax=ax_scatter, fraction=0.03, label="density")
        ax_scatter.set_title(f"particles at t = {s.time:g} ({inside.sum():,})", fontsize=9)
    for ax in (ax_contour, ax_scatter):
        ax.set_xlim(xe[0], xe[-1])
        ax.set_ylim(ye[0], ye[-1])
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)


def render(run_dirs, out):
    fig, axes = plt.subplots(len(run_dirs), 2, figsize=(13, 2.4 * len(run_dirs) + 0.4), squeeze=False)
    for row, run_dir in zip(axes, run_dirs):
        draw_run(run_dir, row[0], row[1])
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(prog="flow_contours", description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", help="run folders holding density_grid.csv")
    parser.add_argument("--out", default="contours.png", help="PNG to write")
    args = parser.parse_args(argv)
    print(render(args.runs, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
