"""Writes the reference fixtures the Rust tests compare against.

    python3 tests/reference/generate.py        # rewrites tests/reference/fixtures/*.json

equations.json: M, F, energy and link ends at random states, for the seed's parameters and
random parameter sets and gravity directions. trajectories.json: solve_ivp DOP853 at
rtol = atol = 1e-13, sampled at evenly spaced times with t_eval.
"""

import json
import math
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from seed_model import PARAM_NAMES, SEED_DURATION, SEED_PARAMS, SEED_STATE, evaluate, ode_function

FIXTURES = Path(__file__).parent / "fixtures"
REFERENCE_TOL = 1e-13


def random_params(rng):
    l_a, l_b = rng.uniform(0.05, 0.6, 2)
    gravity_angle = rng.uniform(-math.pi, math.pi)
    gravity = rng.uniform(0.5, 25.0)
    return {
        "l_a": l_a,
        "l_b": l_b,
        "m_a": rng.uniform(0.01, 2.0),
        "m_b": rng.uniform(0.01, 2.0),
        "I_a": rng.uniform(0.0, 1e-2),
        "I_b": rng.uniform(1e-7, 1e-2),
        "x_a": rng.uniform(-0.2, 0.6),
        "x_b": rng.uniform(-0.2, 0.6),
        "x_p": rng.uniform(0.05, 0.6),
        "g_x": gravity * math.cos(gravity_angle),
        "g_y": gravity * math.sin(gravity_angle),
    }


def random_state(rng):
    return [*rng.uniform(-4 * math.pi, 4 * math.pi, 2), *rng.uniform(-30.0, 30.0, 2)]


def floats(values):
    return [float(v) for v in values]


def equations(rng):
    cases = []
    param_sets = [dict(SEED_PARAMS)] + [random_params(rng) for _ in range(5)]
    for params in param_sets:
        states = [list(SEED_STATE)] + [random_state(rng) for _ in range(8)]
        for state in states:
            mass, forcing, energy, ends = evaluate(params, state)
            cases.append(
                {
                    "params": {k: float(params[k]) for k in PARAM_NAMES},
                    "state": floats(state),
                    "mass_matrix_full": [floats(row) for row in mass],
                    "forcing_full": floats(forcing),
                    "energy": energy,
                    "ends": floats(ends),
                }
            )
    return {"about": "sympy KanesMethod, lambdified: M, F (M x' = F), E = T + V, [a'x, a'y, b'x, b'y]", "cases": cases}


def trajectory(name, params, state, duration, samples):
    t_eval = np.linspace(0.0, duration, samples)
    sol = solve_ivp(
        ode_function(params), [0.0, duration], state, method="DOP853",
        t_eval=t_eval, rtol=REFERENCE_TOL, atol=REFERENCE_TOL,
    )
    assert sol.success, sol.message
    return {
        "name": name,
        "params": {k: float(params[k]) for k in PARAM_NAMES},
        "state": floats(state),
        "duration": duration,
        "t": floats(sol.t),
        "y": [floats(row) for row in sol.y.T],
        "energy": [evaluate(params, row)[2] for row in sol.y.T],
    }


def trajectories(rng):
    runs = [trajectory("seed", SEED_PARAMS, SEED_STATE, SEED_DURATION, 101)]
    for index in range(2):
        params = random_params(rng)
        runs.append(trajectory(f"random-{index}", params, random_state(rng)[:2] + [0.0, 0.0], 3.0, 61))
    sideways = dict(SEED_PARAMS, g_x=6.0, g_y=-7.0)
    runs.append(trajectory("seed-sideways-gravity", sideways, [0.3, 2.0, 1.0, -3.0], 3.0, 61))
    return {"about": f"solve_ivp DOP853, rtol = atol = {REFERENCE_TOL}", "runs": runs}


def main():
    FIXTURES.mkdir(exist_ok=True)
    rng = np.random.default_rng(20261212)
    for name, data in [("equations", equations(rng)), ("trajectories", trajectories(rng))]:
        path = FIXTURES / f"{name}.json"
        path.write_text(json.dumps(data, indent=1) + "\n")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
