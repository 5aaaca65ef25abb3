#!/usr/bin/python3
"""Runs the benchmark matrix of scripts/bench.sh: every selected tool on every selected point
file, one run at a time, and appends one CSV row per run as soon as it ends (so a crash or a
Ctrl-C keeps what was measured). Standard library only.

Every tool is timed the same way: the triangulation call alone, with a steady clock, inside the
tool's own process (dt3: seconds_total of `dt3 triangulate --stats`; the peers: bench/*_triangulate).
A run past --timeout is killed and recorded as a timeout; a tool that times out or fails is
skipped (recorded as such) for the rest of that distribution: its other runs and larger files.
"""
import argparse
import csv
import datetime
import json
import os
import signal
import subprocess
import sys
import tempfile

import machine_info

COLUMNS = ["timestamp", "distribution", "n_requested", "n", "tool", "threads", "malloc", "run",
           "status", "seconds", "tets", "tets_ref", "tets_match", "peak_rss_bytes",
           "points_per_second", "bytes_per_point", "seconds_setup", "seconds_insert",
           "seconds_flip", "seconds_repair", "seconds_degenerate", "seconds_output",
           "nondelaunay_points_after_flip", "degenerate_inserted", "note"]
PHASES = ["setup", "insert", "flip", "repair", "degenerate", "output"]
ALL_TOOLS = ["cgal", "dt3", "dt3-flip", "cgal-parallel", "tetgen", "gmsh", "scipy"]
THREADED = {"dt3", "dt3-flip", "cgal-parallel", "gmsh"}
DT3_TOOLS = {"dt3": "cavity", "dt3-flip": "flip"}  # tool -> --kernel
# glibc's huge-page malloc; CGAL's parallel mode allocates through tbbmalloc, which ignores the
# glibc tunable and has its own switch, so that is set as well.
HUGEPAGE_ENV = {"GLIBC_TUNABLES": "glibc.malloc.hugetlb=1", "TBB_MALLOC_USE_HUGE_PAGES": "1"}


def parse_size(text):
    text = text.strip().upper()
    scale = {"K": 1000, "M": 1000000}.get(text[-1:], 1)
    return int(round(float(text.rstrip("KM")) * scale))


def size_list(text):
    return [parse_size(s) for s in text.split(",") if s.strip()]


