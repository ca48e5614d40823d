#!/usr/bin/python3
"""Scatter plot of clothsim --validate reports: simulated against measured
drape coefficient, one colour per table, with the 1:1 line, the check
resolution's DC as crosses, the input band (--input-band: the DC with B and
G moved down and up) as a vertical bar through each point, and each table's
mean absolute error, rank correlation, resolution and the fabrics inside
their band in the legend (the title has the figures over all the fabrics of
a single report). Usage:
    plot-validation.py REPORT.json [REPORT.json ...] OUT.png
(Debian's python3-matplotlib, no display needed)."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLOURS = ["tab:blue", "tab:green", "tab:red", "tab:purple", "tab:brown"]


def figure(value, digits):
    """A figure of the report, "n/a" where it is undefined (null)."""
    return "n/a" if value is None else "%.*f" % (digits, value)


def read_report(path):
    with open(path) as f:
        return json.loads(f.read().strip().splitlines()[-1])


def tables_of(report):
    """(table, its rows, its figures or None), in the report's order."""
    paths = report["validate"] if isinstance(report["validate"], list) else [report["validate"]]
    figures = {t["table"]: t for t in report.get("tables", [])}
    order = []
    for r in report["fabrics"]:
        table = r.get("table", paths[0])
        if table not in order:
            order.append(table)
    return [(t, [r for r in report["fabrics"] if r.get("table", paths[0]) == t], figures.get(t)) for t in order]


def plot_table(ax, colour, table, rows, figures, report):
    """One table's points (and its check resolution's crosses)."""
    label = "%s, %d x %d" % (os.path.basename(table), report["resolution"], report["resolution"])
    if figures:
        label += " (%d: MAE %s, rho %s)" % (figures["fabric_count"], figure(figures["mean_absolute_error"], 3),
                                           figure(figures["rank_correlation"], 2))
    banded = [r for r in rows if r.get("band_dc") is not None]
    if figures and figures.get("inside_band_count") is not None:
        label += ", %d inside their band (B, G +/- %.0f %%)" % (figures["inside_band_count"],
                                                              100.0 * report["input_band"])
    ax.scatter([r["measured_dc"] for r in rows], [r["simulated_dc"] for r in rows], s=18, color=colour, label=label)
    for r in banded:
        low, high = sorted(r["band_dc"])
        ax.plot([r["measured_dc"]] * 2, [low, high], color=colour, linewidth=1.2, alpha=0.7)
    checked = [(r["measured_dc"], r["check_dc"]) for r in rows if r.get("check_dc") is not None]
    if checked:
        ax.scatter([m for m, _ in checked], [c for _, c in checked], s=14, marker="x", color=colour, linewidths=0.8,
                   label="the same at %d x %d" % (report["check_resolution"], report["check_resolution"]))


def main(report_paths, png_path):
    reports = [read_report(p) for p in report_paths]
    fig, ax = plt.subplots(figsize=(5.2, 5.2), dpi=120)
    ax.plot([0, 1], [0, 1], color="0.6", linewidth=1, label="1:1")
    k = 0
    for report in reports:
        for table, rows, figures in tables_of(report):
            plot_table(ax, COLOURS[k % len(COLOURS)], table, rows, figures, report)
            k += 1
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel("measured drape coefficient")
    ax.set_ylabel("simulated drape coefficient (settled)")
    fabrics = sum(len(r["fabrics"]) for r in reports)
    title = "%d fabrics, %s" % (fabrics, reports[0]["integrator"])
    if len(reports) == 1:
        title = "%d fabrics: MAE %s, rank correlation %s\n%s" % (
            fabrics, figure(reports[0]["mean_absolute_error"], 3), figure(reports[0]["rank_correlation"], 2),
            reports[0]["integrator"])
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    fig.savefig(png_path)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: plot-validation.py REPORT.json [REPORT.json ...] OUT.png")
    main(sys.argv[1:-1], sys.argv[-1])
