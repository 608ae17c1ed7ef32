"""A suite folder (results.json + runs/) or one run folder, read into plain objects.

Layouts: docs/output-files.md. The reader is lenient where the format leaves a choice open (the
key naming a run's folder, a missing errors.json) and strict where nothing can be shown: a missing
folder or results.json raises BadInput with a one-line message naming it.
"""

import os

from . import fits as fitting
from .snapshot import final_snapshot_path, read_csv_columns, read_json


class BadInput(Exception):
    """The input named on the command line is missing or unreadable (exit status 2)."""


# Preferred norm for headline numbers (legends, comparison table, accuracy-cost plot): the
# volume-weighted (m/rho) L1 over the particles, which approximates the integral norm.
WEIGHTING_ORDER = ("volume", "particle")
PROFILE_ORDER = ("particles", "binned-x", "binned-r")


def _rank(value, order):
    return order.index(value) if value in order else len(order)


def pick_row(rows, field, weighting=None, profile=None):
    """The errors row for `field` with the given (or preferred) weighting and profile."""
    cands = [r for r in rows if r.get("field") == field]
    if weighting:
        cands = [r for r in cands if r.get("weighting") == weighting]
    if profile:
        cands = [r for r in cands if r.get("profile") == profile]
    cands.sort(
        key=lambda r: (_rank(r.get("weighting"), WEIGHTING_ORDER), _rank(r.get("profile"), PROFILE_ORDER))
    )
    return cands[0] if cands else None


