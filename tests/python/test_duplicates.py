"""99% duplicates: dt3 triangulates the distinct points and reports the rest in coplanar."""
import numpy as np
import pytest

import dt3
from helpers import canonical, random_points, scipy_delaunay

DISTINCT, TOTAL = 100, 10_000


@pytest.fixture(scope="module")
def case():
    rng = np.random.default_rng(21)
    base = random_points(DISTINCT, seed=22)
    which = rng.permutation(np.concatenate([np.arange(DISTINCT),
                                            rng.integers(0, DISTINCT, TOTAL - DISTINCT)]))
    _, first, inverse = np.unique(which, return_index=True, return_inverse=True)
    # first[b]: the first input index holding base point b; kept[p]: the one kept for point p.
    return base, base[which], first, first[inverse], dt3.Delaunay(base[which])


def test_tets_are_those_of_the_distinct_points(case):
    base, _, first, _, ours = case
    np.testing.assert_array_equal(canonical(ours.simplices),
                                  canonical(first[scipy_delaunay(base).simplices]))
    assert ours.stats["duplicates"] == TOTAL - DISTINCT


def test_vertex_map_names_the_first_equal_point(case):
    _, _, _, kept, ours = case
    np.testing.assert_array_equal(ours.vertex_map, kept)


def test_coplanar_lists_every_duplicate(case):
    _, _, _, kept, ours = case
    dups = np.flatnonzero(kept != np.arange(TOTAL))
    assert ours.coplanar.shape == (TOTAL - DISTINCT, 3) and ours.coplanar.dtype == np.intc
    point, simplex, vertex = ours.coplanar.T
    np.testing.assert_array_equal(point, dups)
    np.testing.assert_array_equal(vertex, kept[dups])
    assert (ours.simplices[simplex] == vertex[:, None]).any(axis=1).all()


def test_duplicates_are_not_vertices(case):
    _, _, _, kept, ours = case
    dup = kept != np.arange(TOTAL)
    assert (ours.vertex_to_simplex[dup] == -1).all() and (ours.vertex_to_simplex[~dup] >= 0).all()
    indptr, _ = ours.vertex_neighbor_vertices
    assert (np.diff(indptr)[dup] == 0).all() and (np.diff(indptr)[~dup] > 0).all()


def test_find_simplex_at_a_duplicate_finds_its_representative(case):
    _, points, _, kept, ours = case
    got = ours.find_simplex(points)
    assert (ours.simplices[got] == kept[:, None]).any(axis=1).all()
