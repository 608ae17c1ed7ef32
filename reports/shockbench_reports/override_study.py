"""Parameter studies: runs of one case, dimension, variant and resolution that differ in a single
numeric --set override (the gates' N_reg study: `Regularization:interval` = 1, 2, 5, 10, 20).
One figure per study: the L1 norm of the density and the case's width metrics against the
parameter, with the same variant without the override and the standard variant at the same
resolution as reference lines."""

import math

from matplotlib.lines import Line2D

from . import style
from .suite import pick_row

METRICS = (("contact_width", "contact width x(10%) − x(90%)"),)


def _single_numeric(overrides):
    """(key, value) of a single `Section:key=value` override with a numeric value, else None."""
    if len(overrides) != 1 or "=" not in overrides[0]:
        return None
    key, value = overrides[0].split("=", 1)
    try:
        v = float(value)
    except ValueError:
        return None
    return (key, v) if math.isfinite(v) else None


def l1_rho(run):
    row = pick_row(run.errors, "rho", weighting="particle", profile="particles") or pick_row(run.errors, "rho")
    v = (row or {}).get("L1")
    return float(v) if isinstance(v, (int, float)) else None


def studies(runs):
    """{(case, dim, variant, resolution, key): [(value, run), ...]} with >= 2 values, sorted."""
    groups = {}
    for r in runs:
        if not r.ok or not r.overrides:
            continue
        kv = _single_numeric(r.overrides)
        if kv is None:
            continue
        groups.setdefault((r.case, r.dim, r.variant, str(r.resolution), kv[0]), []).append((kv[1], r))
    return {k: sorted(v, key=lambda p: p[0]) for k, v in groups.items() if len({p[0] for p in v}) >= 2}


def references(runs, case, dim, variant, resolution):
    """[(label, run)]: the variant itself and `standard` at the same resolution, no overrides."""
    out = []
    for v in dict.fromkeys([variant, "standard"]):
        for r in runs:
            if r.ok and not r.overrides and (r.case, r.dim, r.variant, str(r.resolution)) == (case, dim, v, resolution):
                out.append((f"{v} (no override)", r))
                break
    return out


def plot_study(points, refs, key, title, out_png):
    """points: [(value, run)]; refs: [(label, run)]. Panels: L1(rho), then each metric present."""
    panels = [("L1 of ρ (particle mean)", l1_rho)]
    for m, label in METRICS:
        if any(isinstance((r.metrics or {}).get(m), (int, float)) for _, r in points):
            panels.append((label, lambda run, m=m: (run.metrics or {}).get(m)))
    fig, axes = style.new_figure(1, len(panels), figsize=(4.6 * len(panels), 3.9), squeeze=False)
    colours = style.PALETTE
    for ax, (label, get) in zip(axes.ravel(), panels):
        xs = [v for v, r in points if isinstance(get(r), (int, float))]
        ys = [get(r) for v, r in points if isinstance(get(r), (int, float))]
        ax.plot(xs, ys, "-o", color=colours[0], ms=6, lw=1.4)
        for x, y in zip(xs, ys):
            ax.annotate(f"{y:.3g}", (x, y), textcoords="offset points", xytext=(4, 5), fontsize=7)
        for i, (ref_label, run) in enumerate(refs):
            y = get(run)
            if isinstance(y, (int, float)):
                ax.axhline(y, color=colours[(i + 1) % len(colours)], ls="--", lw=1.0)
        ax.set_xscale("log")
        ax.set_xticks(xs)
        ax.set_xticklabels([f"{x:g}" for x in xs])
        ax.set_xlabel(key)
        ax.set_title(label, fontsize=9)
        ax.grid(True, alpha=0.25)
    handles = [Line2D([], [], color=colours[0], marker="o", label="with the override")]
    handles += [Line2D([], [], color=colours[(i + 1) % len(colours)], ls="--", label=lab) for i, (lab, _) in enumerate(refs)]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False, fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.subplots_adjust(bottom=0.28, top=0.84, wspace=0.3)
    return style.save(fig, out_png)
