"""The plots of one run folder (profiles, density map, conservation), and the words that say how
each norm was taken."""

from . import style
from .conservation_plot import plot_conservation
from .density_map import plot_density_map
from .profile_plot import FIELDS, plot_profiles
from .snapshot import Snapshot, read_csv_columns
from .suite import pick_row

WEIGHTING_TEXT = {"volume": "volume-weighted (m/ρ)", "particle": "particle mean"}
PROFILE_TEXT = {
    "particles": "over particles",
    "binned-x": "of the profile binned in x",
    "binned-r": "of the profile binned in r",
}


def norm_text(row, norm="L1"):
    """E.g. "L1: volume-weighted (m/ρ), over particles; mask: jumps 2h"."""
    if not row:
        return ""
    w = WEIGHTING_TEXT.get(row.get("weighting"), row.get("weighting") or "?")
    p = PROFILE_TEXT.get(row.get("profile"), row.get("profile") or "")
    return f"{norm}: {w}, {p}; mask: {row.get('mask') or 'none'}"


def run_title(run, snapshot=None):
    parts = [style.case_title(run.case, run.dim), f"variant {run.variant}", f"n = {run.n_label}"]
    if getattr(run, "overrides", None):
        parts.append("set " + ", ".join(run.overrides))
    if snapshot is not None:
        parts += [f"N = {snapshot.n:,} particles", f"t = {snapshot.time:.4g}"]
    return " · ".join(parts)


def profile_norms(run):
    """L1 per field for the legend (the preferred weighting, over particles) and its description."""
    rows = {f: pick_row(run.errors, f, profile="particles") or pick_row(run.errors, f) for f in FIELDS}
    l1 = {f: r.get("L1") for f, r in rows.items() if r}
    first = next((rows[f] for f in FIELDS if rows[f]), None)
    return l1, norm_text(first), (first or {}).get("mask")


def draw_profile(run, colour, out_png):
    if not run.snapshot_path:
        raise FileNotFoundError(f"no snapshot_*.h5 in {run.folder}")
    snap = Snapshot(run.snapshot_path)
    exact = read_csv_columns(run.exact_path) if run.exact_path else None
    kind = run.kind
    if exact is not None and kind not in exact:
        exact = None
    l1, note, mask = profile_norms(run)
    return plot_profiles(
        snap, exact, kind, out_png, run_title(run, snap), l1=l1, norm_note=note, colour=colour, mask=mask
    )


FLOW_PROBLEMS = ("wedge", "windtunnel-step")


def is_flow_case(run):
    """The flow cases past bodies have no exact profile along x or r: the report shows their
    density contours instead (flow_contours.py)."""
    info = run.info if isinstance(run.info, dict) else {}
    return info.get("problem") in FLOW_PROBLEMS or info.get("case") in FLOW_PROBLEMS


def draw_flow_contours(run, out_png):
    from .flow_contours import render

    render([run.folder], out_png)
    return out_png


def draw_density_map(run, out_png):
    snap = Snapshot(run.snapshot_path)
    radius = run.metrics.get("shock_radius_exact") if isinstance(run.metrics, dict) else None
    measured = run.metrics.get("shock_radius") if isinstance(run.metrics, dict) else None
    num = lambda v: float(v) if isinstance(v, (int, float)) else None  # noqa: E731
    m = run.metrics if isinstance(run.metrics, dict) else {}
    oblique = None
    if num(m.get("beta_exact_deg")) is not None and num(m.get("x_ramp")) is not None and not m.get("detached"):
        oblique = (
            num(m.get("x_ramp")),
            num(m.get("beta_exact_deg")),
            num(m.get("beta_deg")),
            num(m.get("front_fit_x_at_floor")),
        )
    return plot_density_map(
        snap, run.kind, out_png, run_title(run, snap), num(radius), num(measured), oblique=oblique
    )


def draw_conservation(runs, colour, out_png):
    """Conservation of a variant's ladder (runs coarse to fine, each with conservation.csv)."""
    ladder = [(r.n_label, read_csv_columns(r.conservation_path)) for r in runs]
    first = runs[-1]
    n = ", ".join(r.n_label for r in runs)
    title = f"{style.case_title(first.case, first.dim)} · variant {first.variant} · conservation over time, n = {n}"
    return plot_conservation(ladder, colour, title, out_png)
