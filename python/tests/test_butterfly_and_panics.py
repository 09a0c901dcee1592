"""`twolinks.butterfly`, and a Rust panic reaching Python as an exception."""

import numpy as np
import pytest

import twolinks


def test_the_spread_starts_at_epsilon_and_grows_on_a_chaotic_start():
    result = twolinks.butterfly(copies=16, epsilon_rad=1e-6, duration_secs=3.0, theta0=(2.0, 2.5))
    assert result.t.shape == result.spread_rad.shape == (3001,)
    assert result.t[0] == 0.0 and result.t[-1] == pytest.approx(3.0)
    assert result.spread_rad[0] == pytest.approx(1e-6, rel=1e-6)
    assert result.spread_rad[-1] > 1e-3
    assert np.isnan(result.ftle_per_sec[0]) and result.ftle_per_sec[-1] > 1.0


def test_butterfly_refusals_name_the_argument():
    for kwargs, field in [({"copies": 0}, "copies"), ({"copies": 20_000}, "copies"),
                          ({"epsilon_rad": 0.5}, "epsilon_rad"), ({"duration_secs": -1}, "duration_secs"),
                          ({"duration_secs": 1e5}, "duration_secs"),
                          ({"theta0": (np.nan, 0)}, "theta0")]:
        with pytest.raises(twolinks.ParameterError) as caught:
            twolinks.butterfly(**kwargs)
        assert caught.value.field == field, (kwargs, str(caught.value))


def test_a_rust_panic_becomes_a_python_exception():
    # A hidden, test-only function: no honest input makes the core panic.
    with pytest.raises(BaseException) as caught:
        twolinks._core._panic_for_tests()
    assert type(caught.value).__name__ == "PanicException"
    assert "on purpose" in str(caught.value)
    # The interpreter goes on.
    assert twolinks.simulate(samples=2).t.shape == (2,)
