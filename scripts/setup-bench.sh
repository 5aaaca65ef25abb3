#!/usr/bin/env bash
# Installs, only when missing, the Debian packages of the peers scripts/bench.sh compares dt3
# with: TetGen's library, Gmsh's C++ API, SciPy (and NumPy) for scipy.spatial.Delaunay, and
# matplotlib for the figure. CGAL and TBB come from scripts/setup.sh, which this runs first.
# Safe to run repeatedly; needs root (or sudo) on a fresh Debian 12 machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
pkgs=(libtet1.5-dev libgmsh-dev python3-numpy python3-scipy python3-matplotlib)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-bench: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi
