"""neighbors, find_simplex and transform, checked against the tets and against scipy."""
import numpy as np
import pytest
import scipy.spatial

import dt3
from helpers import canonical_order, random_points, scipy_delaunay

MARGIN = 1e-9  # "well inside / outside": farther than this from every tet or hull boundary


@pytest.fixture(scope="module")
def pair():
    points = random_points(2_000, seed=11)
    return points, dt3.Delaunay(points), scipy_delaunay(points)


def barycentric(transform, simplex, x):
    t = transform[simplex]
    c = np.einsum("ijk,ik->ij", t[:, :3, :], x - t[:, 3, :])
    return np.hstack([c, 1 - c.sum(axis=1, keepdims=True)])


def test_neighbors_share_the_facet_opposite_the_vertex(pair):
    _, ours, _ = pair
    tets, nbrs = ours.simplices, ours.neighbors
    t, i = np.nonzero(nbrs >= 0)
    u = nbrs[t, i]
    back = nbrs[u] == t[:, None]
    assert (back.sum(axis=1) == 1).all()  # u lists t exactly once
    j = back.argmax(axis=1)
    facet = lambda s, k: np.sort(np.where(np.arange(4) == k[:, None], -1, tets[s]), axis=1)
    np.testing.assert_array_equal(facet(t, i), facet(u, j))
    assert (nbrs == -1).sum() == len(ours.convex_hull)


def well_placed_queries(points, ref, count, seed):
    q = np.random.default_rng(seed).uniform(-0.15, 1.15, (count, 3))
    s = ref.find_simplex(q)
    inside = s >= 0
    keep = np.zeros(count, bool)
    keep[inside] = barycentric(ref.transform, s[inside], q[inside]).min(axis=1) > MARGIN
    planes = scipy.spatial.ConvexHull(points).equations
    keep[~inside] = (q[~inside] @ planes[:, :3].T + planes[:, 3]).max(axis=1) > MARGIN
    return q[keep], s[keep]


def test_find_simplex_agrees_with_scipy(pair):
    points, ours, ref = pair
    q, expected = well_placed_queries(points, ref, 20_000, seed=12)
    assert (expected >= 0).sum() > 7_000 and (expected < 0).sum() > 7_000
    got = ours.find_simplex(q)
    assert got.dtype == np.intc and got.shape == expected.shape
    np.testing.assert_array_equal(got < 0, expected < 0)
    inside = expected >= 0
    np.testing.assert_array_equal(np.sort(ours.simplices[got[inside]], axis=1),
                                  np.sort(ref.simplices[expected[inside]], axis=1))
    few = slice(0, 1_000)  # brute force tests every tet per query
    np.testing.assert_array_equal(ours.find_simplex(q[few], bruteforce=True), got[few])


def test_find_simplex_at_the_vertices_returns_tets_holding_them(pair):
    points, ours, _ = pair
    got = ours.find_simplex(points)
    assert (ours.simplices[got] == np.arange(len(points))[:, None]).any(axis=1).all()


def test_find_simplex_keeps_the_leading_shape(pair):
    points, ours, _ = pair
    grid = points[:12].reshape(2, 2, 3, 3)
    assert ours.find_simplex(grid).shape == (2, 2, 3)
    assert ours.find_simplex(points[0]).shape == ()
    assert ours.find_simplex(np.empty((0, 3))).shape == (0,)


def test_find_simplex_of_unrepresentable_queries(pair):
    _, ours, _ = pair
    q = [[np.nan, 0.5, 0.5], [np.inf, 0.5, 0.5], [0.5, -1e300, 0.5], [0.5, 0.5, 0.5]]
    got = ours.find_simplex(q)
    assert list(got[:3]) == [-1, -1, -1] and got[3] >= 0
    with pytest.raises(ValueError, match=r"query point 1: coordinate z = 4\.9\d*e-324 is below"):
        ours.find_simplex([[0.5, 0.5, 0.5], [0.5, 0.5, 5e-324]])
    with pytest.raises(ValueError, match=r"xi must have shape \(\.\.\., 3\), got \(4, 2\)"):
        ours.find_simplex(np.zeros((4, 2)))


def barycentric_matrices(transform, simplices):
    """Per tet the 4x4 B with bary(x) = B @ [x, 1], rows in ascending vertex id (order-free)."""
    inv, r = transform[:, :3, :], transform[:, 3, :]
    top = np.concatenate([inv, -np.einsum("ijk,ik->ij", inv, r)[:, :, None]], axis=2)
    last = np.concatenate([-inv.sum(axis=1), 1 + np.einsum("ijk,ik->i", inv, r)[:, None]], axis=1)
    b = np.concatenate([top, last[:, None, :]], axis=1)
    return np.take_along_axis(b, np.argsort(simplices, axis=1)[:, :, None], axis=1)


def test_transform_matches_scipy(pair):
    _, ours, ref = pair
    mine, theirs = canonical_order(ours.simplices), canonical_order(ref.simplices)
    b_ours = barycentric_matrices(ours.transform, ours.simplices)[mine]
    b_ref = barycentric_matrices(ref.transform, ref.simplices)[theirs]
    assert np.isfinite(b_ref).all() and np.isfinite(b_ours).all()
    rel = np.linalg.norm(b_ours - b_ref, axis=(1, 2)) / np.linalg.norm(b_ref, axis=(1, 2))
    assert rel.max() < 1e-9
    # The layout itself: every centroid has barycentric coordinates (1/4, 1/4, 1/4, 1/4).
    x = ours.points[ours.simplices].mean(axis=1)
    np.testing.assert_allclose(barycentric(ours.transform, np.arange(ours.nsimplex), x), 0.25,
                               rtol=0, atol=1e-9)


def test_transform_of_a_sliver_is_nan_as_in_scipy():
    # Four points 1e-13 off one plane: both triangulations hold that sliver, and scipy marks a
    # transform whose matrix is numerically singular with NaN.
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1e-13], [0.5, 0.5, 1],
                       [0.5, 0.5, -1]])
    ours, ref = dt3.Delaunay(points), scipy_delaunay(points)
    nan_ours = np.isnan(ours.transform).all(axis=(1, 2))
    nan_ref = np.isnan(ref.transform).all(axis=(1, 2))
    assert nan_ours.sum() == 1 and nan_ref.sum() == 1
    np.testing.assert_array_equal(np.sort(ours.simplices[nan_ours]), [[0, 1, 2, 3]])
    np.testing.assert_array_equal(np.sort(ref.simplices[nan_ref]), [[0, 1, 2, 3]])


def test_find_simplex_on_a_lattice():
    # Cospherical everywhere, queries on facets and edges: the walk and the scan may pick
    # different tets for a boundary point, but each must contain it (and agree on outside).
    points = np.stack(np.meshgrid(*[np.arange(6.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    tri = dt3.Delaunay(points)
    rng = np.random.default_rng(13)
    q = np.vstack([rng.integers(-2, 14, (3_000, 3)) / 2.0, rng.uniform(-1, 6, (3_000, 3))])
    walk, scan = tri.find_simplex(q), tri.find_simplex(q, bruteforce=True)
    np.testing.assert_array_equal(walk < 0, scan < 0)
    np.testing.assert_array_equal(walk < 0, ~((q >= 0) & (q <= 5)).all(axis=1))
    for found in (walk, scan):
        inside = found >= 0
        assert barycentric(tri.transform, found[inside], q[inside]).min() > -1e-12
