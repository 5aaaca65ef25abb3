"""Bad input raises the right Python exception, with dt3's one-line message naming the problem."""
import numpy as np
import pytest

import dt3
from helpers import random_points


def raises(cls, code, pattern, points, **kwargs):
    with pytest.raises(cls, match=pattern) as info:
        dt3.Delaunay(points, **kwargs)
    assert isinstance(info.value, dt3.Error)
    assert info.value.code == code
    assert "\n" not in str(info.value)
    return info.value


def with_bad_coordinate(value):
    points = random_points(10, seed=1)
    points[5, 1] = value
    return points


def test_empty_array():
    raises(ValueError, dt3.ErrorCode.DEGENERATE, r"input has 0 points", np.empty((0, 3)))


def test_empty_list_has_no_shape():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT, r"must have shape \(n, 3\), got \(0,\)", [])


def test_wrong_shape():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT, r"points must have shape \(n, 3\), got \(10, 2\)",
           np.zeros((10, 2)))


@pytest.mark.parametrize("n", [1, 2, 3])
def test_too_few_points(n):
    raises(ValueError, dt3.ErrorCode.DEGENERATE, rf"input has {n} points: at least 4",
           random_points(n, seed=n))


def test_coplanar():
    points = random_points(100, seed=2)
    points[:, 2] = 0.5
    raises(ValueError, dt3.ErrorCode.DEGENERATE, r"spans only a plane", points)


def test_collinear():
    t = np.arange(50)[:, None] / 64.0  # dyadic: t, 2t and 3t are exact, the line is too
    raises(ValueError, dt3.ErrorCode.DEGENERATE, r"spans only a line", t * [1.0, 2.0, 3.0])


def test_all_equal():
    raises(ValueError, dt3.ErrorCode.DEGENERATE, r"only 1 distinct points", np.full((20, 3), 0.25))


def test_nan():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT, r"point 5: coordinate y = nan is NaN",
           with_bad_coordinate(np.nan))


def test_inf():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT, r"point 5: coordinate y = -inf is infinite",
           with_bad_coordinate(-np.inf))


def test_huge():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT,
           r"point 5: coordinate y = 1\.0*\d*e\+300 is outside the supported range",
           with_bad_coordinate(1e300))


def test_subnormal():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT,
           r"point 5: coordinate y = 4\.9\d*e-324 is outside the supported range",
           with_bad_coordinate(5e-324))


@pytest.mark.parametrize("threads", [-1, 2000])
def test_bad_thread_count(threads):
    raises(ValueError, dt3.ErrorCode.USAGE, rf"thread count {threads} is outside 0\.\.1024",
           random_points(10, seed=4), threads=threads)


def test_non_numeric():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT,
           r"points cannot be read as float64: could not convert string to float: 'a'",
           [["a", "b", "c"]] * 5)


def test_ragged():
    raises(ValueError, dt3.ErrorCode.INVALID_INPUT, r"points cannot be read as float64",
           [[0.0, 0.0, 0.0], [1.0, 0.0]])


def test_exception_classes():
    assert issubclass(dt3.InputError, dt3.Error) and issubclass(dt3.InputError, ValueError)
    assert issubclass(dt3.ResourceError, dt3.Error) and issubclass(dt3.ResourceError, MemoryError)
    assert issubclass(dt3.InternalError, dt3.Error)
    assert issubclass(dt3.InternalError, RuntimeError)
    assert int(dt3.ErrorCode.DEGENERATE) == 6  # the CLI's exit status for the same failure


def test_unknown_kernel():
    raises(ValueError, dt3.ErrorCode.USAGE, r"kernel must be 'cavity' or 'flip', got 'bw'",
           random_points(10, seed=4), kernel="bw")
