"""The triangulation runs with the GIL released: other Python threads keep running meanwhile."""
import threading
import time

import numpy as np

import dt3
from helpers import canonical, random_points


def test_second_thread_runs_during_a_300k_triangulation():
    points = random_points(300_000, seed=41)
    ticks, stop = [], threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.05)
    start = time.perf_counter()
    tri = dt3.Delaunay(points)
    end = time.perf_counter()
    stop.set()
    thread.join()
    assert tri.nsimplex > 0
    during = [t for t in ticks if start < t < end]
    # Holding the GIL would leave one gap as long as the whole call; released, the ticker wakes
    # every millisecond or so (give it 1/4 of the call on a loaded machine).
    gaps = np.diff([start] + during + [end])
    assert len(during) >= 20, (len(during), end - start)
    assert gaps.max() < (end - start) / 4, (gaps.max(), end - start)


def test_concurrent_triangulations_are_independent():
    clouds = [random_points(10_000, seed=42 + k) for k in range(3)]
    alone = [canonical(dt3.Delaunay(c).simplices) for c in clouds]
    together = [None] * len(clouds)

    def run(k):
        together[k] = canonical(dt3.Delaunay(clouds[k]).simplices)

    threads = [threading.Thread(target=run, args=(k,)) for k in range(len(clouds))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a, b)
