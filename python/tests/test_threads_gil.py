"""Threads change nothing in the output; the GIL is released while the
library computes."""

import threading
import time

import terramob
from conftest import assert_same_arrays, read_csv_columns, DATA

import os


def test_threads_change_nothing(vehicle, wide_design):
    one = terramob.evaluate(vehicle, wide_design, threads=1)
    assert_same_arrays(one, terramob.evaluate(vehicle, wide_design, threads=2))
    assert_same_arrays(one, terramob.evaluate(vehicle, wide_design, threads=3))
    assert_same_arrays(one, terramob.evaluate(vehicle, wide_design))  # 0: per hardware thread
    units = read_csv_columns(open(os.path.join(DATA, "units_mixed.csv")).read())
    assert_same_arrays(terramob.gonogo(vehicle, units, threads=1),
                       terramob.gonogo(vehicle, units, threads=3))
    uncertainty = read_csv_columns(open(os.path.join(DATA, "uncertainty_cgs.csv")).read())
    units = read_csv_columns(open(os.path.join(DATA, "uncertainty_units.csv")).read())
    assert_same_arrays(terramob.uq(vehicle, units, uncertainty, 300, seed=2, threads=1),
                       terramob.uq(vehicle, units, uncertainty, 300, seed=2, threads=3))


def test_a_second_python_thread_runs_during_evaluate(vehicle):
    """With the GIL held for the whole call, a Python thread could not run
    while the points are solved; released, it keeps ticking throughout.
    The design has 8 times the wide design's 160 points, so that the call
    lasts well beyond the 0.02 s the check needs (160 points took 0.02 s on
    this project's machine)."""
    ranges = read_csv_columns(open(os.path.join(DATA, "ranges_wide.csv")).read())
    design = terramob.doe("sobol", 1280, ranges, seed=3)
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        start = time.perf_counter()
        terramob.evaluate(vehicle, design, threads=1)
        end = time.perf_counter()
    finally:
        stop.set()
        ticker.join()
    # The middle half of the call is spent solving points in C++.
    quarter = (end - start) / 4
    during = [t for t in ticks if start + quarter < t < end - quarter]
    assert end - start > 0.02, "too few points to see the ticker"
    assert len(during) >= 5, (len(during), end - start)
