"""One section per (case, dimension): convergence, case metrics, and a card per run with its
profiles, density map, conservation, error norms and scheme parameters."""

import os

from . import flow_ladder, oblique_sweep, override_study, page, run_plots, style
from .convergence_plot import plot_convergence
from .sections_summary import case_anchor
from .suite import PROFILE_ORDER, WEIGHTING_ORDER, _rank

esc = page.esc


def _res(run):
    try:
        return float(run.resolution)
    except (TypeError, ValueError):
        return 0.0


def fit_rows(fits, with_group):
    rows = []
    for f in fits:
        ci = f"[{f.ci[0]:.2f}, {f.ci[1]:.2f}]" if f.ci else ("n/a (2 points)" if len(f.h) == 2 else "n/a")
        rates = ", ".join("–" if r is None else f"{r:.2f}".replace("-0.00", "0.00") for r in f.pair_rates)
        row = [esc(f.variant), esc(style.FIELD_SYMBOL.get(f.field, f.field))]
        if with_group:
            row += [esc(f.weighting), esc(f.profile), esc(f.mask or "–")]
        row += [
            esc(len(f.h)),
            esc("–" if f.order is None else f"{f.order:.3f}"),
            esc(ci),
            esc(style.fmt(f.r_squared)),
            esc(rates or "–"),
            esc(f"{f.expected_order:g}"),
            esc("" if f.source == "results.json" else "fitted by the report"),
        ]
        rows.append(row)
    return rows


def convergence_block(suite, case, dim, colours, images, kind):
    fits = [f for f in suite.fits if (f.case, f.dim) == (case, dim) and len(f.h) >= 2]
    if not fits:
        return '<p class="note">No resolution ladder for this case: no convergence fit.</p>'
    groups = {}
    for f in fits:
        groups.setdefault((f.weighting, f.profile, f.norm), []).append(f)
    keys = sorted(
        groups, key=lambda k: (_rank(k[0], WEIGHTING_ORDER), _rank(k[1], PROFILE_ORDER), k[2] != "L1")
    )
    out = ["<h3>Convergence</h3>"]
    for i, key in enumerate(keys):
        weighting, profile, norm = key
        mask = next((f.mask for f in groups[key] if f.mask), None)
        desc = run_plots.norm_text({"weighting": weighting, "profile": profile, "mask": mask}, norm)
        table = page.table(
            ["Variant", "Field", "Points", "Order p", "95% CI", "R²", "Pair rates", "Expected", ""],
            fit_rows(groups[key], False),
            numeric=(2, 3, 5, 7),
        )
        if i == 0:  # the headline norm gets the figure; the others (same ladders) their tables
            title = f"{style.case_title(case, dim)} — convergence of {norm}\n{desc}"
            name = f"convergence-{case}-{dim}d-{weighting}-{profile}-{norm}.png"
            out.append(
                images.request(
                    name,
                    plot_convergence,
                    (groups[key], colours, title, kind),
                    f"Convergence, {desc}",
                    esc(
                        f"{desc}. Lines: least-squares fits of log E on log h, slope p with its 95% "
                        "interval (Student t); dashed: the expected order."
                    ),
                    cost=2,
                )
            )
            out.append(table)
        else:
            out.append(
                page.details(
                    esc(f"Fits of {norm}, {weighting} weighting, {profile} (mask: {mask or 'none'})"), table
                )
            )
    return "".join(out)


def metrics_block(runs):
    """Case metrics of each run; a metric with an `<name>_exact` partner shows both and the
    relative error in one cell."""
    runs = [r for r in runs if r.ok and isinstance(r.metrics, dict) and r.metrics]
    keys = []
    for r in runs:
        for k, v in r.metrics.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in keys:
                keys.append(k)
    if not keys:
        return ""
    shown = [k for k in keys if not (k.endswith("_exact") and k[: -len("_exact")] in keys)]
    rows = []
    for r in runs:
        m = r.metrics
        row = [f'<a href="#{esc(r.anchor)}">{esc(r.variant)} · n = {esc(r.n_label)}</a>']
        for k in shown:
            a, b = m.get(k), m.get(k + "_exact")
            cell = esc(style.fmt(a, 4))
            if isinstance(a, (int, float)) and isinstance(b, (int, float)):
                rel = f" · rel. error {style.fmt(abs(a / b - 1), 2)}" if b else ""
                cell += f'<br><span class="muted">exact {esc(style.fmt(b, 4))}{esc(rel)}</span>'
            row.append(cell)
        rows.append(row)
    head = ["Run"] + [k.replace("_", " ") for k in shown]
    return "<h3>Case metrics</h3>" + page.table(head, rows, numeric=tuple(range(1, len(head))))


