"""Density maps of 2D and 3D runs: the particles (in 3D a thin slice about z = 0) as a scatter
coloured by density, beside the error against the exact density, with the exact shock drawn over
them: a circle of the exact shock radius for radial cases, lines at the exact shock and contact
positions for planar ones (Sod in 2D and 3D)."""

import textwrap

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from . import style

SLICE_H = 2.0  # 3D: particles with |z| < SLICE_H * h
MIN_SLICE = 400  # fewer than this in the slice: take the particles nearest z = 0 instead


def select_slice(snapshot):
    """Indices of the particles to draw and a description of the selection."""
    if snapshot.dim < 2:
        raise ValueError(f"{snapshot.path}: a density map needs a 2D or 3D run")
    if snapshot.dim < 3:
        return np.arange(snapshot.n), ""
    z = np.abs(snapshot.x[:, 2])
    h = snapshot.fields.get("h")
    if h is not None:
        sel = np.flatnonzero(z < SLICE_H * h)
        if len(sel) >= MIN_SLICE:
            return sel, f"slice |z| < {SLICE_H:g}h"
    k = min(snapshot.n, max(MIN_SLICE, int(round(snapshot.n ** (2.0 / 3.0)))))
    sel = np.argsort(z)[:k]
    return sel, f"the {k:,} particles nearest z = 0 (|z| < {z[sel].max():.3g})"


def marker_size(ax, fig, n, xspan, yspan):
    """Scatter area (points^2) so that n markers roughly tile the axes."""
    bbox = ax.get_position()
    w_pt, h_pt = bbox.width * fig.get_figwidth() * 72, bbox.height * fig.get_figheight() * 72
    return float(np.clip(1.6 * w_pt * h_pt / max(n, 1), 0.15, 40.0))


def shock_overlay(ax, kind, jumps, shock_radius=None, measured_radius=None):
    """Draws the exact shock (and contact) over a map; returns legend handles."""
    handles = []
    if kind == "r":
        r = shock_radius
        if r is None:
            r = next((j.position for j in jumps if "shock" in j.kind), None)
        if r is not None:
            ax.add_patch(Circle((0, 0), r, fill=False, color="#FF3B30", lw=1.3, ls="--", zorder=5))
            handles.append(
                Line2D([], [], color="#FF3B30", ls="--", lw=1.3, label=f"exact shock, r = {r:.4g}")
            )
        if measured_radius is not None:
            ax.add_patch(
                Circle((0, 0), measured_radius, fill=False, color="#FF00FF", lw=1.1, ls=":", zorder=5)
            )
            handles.append(
                Line2D(
                    [],
                    [],
                    color="#FF00FF",
                    ls=":",
                    lw=1.1,
                    label=f"measured shock, r = {measured_radius:.4g}",
                )
            )
        return handles
    for j in jumps:
        if "shock" in j.kind or "contact" in j.kind:
            colour, ls = ("#FF3B30", "--") if "shock" in j.kind else ("#FF00FF", ":")
            ax.axvline(j.position, color=colour, lw=1.2, ls=ls, zorder=5)
            handles.append(
                Line2D([], [], color=colour, ls=ls, lw=1.2, label=f"exact {j.kind}, x = {j.position:.4g}")
            )
    return handles


def oblique_overlay(ax, oblique, hi_y):
    """The wedge's attached shock: a line from the ramp tip at the exact angle, and the fitted one."""
    handles = []
    x0, beta_exact, beta, x_fit = oblique
    for start, angle, colour, ls, label in (
        (x0, beta_exact, "#FF3B30", "--", f"exact shock, β = {beta_exact:.3f}°"),
        (x_fit, beta, "#FF00FF", ":", f"measured shock, β = {beta:.3f}°" if beta is not None else None),
    ):
        if start is None or angle is None:
            continue
        t = np.tan(np.radians(angle))
        ax.plot([start, start + hi_y / t], [0.0, hi_y], color=colour, ls=ls, lw=1.3, zorder=5)
        handles.append(Line2D([], [], color=colour, ls=ls, lw=1.3, label=label))
    return handles