def name_list(text):
    return [s.strip() for s in text.split(",") if s.strip()]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--build", required=True, help="CMake build folder with cli/dt3 and bench/*")
    p.add_argument("--data", required=True, help="folder for the generated point files")
    p.add_argument("--csv", required=True, help="the CSV of every run")
    p.add_argument("--dists", type=name_list, default=name_list("uniform,gaussian,grid,ball,sphere"),
                   help="distributions for `dt3 generate` (comma-separated)")
    p.add_argument("--sizes", type=size_list, default=size_list("200K,400K,600K,800K,1M,1.4M"),
                   help="point counts, e.g. 200K,1.4M,10M")
    p.add_argument("--tools", type=name_list, default=list(ALL_TOOLS), help=",".join(ALL_TOOLS))
    p.add_argument("--threads", type=lambda t: [int(x) for x in name_list(t)], default=[1, 2],
                   help="thread counts for dt3, CGAL parallel and Gmsh (the rest run 1)")
    p.add_argument("--runs", type=int, default=3, help="runs per configuration (median taken)")
    p.add_argument("--hugepage", choices=["off", "on", "both"], default="both",
                   help="off: default malloc; on: huge-page malloc only; both: two columns")
    p.add_argument("--hugepage-tools", type=name_list,
                   default=name_list("cgal,cgal-parallel,tetgen,gmsh,scipy"),
                   help="tools that get the huge-page runs (the peers, by default)")
    p.add_argument("--big-from", type=parse_size, default=parse_size("2M"),
                   help="sizes from this one up run only the --big-tools")
    p.add_argument("--big-tools", type=name_list, default=name_list("dt3,cgal,cgal-parallel,gmsh"))
    p.add_argument("--scipy-max", type=parse_size, default=parse_size("1M"))
    p.add_argument("--timeout", type=float, default=1200, help="seconds a run may take")
    p.add_argument("--dry-run", action="store_true",
                   help="print how many runs and points each tool would get, run nothing")
    p.add_argument("--append", action="store_true",
                   help="resume: keep the CSV's successful runs and skip them; rerun the rest")
    a = p.parse_args(argv)
    unknown = [t for t in a.tools if t not in ALL_TOOLS]
    if unknown:
        p.error(f"unknown tools {unknown}; known: {ALL_TOOLS}")
    return a


class Tool:
    """One tool at one thread count with one malloc: the unit a median is taken over."""

    def __init__(self, name, threads, malloc):
        self.name, self.threads, self.malloc = name, threads, malloc

    def key(self):
        return (self.name, str(self.threads), self.malloc)

    def command(self, build, points, stats_path):
        exe = {"cgal": "bench/cgal_triangulate", "cgal-parallel": "bench/cgal_triangulate",
               "tetgen": "bench/tetgen_triangulate", "gmsh": "bench/gmsh_triangulate"}
        here = os.path.dirname(os.path.abspath(__file__))
        t = str(self.threads)
        if self.name in DT3_TOOLS:
            return [os.path.join(build, "cli/dt3"), "triangulate", points, "-t", t, "--stats",
                    stats_path, "--kernel", DT3_TOOLS[self.name]]
        if self.name == "scipy":
            return ["/usr/bin/python3", os.path.join(here, "scipy_triangulate.py"), points]
        cmd = [os.path.join(build, exe[self.name]), points]
        if self.name == "cgal-parallel":
            cmd += ["--parallel", "-t", t]
        elif self.name == "gmsh":
            cmd += ["-t", t]
        return cmd

    def available(self, build):
        return os.access(self.command(build, "", "")[0], os.X_OK)


def tool_list(a):
    """The reference tool (CGAL sequential, else dt3) comes first, so each file's reference
    tet count is known before the other tools are compared with it."""
    mallocs = {"off": ["default"], "on": ["hugetlb"], "both": ["default", "hugetlb"]}[a.hugepage]
    tools = []
    for name in sorted(a.tools, key=ALL_TOOLS.index):
        for threads in (a.threads if name in THREADED else [1]):
            for malloc in mallocs:
                if malloc == "hugetlb" and name not in a.hugepage_tools:
                    if "default" not in mallocs:
                        tools.append(Tool(name, threads, "default"))
                    continue
                tools.append(Tool(name, threads, malloc))
    return tools


def runs_on(tool, n, a):
    if tool.name == "scipy" and n > a.scipy_max:
        return False
    return n < a.big_from or tool.name in a.big_tools


def point_file(a, dist, n):
    path = os.path.join(a.data, f"{dist}-{n}.npy")
    if not os.path.exists(path):
        cmd = [os.path.join(a.build, "cli/dt3"), "generate", dist, str(n), "-o", path]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return path


def execute(cmd, env, timeout):
    """Runs cmd in its own process group, so a timeout kills the tool's every thread and child."""
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        return "timeout", "", f"killed after {timeout:g} s"
    if proc.returncode != 0:
        lines = [s for s in err.strip().splitlines() if s.strip()]
        return "failed", out, f"exit {proc.returncode}: {lines[-1][:200] if lines else ''}"
    return "ok", out, ""


def dt3_fields(stats):
    """dt3's --stats JSON: seconds_total and seconds_<phase>, or, in the older layout,
    triangulate_seconds and phases.<phase>."""
    phases = stats.get("phases", {})
    row = {"n": stats.get("points"), "tets": stats.get("tets"),
           "seconds": stats.get("seconds_total", stats.get("triangulate_seconds")),
           "peak_rss_bytes": stats.get("peak_rss_bytes"),
           "nondelaunay_points_after_flip": stats.get("nondelaunay_points_after_flip"),
           "degenerate_inserted": stats.get("degenerate_inserted")}
    for ph in PHASES:
        row["seconds_" + ph] = stats.get("seconds_" + ph, phases.get(ph))
    return row


def parse_result(tool, out, stats_path):
    if tool.name in DT3_TOOLS:
        with open(stats_path) as f:
            return dt3_fields(json.load(f))
    lines = [s for s in out.splitlines() if s.startswith("{")]
    if not lines:
        raise ValueError("no JSON line on stdout")
    r = json.loads(lines[-1])
    return {k: r.get(k) for k in ("n", "tets", "seconds", "peak_rss_bytes")}


def run_once(tool, a, points):
    env = dict(os.environ, OMP_NUM_THREADS=str(tool.threads))
    if tool.malloc == "hugetlb":
        env.update(HUGEPAGE_ENV)
    with tempfile.TemporaryDirectory() as tmp:
        stats_path = os.path.join(tmp, "stats.json")
        status, out, note = execute(tool.command(a.build, points, stats_path), env, a.timeout)
        row = {"status": status, "note": note}
        if status == "ok":
            try:
                row.update(parse_result(tool, out, stats_path))
            except (OSError, ValueError, KeyError) as e:
                row.update(status="failed", note=f"unreadable result: {e}")
    if row["status"] == "ok" and row.get("seconds") and row.get("n"):
        row["points_per_second"] = round(row["n"] / row["seconds"])
        row["bytes_per_point"] = round(row["peak_rss_bytes"] / row["n"], 1)
    return row


class Matrix:
    """The CSV, the tet count each file is compared with, and what is already measured."""

    def __init__(self, a):
        self.a, self.done, self.ref, self.failed = a, set(), {}, set()
        kept = []
        if a.append and os.path.exists(a.csv):
            # Resuming keeps the successful runs; timeouts, failures and skips run again (with
            # whatever --timeout this call has), so each leaves one row, not two.
            with open(a.csv, newline="") as f:
                kept = [r for r in csv.DictReader(f) if r["status"] == "ok"]
        os.makedirs(os.path.dirname(os.path.abspath(a.csv)), exist_ok=True)
        self.file = open(a.csv, "w", newline="")
        self.writer = csv.DictWriter(self.file, fieldnames=COLUMNS, extrasaction="ignore")
        self.writer.writeheader()
        for r in kept:
            self.record(r)
            self.writer.writerow(r)
        self.file.flush()

    def record(self, r):
        file_key = (r["distribution"], str(r["n_requested"]))
        tool_key = (r["tool"], str(r["threads"]), r["malloc"])
        self.done.add(file_key + tool_key + (str(r["run"]),))
        if r["status"] == "ok" and file_key not in self.ref:
            self.ref[file_key] = str(r["tets"])
        if r["status"] in ("timeout", "failed", "skipped"):
            self.failed.add((r["distribution"],) + tool_key)

    def add(self, dist, n, tool, run, row):
        row.update(timestamp=datetime.datetime.now().isoformat(timespec="seconds"),
                   distribution=dist, n_requested=n, tool=tool.name, threads=tool.threads,
                   malloc=tool.malloc, run=run)
        ref = self.ref.get((dist, str(n)))
        if row["status"] == "ok":
            ref = ref or str(row["tets"])
            row["tets_ref"] = ref
            row["tets_match"] = "yes" if str(row["tets"]) == ref else "no"
        self.record(row)
        self.writer.writerow(row)
        self.file.flush()
        return row


def describe(row):
    if row["status"] != "ok":
        return f"{row['status']} {row['note']}"
    match = "" if row["tets_match"] == "yes" else f" (reference {row['tets_ref']}: MISMATCH)"
    return (f"{row['seconds']:.3f} s, {row['tets']} tets{match}, "
            f"{row['peak_rss_bytes'] / 2**20:.0f} MiB peak")


def run_file(m, tools, dist, n):
    """All runs of every tool on one point file, run-major, so slow drifts of the machine
    spread over every tool instead of landing on one."""
    a = m.a
    todo = [t for t in tools if runs_on(t, n, a)]
    if not todo:
        return
    points = point_file(a, dist, n)
    for run in range(1, a.runs + 1):
        for tool in todo:
            if (dist, str(n)) + tool.key() + (str(run),) in m.done:
                continue
            if (dist,) + tool.key() in m.failed:
                row = {"status": "skipped", "note": "timed out or failed earlier in this distribution"}
            else:
                row = run_once(tool, a, points)
            row = m.add(dist, n, tool, run, row)
            label = f"{tool.name} t={tool.threads} {tool.malloc}"
            print(f"  {dist} {n} run {run}: {label:<28} {describe(row)}", flush=True)


def dry_run(a, tools):
    total = 0
    for t in tools:
        sizes = [n for n in a.sizes if runs_on(t, n, a)]
        runs = len(sizes) * len(a.dists) * a.runs
        total += runs
        print(f"{t.name:<14} t={t.threads} {t.malloc:<8} {runs:4d} runs, "
              f"{sum(sizes) * len(a.dists) * a.runs / 1e6:8.1f} M points")
    print(f"{total} runs")


def main(argv):
    a = parse_args(argv)
    tools = []
    for t in tool_list(a):
        if t.available(a.build):
            tools.append(t)
        else:
            print(f"run_matrix: {t.name}: {t.command(a.build, '', '')[0]} not built, skipped",
                  file=sys.stderr)
    if a.dry_run:
        dry_run(a, tools)
        return
    os.makedirs(a.data, exist_ok=True)
    m = Matrix(a)
    machine_info.write(os.path.join(os.path.dirname(os.path.abspath(a.csv)), "machine.json"),
                       vars(a))
    for dist in a.dists:
        for n in sorted(a.sizes):
            run_file(m, tools, dist, n)
    print(f"run_matrix: rows in {a.csv}")


if __name__ == "__main__":
    main(sys.argv[1:])
