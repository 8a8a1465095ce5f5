"""pylib.core.stats.plateau_start (Chodera 2016's automated equilibration detection), on
synthetic series of known shape: relaxations of several sizes and times, correlated noise,
a series stationary from the start, and a drift that never stops."""
import numpy as np
import pytest

from pylib.core import stats


def true_sem(n, phi=0.5, sigma=0.3):
    """the standard error of the mean of n values of the AR(1) process below (known exactly)"""
    return sigma / np.sqrt(1 - phi * phi) * np.sqrt((1 + phi) / (1 - phi) / n)


def ar1(n, phi, sigma, rng):
    x = np.zeros(n)
    for i in range(1, n):
        x[i] = phi * x[i - 1] + rng.normal(0.0, sigma)
    return x


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("n", [60, 200])
def test_a_stationary_series_gives_an_unbiased_window(seed, n):
    """the start may fall anywhere (tau_int of a tail is noisy), the mean after it is right"""
    rng = np.random.default_rng(seed)
    x = 42.0 + ar1(n, 0.5, 0.3, rng)
    k = stats.plateau_start(x)
    assert n - k >= 16 and abs(x[k:].mean() - 42.0) <= 3 * true_sem(n - k)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("tau,amplitude", [(5, 10.0), (10, 20.0), (20, -15.0), (8, 3.0)])
def test_a_relaxation_is_left_out_and_the_plateau_kept(seed, tau, amplitude):
    """x = 65 + A exp(-i / tau) + noise (sd 0.3, correlated over ~2 samples): the start found
    leaves the transient out - the mean after it is the plateau within 3 of its standard errors
    plus 5% of A - and keeps at least 30% of the series."""
    n = 150
    rng = np.random.default_rng(100 + seed)
    i = np.arange(n)
    x = 65.0 + amplitude * np.exp(-i / tau) + ar1(n, 0.5, 0.3, rng)
    k = stats.plateau_start(x)
    assert k >= tau and n - k >= 0.3 * n
    assert abs(x[k:].mean() - 65.0) <= 3 * true_sem(n - k) + 0.05 * abs(amplitude)


def test_a_drift_that_never_stops_is_left_to_the_steadiness_test():
    """no plateau: the start found leaves a short window, and over it the drift is detected"""
    rng = np.random.default_rng(7)
    t = np.arange(120) * 1e-3
    x = 60.0 + 200.0 * t + rng.normal(0.0, 0.2, t.size)
    k = stats.plateau_start(x)
    st = stats.steadiness(t[k:], x[k:])
    assert st.verdict == "transient"


def test_too_short_or_not_finite_is_an_error():
    with pytest.raises(ValueError, match="needs 16 finite values"):
        stats.plateau_start(np.ones(10))
    with pytest.raises(ValueError, match="finite"):
        stats.plateau_start(np.r_[np.ones(30), np.nan])