def _number(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def fmt_resolution(res):
    v = _number(res)
    if v is None:
        return str(res) if res is not None else "?"
    return str(int(v)) if v == int(v) else f"{v:g}"


class Run:
    """One run folder: run.json, errors, metrics and the paths of its other files."""

    def __init__(self, name, folder, info, status, error=None):
        self.name = name
        self.folder = folder  # absolute path, or None when the folder is missing
        self.info = info or {}
        self.status = status  # "ok", "failed" or "missing"
        self.error = error
        self.case = self.info.get("case", "?")
        self.dim = int(self.info["dim"]) if _number(self.info.get("dim")) is not None else None
        self.variant = self.info.get("variant", "?")
        self.resolution = self.info.get("resolution")
        self.overrides = []  # the --set overrides of a gate's run (results.json); [] on a ladder
        self.errors = []
        self.metrics = {}
        self.snapshot_path = self.exact_path = self.conservation_path = None
        self.problems = []  # files that were expected but unreadable, shown on the page
        if folder and status == "ok":
            self._read_files()

    def _read_files(self):
        self.errors = self._read_errors()
        mpath = os.path.join(self.folder, "metrics.json")
        if os.path.isfile(mpath):
            try:
                self.metrics = read_json(mpath)
            except (OSError, ValueError) as e:
                self.problems.append(f"metrics.json: {e}")
        for attr, fname in (("exact_path", "exact.csv"), ("conservation_path", "conservation.csv")):
            p = os.path.join(self.folder, fname)
            setattr(self, attr, p if os.path.isfile(p) else None)
        self.snapshot_path = final_snapshot_path(self.folder)

    def _read_errors(self):
        jpath, cpath = os.path.join(self.folder, "errors.json"), os.path.join(self.folder, "errors.csv")
        try:
            if os.path.isfile(jpath):
                data = read_json(jpath)
                if isinstance(data, dict):  # tolerate {"rows": [...]} or {"errors": [...]}
                    data = data.get("rows", data.get("errors", []))
                return [r for r in data if isinstance(r, dict)]
            if os.path.isfile(cpath):
                cols = read_csv_columns(cpath)
                n = len(next(iter(cols.values()))) if cols else 0
                return [
                    {k: (v[i].item() if hasattr(v[i], "item") else v[i]) for k, v in cols.items()}
                    for i in range(n)
                ]
        except (OSError, ValueError, StopIteration) as e:
            self.problems.append(f"errors file: {e}")
        return []

    @property
    def ok(self):
        return self.status == "ok"

    @property
    def kind(self):
        """Profile coordinate: 'x' (planar) or 'r' (radial), from exact.csv's first column, else
        from the errors' binned profile, else x in 1D and r otherwise."""
        if self.exact_path:
            with open(self.exact_path) as f:
                first = f.readline().split(",")[0].strip()
            if first in ("x", "r"):
                return first
        for r in self.errors:
            if r.get("profile") in ("binned-x", "binned-r"):
                return r["profile"][-1]
        return "x" if self.dim == 1 else "r"

    @property
    def n_label(self):
        return fmt_resolution(self.resolution)

    @property
    def anchor(self):
        return "run-" + "".join(c if c.isalnum() or c in "-_" else "_" for c in self.name)

    def value(self, key):
        return self.info.get(key)


def load_run(folder, embedded=None, name=None):
    """A run from its folder; `embedded` is the run.json copy in results.json (used when the
    folder or its run.json is missing)."""
    info, status, error = dict(embedded or {}), None, None
    name = name or (os.path.basename(os.path.normpath(folder)) if folder else default_name(info))
    rj = os.path.join(folder, "run.json") if folder else None
    if folder and os.path.isdir(folder):
        if os.path.isfile(rj):
            try:
                info.update(read_json(rj))
            except (OSError, ValueError) as e:
                status, error = "failed", f"run.json unreadable: {e}"
        elif not embedded:
            status, error = "missing", f"no run.json in {folder}"
    else:
        status, error = "missing", f"run folder not found: {folder}"
        folder = None
    if str(info.get("status", "")).lower() == "failed":
        status, error = "failed", info.get("error") or error or "failed (no error text)"
    status = status or "ok"
    return Run(name, folder, info, status, error)


def default_name(info):
    return f"{info.get('case', 'run')}-{info.get('dim', '?')}d-{info.get('variant', '?')}-n{fmt_resolution(info.get('resolution'))}"


FOLDER_KEYS = ("folder", "dir", "path", "run_dir", "name")


def _resolve_folder(suite_dir, entry):
    for key in FOLDER_KEYS:
        value = entry.get(key)
        if isinstance(value, str) and value:
            for cand in (value, os.path.join(suite_dir, value), os.path.join(suite_dir, "runs", value)):
                if os.path.isdir(cand):
                    return os.path.abspath(cand)
            return os.path.join(suite_dir, value)  # missing: reported as such
    run = entry.get("run") or {}
    return os.path.join(suite_dir, "runs", default_name(run))


class Suite:
    def __init__(self, directory, results, runs):
        self.dir = directory
        self.results = results
        self.name = results.get("suite", os.path.basename(os.path.normpath(directory)))
        self.git_commit = results.get("git_commit")
        self.machine = results.get("machine")
        self.started = results.get("started")
        self.wall_s = _number(results.get("wall_s"))
        self.runs = runs
        self.variants = []
        for r in runs:
            if r.variant not in self.variants:
                self.variants.append(r.variant)
        self.gates = normalise_gates(results.get("gates"), runs)
        self.fits = fitting.read_fits(results.get("convergence"), runs, results.get("expected_order"))
        self.fits += fitting.missing_fits(self.fits, runs, results.get("expected_order"))

    def cases(self):
        """(case, dim) pairs in the order the runs list them."""
        out = []
        for r in self.runs:
            if (r.case, r.dim) not in out:
                out.append((r.case, r.dim))
        return out


def _gate_dim(g, runs):
    """A gate without `dim`: the dimension of the runs of its case and variant (and resolution),
    when they have one, or the one its id names ("sod-1d-..."); else None (the gate then counts
    for every dimension of its case)."""
    same = [r for r in runs if r.case == g.get("case") and r.variant == g.get("variant")]
    res = _number(g.get("resolution"))
    at = [r for r in same if res is not None and _number(r.resolution) == res]
    for group in (at, same):
        dims = {r.dim for r in group}
        if len(dims) == 1:
            return dims.pop()
    named = [d for d in {r.dim for r in same} if f"{g.get('case')}-{d}d" in str(g.get("id", ""))]
    return named[0] if len(named) == 1 else None  # a ladder gate named like its runs


def normalise_gates(gates, runs=()):
    if isinstance(gates, dict):
        gates = [dict(v, id=v.get("id", k)) for k, v in gates.items() if isinstance(v, dict)]
    out = []
    for g in gates or []:
        if isinstance(g, dict):
            g = dict(g)
            g["pass"] = bool(g.get("pass", g.get("passed", False)))
            if _number(g.get("dim")) is not None:
                g["dim"] = int(g["dim"])
            else:
                g["dim"] = _gate_dim(g, runs)
            out.append(g)
    return out


def load_suite(directory):
    if not os.path.isdir(directory):
        raise BadInput(f"suite folder not found: {directory}")
    path = os.path.join(directory, "results.json")
    if not os.path.isfile(path):
        raise BadInput(f"results file not found: {path}")
    try:
        results = read_json(path)
    except (OSError, ValueError) as e:
        raise BadInput(f"results file unreadable: {path}: {e}".replace("\n", " ")) from None
    if not isinstance(results, dict):
        raise BadInput(f"results file is not a JSON object: {path}")
    runs = []
    entries = results.get("runs")
    if isinstance(entries, list) and entries:
        for e in entries:
            if not isinstance(e, dict):
                continue
            run = load_run(_resolve_folder(directory, e), e.get("run"))
            if isinstance(e.get("overrides"), list):
                run.overrides = [str(o) for o in e["overrides"]]
            if str(e.get("status", "")).lower() == "failed" and run.status != "failed":
                run.status, run.error = (
                    "failed",
                    run.info.get("error") or e.get("error") or "failed (no error text)",
                )
            runs.append(run)
    else:  # no list: every runs/* folder with a run.json
        base = os.path.join(directory, "runs")
        for n in sorted(os.listdir(base)) if os.path.isdir(base) else []:
            if os.path.isfile(os.path.join(base, n, "run.json")):
                runs.append(load_run(os.path.join(base, n)))
    return Suite(os.path.abspath(directory), results, runs)