def errors_block(run):
    if not run.errors:
        return '<p class="note">No errors file.</p>'
    cols = []
    for r in run.errors:
        c = (r.get("weighting"), r.get("profile"))
        if c not in cols:
            cols.append(c)
    cols.sort(key=lambda c: (_rank(c[1], PROFILE_ORDER), _rank(c[0], WEIGHTING_ORDER)))
    fields = []
    for r in run.errors:
        if r.get("field") not in fields:
            fields.append(r.get("field"))
    masks = sorted({str(r.get("mask")) for r in run.errors})
    head = ["Field"] + [f"L1 {w} · {p}" for w, p in cols]
    rows = []
    for f in fields:
        row = [esc(f)]
        for w, p in cols:
            hit = next(
                (
                    r
                    for r in run.errors
                    if (r.get("field"), r.get("weighting"), r.get("profile")) == (f, w, p)
                ),
                None,
            )
            row.append(esc(style.fmt(hit.get("L1")) if hit else "–"))
        rows.append(row)
    note = f'<p class="note">Weighting: particle = plain mean over particles, volume = m/ρ-weighted. Mask: {esc("; ".join(masks))}.</p>'
    full_head = ["Field", "Weighting", "Profile", "Mask", "n", "h mean", "L1", "L2", "L∞", "Time", "Steps"]
    full = [
        [
            esc(r.get("field")),
            esc(r.get("weighting")),
            esc(r.get("profile")),
            esc(r.get("mask")),
            esc(style.fmt(r.get("n"))),
            esc(style.fmt(r.get("h_mean"))),
            esc(style.fmt(r.get("L1"))),
            esc(style.fmt(r.get("L2"))),
            esc(style.fmt(r.get("Linf"))),
            esc(style.fmt(r.get("time"))),
            esc(style.fmt(r.get("steps"))),
        ]
        for r in run.errors
    ]
    return (
        page.table(head, rows, numeric=tuple(range(1, len(head))))
        + note
        + page.details(
            f"All error norms ({len(run.errors)} rows)",
            page.table(full_head, full, numeric=(4, 5, 6, 7, 8, 9, 10)),
        )
    )


def facts(run, suite_dir):
    i = run.info
    items = [
        ("particles", style.fmt(i.get("particles"))),
        ("steps", style.fmt(i.get("steps"))),
        ("wall time", style.fmt_seconds(i.get("wall_s")) if i.get("wall_s") is not None else None),
        ("t end", style.fmt(i.get("t_end"))),
        ("mean neighbours", style.fmt(i.get("mean_neighbours"))),
    ]
    worst = (
        (i.get("conservation") or {}).get("worst_relative_error")
        if isinstance(i.get("conservation"), dict)
        else None
    )
    if isinstance(worst, dict):
        items.append(("worst conservation error", ", ".join(f"{k} {style.fmt(v)}" for k, v in worst.items())))
    folder = os.path.relpath(run.folder, suite_dir) if run.folder else None
    items.append(("folder", folder))
    spans = " ".join(f"<span><b>{esc(k)}</b> {esc(v)}</span>" for k, v in items if v not in (None, "–"))
    return f'<p class="facts">{spans}</p>'


def run_card(run, colours, images, suite_dir):
    colour = colours.get(run.variant, (style.PALETTE[0], "o"))[0]
    status = {"ok": ("ok", "ok"), "failed": ("FAILED", "failed"), "missing": ("MISSING", "missing")}[
        run.status
    ]
    out = [
        f'<article class="run {status[1]}" id="{esc(run.anchor)}">',
        f"<h3>{esc(run_plots.run_title(run))} {page.badge(status[0], status[1])}</h3>",
        facts(run, suite_dir),
    ]
    if not run.ok:  # the error and the configuration that produced it; nothing to plot
        out.append(f'<pre class="error">{esc(run.error or run.status)}</pre>')
        out += parameter_blocks(run)
        out.append("</article>")
        return "".join(out)
    cost = float(run.info.get("particles") or 1000)
    if run.snapshot_path and run_plots.is_flow_case(run):
        out.append(
            images.request(
                f"{run.name}-contours.png",
                run_plots.draw_flow_contours,
                (run,),
                f"Density contours of {run.name}",
                "30 density contours (left) beside the particles coloured by density (right), as in "
                "Woodward & Colella's figures.",
                cost=cost,
            )
        )
    if run.snapshot_path and not run_plots.is_flow_case(run):
        out.append(
            images.request(
                f"{run.name}-profiles.png",
                run_plots.draw_profile,
                (run, colour),
                f"Profiles of {run.name}",
                "Dots: particles; band: binned mean ± σ (2D/3D); black: exact; lower panels: particle − exact "
                "at the particle, grey: windows excluded from the norms.",
                cost=cost,
            )
        )
    if run.snapshot_path:
        if run.dim and run.dim >= 2:
            out.append(
                images.request(
                    f"{run.name}-density-map.png",
                    run_plots.draw_density_map,
                    (run,),
                    f"Density map of {run.name}",
                    "Particles coloured by density (3D: a thin slice about z = 0) and by the error against the exact "
                    "density; red dashed: the exact shock.",
                    cost=cost,
                )
            )
    else:
        out.append('<p class="plot-problem">No snapshot in the run folder: no profiles.</p>')
    out.append("<h4>Error norms</h4>" + errors_block(run))
    for p in run.problems:
        out.append(f'<p class="plot-problem">{esc(p)}</p>')
    out += parameter_blocks(run)
    out.append("</article>")
    return "".join(out)


