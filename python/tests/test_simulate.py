"""`twolinks.simulate` against the seed's own derivation (sympy KanesMethod, scipy solve_ivp)."""

import json

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import twolinks
from generate import REFERENCE_TOL, random_params, random_state
from seed_model import PARAM_NAMES, evaluate, ode_function
from conftest import REFERENCE, interrupted_soon

SYMBOLS = ["l_a", "l_b", "m_a", "m_b", "I_a", "I_b", "x_a", "x_b", "x_p"]
ANGLE_TOLERANCE_RAD = 1e-9


def params_of(values):
    return twolinks.Params(**{k: float(values[k]) for k in SYMBOLS}, g=(float(values["g_x"]), float(values["g_y"])))


def fixture_runs():
    return json.loads((REFERENCE / "fixtures" / "trajectories.json").read_text())["runs"]


@pytest.mark.parametrize("run", fixture_runs(), ids=lambda run: run["name"])
def test_agrees_with_the_committed_solve_ivp_runs_to_a_nanoradian(run):
    # The fixtures: solve_ivp DOP853 at rtol = atol = 1e-13, the seed's and random parameters.
    result = twolinks.simulate(
        params_of(run["params"]), run["state"][:2], run["state"][2:],
        t_eval=run["t"], rtol=1e-13, atol=1e-13,
    )
    expected = np.array(run["y"])
    np.testing.assert_array_equal(result.t, run["t"])
    assert np.abs(result.y[:2].T - expected[:, :2]).max() < ANGLE_TOLERANCE_RAD
    np.testing.assert_allclose(result.energy, run["energy"], rtol=1e-9, atol=1e-12)


def test_agrees_with_kanes_method_on_fresh_random_parameters():
    rng = np.random.default_rng(20261224)
    t_eval = np.linspace(0.0, 1.0, 21)
    for _ in range(4):
        values = random_params(rng)
        state = random_state(rng)
        reference = solve_ivp(
            ode_function(values), [0.0, 1.0], state, method="DOP853",
            t_eval=t_eval, rtol=REFERENCE_TOL, atol=REFERENCE_TOL,
        )
        result = twolinks.simulate(params_of(values), state[:2], state[2:], t_eval=t_eval, rtol=1e-13, atol=1e-13)
        assert np.abs(result.y[:2] - reference.y[:2]).max() < ANGLE_TOLERANCE_RAD, values
        energy = evaluate({k: values[k] for k in PARAM_NAMES}, reference.y[:, -1])[2]
        assert result.energy[-1] == pytest.approx(energy, rel=1e-8, abs=1e-10)


def test_the_default_run_is_the_seed_scenario_at_the_cli_sample_times():
    result = twolinks.simulate()
    assert result.t.shape == (101,) and result.t[-1] == twolinks.SEED_DURATION_SECS
    assert result.y.shape == (4, 101)
    np.testing.assert_array_equal(result.theta_a, result.y[0])
    np.testing.assert_array_equal(result.omega_b, result.y[3])
    assert result.theta_a[0] == np.radians(44)
    seed = next(r for r in fixture_runs() if r["name"] == "seed")
    np.testing.assert_allclose(result.t, seed["t"], rtol=0, atol=1e-15)
    # The default tolerances, 1e-10, hold the seed's 1.75 s to a few 1e-8 rad.
    assert np.abs(result.y[:2].T - np.array(seed["y"])[:, :2]).max() < 1e-7


def test_cli_simulate_prints_the_same_numbers(twolinks_cli):
    import subprocess
    out = subprocess.run(
        [str(twolinks_cli), "simulate", "--format", "json", "--samples", "11", "--rtol", "1e-10", "--atol", "1e-10"],
        capture_output=True, text=True, check=True,
    ).stdout
    samples = json.loads(out)["samples"]
    result = twolinks.simulate(samples=11)
    for name in ["theta_a", "theta_b", "omega_a", "omega_b", "energy"]:
        np.testing.assert_array_equal(getattr(result, name), [s[name] for s in samples], err_msg=name)


@pytest.mark.parametrize("method", ["dop853", "dopri5", "rk4", "gl4"])
def test_a_batch_equals_the_same_starts_run_one_at_a_time(method):
    rng = np.random.default_rng(7)
    theta0 = rng.uniform(-np.pi, np.pi, (6, 2))
    omega0 = rng.uniform(-5, 5, (6, 2))
    t_eval = np.linspace(0, 0.5, 11)
    batch = twolinks.simulate(None, theta0, omega0, t_eval=t_eval, method=method, dt_secs=1e-3)
    assert batch.y.shape == (6, 4, 11) and batch.energy.shape == (6, 11) and batch.nfev.shape == (6,)
    for k in range(6):
        single = twolinks.simulate(None, theta0[k], omega0[k], t_eval=t_eval, method=method, dt_secs=1e-3)
        np.testing.assert_array_equal(batch.y[k], single.y)
        np.testing.assert_array_equal(batch.energy[k], single.energy)
        assert batch.nfev[k] == single.nfev
    # One omega0 pair applies to every start.
    shared = twolinks.simulate(None, theta0, (0.5, -0.5), t_eval=t_eval, method=method, dt_secs=1e-3)
    alone = twolinks.simulate(None, theta0[3], (0.5, -0.5), t_eval=t_eval, method=method, dt_secs=1e-3)
    np.testing.assert_array_equal(shared.y[3], alone.y)


