#!/usr/bin/env bash
# Benchmarks dt3 against its peers (CGAL sequential and parallel, TetGen, Gmsh, scipy) on the
# paper's point sets, then writes bench/results/runs.csv (every run), bench/RESULTS.md and
# bench/fig2_speedup.png. Peers come from scripts/setup-bench.sh (Debian packages).
#
#   scripts/bench.sh --quick            5 distributions x 20K, 100K; 1 run (minutes)
#   scripts/bench.sh --paper            5 distributions x 200K..1.4M (+ 4M, 10M for dt3, CGAL
#                                       and Gmsh), 1 and 2 threads, 3 runs, both mallocs (hours)
#   scripts/bench.sh --report-only      only regenerate RESULTS.md and the figure from the CSV
#
# Anything else goes to bench/run_matrix.py (see --help there), after the preset, so it
# overrides it: e.g. --sizes 200K,1M --tools dt3,cgal --runs 5 --hugepage off --timeout 600
# --append (resume: keep the CSV's successful runs and rerun only what is missing or failed).
# Environment: BUILD_DIR (default build), DATA_DIR (default data/bench), BENCH_CSV (default
# bench/results/runs.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
DATA_DIR=${DATA_DIR:-data/bench}
BENCH_CSV=${BENCH_CSV:-bench/results/runs.csv}
PY=/usr/bin/python3  # Debian's, which has numpy/scipy/matplotlib; a pyenv python may not

preset=(); report_only=0; rest=()
for arg in "$@"; do
  case "$arg" in
    --quick) preset=(--sizes 20K,100K --runs 1 --timeout 300) ;;
    --paper) preset=(--sizes 200K,400K,600K,800K,1M,1.4M,4M,10M --runs 3 --threads 1,2
                     --hugepage both --big-from 2M --big-tools dt3,cgal,cgal-parallel,gmsh
                     --timeout 1800) ;;
    --report-only) report_only=1 ;;
    *) rest+=("$arg") ;;
  esac
done

build() {
  if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$BUILD_DIR/CMakeCache.txt" ||
    echo "bench: warning: $BUILD_DIR is not a Release build" >&2
  # Only the CLI and the drivers: the benchmark needs no tests built.
  local targets=(dt3_cli) available
  available=$(cmake --build "$BUILD_DIR" --target help)
  for t in cgal_triangulate tetgen_triangulate gmsh_triangulate; do
    if grep -q "\b$t\b" <<<"$available"; then targets+=("$t")
    else echo "bench: $t is not configured (its package is missing?), skipped" >&2; fi
  done
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target "${targets[@]}"
}

if [ "$report_only" -eq 0 ]; then
  build
  status=0
  "$PY" bench/run_matrix.py --build "$BUILD_DIR" --data "$DATA_DIR" --csv "$BENCH_CSV" \
    "${preset[@]}" "${rest[@]}" || status=$?
  # A broken or interrupted matrix still reports the rows it wrote.
  [ -s "$BENCH_CSV" ] && "$PY" bench/report.py --csv "$BENCH_CSV" --out bench
  exit "$status"
fi
"$PY" bench/report.py --csv "$BENCH_CSV" --out bench
