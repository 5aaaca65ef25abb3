"""The Markdown of bench/RESULTS.md (report.py computes the medians, this lays them out)."""
from collections import Counter, defaultdict

TOOL_ORDER = ["dt3", "dt3-flip", "cgal", "cgal-parallel", "tetgen", "gmsh", "scipy"]
TOOL_NAMES = {"dt3": "dt3 (cavity kernel)", "dt3-flip": "dt3 flip kernel (the paper's)", "cgal": "CGAL sequential", "cgal-parallel": "CGAL parallel (TBB)",
              "tetgen": "TetGen 1.5", "gmsh": "Gmsh 4.8 (HXT)", "scipy": "scipy (Qhull)"}


def size_label(n):
    if n >= 1000000 and n % 100000 == 0:
        return f"{n / 1e6:g}M"
    if n >= 1000 and n % 1000 == 0:
        return f"{n // 1000}K"
    return str(n)


def table(header, body):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in body]
    return "\n".join(lines) + "\n"


def tool_configs(med):
    """(tool, threads) pairs present, in a stable reading order."""
    pairs = {(k[2], k[3]) for k in med}
    return sorted(pairs, key=lambda p: (TOOL_ORDER.index(p[0]) if p[0] in TOOL_ORDER else 99, p[1]))


def machine_section(machine, rows):
    if not machine:
        return "## Machine\n\nNo machine.json beside the CSV.\n"
    pk = machine.get("packages", {})
    load = machine.get("load_average_at_start")
    body = [["CPU", f"{machine.get('cpu')} ({machine.get('cores')} cores)"],
            ["Memory", f"{machine.get('memory_gib')} GiB"],
            ["OS / kernel", f"{machine.get('os')} / {machine.get('kernel')}"],
            ["Transparent huge pages", f"`{machine.get('transparent_hugepage')}`"],
            ["Load average when the matrix started", ", ".join(f"{x:.2f}" for x in load or [])],
            ["Matrix started", machine.get("date")],
            ["Runs recorded", f"{len(rows)} rows, from {min(r['timestamp'] for r in rows)} to "
                              f"{max(r['timestamp'] for r in rows)}" if rows else "none"]]
    body += [[f"`{name}`", version] for name, version in pk.items()]
    text = "## Machine\n\n" + table(["", ""], body)
    if load and machine.get("cores") and load[0] > 0.5 * machine["cores"]:
        text += ("\n**The machine was busy when the matrix started** (load average above half "
                 "its cores): other work shared the cores, so the times, and above all the "
                 "multi-threaded ones, are not representative.\n")
    return text


def measured_section(rows, med):
    sizes = defaultdict(set)
    runs = defaultdict(list)
    for k, m in med.items():
        sizes[(k[2], k[3], k[4])].add(k[1])
        runs[(k[2], k[3], k[4])].append(m["runs"])
    body = []
    for (tool, threads) in tool_configs(med):
        for malloc in ("default", "hugetlb"):
            key = (tool, threads, malloc)
            if key in sizes:
                r = runs[key]
                body.append([TOOL_NAMES.get(tool, tool), threads, malloc,
                             ", ".join(size_label(n) for n in sorted(sizes[key])),
                             f"{min(r)}" if min(r) == max(r) else f"{min(r)}-{max(r)}"])
    status = Counter(r["status"] for r in rows)
    dists = sorted({r["distribution"] for r in rows})
    text = ("## What was measured\n\nDistributions: " + ", ".join(dists) + ". Run status counts: "
            + ", ".join(f"{s} {c}" for s, c in sorted(status.items())) + ".\n\n")
    text += table(["tool", "threads", "malloc", "sizes", "runs per median"], body)
    bad = [r for r in rows if r["status"] != "ok"]
    if bad:
        text += "\nRuns that did not finish:\n\n" + table(
            ["distribution", "n", "tool", "threads", "malloc", "run", "status", "note"],
            [[r["distribution"], size_label(int(r["n_requested"])), r["tool"], r["threads"],
              r["malloc"], r["run"], r["status"], r["note"]] for r in bad])
    return text


