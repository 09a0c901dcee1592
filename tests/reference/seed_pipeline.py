"""The seed notebook's own pipeline, timed: lambdified sympy M and F, numpy.linalg.solve,
solve_ivp RK45 at rtol = 1e-9 (default atol) over its 1.75 s scenario. scripts/bench.sh runs
it beside the Rust core and prints the ratio.

    python3 tests/reference/seed_pipeline.py [--repeats N]   # prints one JSON line
"""

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from seed_model import SEED_DURATION, SEED_PARAMS, SEED_STATE, ode_function

FIXTURES = Path(__file__).parent / "fixtures"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    ode = ode_function(SEED_PARAMS)
    reference = next(r for r in json.loads((FIXTURES / "trajectories.json").read_text())["runs"] if r["name"] == "seed")
    times = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        sol = solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9)
        times.append(time.perf_counter() - start)
    # Its angle error at the reference's sample times (same steps, dense output only for comparison).
    dense = solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9, t_eval=reference["t"])
    error = float(np.abs(dense.y[:2].T - np.array(reference["y"])[:, :2]).max())
    print(json.dumps({
        "seed_pipeline_secs": statistics.median(times),
        "rhs_evaluations": int(sol.nfev),
        "angle_error_rad": error,
        "simulated_secs": SEED_DURATION,
    }))


if __name__ == "__main__":
    main()
