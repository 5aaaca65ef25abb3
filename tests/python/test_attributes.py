"""The attributes are read-only, owned by the object's capsules, and independent of the input."""
import gc

import numpy as np
import pytest

import dt3
from helpers import random_points

ARRAYS = ["points", "simplices", "neighbors", "vertex_to_simplex", "coplanar", "vertex_map",
          "convex_hull", "transform"]


@pytest.fixture()
def tri():
    return dt3.Delaunay(random_points(500, seed=31))


@pytest.mark.parametrize("name", ARRAYS)
def test_arrays_are_read_only(tri, name):
    a = getattr(tri, name)
    assert not a.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        a[...] = 0
    with pytest.raises(ValueError):
        a.flags.writeable = True  # the buffer belongs to a capsule, not to the array
    with pytest.raises(AttributeError):
        setattr(tri, name, a)


def test_csr_arrays_are_read_only(tri):
    for a in tri.vertex_neighbor_vertices:
        assert not a.flags.writeable


def test_attributes_are_the_same_object_each_time(tri):
    for name in ARRAYS + ["vertex_neighbor_vertices"]:
        assert getattr(tri, name) is getattr(tri, name), name


def test_arrays_outlive_the_object():
    points = random_points(500, seed=32)
    tri = dt3.Delaunay(points)
    simplices, expected = tri.simplices, tri.simplices.copy()
    del tri
    gc.collect()
    np.testing.assert_array_equal(simplices, expected)
    assert simplices.base is not None  # a view of the capsule-owned buffer, not a copy


def test_points_are_a_private_copy_of_a_float64_array():
    points = random_points(500, seed=33)
    tri = dt3.Delaunay(points)
    points[0] = 7.0  # the caller's array stays the caller's
    assert not np.shares_memory(points, tri.points) and (tri.points[0] != 7.0).all()


@pytest.mark.parametrize("convert", [lambda p: p.tolist(), lambda p: p.astype(np.float32),
                                     lambda p: np.asfortranarray(p), lambda p: p.astype(int)],
                         ids=["list", "float32", "fortran", "int"])
def test_array_like_input(convert):
    raw = convert(random_points(500, seed=34) * 1000)
    tri = dt3.Delaunay(raw)
    assert tri.points.dtype == np.float64 and tri.points.flags.c_contiguous
    np.testing.assert_array_equal(tri.points, np.asarray(raw, dtype=np.float64))
    assert tri.nsimplex > 0


def test_find_simplex_result_is_an_ordinary_array(tri):
    out = tri.find_simplex(tri.points)
    assert out.flags.writeable and out.dtype == np.intc
