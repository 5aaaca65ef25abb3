#!/usr/bin/python3
"""Writes bench/RESULTS.md and bench/fig2_speedup.png from the CSV of runs (bench/run_matrix.py),
from whatever rows it holds: a quick run gives a short report, the paper matrix the full one.

    /usr/bin/python3 bench/report.py [--csv bench/results/runs.csv] [--out bench]

Every number is the median over a configuration's successful runs (tool, thread count, malloc,
distribution, size). The figure uses matplotlib when it imports, else gnuplot, else none.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
from collections import defaultdict

import report_tables as tables

PAPER_TABLE_SIZES = [200000, 400000, 1400000]


def load_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def config_key(r):
    return (r["distribution"], int(r["n_requested"]), r["tool"], int(r["threads"]), r["malloc"])


def medians(rows):
    """(dist, n, tool, threads, malloc) -> medians of the run fields, and the run count."""
    groups = defaultdict(list)
    for r in rows:
        if r["status"] == "ok":
            groups[config_key(r)].append(r)
    out = {}
    for key, runs in groups.items():
        m = {"runs": len(runs), "n": int(runs[0]["n"])}
        for field in ("seconds", "peak_rss_bytes", "points_per_second", "bytes_per_point",
                      "nondelaunay_points_after_flip"):
            values = [float(r[field]) for r in runs if r.get(field) not in (None, "")]
            if values:
                m[field] = statistics.median(values)
        if key[2] in ("dt3", "dt3-flip"):
            m["shares"] = phase_shares(runs)
        out[key] = m
    return out


def phase_shares(runs):
    """Median share of dt3's total time per phase group, each share taken within one run."""
    groups = {"setup+insert": ["setup", "insert"], "flip": ["flip"], "repair": ["repair"],
              "other": ["degenerate", "output"]}
    shares = defaultdict(list)
    for r in runs:
        total = float(r["seconds"])
        if total <= 0:
            continue
        for name, phases in groups.items():
            part = sum(float(r["seconds_" + p] or 0) for p in phases)
            shares[name].append(100.0 * part / total)
    return {k: statistics.median(v) for k, v in shares.items()}


def dt3_thread_counts(med):
    return sorted({k[3] for k in med if k[2] == "dt3" and k[4] == "default"})


def speedup_series(med, baseline, threads):
    """dist -> [(n, cgal_seconds / dt3_seconds)] for dt3 at `threads` threads against CGAL
    `baseline` ("cgal": sequential; "cgal-parallel": at the same thread count)."""
    series = defaultdict(list)
    peer_threads = 1 if baseline == "cgal" else threads
    for (dist, n, tool, t, malloc) in sorted(med):
        if tool != "dt3" or t != threads or malloc != "default":
            continue
        peer = med.get((dist, n, baseline, peer_threads, "default"))
        if peer:
            series[dist].append((n, peer["seconds"] / med[(dist, n, tool, t, malloc)]["seconds"]))
    return series


def speedup_panels(med):
    """dt3 on one thread and on the most it ran with, over CGAL sequential; and over CGAL
    parallel at that same thread count."""
    counts = dt3_thread_counts(med)
    panels = []
    for t in sorted({counts[0], counts[-1]}) if counts else []:
        panels.append((f"dt3 ({t} thread{'s' if t > 1 else ''}) over CGAL sequential",
                       speedup_series(med, "cgal", t)))
    if counts and counts[-1] > 1:
        t = counts[-1]
        panels.append((f"dt3 ({t} threads) over CGAL parallel ({t} threads)",
                       speedup_series(med, "cgal-parallel", t)))
    return [pn for pn in panels if pn[1]]


def plot_matplotlib(panels, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.5), squeeze=False,
                             sharey=True)
    for ax, (title, series) in zip(axes[0], panels):
        for dist, pts in sorted(series.items()):
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=dist)
        ax.axhline(1.0, color="grey", linewidth=0.8, linestyle="--")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("points n")
        ax.set_ylabel("speedup (CGAL time / dt3 time)")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return "matplotlib"


def plot_gnuplot(panels, path):
    tmp = path + ".dat"
    plots = []
    with open(tmp, "w") as f:
        index = 0
        for title, series in panels:
            for dist, pts in sorted(series.items()):
                f.write(f"# {title} {dist}\n" + "".join(f"{n} {s}\n" for n, s in pts) + "\n\n")
                plots.append(f"'{tmp}' index {index} with linespoints title '{dist}: {title}'")
                index += 1
    script = (f"set terminal pngcairo size 900,600; set output '{path}'; set logscale xy; "
              "set xlabel 'points n'; set ylabel 'speedup (CGAL time / dt3 time)'; set grid; "
              "plot " + ", ".join(plots) + "\n")
    try:
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    finally:
        os.remove(tmp)
    return "gnuplot"


def plot(panels, path):
    if not any(series for _, series in panels):
        return None
    try:
        return plot_matplotlib(panels, path)
    except ImportError:
        pass
    try:
        return plot_gnuplot(panels, path)
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"report: no figure (neither matplotlib nor gnuplot worked: {e})", file=sys.stderr)
        return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    p.add_argument("--csv", default=os.path.join(here, "results", "runs.csv"))
    p.add_argument("--out", default=here, help="folder for RESULTS.md and fig2_speedup.png")
    a = p.parse_args()
    rows = load_rows(a.csv)
    machine_path = os.path.join(os.path.dirname(os.path.abspath(a.csv)), "machine.json")
    machine = json.load(open(machine_path)) if os.path.exists(machine_path) else {}
    med = medians(rows)
    panels = speedup_panels(med)
    fig = os.path.join(a.out, "fig2_speedup.png")
    plotter = plot(panels, fig)
    text = tables.document(rows, med, machine, panels, plotter and os.path.basename(fig),
                           PAPER_TABLE_SIZES, os.path.relpath(a.csv, a.out))
    with open(os.path.join(a.out, "RESULTS.md"), "w") as f:
        f.write(text)
    print(f"report: {os.path.join(a.out, 'RESULTS.md')}" + (f", {fig} ({plotter})" if plotter else ""))


if __name__ == "__main__":
    main()
