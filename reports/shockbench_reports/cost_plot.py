"""Accuracy against cost: the headline error norm against wall time, one panel per case, one
line per variant through its resolutions (labelled with n)."""

import math

from matplotlib.lines import Line2D

from . import style


def plot_accuracy_cost(panels, colours, ylabel, title, out_png, xlabel="wall time (s)"):
    """panels: list of (panel title, {variant: [(cost, error, n_label), ...]}); the cost is the
    wall time in seconds unless xlabel says otherwise (the particle count)."""
    ncol = min(3, len(panels))
    nrow = math.ceil(len(panels) / ncol)
    # Wide enough for the title and the legend even with one panel; the legend's rows of
    # variants (5 to a row at most) get their own space on top.
    width = max(4.4 * ncol, 8.8)
    legend_cols = min(len(colours), max(2, int(width / 1.7)), 5) or 1
    legend_rows = math.ceil(len(colours) / legend_cols)
    top = 0.55 + 0.28 * legend_rows  # inches above the panels for the title and the legend
    height = 3.6 * nrow + top
    fig, axes = style.new_figure(nrow, ncol, figsize=(width, height), squeeze=False)
    for ax in axes.ravel()[len(panels) :]:
        ax.set_visible(False)
    for ax, (name, series) in zip(axes.ravel(), panels):
        for variant in [v for v in colours if v in series]:
            pts = sorted(p for p in series[variant] if p[0] and p[1] and p[0] > 0 and p[1] > 0)
            if not pts:
                continue
            colour, marker = colours[variant]
            ax.plot(
                [p[0] for p in pts], [p[1] for p in pts], "-", marker=marker, color=colour, ms=5.5, lw=1.3
            )
            for w, e, n in pts:
                ax.annotate(
                    f"n={n}", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7, color=colour
                )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.25)
        ax.set_title(name)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.margins(0.12)
        style.log_ticks(ax, "y")
        style.log_ticks(ax, "x", dense_below=1.0)
    handles = [Line2D([], [], color=c, marker=m, lw=1.3, ms=5.5, label=v) for v, (c, m) in colours.items()]
    fig.suptitle(title, fontsize=11, y=1 - 0.1 / height, va="top")
    fig.legend(
        handles=handles,
        loc="upper center",
        ncol=legend_cols,
        frameon=False,
        bbox_to_anchor=(0.5, 1 - 0.4 / height),
    )
    # The left margin holds the y label beside tick labels as wide as "5 x 10^-3" (at 0.8 inch
    # the label's first letters were cut off at the figure's edge).
    fig.subplots_adjust(
        left=1.05 / width, right=0.98, bottom=0.55 / height, top=1 - (top + 0.3) / height, wspace=0.36, hspace=0.5
    )
    return style.save(fig, out_png)


def plot_accuracy_particles(panels, colours, ylabel, title, out_png):
    """The same against the particle count (panels hold (particles, error, n_label))."""
    return plot_accuracy_cost(panels, colours, ylabel, title, out_png, xlabel="particles at the end of the run")