def test_a_batch_of_many_chunks_lands_each_start_in_its_own_row():
    # Enough starts for the batch to be cut into chunks of different sizes, an odd count so
    # the last is short: each row must still be its own start's run.
    rng = np.random.default_rng(11)
    theta0 = rng.uniform(-np.pi, np.pi, (1001, 2))
    t_eval = np.linspace(0, 0.2, 5)
    batch = twolinks.simulate(None, theta0, t_eval=t_eval)
    for k in [0, 1, 2, 500, 999, 1000]:
        single = twolinks.simulate(None, theta0[k], t_eval=t_eval)
        np.testing.assert_array_equal(batch.y[k], single.y, err_msg=f"start {k}")
        np.testing.assert_array_equal(batch.energy[k], single.energy, err_msg=f"start {k}")
        assert batch.nfev[k] == single.nfev


def test_keyboard_interrupt_stops_a_long_batch():
    with interrupted_soon():
        # 4000 starts of 20 s at 1e-12: about 20 s of work on two cores.
        twolinks.simulate(None, np.zeros((4000, 2)) + (2.0, 2.5), duration_secs=20.0, rtol=1e-12, atol=1e-12)


def test_damping_takes_energy_out():
    damped = twolinks.simulate(twolinks.Params(damping=(1e-3, 1e-3)))
    free = twolinks.simulate(twolinks.Params())
    assert damped.energy[-1] < damped.energy[0] - 1e-4
    assert abs(free.energy[-1] - free.energy[0]) < 1e-9


def field_of(call):
    with pytest.raises(twolinks.ParameterError) as caught:
        call()
    assert isinstance(caught.value, ValueError)
    message = str(caught.value)
    assert caught.value.field in message, message
    return caught.value.field, message


def test_bad_input_raises_a_value_error_naming_the_field():
    assert field_of(lambda: twolinks.Params(m_b=0)) == ("m_b", "m_b must be > 0 (got 0)")
    assert field_of(lambda: twolinks.Params(I_a=-1))[0] == "I_a"
    assert field_of(lambda: twolinks.Params(g=(np.nan, -9.8)))[0] == "g_x"
    assert field_of(lambda: twolinks.Params(damping=(0, -1)))[0] == "c_b"
    assert field_of(lambda: twolinks.Params().replace(x_q=1))[0] == "x_q"
    assert field_of(lambda: twolinks.simulate(theta0=(np.nan, 0)))[0] == "theta0"
    assert field_of(lambda: twolinks.simulate(theta0=[[0, 0], [0, np.inf]]))[1].startswith("theta0[1]: theta_b must be a finite")
    assert field_of(lambda: twolinks.simulate(omega0=(0, np.inf)))[0] == "omega0"
    assert field_of(lambda: twolinks.simulate(theta0=(1, 2, 3)))[0] == "theta0"
    assert field_of(lambda: twolinks.simulate(rtol=0))[0] == "rtol"
    assert field_of(lambda: twolinks.simulate(method="rk4", dt_secs=-1))[0] == "dt_secs"
    assert field_of(lambda: twolinks.simulate(method="RK45"))[0] == "method"
    assert field_of(lambda: twolinks.simulate(t_eval=[0, 1, 0.5])) == ("t_eval", "t_eval must be in increasing order")
    assert field_of(lambda: twolinks.simulate(t_eval=[0, 1], duration_secs=1))[0] == "duration_secs"
    assert field_of(lambda: twolinks.simulate(samples=1))[0] == "samples"
    assert field_of(lambda: twolinks.simulate("seed"))[0] == "params"


def test_params_read_back_and_replace():
    params = twolinks.Params(m_b=0.2, g=(1.0, -9.0), damping=(0.01, 0.02))
    assert (params.m_b, params.g_x, params.g, params.c_b) == (0.2, 1.0, (1.0, -9.0), 0.02)
    assert params.I_a == 5e-6
    assert params.replace(m_b=0.1, g=(0.0, -9.8), damping=(0, 0)) == twolinks.Params()
    assert params.to_dict()["I_b"] == 5e-6
    assert "m_b=0.2" in repr(params)


def test_the_package_docstring_example_runs():
    import doctest
    assert doctest.testmod(twolinks).failed == 0
