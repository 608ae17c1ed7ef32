"""The performance dashboard: an HTML page with one time-series plot per benchmark family.

Everything it shows comes from perf_summary.json, written by `shockbench perf dashboard`: the
medians, quartiles, control normalisation, regression verdicts and target status are computed
there (C++, perf/include/shockbench/perf/dashboard_summary.hpp) and only drawn here, so a "regression" has
one definition. The page needs no network: the PNGs sit next to index.html.
"""

import html
import json
import math
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TIME_UNITS = [(1e9, "s"), (1e6, "ms"), (1e3, "µs"), (1.0, "ns")]


def time_scale(values_ns):
    """A divisor and unit name for times in ns, chosen from the largest value."""
    top = max((abs(v) for v in values_ns if v is not None), default=1.0)
    for divisor, name in TIME_UNITS:
        if top >= divisor:
            return divisor, name
    return 1.0, "ns"


def shown_path(path):
    """The history folder as the user would type it: relative to the working folder when inside."""
    if not path:
        return ""
    rel = os.path.relpath(path)
    return path if rel.startswith("..") else rel


def slug(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_") or "benchmark"


def short_commit(record):
    c = record["commit"]
    return c if c == "unknown" else c[:8] + ("+" if record.get("dirty") else "")


def record_name(record):
    return f"#{record['index']} {short_commit(record)}"


def record_label(record):
    date = (record.get("commit_date") or record.get("recorded_at") or "")[:16].replace("T", " ")
    return f"#{record['index']} {short_commit(record)}\n{date}"


def groups(summary):
    """Benchmarks grouped into plots: one per (family, unit), control benchmarks apart."""
    out = {}
    for b in summary["benchmarks"]:
        if not b["points"]:
            continue
        key = ("control" if b["control"] else b["family"], b["unit"])
        out.setdefault(key, []).append(b)
    return out


def display_unit(benchmarks):
    """(divisor, unit label) for a group: times in ns are rescaled, other units kept."""
    unit = benchmarks[0]["unit"]
    if unit != "ns":
        return 1.0, unit
    values = [p["q3"] for b in benchmarks for p in b["points"]]
    divisor, name = time_scale(values)
    return divisor, f"{name} per iteration"


def plot_group(summary, key, benchmarks, out_dir):
    family, _ = key
    records = summary["records"]
    targets = summary["targets"]
    divisor, unit = display_unit(benchmarks)
    control = family == "control"
    if control:  # the controls measure the machine: normalising them by themselves says nothing
        fig, ax = plt.subplots(1, 1, figsize=(7.5, 4.2))
        axes = [ax]
        panels = [(ax, False, "raw (these define the control time)")]
    else:
        fig, axes = plt.subplots(1, 2, figsize=(12.5, 4.2), sharey=False)
        panels = [(axes[0], False, "raw"),
                  (axes[1], True, "control-normalised (machine speed of the newest record)")]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    all_values = []
    for ax, normalised, title in panels:
        for k, b in enumerate(benchmarks):
            colour = colours[k % len(colours)]
            xs, med, lo, hi = [], [], [], []
            for p in b["points"]:
                src = p["normalised"] if normalised else p
                if src is None:
                    continue
                xs.append(p["record"])
                med.append(src["median"] / divisor)
                lo.append(src["q1"] / divisor)
                hi.append(src["q3"] / divisor)
            if not xs:
                continue
            all_values += lo + hi
            rest = b["name"][len(b["family"]) + 1 :]
            label = rest if rest and not b["control"] else b["name"]
            ax.fill_between(xs, lo, hi, color=colour, alpha=0.2, lw=0)
            ax.plot(xs, med, "o-", color=colour, ms=4, lw=1.3, label=label)
            for p, x, y in zip(b["points"], xs, med):
                v = p.get("vs_previous")
                if not v:
                    continue
                verdict = v["normalised_verdict"] if normalised else v["verdict"]
                if verdict == "slower" and not b["control"]:
                    ax.plot([x], [y], "v", color="red", ms=11, mfc="none", mew=2)
                    ax.annotate(f"×{(v['normalised_ratio'] if normalised else v['ratio']):.2f}",
                                (x, y), textcoords="offset points", xytext=(6, 6), color="red", fontsize=8)
                elif verdict == "faster" and not b["control"]:
                    ax.plot([x], [y], "^", color="green", ms=11, mfc="none", mew=2)
            if not normalised and b["target"] is not None:
                t = targets[b["target"]]
                ax.axhline(t["bound"], color=colour, ls="--", lw=1.2)
                ax.annotate(f"target ≤ {t['bound']:g} {t['unit']}", (0.01, t["bound"]),
                            xycoords=("axes fraction", "data"), textcoords="offset points",
                            xytext=(0, 3), fontsize=8, color=colour)
                all_values.append(t["bound"])
        ax.set_title(title, fontsize=9)
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
        ax.set_xticks(range(len(records)))
        ax.set_xticklabels([record_label(r) for r in records], fontsize=7)
        ax.set_xlim(-0.5, len(records) - 0.5)
    positive = [v for v in all_values if v and v > 0]
    for ax, _, _ in panels:
        if positive and max(positive) / min(positive) > 30:
            ax.set_yscale("log")
        else:
            # Room above the highest point for the ratio of a marked step.
            ax.set_ylim(bottom=0, top=ax.get_ylim()[1] * 1.12)
    axes[0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{family}: median and interquartile band over the repetitions; ▽ slower, △ faster "
                 f"than the previous record", fontsize=10)
    fig.tight_layout()
    name = f"perf_{slug(family)}_{slug(unit)}.png"
    fig.savefig(os.path.join(out_dir, name), dpi=100)
    plt.close(fig)
    return name


def fmt_value(value, unit):
    if value is None:
        return "–"
    if unit == "ns":
        divisor, name = time_scale([value])
        return f"{value / divisor:.3g} {name}"
    return f"{value:.3g} {unit}"


def fmt_p(p):
    return "–" if p is None else f"{p:.3g}"


def table(header, rows, classes=None):
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for i, row in enumerate(rows):
        cls = f' class="{classes[i]}"' if classes and classes[i] else ""
        out.append(f"<tr{cls}>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def latest_rows(summary):
    rows, classes = [], []
    records = summary["records"]
    for b in summary["benchmarks"]:
        if not b["points"]:
            continue
        p = b["points"][-1]
        v = p.get("vs_previous") or {}
        verdict = v.get("verdict", "–")
        norm_verdict = v.get("normalised_verdict") or "–"
        target = ""
        if b["target"] is not None:
            t = summary["targets"][b["target"]]
            met = p["median"] <= t["bound"]
            target = f"≤ {t['bound']:g} {html.escape(t['unit'])} ({'met' if met else 'missed'})"
        norm = p["normalised"]["median"] if p["normalised"] else None
        rows.append([
            html.escape(b["name"]) + (" <i>(control)</i>" if b["control"] else ""),
            html.escape(b["suite"]),
            html.escape(record_name(records[p["record"]])),
            str(p["n"]),
            fmt_value(p["median"], b["unit"]),
            f"{fmt_value(p['q1'], b['unit'])} – {fmt_value(p['q3'], b['unit'])}",
            fmt_value(norm, b["unit"]),
            "–" if not v else f"{v['ratio']:.3f}",
            fmt_p(v.get("p_value")),
            verdict,
            norm_verdict,
            target,
        ])
        classes.append("slower" if verdict == "slower" and not b["control"] else
                       "faster" if verdict == "faster" and not b["control"] else "")
    return rows, classes


def build_page(summary, images):
    records = summary["records"]
    o = summary["options"]
    newest = records[-1] if records else {}
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>ShockBench performance</title>",
        "<style>body{font-family:sans-serif;margin:1.5em;max-width:1400px}"
        "table{border-collapse:collapse;margin:0.5em 0 1.5em}"
        "td,th{border:1px solid #ccc;padding:3px 7px;font-size:13px;text-align:left}"
        "th{background:#eee}tr.slower td{background:#fdd}tr.faster td{background:#dfd}"
        "td.met{color:#060}td.missed{color:#a00;font-weight:bold}"
        "img{max-width:100%;border:1px solid #ddd;margin-bottom:1em}"
        "p.note{color:#555;font-size:13px}</style></head><body>",
        "<h1>ShockBench performance</h1>",
        f"<p class='note'>{len(records)} record(s) from <code>{html.escape(shown_path(summary.get('history', '')))}</code>, "
        f"ordered by commit date. Metric <b>{html.escape(o['metric'])}</b> per iteration "
        "(targets: their own quantity). Verdict against the previous record: slower or faster when the "
        f"median ratio is beyond ±{100 * o['threshold']:g}% <i>and</i> the two-sided Mann–Whitney U test "
        f"over the repetitions gives p &lt; {o['alpha']:g}; else unchanged. "
        "Normalised values are divided by the control time of their own run (bench_control: memory "
        "triad and dependent integer chain) and rescaled to the newest record's machine speed. "
        f"Newest record: CPU {html.escape(str(newest.get('cpu_model', '?')))}, "
        f"{html.escape(str(newest.get('threads', '?')))} thread(s), load average before "
        f"{html.escape(str(newest.get('load_average_before')))}.</p>",
    ]
    regressions = summary["regressions"]
    parts.append("<h2>Regressions</h2>")
    if regressions:
        rows = [[html.escape(r["benchmark"]), html.escape(record_name(records[r["previous"]])),
                 html.escape(record_name(records[r["record"]])), f"{r['ratio']:.3f}", fmt_p(r["p_value"]),
                 "normalised" if r["normalised"] else "raw"] for r in regressions]
        parts.append(table(["benchmark", "from", "to", "ratio", "p-value", "comparison"], rows))
    else:
        parts.append("<p>None: no benchmark is significantly slower than its previous record.</p>")

    parts.append("<h2>Targets (one thread)</h2>")
    rows = []
    for t in summary["targets"]:
        latest = t["latest"]
        bound = ("≤ " if t["kind"] == "max" else "≥ ") + f"{t['bound']:g} {t['unit']}"
        what = html.escape(t["benchmark"]) + (f" vs {html.escape(t['baseline'])}" if t["baseline"] else "")
        if latest is None:
            rows.append([html.escape(t["label"]), what, "no data yet", bound, "–"])
        else:
            status = "<span style='color:#060'>met</span>" if latest["met"] else "<b style='color:#a00'>missed</b>"
            rows.append([html.escape(t["label"]), what,
                         f"{latest['value']:.3g} {html.escape(t['unit'])} "
                         f"({html.escape(record_name(records[latest['record']]))})", html.escape(bound), status])
    parts.append(table(["target", "benchmark", "latest (median)", "bound", "status"], rows))

    parts.append("<h2>Latest figures</h2>")
    rows, classes = latest_rows(summary)
    parts.append(table(["benchmark", "suite", "record", "reps", "median", "interquartile range",
                        "normalised median", "ratio vs previous", "p-value", "verdict",
                        "normalised verdict", "target"], rows, classes))

    parts.append("<h2>Time series</h2>")
    for name in images:
        parts.append(f"<img src='{html.escape(name)}' alt='{html.escape(name)}'>")

    parts.append("<h2>Records</h2>")
    rows = []
    for r in records:
        rows.append([str(r["index"]), html.escape(short_commit(r)), html.escape(r.get("commit_date") or ""),
                     html.escape(r["recorded_at"]), html.escape(str(r.get("load_average_before"))),
                     html.escape(str(r.get("load_average_after"))), fmt_value(r.get("control_ns"), "ns"),
                     html.escape(r["file"])])
    parts.append(table(["#", "commit", "commit date", "recorded (UTC)", "load before", "load after",
                        "control time", "file"], rows))
    if summary.get("skipped"):
        parts.append("<h2>Skipped files</h2><ul>")
        for s in summary["skipped"]:
            parts.append(f"<li><code>{html.escape(s['file'])}</code>: {html.escape(s['reason'])}</li>")
        parts.append("</ul>")
    parts.append("</body></html>")
    return "\n".join(parts)


def build_dashboard(summary_path, out_dir):
    """Draws the plots and writes index.html into out_dir; returns the path of index.html."""
    with open(summary_path, encoding="utf-8") as f:
        summary = json.load(f)
    if summary.get("schema") != "shockbench-perf-summary":
        raise ValueError(f"{summary_path}: not a perf summary (write it with `shockbench perf dashboard`)")
    os.makedirs(out_dir, exist_ok=True)
    def order(item):  # families with a target first, the control last
        (family, unit), benchmarks = item
        has_target = any(b["target"] is not None for b in benchmarks)
        return (family == "control", not has_target, family.lower(), unit)

    images = [plot_group(summary, key, bs, out_dir) for key, bs in sorted(groups(summary).items(), key=order)]
    page = build_page(summary, images)
    index = os.path.join(out_dir, "index.html")
    tmp = index + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(tmp, index)
    return index


def dashboard_command(args):
    """Entry of `python -m shockbench_reports dashboard --summary FILE --out DIR`."""
    index = build_dashboard(args.summary, args.out)
    print(f"wrote {index}")
    return 0


def add_dashboard_parser(subparsers):
    p = subparsers.add_parser("dashboard", help="performance dashboard from perf_summary.json")
    p.add_argument("--summary", required=True, help="perf_summary.json written by `shockbench perf dashboard`")
    p.add_argument("--out", required=True, help="output folder for index.html and the PNGs")
    p.set_defaults(func=dashboard_command)