def plot_density_map(
    snapshot, kind, out_png, title, shock_radius=None, measured_radius=None, oblique=None
):
    sel, how = select_slice(snapshot)
    pick = sel[style.subsample(len(sel))]
    x, y = snapshot.x[pick, 0], snapshot.x[pick, 1]
    rho = snapshot.fields["rho"][pick]
    ref = snapshot.reference.get("rho")
    lo = (
        snapshot.box_lo[:2]
        if snapshot.box_lo is not None and len(snapshot.box_lo) >= 2
        else [x.min(), y.min()]
    )
    hi = (
        snapshot.box_hi[:2]
        if snapshot.box_hi is not None and len(snapshot.box_hi) >= 2
        else [x.max(), y.max()]
    )
    xspan, yspan = float(hi[0] - lo[0]), float(hi[1] - lo[1])
    panels = 2 if ref is not None else 1
    wide = xspan / max(yspan, 1e-12) > 2.5  # a shock tube: panels stacked
    # Fixed layouts (tight_layout would cost as much as the drawing): the axes keep the box's aspect.
    if wide:
        panel_h = max(0.9, 10.0 * yspan / xspan)
        height = 1.0 + panels * (panel_h + 0.75) + 0.4
        fig, axes = style.new_figure(panels, 1, figsize=(12, height), squeeze=False)
        axes = axes[:, 0]
        fig.subplots_adjust(
            left=0.06, right=0.93, top=1 - 0.85 / height, bottom=0.75 / height, hspace=0.75 / (panel_h + 0.1)
        )
    else:
        fig, axes = style.new_figure(1, panels, figsize=(max(5.4 * panels + 0.6, 8.0), 5.6), squeeze=False)
        axes = axes[0]
        fig.subplots_adjust(left=0.06, right=0.935, top=0.86, bottom=0.14, wspace=0.32)
    vmin, vmax = np.percentile(rho, [0.2, 99.8])
    data = [(rho, "viridis", (vmin, vmax), "density ρ")]
    if ref is not None:
        err = rho - ref[pick]
        lim = float(np.percentile(np.abs(err), 99.5)) or 1.0
        data.append((err, "RdBu_r", (-lim, lim), "ρ − ρ exact"))
    handles = []
    for ax, (c, cmap, (a, b), label) in zip(axes, data):
        ax.set_aspect("equal")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.grid(False)
        ax.set_facecolor("0.93")
        ax.tick_params(labelsize=8)
        s = marker_size(ax, fig, len(pick), xspan, yspan)
        sc = ax.scatter(x, y, c=c, s=s, cmap=cmap, vmin=a, vmax=b, lw=0, rasterized=True)
        cb = fig.colorbar(
            sc, ax=ax, shrink=0.9 if not wide else 1.0, pad=0.02, fraction=0.046 if not wide else 0.02
        )
        cb.set_label(label)
        if oblique is not None:
            handles = oblique_overlay(ax, oblique, float(hi[1]))
        else:
            handles = shock_overlay(ax, kind, snapshot.jumps, shock_radius, measured_radius)
        ax.set_xlabel("x")
        ax.set_ylabel("y")
        ax.set_title(label)
    sub = [how] if how else []
    if len(pick) < len(sel):
        sub.append(f"{len(pick):,} of {len(sel):,} particles drawn")
    elif how:
        sub.append(f"{len(sel):,} particles")
    # Wrapped to the figure's width: a title with overrides ("set Case:theta_deg=30") ran off it.
    width_chars = max(40, int(fig.get_figwidth() * 72 / 6.5))
    lines = textwrap.wrap(title, width_chars) + ([", ".join(sub)] if sub else [])
    fig.suptitle("\n".join(lines), fontsize=11)
    if handles:
        fig.legend(
            handles=handles, loc="lower center", ncol=len(handles), frameon=False, bbox_to_anchor=(0.5, 0.0)
        )
    return style.save(fig, out_png)