def parameter_blocks(run):
    """Collapsible scheme parameters, resolved configuration and conservation totals of run.json."""
    out = []
    for title, key in (
        ("Scheme parameters", "scheme"),
        ("Resolved configuration", "parameters"),
        ("Conservation totals", "conservation"),
    ):
        value = run.info.get(key)
        if value:
            n = f" ({len(value)} keys)" if isinstance(value, dict) else ""
            out.append(page.details(esc(title + n), page.kv_table(value, style.fmt)))
    return out


def case_section(suite, case, dim, colours, images):
    runs = [r for r in suite.runs if (r.case, r.dim) == (case, dim)]
    kind = next((r.kind for r in runs if r.ok), "x" if dim == 1 else "r")
    res = sorted({r.n_label for r in runs}, key=lambda s: float(s) if s.replace(".", "").isdigit() else 0)
    out = [
        f'<section class="block" id="{case_anchor(case, dim)}"><h2>{esc(style.case_title(case, dim))}</h2>',
        f'<p class="note">{len(runs)} runs · variants {esc(", ".join(dict.fromkeys(r.variant for r in runs)))} · '
        f"resolutions n = {esc(', '.join(res))} · profile coordinate {'x' if kind == 'x' else 'r (radial)'}</p>",
        convergence_block(suite, case, dim, colours, images, kind),
        metrics_block(runs),
    ]
    if case == "wedge":
        out.append(sweep_block(runs, images))
    out.append(study_block(suite.runs, runs, images))
    ladders = [r for r in runs if not r.overrides]
    if case in flow_ladder.FEATURES:
        out.append(self_convergence_block(ladders, case))
    for v in dict.fromkeys(r.variant for r in ladders):
        ladder = sorted([r for r in ladders if r.variant == v], key=_res)
        finest = ladder[-1]
        out.append(run_card(finest, colours, images, suite.dir))
        kept = [r for r in ladder if r.ok and r.conservation_path]
        if kept:
            out.append("<h4>Conservation over time</h4>")
            out.append(
                images.request(
                    f"{case}-{dim}d-{v}-conservation.png",
                    run_plots.draw_conservation,
                    (kept, colours.get(v, (style.PALETTE[0], "o"))[0]),
                    f"Conservation of {v}",
                    "Running maximum of the relative errors of the runs of this variant (darkest and solid: the "
                    "finest); right: the energy budget of the finest run.",
                    cost=len(kept) * 500,
                )
            )
        if len(ladder) > 1:
            coarse = "".join(run_card(r, colours, images, suite.dir) for r in ladder[:-1])
            label = f"Coarser runs of {v} (n = {', '.join(r.n_label for r in ladder[:-1])})"
            out.append(page.details(esc(label), coarse, cls="group"))
    extra = [r for r in runs if r.overrides]
    if extra:
        cards = "".join(run_card(r, colours, images, suite.dir) for r in extra)
        out.append(page.details(esc(f"Runs with --set overrides ({len(extra)}), the gates' own"), cards, cls="group"))
    out.append("</section>")
    return "".join(out)


