#!/usr/bin/python3
"""Plot the outputs of `shipnav demo --out DIR` and write DIR/report.md embedding them.

Usage: /usr/bin/python3 tools/plot_demo.py DIR
Reads DIR/demo_tracks.csv, DIR/demo_summary.json, DIR/init_report.json and, when present,
DIR/init_difference.csv (Debian's python3-numpy and python3-matplotlib, headless Agg backend). Writes into DIR:
  track.png         the true track and each case's solution, the GNSS outage marked
  drift.png         horizontal error against time for each case, with its reported 3-sigma, and the 1 NM line
  biases.png        per axis: the truth, every strategy's estimate, the final estimate (after X/Y) and each
                    case's bias at the outage start
  residuals.png     (with init_difference.csv) per axis, histograms of the residuals r = d - b of every
                    strategy (the paper's residual statistics, METHOD.md section 9)
  xy_landscape.png  (with `shipnav demo --xy-landscape N`) the altitude objective over (bx, by) with the Ceres
                    path and the grid loop drawn over it, the truth and both results marked
  report.md         the drift table, the X/Y refiners' table and the figures
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

AXES = ["gyro x", "gyro y", "gyro z", "accel x", "accel y", "accel z"]
R2D = 180.0 / math.pi


def load_tracks(path):
    cases = {}
    with open(path, newline="", encoding="ascii") as f:
        for row in csv.DictReader(f):
            key = (row["bias_start"], row["speed_log"] == "1")
            c = cases.setdefault(key, {k: [] for k in ("t_s", "lat", "lon", "tlat", "tlon", "err", "sig")})
            c["t_s"].append(float(row["t_s"]))
            c["lat"].append(float(row["lat_deg"]))
            c["lon"].append(float(row["lon_deg"]))
            c["tlat"].append(float(row["truth_lat_deg"]))
            c["tlon"].append(float(row["truth_lon_deg"]))
            c["err"].append(float(row["error_h_m"]))
            c["sig"].append(float(row["sigma_h_m"]))
    return {k: {n: np.array(v) for n, v in c.items()} for k, c in cases.items()}


def label(key):
    return key[0] + (" + speed log" if key[1] else "")


def to_local_m(lat, lon, lat0, lon0):
    """North / east metres from (lat0, lon0), spherical approximation (plots only)."""
    r = 6371000.0
    return (lat - lat0) / R2D * r, (lon - lon0) / R2D * r * math.cos(lat0 / R2D)


def plot_track(cases, summary, out):
    first = next(iter(cases.values()))
    lat0, lon0 = first["tlat"][0], first["tlon"][0]
    fig, ax = plt.subplots(figsize=(8, 7))
    n, e = to_local_m(first["tlat"], first["tlon"], lat0, lon0)
    ax.plot(e / 1000, n / 1000, "k-", lw=2.5, label="truth")
    t_out = summary.get("outage_start_s")
    if t_out is not None:
        i = int(np.searchsorted(first["t_s"], t_out))
        i = min(i, len(first["t_s"]) - 1)
        ax.plot(e[i] / 1000, n[i] / 1000, "rv", ms=12, label="GNSS lost")
    for key, c in cases.items():
        n, e = to_local_m(c["lat"], c["lon"], lat0, lon0)
        ok = np.hypot(n, e) < 50 * np.hypot(*to_local_m(c["tlat"], c["tlon"], lat0, lon0)).max() + 1e4
        ax.plot(e[ok] / 1000, n[ok] / 1000, lw=1, label=label(key))
    ax.set_xlabel("east [km]")
    ax.set_ylabel("north [km]")
    ax.set_title("Track: truth and each way of starting the outage")
    ax.axis("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_drift(cases, summary, out):
    fig, axs = plt.subplots(1, 2, figsize=(13, 5), sharey=True)
    t_out = summary.get("outage_start_s") or 0.0
    nm = summary["nautical_mile_m"]
    for ax, log in zip(axs, (False, True)):
        for key, c in cases.items():
            if key[1] != log:
                continue
            t_min = (c["t_s"] - t_out) / 60.0
            (line,) = ax.semilogy(t_min, np.maximum(c["err"], 1e-3), lw=1.2, label=label(key))
            ax.semilogy(t_min, np.maximum(3 * c["sig"], 1e-3), "--", color=line.get_color(), lw=0.8)
        ax.axhline(nm, color="r", lw=1, label="1 NM")
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel("minutes since GNSS was lost")
        ax.set_title("gyrocompass + speed log" if log else "gyrocompass only")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axs[0].set_ylabel("horizontal error [m] (dashed: reported 3 sigma)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def strategy_biases(init_report):
    """(name, 6 biases SI) of every strategy that produced an estimate, the selected one first."""
    rows = []
    for st in init_report.get("strategies", []):
        if st.get("ok") and st.get("axes"):
            rows.append((st["name"], np.array([a["bias_si"] for a in st["axes"]])))
    return rows


def plot_biases(summary, init_report, out):
    truth = np.array(summary["truth_bias_si"])
    final = np.array([a["bias_si"] for a in init_report["final"]])
    strategies = strategy_biases(init_report)
    fig, axs = plt.subplots(2, 3, figsize=(14, 4 + 0.25 * len(strategies)))
    for i, ax in enumerate(axs.flat):
        scale, unit = (R2D, "deg/s") if i < 3 else (1.0, "m/s^2")
        names, values, colors = ["truth"], [truth[i] * scale], ["k"]
        for name, b in strategies:
            names.append(name)
            values.append(b[i] * scale)
            colors.append("tab:orange")
        names.append("final (" + (summary.get("xy_method") or "no X/Y") + ")")
        values.append(final[i] * scale)
        colors.append("tab:green")
        for c in summary["cases"]:
            if not c["speed_log"]:
                names.append(c["bias_start"] + " @ outage")
                values.append(c["bias_at_outage_si"][i] * scale)
                colors.append("tab:blue")
        ax.barh(range(len(values)), values, color=colors)
        ax.set_yticks(range(len(values)))
        ax.set_yticklabels(names, fontsize=7)
        ax.invert_yaxis()
        ax.set_title(f"{AXES[i]} [{unit}]", fontsize=9)
        ax.axvline(truth[i] * scale, color="k", lw=0.8)
        ax.grid(True, axis="x", alpha=0.3)
    fig.suptitle("Bias estimates per strategy against the truth (realised mean over the aided part); "
                 "accel x / y of the strategies are not observable from the difference")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def load_difference(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != 7:
        raise ValueError(f"{path}: expected 7 columns, found {data.shape[1]}")
    return data[:, 1:]


def plot_residuals(diff, init_report, out):
    """Histograms of r = d - b per axis and strategy; d = IMU - TG of the initialization window."""
    strategies = strategy_biases(init_report)
    fig, axs = plt.subplots(2, 3, figsize=(14, 7))
    for i, ax in enumerate(axs.flat):
        scale, unit = (R2D, "deg/s") if i < 3 else (1.0, "m/s^2")
        d = diff[:, i] * scale
        # Common bins: the central 99.8 % of the mean-removed difference, so every strategy is comparable.
        lo, hi = np.percentile(d - d.mean(), [0.1, 99.9])
        span = max(hi - lo, 1e-12)
        bins = np.linspace(lo - 0.25 * span, hi + 0.25 * span, 81)
        for name, b in strategies:
            r = d - b[i] * scale
            rms = float(np.sqrt(np.mean(r * r)))
            ax.hist(r, bins=bins, histtype="step", lw=1.0, label=f"{name} (mean {r.mean():+.2e}, rms {rms:.2e})")
        ax.set_title(f"{AXES[i]} residual d - b [{unit}]", fontsize=9)
        ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=5)
    fig.suptitle(f"Residuals after bias correction, {diff.shape[0]} samples of the initialization window "
                 "(an estimate far from the bulk shifts its histogram)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def refiners(init_report):
    """(method, refinement dict) of the used X/Y refiner, then the compared ones."""
    rows = []
    xy = init_report.get("xy")
    if xy and "path" in xy:
        rows.append((xy["method"], xy))
    for c in init_report.get("xy_compared", []):
        rows.append((c["method"], c))
    return rows


def plot_landscape(init_report, summary, out):
    land = init_report["xy_landscape"]
    x = np.array(land["x_mps2"])
    y = np.array(land["y_mps2"])
    cost = np.array(land["cost_m2"]).reshape(len(y), len(x))
    fig, ax = plt.subplots(figsize=(8.5, 7))
    levels = np.linspace(np.log10(cost.min()), np.log10(cost.max()), 25)
    cs = ax.contourf(x, y, np.log10(cost), levels=levels, cmap="viridis")
    ax.contour(x, y, np.log10(cost), levels=levels, colors="w", linewidths=0.3, alpha=0.5)
    fig.colorbar(cs, ax=ax, label="log10 cost 0.5 sum r^2 [m^2]")
    styles = {"xy_ceres": ("r", "o", "-"), "xy_grid": ("w", "s", "--")}
    for method, r in refiners(init_report):
        color, marker, ls = styles.get(method, ("m", "^", ":"))
        pts = np.array([p["accel_bias_mps2"][:2] for p in r["path"]])
        if len(pts):
            ax.plot(pts[:, 0], pts[:, 1], ls, color=color, marker=marker, ms=4, lw=1.2,
                    label=f"{method}: {len(pts) - 1} steps, {r['objective_evaluations']} EKF re-runs")
        b = r["accel_bias_mps2"]
        ax.plot(b[0], b[1], marker, color=color, ms=10, mfc="none", mew=2)
    t = summary["truth_bias_si"]
    ax.plot(t[3], t[4], "*", color="gold", ms=16, mec="k", label="truth")
    ax.set_xlim(x[0], x[-1])
    ax.set_ylim(y[0], y[-1])
    ax.set_xlabel("accel x bias [m/s^2]")
    ax.set_ylabel("accel y bias [m/s^2]")
    ax.set_title(f"X/Y altitude objective ({len(x)} x {len(y)} EKF re-runs, accel z {land['z_mps2']:+.5f} m/s^2)")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fmt_drift(m):
    return "-" if m is None else (f"{m:.0f} m" if m < 10000 else f"{m / 1852.0:.1f} NM")


def write_report(summary, init_report, figures, d):
    lines = ["# shipnav demo report", ""]
    lines.append(f"Seed {summary['seed']}: {summary['aided_s'] / 60:.0f} min with GNSS (the initialization window, "
                 f"strategy {summary.get('strategy', '-')}, X/Y {summary.get('xy_method') or 'none'}), then a "
                 f"{summary['outage_s'] / 60:.0f} min GNSS outage.")
    lines.append("")
    cps = summary["checkpoints_s"]
    lines.append("| bias start | aiding | " + "".join(f"{c / 60:.0f} min | " for c in cps) +
                 "end of outage | inside 1 NM |")
    lines.append("|---|---|" + "---|" * len(cps) + "---|---|")
    for c in summary["cases"]:
        aid = "gyrocompass + speed log" if c["speed_log"] else "gyrocompass"
        lines.append(f"| {c['bias_start']} | {aid} | " + "".join(fmt_drift(x) + " | " for x in c["drift_m"]) +
                     f"{fmt_drift(c['final_drift_m'])} | {'yes' if c['inside_1nm'] else 'no'} |")
    rows = refiners(init_report)
    if rows:
        t = summary["truth_bias_si"]
        lines += ["", "| X/Y refiner | accel x [m/s^2] | accel y [m/s^2] | error x | error y | EKF re-runs | "
                  "final cost [m^2] | used |", "|---|---|---|---|---|---|---|---|"]
        for i, (method, r) in enumerate(rows):
            b = r["accel_bias_mps2"]
            lines.append(f"| {method} | {b[0]:+.5f} | {b[1]:+.5f} | {b[0] - t[3]:+.5f} | {b[1] - t[4]:+.5f} | "
                         f"{r['objective_evaluations']} | {r['final_cost']:.6g} | "
                         f"{'yes' if i == 0 else 'compared'}{'' if r['observable'] else ' (guard: prior kept)'} |")
    lines.append("")
    for f in figures:
        lines += [f"![{f[:-4]}]({f})", ""]
    with open(os.path.join(d, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = sys.argv[1]
    try:
        with open(os.path.join(d, "demo_summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
        with open(os.path.join(d, "init_report.json"), encoding="utf-8") as f:
            init_report = json.load(f)
        cases = load_tracks(os.path.join(d, "demo_tracks.csv"))
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_demo: cannot read the demo outputs in {d}: {e}", file=sys.stderr)
        return 1
    if summary.get("format") != "shipnav-demo-summary":
        print(f"plot_demo: {d}/demo_summary.json is not a shipnav demo summary", file=sys.stderr)
        return 1
    figures = ["track.png", "drift.png", "biases.png"]
    plot_track(cases, summary, os.path.join(d, "track.png"))
    plot_drift(cases, summary, os.path.join(d, "drift.png"))
    plot_biases(summary, init_report, os.path.join(d, "biases.png"))
    diff_path = os.path.join(d, "init_difference.csv")
    if os.path.exists(diff_path):
        try:
            diff = load_difference(diff_path)
        except (OSError, ValueError) as e:
            print(f"plot_demo: cannot read {diff_path}: {e}", file=sys.stderr)
            return 1
        plot_residuals(diff, init_report, os.path.join(d, "residuals.png"))
        figures.append("residuals.png")
    if "xy_landscape" in init_report:
        plot_landscape(init_report, summary, os.path.join(d, "xy_landscape.png"))
        figures.append("xy_landscape.png")
    write_report(summary, init_report, figures, d)
    for n in figures + ["report.md"]:
        print(os.path.join(d, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
