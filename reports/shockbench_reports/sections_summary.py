"""The top of the report: header, summary (gates and runs) and the variant comparison."""

import datetime

from . import page, style
from .cost_plot import plot_accuracy_cost, plot_accuracy_particles
from .run_plots import norm_text
from .suite import fmt_resolution, pick_row

esc = page.esc


def case_anchor(case, dim):
    return f"case-{images_safe(case)}-{dim}d"


def images_safe(text):
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in str(text))


def when(text):
    """ISO 8601 time as 'YYYY-MM-DD HH:MM:SS UTC' (or the text as given)."""
    if not text:
        return "–"
    try:
        t = datetime.datetime.fromisoformat(str(text).replace("Z", "+00:00"))
    except ValueError:
        return str(text)
    if t.tzinfo is not None:
        t = t.astimezone(datetime.timezone.utc)
        return t.strftime("%Y-%m-%d %H:%M:%S UTC")
    return t.strftime("%Y-%m-%d %H:%M:%S")


def counts(suite):
    passed = sum(1 for g in suite.gates if g["pass"])
    ok = sum(1 for r in suite.runs if r.ok)
    return passed, len(suite.gates) - passed, ok, len(suite.runs) - ok


def header(suite):
    passed, failed, ok, bad = counts(suite)
    wall = (
        suite.wall_s
        if suite.wall_s is not None
        else sum(float(r.info.get("wall_s") or 0) for r in suite.runs)
    )
    commit = suite.git_commit or "–"
    items = [
        ("Suite", esc(suite.name)),
        ("Git commit", f'<span class="mono" title="{esc(commit)}">{esc(commit[:12])}</span>'),
        ("Machine", esc(suite.machine or "–")),
        ("Started", esc(when(suite.started))),
        ("Total wall time", esc(style.fmt_seconds(wall))),
        (
            "Gates",
            f'{page.badge(f"{passed} passed", "pass")} {page.badge(f"{failed} failed", "fail" if failed else "pass")}',
        ),
        (
            "Runs",
            f'{page.badge(f"{ok} ok", "pass")} {page.badge(f"{bad} failed", "fail" if bad else "pass")}',
        ),
    ]
    meta = "".join(f"<div><dt>{k}</dt><dd>{v}</dd></div>" for k, v in items)
    return (
        f'<header class="top"><h1>ShockBench verification report · <span class="suite">{esc(suite.name)}</span></h1>'
        f'<dl class="meta">{meta}</dl></header>'
    )


def nav(suite):
    links = ['<a href="#summary">Summary</a>', '<a href="#comparison">Variant comparison</a>']
    links += [f'<a href="#{case_anchor(c, d)}">{esc(style.case_title(c, d))}</a>' for c, d in suite.cases()]
    return "".join(links)


def _bound(g):
    t = g.get("threshold")
    b = str(g.get("bound", "max")).lower()
    return ("≤ " if b == "max" else "≥ ") + style.fmt(t, 3) if t is not None else "–"


def gates_table(suite):
    if not suite.gates:
        return '<p class="note">This suite has no gates.</p>'
    order = sorted(range(len(suite.gates)), key=lambda i: (suite.gates[i]["pass"], i))  # failures first
    rows, classes = [], []
    for i in order:
        g = suite.gates[i]
        res = g.get("resolution")
        rows.append(
            [
                ("PASS" if g["pass"] else "FAIL", "result"),
                f'<span class="mono">{esc(g.get("id", ""))}</span>',
                esc(style.case_title(g.get("case", "?"), g.get("dim")) if g.get("case") else "–"),
                (esc(g.get("variant", "–")), "name"),
                esc(fmt_resolution(res) if res is not None else "ladder"),
                esc(g.get("field", "–")),
                esc(g.get("norm", "–")),
                esc(g.get("weighting", "–")),
                esc(g.get("mask", "–")),
                (esc(_bound(g)), "nowrap"),
                esc(style.fmt(g.get("value"), 4)),
                esc(g.get("reason", "")),
            ]
        )
        classes.append("gate " + ("pass" if g["pass"] else "fail"))
    head = [
        "Result",
        "Gate",
        "Case",
        "Variant",
        "n",
        "Field",
        "Norm",
        "Weighting",
        "Mask",
        "Bound",
        "Value",
        "Reason",
    ]
    return page.table(head, rows, row_classes=classes, numeric=(4, 10), table_id="gates")