def sweep_block(runs, images):
    """The wedge's theta-beta-M table and figure over every wedge run (the sweep's runs carry
    their Mach number and ramp angle as --set overrides)."""
    points = oblique_sweep.sweep_points(runs)
    if not points:
        return ""
    gamma = next((r.info.get("scheme", {}).get("gamma") for r in runs if isinstance(r.info.get("scheme"), dict)), None)
    gamma = float(gamma) if isinstance(gamma, (int, float)) else 1.4
    rows = []
    for p in points:
        link = f'<a href="#{esc(p["anchor"])}">{esc(p["variant"])} · n = {esc(p["n"])}</a>'
        if p["detached"]:
            so = p["standoff"]
            measured = "detached: stand-off " + (style.fmt(so, 4) if isinstance(so, (int, float)) and so >= 0 else "n/a (reached the inflow)")
            rows.append([link, esc(f"{p['mach']:g}"), esc(f"{p['theta']:g}"), esc(f"exact: detached (θ_max {style.fmt(p['theta_max'], 4)}°)"), esc(measured), "–"])
        else:
            rows.append([link, esc(f"{p['mach']:g}"), esc(f"{p['theta']:g}"), esc(style.fmt(p["beta_exact"], 5)), esc(style.fmt(p["beta"], 5)), esc(style.fmt(p["error"], 3))])
    table = page.table(["Run", "M", "θ (deg)", "β exact (deg)", "β measured (deg)", "error (deg)"], rows, numeric=(1, 2, 3, 4, 5))
    figure = images.request(
        "wedge-theta-beta-mach.png",
        oblique_sweep.plot_sweep,
        (points, gamma, "Oblique wedge: measured shock angles on the θ-β-M relation"),
        "Theta-beta-Mach curves with the measured shock angles",
        "Curves: the θ-β-M relation (NACA 1135 eq. 138), weak branch solid, strong dashed, θ_max marked; circles: "
        "the fitted shock angle of each run; crosses: runs past θ_max, whose shock is detached.",
        cost=2,
    )
    return "<h3>Shock angle against the θ-β-M relation</h3>" + figure + table


def self_convergence_block(ladders, case):
    """Per variant with >= 2 rungs: the features at each rung, their successive differences, and
    the L1 difference of the density grids between successive rungs."""
    out = []
    for v in dict.fromkeys(r.variant for r in ladders):
        ladder = sorted([r for r in ladders if r.variant == v and r.ok], key=_res)
        if len(ladder) < 2:
            continue
        try:
            features, grid, grid_order = flow_ladder.ladder_rows(ladder, case)
        except (OSError, ValueError) as e:
            out.append(f'<p class="plot-problem">self-convergence of {esc(v)}: {esc(e)}</p>')
            continue
        ns = [r.n_label for r in ladder]
        head = ["Feature"] + [f"n = {n}" for n in ns] + [f"|Δ| {a}→{b}" for a, b in zip(ns, ns[1:])] + ["order"]
        rows = []
        for label, values, diffs, order in features:
            rows.append(
                [esc(label)]
                + [esc(style.fmt(x, 4)) for x in values]
                + [esc(style.fmt(d, 3)) for d in diffs]
                + [esc("–" if order is None else f"{order:.2f}")]
            )
        if grid:
            l1_from = {a: l1 for a, _, l1, _ in grid}  # keyed by the coarser rung of each pair
            row = ["density grid, L1 of ρ between rungs"] + ["" for _ in ns]
            row += [esc(style.fmt(l1_from[a], 3)) if a in l1_from else "–" for a in ns[:-1]]
            row += [esc("–" if grid_order is None else f"{grid_order:.2f}")]
            rows.append(row)
        out.append(f"<h4>Self-convergence of {esc(v)}</h4>")
        out.append(page.table(head, rows, numeric=tuple(range(1, len(head)))))
    if not out:
        return ""
    return (
        "<h3>Self-convergence across the ladder</h3>"
        '<p class="note">No exact solution for the whole flow: the features at each resolution, their changes '
        "between successive resolutions (order: log of the ratio of successive changes over log of the refinement "
        "ratio), and the mean |Δρ| between successive runs on the common 100-per-unit grid.</p>" + "".join(out)
    )


def study_block(all_runs, runs, images):
    """A figure and table per parameter study among this case's runs (override_study.py)."""
    out = []
    for (case, dim, variant, res, key), points in override_study.studies(runs).items():
        refs = override_study.references(all_runs, case, dim, variant, res)
        name = f"study-{case}-{dim}d-{variant}-n{res}-{key}.png"
        title = f"{style.case_title(case, dim)} · {variant} · n = {style.fmt(float(res))}: against {key}"
        out.append(f"<h3>{esc(variant)} against {esc(key)}</h3>")
        out.append(
            images.request(
                name,
                override_study.plot_study,
                (points, refs, key, title),
                f"{variant} against {key}",
                "Solid: the runs with the override; dashed: the same variant without it and the standard variant at "
                "the same resolution.",
                cost=2,
            )
        )
        head = [key, "L1 of ρ"] + [label for m, label in override_study.METRICS]

        def row(first_cell, r):
            return [first_cell, esc(style.fmt(override_study.l1_rho(r), 4))] + [
                esc(style.fmt((r.metrics or {}).get(m), 4)) for m, _ in override_study.METRICS
            ]

        rows = [row(f'<a href="#{esc(r.anchor)}">{esc(f"{v:g}")}</a>', r) for v, r in points]
        rows += [row(esc(label), r) for label, r in refs]
        out.append(page.table(head, rows, numeric=tuple(range(1, len(head)))))
    return "".join(out)
