#!/usr/bin/python3
"""The peer scipy.spatial.Delaunay (Qhull) on a dt3 point file, timed like dt3: the Delaunay
call alone, with a monotonic clock. Prints the same JSON line as the C++ drivers (driver.hpp).

    /usr/bin/python3 bench/scipy_triangulate.py POINTS      (.npy or .xyz)

Qhull is sequential. Its simplices are the finite tets (no ghost cells), so their number
compares with the other tools' counts.
"""
import json
import sys
import time

import numpy as np
from scipy.spatial import Delaunay


def read_points(path):
    if path.lower().endswith(".npy"):
        pts = np.load(path)
    elif path.lower().endswith(".xyz"):
        pts = np.loadtxt(path, comments="#", usecols=(0, 1, 2), ndmin=2)
    else:
        sys.exit(f"scipy_triangulate: {path}: only .npy and .xyz are read here")
    return np.ascontiguousarray(pts, dtype=np.float64)


def peak_rss_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    return 0


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: scipy_triangulate.py POINTS")
    pts = read_points(sys.argv[1])
    start = time.perf_counter()
    tri = Delaunay(pts)
    seconds = time.perf_counter() - start
    print(json.dumps({"tool": "scipy", "threads": 1, "n": int(pts.shape[0]),
                      "tets": int(tri.simplices.shape[0]), "seconds": seconds,
                      "peak_rss_bytes": peak_rss_bytes()}), flush=True)


if __name__ == "__main__":
    main()
