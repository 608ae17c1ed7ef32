"""Convergence fits: read from results.json `convergence`, or fitted here from the runs' errors
files when the suite has none for a ladder (same model as verification/convergence_fit.hpp: the
least-squares line through (log h, log E), its standard error, a Student-t 95% interval and the
rate between consecutive pairs)."""

import math

import numpy as np

# Two-sided 95% Student-t quantiles for 1..30 degrees of freedom (any statistics table).
T95 = [
    12.706,
    4.303,
    3.182,
    2.776,
    2.571,
    2.447,
    2.365,
    2.306,
    2.262,
    2.228,
    2.201,
    2.179,
    2.160,
    2.145,
    2.131,
    2.120,
    2.110,
    2.101,
    2.093,
    2.086,
    2.080,
    2.074,
    2.069,
    2.064,
    2.060,
    2.056,
    2.052,
    2.048,
    2.045,
    2.042,
]

KEY = ("case", "dim", "variant", "field", "weighting", "profile", "norm")
NESTED_ORDER = ("case", "variant", "field", "weighting", "profile")


def _num(v):
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


class Fit:
    def __init__(self, **kw):
        self.case = kw.get("case")
        self.dim = kw.get("dim")
        self.variant = kw.get("variant")
        self.field = kw.get("field")
        self.weighting = kw.get("weighting")
        self.profile = kw.get("profile")
        self.norm = kw.get("norm") or "L1"
        self.h = [float(x) for x in kw.get("h", [])]
        self.error = [float(x) for x in kw.get("error", [])]
        self.order = _num(kw.get("order"))
        self.standard_error = _num(kw.get("standard_error"))
        self.ci = kw.get("ci")
        self.r_squared = _num(kw.get("r_squared"))
        self.pair_rates = [_num(x) for x in kw.get("pair_rates") or []]
        self.expected_order = kw.get("expected_order", 1.0)
        self.mask = kw.get("mask")
        self.source = kw.get("source", "results.json")

    def key(self):
        return tuple(getattr(self, k) for k in KEY)

    def log_intercept(self):
        """log C of E = C h^p for the reported slope p (results.json stores no intercept)."""
        pts = [(h, e) for h, e in zip(self.h, self.error) if h > 0 and e > 0]
        if not pts or self.order is None:
            return None
        return float(np.mean([math.log(e) - self.order * math.log(h) for h, e in pts]))

    def ci_text(self):
        if self.ci is None:
            return "no interval (2 points)" if len(self.h) == 2 else "no interval"
        return f"95% CI [{self.ci[0]:.2f}, {self.ci[1]:.2f}]"


def fit_order(h, e):
    """(order, standard_error, ci95 (lo, hi) or None, r_squared, pair_rates)."""
    lh, le = np.log(np.asarray(h, float)), np.log(np.asarray(e, float))
    k = len(lh)
    sxx = float(np.sum((lh - lh.mean()) ** 2))
    p = float(np.sum((lh - lh.mean()) * (le - le.mean())) / sxx)
    res = le - (le.mean() + p * (lh - lh.mean()))
    sst = float(np.sum((le - le.mean()) ** 2))
    r2 = 1.0 - float(np.sum(res**2)) / sst if sst > 0 else 1.0
    rates = [float((le[i] - le[i + 1]) / (lh[i] - lh[i + 1])) for i in range(k - 1)]
    if k < 3:
        return p, None, None, r2, rates
    se = math.sqrt(float(np.sum(res**2)) / (k - 2) / sxx)
    t = T95[k - 3] if k - 2 <= len(T95) else 1.960
    return p, se, (p - t * se, p + t * se), r2, rates


def _ci(entry):
    ci = entry.get("ci95")
    if isinstance(ci, (list, tuple)) and len(ci) == 2 and all(_num(c) is not None for c in ci):
        return float(ci[0]), float(ci[1])
    if isinstance(ci, dict):
        lo, hi = _num(ci.get("low", ci.get("lo"))), _num(ci.get("high", ci.get("hi")))
        if lo is not None and hi is not None:
            return lo, hi
    lo, hi = _num(entry.get("ci95_low")), _num(entry.get("ci95_high"))
    if lo is not None and hi is not None:
        return lo, hi
    half, order = _num(ci), _num(entry.get("order"))
    if half is not None and order is not None:  # a half-width
        return order - half, order + half
    return None


def expected_order_for(case, dim, entry, expected):
    v = _num(entry.get("expected_order")) if entry else None
    if v is not None:
        return v
    if isinstance(expected, dict):
        for key in (f"{case}-{dim}d", case):
            if _num(expected.get(key)) is not None:
                return float(expected[key])
    elif _num(expected) is not None:
        return float(expected)
    return 1.0


def _leaves(node, path=()):
    """Entries of a nested {case: {variant: {field: {weighting: {profile: fit}}}}} mapping."""
    if isinstance(node, dict):
        if "h" in node and "error" in node:
            entry = dict(node)
            for name, value in zip(NESTED_ORDER, path):
                entry.setdefault(name, value)
            yield entry
            return
        for k, v in node.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(node, list):
        for v in node:
            yield from _leaves(v, path)


def _infer_dim(case, variant, runs):
    dims = {r.dim for r in runs if r.case == case and r.variant == variant}
    return dims.pop() if len(dims) == 1 else None


def _mask_for(key, runs):
    case, dim, variant, field, weighting, profile, _ = key
    for r in runs:
        if (r.case, r.dim, r.variant) == (case, dim, variant):
            for row in r.errors:
                if (row.get("field"), row.get("weighting"), row.get("profile")) == (
                    field,
                    weighting,
                    profile,
                ):
                    return row.get("mask")
    return None


def read_fits(convergence, runs, expected):
    fits = []
    for e in _leaves(convergence or []):
        if not isinstance(e.get("h"), list) or not isinstance(e.get("error"), list):
            continue
        dim = e.get("dim")
        dim = int(dim) if _num(dim) is not None else _infer_dim(e.get("case"), e.get("variant"), runs)
        f = Fit(
            **dict(e, dim=dim, ci=_ci(e), expected_order=expected_order_for(e.get("case"), dim, e, expected))
        )
        f.mask = e.get("mask") or _mask_for(f.key(), runs)
        fits.append(f)
    return fits


def missing_fits(existing, runs, expected):
    """Fits of L1 over every ladder of >= 2 resolutions in the errors files that results.json
    does not already fit."""
    have = {f.key() for f in existing}
    groups = {}
    for r in runs:
        if not r.ok or getattr(r, "overrides", None):  # a run with --set is no rung of a ladder
            continue
        for row in r.errors:
            h, e = _num(row.get("h_mean")), _num(row.get("L1"))
            if h is None or e is None or h <= 0 or e <= 0:
                continue
            key = (r.case, r.dim, r.variant, row.get("field"), row.get("weighting"), row.get("profile"), "L1")
            groups.setdefault(key, {"mask": row.get("mask"), "pts": {}})["pts"][h] = e
    out = []
    for key, g in groups.items():
        if key in have or len(g["pts"]) < 2:
            continue
        h = sorted(g["pts"], reverse=True)
        e = [g["pts"][x] for x in h]
        p, se, ci, r2, rates = fit_order(h, e)
        kw = dict(zip(KEY, key))
        out.append(
            Fit(
                **kw,
                h=h,
                error=e,
                order=p,
                standard_error=se,
                ci=ci,
                r_squared=r2,
                pair_rates=rates,
                expected_order=expected_order_for(key[0], key[1], None, expected),
                mask=g["mask"],
                source="report",
            )
        )
    return out
