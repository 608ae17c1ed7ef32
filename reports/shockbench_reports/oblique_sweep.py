"""The wedge sweep: every wedge run's measured shock angle on the theta-beta-M curves.

The curves come from the explicit theta-beta-M relation (NACA Report 1135, eq. 138),

    tan(theta) = 2 cot(beta) (M^2 sin^2(beta) - 1) / (M^2 (gamma + cos(2 beta)) + 2),

evaluated on a fine grid of beta from the Mach angle to 90 degrees: the weak branch runs from the
Mach angle up to the beta of theta_max, the strong branch beyond it. The harness computes the
exact beta of each run with reference::ObliqueShock (the same relation solved for beta); the
report only draws it.
"""

import math

import numpy as np

from . import style


def theta_of_beta(mach, beta_rad, gamma=1.4):
    """Deflection angle (radians) of an oblique shock of angle beta (radians), NaN outside
    [Mach angle, 90 deg]."""
    beta = np.asarray(beta_rad, dtype=float)
    m2s2 = mach**2 * np.sin(beta) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t = 2.0 / np.tan(beta) * (m2s2 - 1.0) / (mach**2 * (gamma + np.cos(2.0 * beta)) + 2.0)
    theta = np.arctan(t)
    return np.where((m2s2 >= 1.0) & (beta <= math.pi / 2 + 1e-12), theta, np.nan)


def curve(mach, gamma=1.4, samples=2000):
    """(theta_deg, beta_deg, i_max): the relation on a beta grid, and the index of theta_max."""
    mu = math.asin(1.0 / mach)
    beta = np.linspace(mu, math.pi / 2, samples)
    theta = theta_of_beta(mach, beta, gamma)
    i_max = int(np.nanargmax(theta))
    return np.degrees(theta), np.degrees(beta), i_max


def sweep_points(runs):
    """One dict per wedge run with metrics: mach, theta, beta measured and exact (None when the
    shock is detached), error, stand-off, variant, n."""
    points = []
    for r in runs:
        m = r.metrics if isinstance(r.metrics, dict) else {}
        if not r.ok or "theta_deg" not in m or "mach" not in m:
            continue
        detached = bool(m.get("detached"))
        points.append(
            {
                "variant": r.variant,
                "n": r.n_label,
                "anchor": r.anchor,
                "mach": float(m["mach"]),
                "theta": float(m["theta_deg"]),
                "theta_max": m.get("theta_max_deg"),
                "detached": detached,
                "beta": None if detached else m.get("beta_deg"),
                "beta_exact": None if detached else m.get("beta_exact_deg"),
                "error": None if detached else m.get("beta_error_deg"),
                "standoff": m.get("standoff") if detached else None,
            }
        )
    points.sort(key=lambda p: (-p["mach"], p["theta"], p["variant"], float(p["n"]) if _is_number(p["n"]) else 0))
    return points


def _is_number(text):
    try:
        float(text)
        return True
    except (TypeError, ValueError):
        return False


def plot_sweep(points, gamma, title, out_png):
    """The theta-beta-M curves of every Mach number in points (weak branch solid, strong dashed,
    theta_max marked) with the measured points on them; detached runs as a cross at theta on the
    axis below the curves."""
    fig, ax = style.new_figure(1, 1, figsize=(7.6, 5.2))
    machs = sorted({p["mach"] for p in points})
    colours = {m: style.PALETTE[i % len(style.PALETTE)] for i, m in enumerate(machs)}
    for m in machs:
        theta, beta, i_max = curve(m, gamma)
        c = colours[m]
        ax.plot(theta[: i_max + 1], beta[: i_max + 1], "-", color=c, lw=1.4, label=f"M = {m:g}, weak branch")
        ax.plot(theta[i_max:], beta[i_max:], "--", color=c, lw=0.9, alpha=0.7, label=f"M = {m:g}, strong branch")
        ax.plot([theta[i_max]], [beta[i_max]], "v", color=c, ms=6)
        ax.annotate(
            f"θ_max {theta[i_max]:.2f}°", (theta[i_max], beta[i_max]), textcoords="offset points",
            xytext=(4, 4), fontsize=7, color=c,
        )
        attached = [p for p in points if p["mach"] == m and not p["detached"] and p["beta"] is not None]
        if attached:
            ax.plot(
                [p["theta"] for p in attached], [p["beta"] for p in attached], "o", mfc="white", mec=c,
                mew=1.6, ms=7, label=f"M = {m:g}, measured",
            )
        detached = [p for p in points if p["mach"] == m and p["detached"]]
        for p in detached:
            ax.plot([p["theta"]], [88.0], "x", color=c, ms=9, mew=2)
            ax.annotate(
                "detached" + (f", stand-off {p['standoff']:.3g}" if isinstance(p["standoff"], (int, float)) else ""),
                (p["theta"], 88.0), textcoords="offset points", xytext=(-10, -14), fontsize=7, color=c,
            )
    ax.set_xlabel("ramp angle θ (deg)")
    ax.set_ylabel("shock angle β (deg)")
    ax.set_xlim(0, max([40.0] + [p["theta"] + 5 for p in points]))
    ax.set_ylim(0, 92)
    ax.grid(True, alpha=0.25)
    ax.legend(fontsize=7, loc="lower right", frameon=False)
    ax.set_title(title, fontsize=10)
    return style.save(fig, out_png)
