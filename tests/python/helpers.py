"""Shared helpers of the dt3 Python tests: canonical tet sets and the scipy reference."""
import numpy as np
import scipy.spatial

# scipy's defaults for 3D input plus Qt, which scipy always adds: on random points (no four
# cospherical) Qhull's triangulation is the unique Delaunay one, the same set of tets as dt3's.
SCIPY_OPTIONS = "Qbb Qc Qz Q12 Qt"


def random_points(n, seed):
    return np.random.default_rng(seed).random((n, 3))


def scipy_delaunay(points):
    return scipy.spatial.Delaunay(points, qhull_options=SCIPY_OPTIONS)


def canonical(simplices):
    """The set of tets as a sorted array: vertex ids sorted within each tet, then rows sorted."""
    return np.unique(np.sort(np.asarray(simplices), axis=1), axis=0)


def canonical_order(simplices):
    """Permutation listing the tets in canonical order (for matching two triangulations)."""
    s = np.sort(np.asarray(simplices), axis=1)
    return np.lexsort(s.T[::-1])


def orientation(points, simplices):
    """det[b-a, c-a, d-a] per tet (floating point; fine for well-spread random points)."""
    p = points[simplices]
    return np.linalg.det(p[:, 1:] - p[:, :1])