def tets_section(rows):
    ok = [r for r in rows if r["status"] == "ok"]
    bad = [r for r in ok if r["tets_match"] != "yes"]
    text = ("## Tet counts\n\nEvery tool reports finite tets only; each run is compared with the "
            "first tool measured on the same file (CGAL sequential when it ran).\n\n")
    if not bad:
        return text + f"All {len(ok)} successful runs gave the same count as their reference.\n"
    return text + f"{len(bad)} of {len(ok)} runs differ:\n\n" + table(
        ["distribution", "n", "tool", "threads", "tets", "reference"],
        [[r["distribution"], size_label(int(r["n_requested"])), r["tool"], r["threads"],
          r["tets"], r["tets_ref"]] for r in bad])


def speedup_section(panels, fig):
    text = "## Fig. 2: speedup of dt3 over CGAL\n\n"
    if fig:
        text += f"![speedup of dt3 over CGAL]({fig})\n\n"
    for title, series in panels:
        if not series:
            continue
        ns = sorted({n for pts in series.values() for n, _ in pts})
        body = [[d] + [next((f"{s:.2f}" for m, s in pts if m == n), "") for n in ns]
                for d, pts in sorted(series.items())]
        text += f"{title} (CGAL time / dt3 time):\n\n" + table(
            ["distribution"] + [size_label(n) for n in ns], body) + "\n"
    return text if any(s for _, s in panels) else text + "No size has both dt3 and CGAL.\n"


def paper_kernel(med):
    """The runs of the paper's algorithm (dt3's flip kernel), for the paper's Tables 1-4; dt3's
    default runs when there are none (older CSVs, where dt3 had only that kernel)."""
    flip = {k: m for k, m in med.items() if k[2] == "dt3-flip" and k[4] == "default"}
    return flip or {k: m for k, m in med.items() if k[2] == "dt3" and k[4] == "default"}


def phase_tables(med, paper_sizes):
    dt3 = paper_kernel(med)
    measured = sorted({k[1] for k in dt3})
    sizes = [n for n in paper_sizes if n in measured]
    text = ("## Tables 1-3: share of dt3's time per phase\n\nThe paper's algorithm (dt3's flip "
            "kernel, `--kernel flip`). Median share of `seconds_total` (dt3's --stats); other = "
            "cavity insertion of degenerate points + output.\n\n")
    if not sizes:
        sizes = measured[:3]
        if sizes:
            text += ("None of the paper's sizes (" + ", ".join(size_label(n) for n in paper_sizes)
                     + ") was measured; these tables use the sizes that were.\n\n")
    for i, n in enumerate(sizes, 1):
        body = []
        for k in sorted(k for k in dt3 if k[1] == n):
            s = dt3[k]["shares"]
            body.append([k[0], k[3], f"{s.get('setup+insert', 0):.1f}", f"{s.get('flip', 0):.1f}",
                         f"{s.get('repair', 0):.1f}", f"{s.get('other', 0):.1f}",
                         f"{dt3[k]['seconds']:.3f}"])
        text += f"Table {i}: n = {size_label(n)}\n\n" + table(
            ["distribution", "threads", "set-up + insertion %", "flipping %", "repair %",
             "other %", "total s"], body) + "\n"
    return text if sizes else text + "No dt3 runs.\n"


def nondelaunay_table(med):
    dt3 = paper_kernel(med)
    ns = sorted({k[1] for k in dt3})
    cells = defaultdict(dict)
    for (dist, n, _, threads, _), m in dt3.items():
        if "nondelaunay_points_after_flip" in m:
            cells[dist].setdefault(n, set()).add(
                100.0 * m["nondelaunay_points_after_flip"] / m["n"])
    body = [[d] + [" / ".join(f"{v:.4f}" for v in sorted(cells[d].get(n, []))) for n in ns]
            for d in sorted(cells)]
    return ("## Table 4: points left non-Delaunay after flipping (%)\n\nDistinct vertices of the "
            "locally non-Delaunay facets left for star splaying, over n (dt3's "
            "`nondelaunay_points_after_flip`); two values where thread counts differ.\n\n"
            + table(["distribution"] + [size_label(n) for n in ns], body))


