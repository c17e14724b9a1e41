"""Tests for bezraster.timing against an exact rational reference."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bezraster import timing

unit = st.floats(0.0, 1.0, allow_nan=False)
overshoot = st.floats(-3.0, 3.0, allow_nan=False)

_REF_BITS = 64  # reference t is exact to 2^-64


def _x_exact(x1: Fraction, x2: Fraction, t: Fraction) -> Fraction:
    u = 1 - t
    return 3 * u * u * t * x1 + 3 * u * t * t * x2 + t * t * t


def reference_t(x1: float, x2: float, time: float) -> Fraction:
    """Bisection in exact rational arithmetic: independent of the solver."""
    fx1, fx2, ft = Fraction(x1), Fraction(x2), Fraction(time)
    lo, hi = Fraction(0), Fraction(1)
    for _ in range(_REF_BITS):
        mid = (lo + hi) / 2
        if _x_exact(fx1, fx2, mid) < ft:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def reference_progress(x1, y1, x2, y2, time) -> float:
    t = reference_t(x1, x2, time)
    return float(_x_exact(Fraction(y1), Fraction(y2), t))


@settings(deadline=None, max_examples=300)
@given(unit, overshoot, unit, overshoot, unit)
def test_progress_matches_exact_bisection(x1, y1, x2, y2, time):
    got = timing.cubic_bezier(x1, y1, x2, y2)(time)
    assert got == pytest.approx(reference_progress(x1, y1, x2, y2, time), abs=1e-7)


@settings(deadline=None, max_examples=300)
@given(unit, unit, unit)
def test_solve_t_matches_exact_bisection(x1, x2, time):
    t = timing.solve_t(x1, x2, time)
    assert abs(Fraction(t) - reference_t(x1, x2, time)) <= 1e-7


@settings(deadline=None)
@given(unit, unit, st.lists(unit, min_size=2, max_size=50))
def test_solved_t_non_decreasing_in_time(x1, x2, times):
    times = np.sort(np.array(times))
    t = timing.solve_t(x1, x2, times)
    # Monotone up to the solver's accuracy (two nearly equal times may swap by rounding).
    assert np.all(np.diff(t) >= -1e-12)
    assert np.all((t >= 0.0) & (t <= 1.0))


@settings(deadline=None)
@given(unit, overshoot, unit, overshoot)
def test_endpoints_are_exact(x1, y1, x2, y2):
    f = timing.cubic_bezier(x1, y1, x2, y2)
    assert f(0.0) == 0.0
    assert f(1.0) == 1.0


@settings(deadline=None)
@given(unit)
def test_linear_is_identity(time):
    assert timing.named("linear")(time) == pytest.approx(time, abs=1e-12)


def test_linear_is_identity_on_a_dense_grid():
    times = np.linspace(0.0, 1.0, 10001)
    np.testing.assert_allclose(timing.named("linear")(times), times, rtol=0, atol=1e-12)


def test_overshoot_allowed_when_y1_above_one():
    f = timing.cubic_bezier(0.3, 1.5, 0.7, 1.0)
    progress = f(np.linspace(0.0, 1.0, 1001))
    assert progress.max() > 1.0


def test_undershoot_allowed_when_y1_below_zero():
    f = timing.cubic_bezier(0.3, -0.8, 0.7, 1.0)
    assert f(np.linspace(0.0, 1.0, 1001)).min() < 0.0


@pytest.mark.parametrize("bad", [-0.01, 1.01, float("nan"), float("inf")])
@pytest.mark.parametrize("slot", ["x1", "x2"])
def test_x_outside_unit_interval_refused(bad, slot):
    args = {"x1": 0.5, "y1": 0.0, "x2": 0.5, "y2": 1.0, slot: bad}
    with pytest.raises(ValueError, match=slot):
        timing.cubic_bezier(**args)
    with pytest.raises(ValueError, match=slot):
        timing.solve_t(args["x1"], args["x2"], 0.5)


@pytest.mark.parametrize("slot", ["y1", "y2"])
def test_non_finite_y_refused(slot):
    args = {"x1": 0.5, "y1": 0.0, "x2": 0.5, "y2": 1.0, slot: float("nan")}
    with pytest.raises(ValueError, match=slot):
        timing.cubic_bezier(**args)


@settings(deadline=None)
@given(unit, overshoot, unit, overshoot, st.lists(unit, min_size=1, max_size=40))
def test_arrays_give_the_same_as_scalars(x1, y1, x2, y2, times):
    f = timing.cubic_bezier(x1, y1, x2, y2)
    arr = np.array(times)
    got = f(arr)
    assert isinstance(got, np.ndarray) and got.shape == arr.shape
    assert got.tolist() == [f(t) for t in times]
    assert timing.solve_t(x1, x2, arr).tolist() == [timing.solve_t(x1, x2, t) for t in times]
    assert isinstance(f(times[0]), float)


def test_array_shape_is_kept():
    f = timing.named("ease")
    times = np.linspace(0.0, 1.0, 12).reshape(3, 4)
    assert f(times).shape == (3, 4)


def test_time_outside_unit_interval_is_clamped():
    f = timing.cubic_bezier(0.2, 1.7, 0.6, -0.4)
    assert f(-0.5) == f(0.0) == 0.0
    assert f(2.0) == f(1.0) == 1.0
    assert timing.solve_t(0.2, 0.6, -1.0) == 0.0
    assert timing.solve_t(0.2, 0.6, 3.0) == 1.0


def test_nan_time_refused():
    with pytest.raises(ValueError, match="time"):
        timing.named("ease")(float("nan"))


@pytest.mark.parametrize("name", sorted(timing.NAMED))
def test_named_curves_use_css_control_points(name):
    x1, y1, x2, y2 = timing.NAMED[name]
    f = timing.named(name)
    for time in (0.1, 0.37, 0.5, 0.81):
        assert f(time) == pytest.approx(reference_progress(x1, y1, x2, y2, time), abs=1e-7)


def test_named_table_is_css():
    assert timing.NAMED == {
        "linear": (0, 0, 1, 1),
        "ease": (0.25, 0.1, 0.25, 1.0),
        "ease-in": (0.42, 0, 1, 1),
        "ease-out": (0, 0, 0.58, 1),
        "ease-in-out": (0.42, 0, 0.58, 1),
    }


def test_unknown_name_lists_valid_names():
    with pytest.raises(ValueError) as info:
        timing.named("bounce")
    for name in timing.NAMED:
        assert name in str(info.value)


def test_degenerate_corner_curves_converge():
    # x1 = 1, x2 = 0 has x'(1/2) = 0 (a triple root) and x1 = x2 = 0 has
    # x = t^3: Newton alone converges only linearly there.
    for x1, x2 in [(1.0, 0.0), (0.0, 0.0), (1.0, 1.0), (0.0, 1.0)]:
        times = np.linspace(0.0, 1.0, 257)
        t = timing.solve_t(x1, x2, times)
        ref = np.array([float(reference_t(x1, x2, s)) for s in times])
        np.testing.assert_allclose(t, ref, rtol=0, atol=1e-7)


def test_triple_root_corner_near_half_is_accurate():
    # x1 = 1, x2 = 0: x - 1/2 = 4 (t - 1/2)^3, so plain-double residuals
    # (error ~1e-16) would move t by ~3e-7 for times this close to 1/2.
    times = [0.5 + k * 2.0**-53 for k in range(-8, 9)] + [0.5 + 1e-15, 0.5 - 3e-16]
    f = timing.cubic_bezier(1.0, 0.0, 0.0, 1.0)
    for time in times:
        assert f(time) == pytest.approx(reference_progress(1.0, 0.0, 0.0, 1.0, time), abs=1e-9)
