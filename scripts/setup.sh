#!/usr/bin/env bash
# Installs, only when missing, every Debian package dt3 builds, tests or benchmarks with.
# Safe to run repeatedly; needs root (or sudo) on a fresh Debian 12 machine.
set -euo pipefail
pkgs=(build-essential cmake ninja-build libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
      libomp-dev libgmp-dev libcgal-dev libtbb-dev clang libclang-rt-14-dev
      pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