def per_tool_tables(med, field, title, fmt):
    """One table per distribution: a row per (tool, threads), a column per size, the cell
    'default malloc / huge-page malloc' where both ran."""
    text = (f"## {title}\n\nMedians; where a tool also ran with huge pages the cell reads "
            "`default malloc / huge-page malloc`.\n\n")
    for dist in sorted({k[0] for k in med}):
        ns = sorted({k[1] for k in med if k[0] == dist})
        body = []
        for (tool, threads) in tool_configs({k: m for k, m in med.items() if k[0] == dist}):
            row = [TOOL_NAMES.get(tool, tool), threads]
            for n in ns:
                vals = [med.get((dist, n, tool, threads, mal), {}).get(field)
                        for mal in ("default", "hugetlb")]
                row.append(" / ".join(fmt(v) if v is not None else "-" for v in vals)
                           if vals[1] is not None else (fmt(vals[0]) if vals[0] is not None else ""))
            body.append(row)
        text += f"{dist}:\n\n" + table(["tool", "threads"] + [size_label(n) for n in ns], body)
        text += "\n"
    return text


NOTES = """## How the numbers were taken

- Each tool runs in its own process, one at a time, on the same `.npy` file, read with dt3's
  reader (scipy: `numpy.load`, the same bits). The clock (steady/monotonic) covers the
  triangulation call alone: dt3's library call (`seconds_total`), CGAL's range constructor
  (which sorts spatially), TetGen's `tetrahedralize("zQNF")`, Gmsh's
  `gmsh::model::mesh::tetrahedralize` with `Mesh.Algorithm3D = 10` (HXT) and scipy's
  `Delaunay`. Freeing the result is outside the clock, except inside Gmsh's call, which
  builds and deletes its own vertex and tet objects before returning the tet array.
- Peak bytes per point is the process's VmHWM over n, so it includes the input (24 bytes per
  point, twice where a tool copies it into its own type) and the process's baseline: Gmsh's
  library and the Python interpreter with NumPy/SciPy add tens of MiB, which dominates at
  small n. dt3's CLI holds the input only until the library has its own sorted copy: it
  frees its buffer in `Options::input_done` and reads the file again to write a `.node`
  (since session 8; a library caller that keeps its points keeps those 24 bytes per point).
- Huge pages (cells `default / huge-page`): the peers also run with
  `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` (glibc's malloc asks for transparent huge pages).
  CGAL's parallel mode allocates its cells and vertices through TBB's `scalable_allocator`,
  which ignores that setting; its huge-page runs also set `TBB_MALLOC_USE_HUGE_PAGES=1`,
  tbbmalloc's own switch. Sampled 2.5 s into a 400K-point run when this harness was written
  (THP in `madvise` mode), `AnonHugePages` read 0 kB without the tunable, about 124 MiB for
  CGAL sequential with it, and 18 MiB for CGAL parallel with it whether or not the TBB switch
  was set: CGAL parallel's cells stay on normal pages.
- TetGen, CGAL sequential and scipy are sequential and run with 1 thread only.
"""


def document(rows, med, machine, panels, fig, paper_sizes, csv_rel):
    parts = ["# Benchmark results\n\nGenerated by `bench/report.py` from "
             f"[`{csv_rel}`]({csv_rel}) (every run; `scripts/bench.sh` runs the matrix). "
             "Numbers are medians over each configuration's successful runs.\n",
             machine_section(machine, rows), measured_section(rows, med), tets_section(rows),
             speedup_section(panels, fig), phase_tables(med, paper_sizes), nondelaunay_table(med),
             per_tool_tables(med, "points_per_second", "Points per second (millions)",
                             lambda v: f"{v / 1e6:.3f}"),
             per_tool_tables(med, "bytes_per_point", "Peak bytes per point",
                             lambda v: f"{v:.0f}"),
             NOTES]
    return "\n".join(parts)
