#!/usr/bin/python3
"""Plot the outputs of `shipnav demo --out DIR` and write DIR/report.md embedding them.

Usage: /usr/bin/python3 tools/plot_demo.py DIR
Reads DIR/demo_tracks.csv, DIR/demo_summary.json and DIR/init_report.json (Debian's python3-numpy and
python3-matplotlib, headless Agg backend). Writes into DIR:
  track.png   the true track and each case's solution, the GNSS outage marked
  drift.png   horizontal error against time for each case, with its reported 3-sigma, and the 1 NM line
  biases.png  per axis: the truth, the initialization's estimate, and each case's bias at the outage start
  report.md   the drift table and the three figures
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


def plot_biases(summary, init_report, out):
    truth = np.array(summary["truth_bias_si"])
    init = np.array([a["bias_si"] for a in init_report["final"]])
    fig, axs = plt.subplots(2, 3, figsize=(13, 6))
    for i, ax in enumerate(axs.flat):
        scale, unit = (R2D, "deg/s") if i < 3 else (1.0, "m/s^2")
        names = ["truth", "init (" + summary.get("strategy", "?") + ")"]
        values = [truth[i] * scale, init[i] * scale]
        for c in summary["cases"]:
            if not c["speed_log"]:
                names.append(c["bias_start"] + " @ outage")
                values.append(c["bias_at_outage_si"][i] * scale)
        colors = ["k", "tab:green"] + ["tab:blue"] * (len(values) - 2)
        ax.barh(range(len(values)), values, color=colors)
        ax.set_yticks(range(len(values)))
        ax.set_yticklabels(names, fontsize=7)
        ax.set_title(f"{AXES[i]} [{unit}]", fontsize=9)
        ax.axvline(truth[i] * scale, color="k", lw=0.8)
        ax.grid(True, axis="x", alpha=0.3)
    fig.suptitle("Bias estimates against the truth (realised mean over the aided part)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def fmt_drift(m):
    return "-" if m is None else (f"{m:.0f} m" if m < 10000 else f"{m / 1852.0:.1f} NM")


def write_report(summary, d):
    lines = ["# shipnav demo report", ""]
    lines.append(f"Seed {summary['seed']}: {summary['aided_s'] / 60:.0f} min with GNSS (the initialization window, "
                 f"strategy {summary.get('strategy', '-')}, X/Y {summary.get('xy_method') or 'none'}), then a "
                 f"{summary['outage_s'] / 60:.0f} min GNSS outage.")
    lines.append("")
    cps = summary["checkpoints_s"]
    lines.append("| bias start | aiding | " + " | ".join(f"{c / 60:.0f} min" for c in cps) + " | inside 1 NM |")
    lines.append("|---|---|" + "---|" * len(cps) + "---|")
    for c in summary["cases"]:
        aid = "gyrocompass + speed log" if c["speed_log"] else "gyrocompass"
        lines.append(f"| {c['bias_start']} | {aid} | " + " | ".join(fmt_drift(x) for x in c["drift_m"]) +
                     f" | {'yes' if c['inside_1nm'] else 'no'} |")
    lines += ["", "![track](track.png)", "", "![drift](drift.png)", "", "![biases](biases.png)", ""]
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
    plot_track(cases, summary, os.path.join(d, "track.png"))
    plot_drift(cases, summary, os.path.join(d, "drift.png"))
    plot_biases(summary, init_report, os.path.join(d, "biases.png"))
    write_report(summary, d)
    for n in ("track.png", "drift.png", "biases.png", "report.md"):
        print(os.path.join(d, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