def runs_table(suite):
    rows, classes = [], []
    for r in suite.runs:
        row = pick_row(r.errors, "rho")
        note = esc(r.error) if r.error else ""
        if r.problems:
            note += esc("; ".join(r.problems))
        rows.append(
            [
                ({"ok": "ok", "failed": "FAILED", "missing": "MISSING"}.get(r.status, r.status), "result"),
                (f'<a href="#{esc(r.anchor)}">{esc(r.name)}</a>', "name"),
                esc(style.case_title(r.case, r.dim)),
                (esc(r.variant), "name"),
                esc(r.n_label),
                esc(style.fmt(r.info.get("particles"))),
                esc(style.fmt(r.info.get("steps"))),
                esc(style.fmt_seconds(r.info.get("wall_s"))),
                esc(style.fmt(row.get("L1")) if row else "–"),
                note,
            ]
        )
        classes.append("run " + r.status)
    head = ["Status", "Run", "Case", "Variant", "n", "Particles", "Steps", "Wall time", "L1 ρ", "Error"]
    return page.table(head, rows, row_classes=classes, numeric=(4, 5, 6, 7, 8), table_id="runs")


def summary(suite):
    passed, failed, ok, bad = counts(suite)
    return (
        '<section class="block" id="summary"><h2>Summary</h2>'
        f"<h3>Gates: {passed} passed, {failed} failed</h3>"
        '<p class="note">Accuracy gates against the exact solution; failures first. The mask names the windows '
        "left out of each norm (k·h around each jump of the exact solution, around the origin or walls).</p>"
        f"{gates_table(suite)}"
        f"<h3>Runs: {ok} ok, {bad} failed</h3>"
        '<p class="note">L1 ρ: the headline norm of each run (volume-weighted (m/ρ) where available, over '
        "particles, with the run's mask).</p>"
        f"{runs_table(suite)}</section>"
    )


def _wall(run):
    w = run.info.get("wall_s")
    if w is None and run.errors:
        w = run.errors[0].get("wall_s")
    try:
        return float(w)
    except (TypeError, ValueError):
        return None


def _res(run):
    try:
        return float(run.resolution)
    except (TypeError, ValueError):
        return 0.0


