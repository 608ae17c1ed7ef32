"""Self-convergence of the flow cases past bodies, which have no exact solution for the whole flow:
the reported features (shock positions, stand-off, Mach stem) at each rung of a variant's ladder
with their differences between successive rungs, and the L1 difference between the successive
rungs' densities on the common uniform grid (density_grid.csv: 100 cells per unit length at every
resolution, so the grids compare cell by cell).

With three rungs at refinement ratio r, differences d1 (coarse pair) and d2 (fine pair) give the
observed order log(d1 / d2) / log(r)."""

import math
import os

import numpy as np

from .flow_contours import read_density_grid

# Metrics of the flow cases that are positions or sizes of features (the list).
FEATURES = {
    "windtunnel-step": (
        ("bow_shock_standoff", "bow-shock stand-off on the floor"),
        ("mach_stem_height", "Mach-stem height at the roof"),
        ("reflected_shock_roof_x", "reflected shock on the roof, x"),
        ("reflected_shock_step_x", "reflected shock on the step, x"),
        ("corner_pressure", "corner pressure / p1"),
        ("step_top_entropy", "entropy A/A1 along the step top"),
    ),
    "wedge": (
        ("beta_deg", "shock angle β (deg)"),
        ("p2_p1", "plateau p2/p1"),
        ("rho2_rho1", "plateau ρ2/ρ1"),
        ("standoff", "stand-off of the detached shock"),
    ),
}


def grid_l1(path_a, path_b):
    """Mean |rho_a - rho_b| over the cells with a value in both grids (the body's cells have none),
    and the number of such cells. Raises ValueError if the grids differ in shape or extent."""
    xa, ya, ra = read_density_grid(path_a)
    xb, yb, rb = read_density_grid(path_b)
    if ra.shape != rb.shape or not (np.allclose(xa, xb) and np.allclose(ya, yb)):
        raise ValueError(f"{path_a} and {path_b}: the density grids differ in shape or extent")
    both = np.isfinite(ra) & np.isfinite(rb)
    if not both.any():
        raise ValueError(f"{path_a} and {path_b}: no cell has a value in both grids")
    return float(np.mean(np.abs(ra[both] - rb[both]))), int(both.sum())


def observed_order(d_coarse, d_fine, ratio):
    if not (d_coarse and d_fine) or d_coarse <= 0 or d_fine <= 0 or ratio <= 1:
        return None
    return math.log(d_coarse / d_fine) / math.log(ratio)


def _number(v):
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else None


def ladder_rows(ladder, case):
    """ladder: runs of one variant, coarse to fine. Returns (features, grid): features is a list
    of (label, [value per rung], [difference per successive pair], order or None); grid is a list
    of (n_coarse, n_fine, L1, cells) and the observed order of the grid differences or None."""
    features = []
    for key, label in FEATURES.get(case, ()):
        values = [_number((r.metrics or {}).get(key)) for r in ladder]
        if all(v is None for v in values):
            continue
        diffs = [
            abs(b - a) if a is not None and b is not None else None for a, b in zip(values, values[1:])
        ]
        order = None
        if len(diffs) >= 2:
            ratio = _ratio(ladder[-3], ladder[-2])
            order = observed_order(diffs[-2], diffs[-1], ratio)
        features.append((label, values, diffs, order))
    grid = []
    for a, b in zip(ladder, ladder[1:]):
        pa, pb = (os.path.join(r.folder or "", "density_grid.csv") for r in (a, b))
        if not (os.path.isfile(pa) and os.path.isfile(pb)):
            continue
        l1, cells = grid_l1(pa, pb)
        grid.append((a.n_label, b.n_label, l1, cells))
    grid_order = None
    if len(grid) >= 2 and len(ladder) >= 3:
        grid_order = observed_order(grid[-2][2], grid[-1][2], _ratio(ladder[-3], ladder[-2]))
    return features, grid, grid_order


def _ratio(coarse, fine):
    try:
        return float(fine.resolution) / float(coarse.resolution)
    except (TypeError, ValueError, ZeroDivisionError):
        return 0.0
