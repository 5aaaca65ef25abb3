"""What the benchmark ran on, recorded beside the CSV (machine.json) so that bench/RESULTS.md
names the machine that measured, not the one that wrote the report."""
import datetime
import json
import os
import platform
import subprocess

PACKAGES = ["libcgal-dev", "libtbb-dev", "libtet1.5-dev", "libgmsh-dev", "python3-scipy",
            "libc6", "g++"]


def _first(path, prefix):
    try:
        with open(path) as f:
            for line in f:
                if line.startswith(prefix):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return ""


def _text(path):
    try:
        with open(path) as f:
            return f.read().strip()
    except OSError:
        return ""


def _os_name():
    for line in _text("/etc/os-release").splitlines():
        if line.startswith("PRETTY_NAME="):
            return line.split("=", 1)[1].strip('"')
    return platform.platform()


def _package_versions():
    versions = {}
    for p in PACKAGES:
        r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", p], capture_output=True,
                           text=True)
        versions[p] = r.stdout.strip() if r.returncode == 0 else "not installed"
    return versions


def collect(config):
    mem_kb = _first("/proc/meminfo", "MemTotal").split()
    return {
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "host": platform.node(),
        "cpu": _first("/proc/cpuinfo", "model name"),
        "cores": os.cpu_count(),
        "memory_gib": round(int(mem_kb[0]) / 2**20, 1) if mem_kb else None,
        "kernel": platform.release(),
        "os": _os_name(),
        "transparent_hugepage": _text("/sys/kernel/mm/transparent_hugepage/enabled"),
        "load_average_at_start": os.getloadavg(),
        "packages": _package_versions(),
        "config": {k: v for k, v in config.items()},
    }


def write(path, config):
    with open(path, "w") as f:
        json.dump(collect(config), f, indent=1)
        f.write("\n")