def comparison(suite, colours, images):
    """Per variant totals, per case the finest run of each variant, and accuracy against cost."""
    vrows = []
    for v in suite.variants:
        runs = [r for r in suite.runs if r.variant == v]
        gates = [g for g in suite.gates if g.get("variant") == v]
        gp = sum(1 for g in gates if g["pass"])
        vrows.append(
            [
                f'<span style="color:{colours[v][0]}">■</span> {esc(v)}',
                esc(f"{sum(1 for r in runs if r.ok)} / {len(runs)}"),
                esc(f"{gp} / {len(gates)}"),
                esc(style.fmt_seconds(sum(_wall(r) or 0 for r in runs))),
            ]
        )
    out = ['<section class="block" id="comparison"><h2>Variant comparison</h2>']
    out.append(
        page.table(["Variant", "Runs ok", "Gates passed", "Wall time (all runs)"], vrows, numeric=(1, 2, 3))
    )
    rows, classes, panels, count_panels, note = [], [], [], [], ""
    for case, dim in suite.cases():
        series, counts, block = {}, {}, []
        for v in suite.variants:
            runs = sorted([r for r in suite.runs if (r.case, r.dim, r.variant) == (case, dim, v)], key=_res)
            ok = [r for r in runs if r.ok]
            pts = []
            by_count = []
            for r in ok:
                if r.overrides:
                    continue
                row = pick_row(r.errors, "rho")
                if row and _wall(r):
                    pts.append((_wall(r), row.get("L1"), r.n_label))
                    note = note or norm_text(dict(row, mask="each run's own (see its errors table)"))
                n = r.info.get("final_particles", r.info.get("particles"))
                if row and isinstance(n, (int, float)) and n > 0:
                    by_count.append((float(n), row.get("L1"), r.n_label))
            if pts:
                series[v] = pts
            if by_count:
                counts[v] = by_count
            if not runs:
                continue
            fin = ok[-1] if ok else None
            row_rho = pick_row(fin.errors, "rho") if fin else None
            row_p = pick_row(fin.errors, "p") if fin else None
            fit = next(
                (
                    f
                    for f in suite.fits
                    if (f.case, f.dim, f.variant, f.field) == (case, dim, v, "rho")
                    and row_rho
                    and (f.weighting, f.profile) == (row_rho.get("weighting"), row_rho.get("profile"))
                ),
                None,
            )
            order = "–"
            if fit and fit.order is not None:
                order = f"{fit.order:.2f}" + (f" [{fit.ci[0]:.2f}, {fit.ci[1]:.2f}]" if fit.ci else "")
            gates = [
                g
                for g in suite.gates
                if g.get("variant") == v and g.get("case") == case and g.get("dim") in (dim, None)
            ]
            failed_runs = len(runs) - len(ok)
            block.append(
                [
                    esc(style.case_title(case, dim)),
                    f'<span style="color:{colours[v][0]}">■</span> {esc(v)}',
                    esc(fin.n_label if fin else "–"),
                    [row_rho.get("L1") if row_rho else None],
                    esc(style.fmt(row_p.get("L1")) if row_p else "–"),
                    esc(order),
                    esc(style.fmt_seconds(_wall(fin)) if fin else "–"),
                    esc(f"{sum(1 for g in gates if g['pass'])} / {len(gates)}" if gates else "–"),
                    esc(f"{failed_runs} failed" if failed_runs else ""),
                ]
            )
        values = [b[3][0] for b in block if b[3][0] is not None]
        best = min(values) if values else None
        for b in block:
            v = b[3][0]
            b[3] = (
                (esc(style.fmt(v)), "num best")
                if v is not None and v == best and len(values) > 1
                else esc(style.fmt(v))
            )
            rows.append(b)
            classes.append("failed" if b[8] else "")
        if series:
            panels.append((style.case_title(case, dim), series))
        if counts:
            count_panels.append((style.case_title(case, dim), counts))
    head = [
        "Case",
        "Variant",
        "Finest n",
        "L1 ρ",
        "L1 p",
        "Order ρ [95% CI]",
        "Wall time",
        "Gates passed",
        "Runs",
    ]
    out.append("<h3>Per case, at the finest resolution of each variant</h3>")
    out.append(
        f'<p class="note">{esc(note)}. Bold: the smallest L1 ρ of the case. Order: the fitted slope of L1 ρ '
        "over the resolution ladder.</p>"
    )
    out.append(page.table(head, rows, row_classes=classes, numeric=(2, 3, 4, 6, 7)))
    out.append(metrics_comparison(suite, colours))
    if panels:
        out.append("<h3>Accuracy against cost</h3>")
        out.append(
            images.request(
                "accuracy-cost.png",
                plot_accuracy_cost,
                (
                    panels,
                    colours,
                    "L1 error of ρ",
                    "L1 error of density against wall time, per variant (labels: resolution n)",
                ),
                "Accuracy against cost",
                esc(note),
                cost=5,
            )
        )
    if count_panels:
        out.append("<h3>Accuracy against particle count</h3>")
        out.append(
            images.request(
                "accuracy-particles.png",
                plot_accuracy_particles,
                (
                    count_panels,
                    colours,
                    "L1 error of ρ",
                    "L1 error of density against the particle count at the end of the run, per variant",
                ),
                "Accuracy against particle count",
                esc(note + ". The particle count at the end: regularization with levels sets it by the refinement."),
                cost=5,
            )
        )
    out.append("</section>")
    return "".join(out)


def metrics_comparison(suite, colours):
    """Per case with metrics: the finest ladder run of each variant, its particles, wall time and
    metrics (the flow cases have no L1 against an exact solution; these are their figures)."""
    out = []
    for case, dim in suite.cases():
        rows = []
        for v in suite.variants:
            ladder = sorted(
                [r for r in suite.runs if (r.case, r.dim, r.variant) == (case, dim, v) and r.ok and not r.overrides],
                key=_res,
            )
            if not ladder:
                continue
            fin = ladder[-1]
            rows.append((v, fin, fin.metrics if isinstance(fin.metrics, dict) else {}))
        keys = [
            k
            for k in suite.results.get("comparison_metrics", [])
            if any(isinstance(m.get(k), (int, float)) and not isinstance(m.get(k), bool) for _, _, m in rows)
        ]
        if not keys:
            continue
        table = [
            [
                f'<span style="color:{colours[v][0]}">■</span> {esc(v)}',
                esc(fin.n_label),
                esc(style.fmt(fin.info.get("particles"))),
                esc(style.fmt(fin.info.get("final_particles"))),
                esc(style.fmt_seconds(_wall(fin)) if _wall(fin) else "–"),
            ]
            + [esc(style.fmt(m.get(k), 4)) for k in keys]
            for v, fin, m in rows
        ]
        out.append(f"<h4>{esc(style.case_title(case, dim))}: case metrics of the finest runs</h4>")
        out.append(
            page.table(
                ["Variant", "n", "Particles at start", "at the end", "Wall time"] + keys,
                table,
                numeric=tuple(range(1, 5 + len(keys))),
            )
        )
    if not out:
        return ""
    return "<h3>Case metrics</h3>" + "".join(out)
