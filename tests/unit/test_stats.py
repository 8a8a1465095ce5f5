"""pylib.core.stats on synthetic series of known statistics: AR(1) series x_t = phi x_{t-1} +
e_t, whose integrated autocorrelation time is tau = (1 + phi) / (2 (1 - phi)) and whose
mean has the standard error sqrt(var x * 2 tau / n), with and without a linear drift."""
import math

import numpy as np
import pytest
from scipy.signal import lfilter

from pylib.core import stats


def ar1(n, phi, seed):
    """An AR(1) series of unit innovations, started in its stationary state."""
    rng = np.random.default_rng(seed)
    e = rng.normal(0.0, 1.0, n)
    e[0] /= math.sqrt(1.0 - phi ** 2)
    return lfilter([1.0], [1.0, -phi], e)


def known(n, phi):
    """(tau_int, standard error of the mean) of an AR(1) series of length n."""
    tau = 0.5 * (1.0 + phi) / (1.0 - phi)
    return tau, math.sqrt(2.0 * tau / (n * (1.0 - phi ** 2)))


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.8, 0.9, 0.95])
@pytest.mark.parametrize("n", [2 ** 15, 2 ** 17])
def test_blocking_and_autocorrelation_time_recover_the_known_error(phi, n):
    """Over 6 seeds, within 3 of their own statistical errors: tau_int (Sokal's window, whose
    relative error is sqrt(20 tau / n)), the error of the mean from it, and the blocked error
    (relative error 1 / sqrt(2 blocks) at the plateau, which lies up to 15 % below the true
    error: blocks of b samples still carry a correlation of ~tau/b)."""
    tau, sem = known(n, phi)
    rel_tau = max(3 * math.sqrt(20 * tau / n), 0.05)
    for seed in range(6):
        x = ar1(n, phi, seed)
        t = stats.autocorrelation_time(x)
        assert t == pytest.approx(tau, rel=rel_tau), (seed, t)
        assert x.std() * math.sqrt(2 * t / n) == pytest.approx(sem, rel=rel_tau)
        b = stats.blocking(x)
        assert b.plateau is not None
        rel = 0.15 + 3 / math.sqrt(2 * b.n_blocks[b.plateau])
        assert b.sem_plateau == pytest.approx(sem, rel=rel), (seed, b.sem_plateau / sem)
        assert b.block_size[b.plateau] >= tau
        assert b.mean == pytest.approx(x.mean())


def test_blocking_of_independent_samples_is_the_naive_error_at_the_first_level():
    x = np.random.default_rng(1).normal(0.0, 2.0, 4096)
    b = stats.blocking(x)
    assert b.plateau == 0
    assert b.sem_plateau == pytest.approx(x.std(ddof=1) / math.sqrt(len(x)), rel=1e-6)
    assert np.all(b.block_size == 2 ** np.arange(len(b.block_size)))
    assert np.all(np.diff(b.n_blocks) < 0) and b.n_blocks[-1] >= 4


def test_blocking_grows_with_correlation_and_says_when_there_is_no_plateau():
    """The blocked error rises with the block size for a correlated series; a series only a
    few correlation times long has no plateau (NaN), it does not pretend to one."""
    x = ar1(2 ** 14, 0.9, 3)
    b = stats.blocking(x)
    assert b.sem[b.plateau] > 3 * b.sem[0]
    short = ar1(256, 0.995, 4)
    assert math.isnan(stats.blocked_sem(short)) or stats.blocking(short).plateau is None
    with pytest.raises(ValueError, match="at least"):
        stats.blocking([1.0, 2.0, 3.0])


@pytest.mark.parametrize("phi", [0.0, 0.5, 0.9])
@pytest.mark.parametrize("n", [400, 4000])
def test_steadiness_verdicts_on_flat_and_drifting_series(phi, n):
    """A drift over the window of D standard errors of the mean: no drift is 'steady' (at
    least 19 of 20 seeds: the test is at 3 sigma), D = 40 is 'transient' in every seed; the
    measured drift matches the one put in within 4 of its standard errors."""
    tau, sem = known(n, phi)
    t = np.linspace(0.0, 1e-2, n)
    for drift, expected, needed in ((0.0, "steady", 19), (40.0, "transient", 20)):
        got = []
        for seed in range(20):
            x = ar1(n, phi, 100 + seed) + drift * sem * (t - t.mean()) / np.ptp(t)
            st = stats.steadiness(t, x)
            got.append(st.verdict)
            assert abs(st.drift - drift * sem) <= 4 * st.sigma_slope * np.ptp(t)
            assert st.sem == pytest.approx(sem, rel=0.5)
            if n >= 100 * tau:               # shorter windows underestimate tau_int
                assert st.tau_int == pytest.approx(tau, rel=0.6)
        assert got.count(expected) >= needed, got


def test_steadiness_needs_samples_and_a_time_span():
    with pytest.raises(ValueError):
        stats.steadiness(np.zeros(20), np.arange(20.0))
    with pytest.raises(ValueError):
        stats.steadiness(np.arange(5.0), np.arange(5.0))
    st = stats.steadiness(np.arange(50.0), 3.0 + 0.0 * np.arange(50.0) + np.sin(np.arange(50.0)) * 1e-9)
    assert st.verdict == "steady" and st.mean == pytest.approx(3.0)


def test_converged_mean_and_block_error():
    mean, err = stats.converged_mean([5.0, 1.0, 1.01, 0.99, 1.0, 1.0], n_last=5, rtol=0.05)
    assert mean == pytest.approx(1.0) and 0 < err < 0.01
    with pytest.raises(stats.NotConvergedError, match="not converged"):
        stats.converged_mean([1.0, 2.0, 3.0, 4.0, 5.0], n_last=5, rtol=0.05)
    x = np.random.default_rng(0).normal(0, 1, 10000)
    assert stats.block_error(x, 10) == pytest.approx(0.01, rel=0.5)
