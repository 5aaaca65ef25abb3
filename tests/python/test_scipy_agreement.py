"""dt3.Delaunay gives scipy.spatial.Delaunay's triangulation, in scipy's shapes and dtypes."""
import numpy as np
import pytest

import dt3
from helpers import canonical, orientation, random_points, scipy_delaunay


@pytest.fixture(scope="module", params=[1_000, 20_000], ids=["1K", "20K"])
def pair(request):
    points = random_points(request.param, seed=request.param)
    return points, dt3.Delaunay(points), scipy_delaunay(points)


def test_same_tets_as_scipy(pair):
    _, ours, ref = pair
    assert ours.nsimplex == ref.nsimplex
    np.testing.assert_array_equal(canonical(ours.simplices), canonical(ref.simplices))


def test_flip_kernel_gives_the_same_tets(pair):
    points, ours, _ = pair
    flip = dt3.Delaunay(points, kernel="flip")
    np.testing.assert_array_equal(canonical(flip.simplices), canonical(ours.simplices))


def test_shapes_and_dtypes(pair):
    points, ours, ref = pair
    n, m = len(points), ours.nsimplex
    assert (ours.npoints, ours.ndim, ours.furthest_site) == (ref.npoints, 3, False)
    np.testing.assert_array_equal(ours.points, points)
    for name, shape, dtype in [("points", (n, 3), np.float64), ("simplices", (m, 4), np.intc),
                               ("neighbors", (m, 4), np.intc), ("vertex_to_simplex", (n,), np.intc),
                               ("vertex_map", (n,), np.intc), ("coplanar", (0, 3), np.intc),
                               ("transform", (m, 4, 3), np.float64)]:
        a = getattr(ours, name)
        assert a.shape == shape and a.dtype == dtype, name
        if name != "vertex_map":  # dt3's own; scipy has the rest, in the same dtypes
            assert a.dtype == getattr(ref, name).dtype, name


def test_tets_are_positively_oriented(pair):
    points, ours, _ = pair
    assert (orientation(points, ours.simplices) > 0).all()


def test_vertex_to_simplex_points_at_a_tet_with_that_vertex(pair):
    points, ours, _ = pair
    v2s = ours.vertex_to_simplex
    assert (v2s >= 0).all()
    assert (ours.simplices[v2s] == np.arange(len(points))[:, None]).any(axis=1).all()


def test_convex_hull_is_scipys_and_faces_outward(pair):
    points, ours, ref = pair
    np.testing.assert_array_equal(canonical(ours.convex_hull), canonical(ref.convex_hull))
    a, b, c = (points[ours.convex_hull[:, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    inside = points.mean(axis=0)  # strictly inside the hull of uniform random points
    assert (np.einsum("ij,ij->i", normal, inside - a) < 0).all()


def test_vertex_neighbor_vertices_are_scipys(pair):
    points, ours, ref = pair
    indptr, indices = ours.vertex_neighbor_vertices
    rptr, rind = ref.vertex_neighbor_vertices
    assert indptr.dtype == np.intc and indices.dtype == np.intc
    assert indptr.shape == (len(points) + 1,) and indptr[-1] == len(indices)
    for k in range(len(points)):
        row = indices[indptr[k]:indptr[k + 1]]
        assert (np.diff(row) > 0).all()
        np.testing.assert_array_equal(row, np.sort(rind[rptr[k]:rptr[k + 1]]))


def test_stats_describe_the_run(pair):
    points, ours, _ = pair
    stats = ours.stats
    assert (stats["points"], stats["tets"], stats["duplicates"]) == (len(points), ours.nsimplex, 0)
    assert stats["threads"] >= 1 and stats["triangulate_seconds"] > 0


def test_thread_count_does_not_change_the_tets():
    points = random_points(5_000, seed=3)
    one, two = dt3.Delaunay(points, threads=1), dt3.Delaunay(points, threads=2)
    assert (one.stats["threads"], two.stats["threads"]) == (1, 2)
    np.testing.assert_array_equal(canonical(one.simplices), canonical(two.simplices))
