"""The seed's scenario in one Python process: `twolinks.simulate` (DOP853 at rtol = atol =
1e-10, 101 samples, the CLI's default times) against the seed notebook's own pipeline
(lambdified sympy M and F, numpy.linalg.solve, solve_ivp RK45 at rtol = 1e-9, as
tests/reference/seed_pipeline.py times it). Prints one JSON line: medians, angle errors
against the DOP853 1e-13 fixture, and the ratio.

    .venv-python/bin/python python/bench_seed.py [--repeats N]
"""

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import twolinks

REFERENCE = Path(__file__).resolve().parents[1] / "tests" / "reference"
sys.path.insert(0, str(REFERENCE))
from seed_model import SEED_DURATION, SEED_PARAMS, SEED_STATE, ode_function  # noqa: E402


def median_secs(repeats, work):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    seed = next(r for r in json.loads((REFERENCE / "fixtures" / "trajectories.json").read_text())["runs"] if r["name"] == "seed")
    expected = np.array(seed["y"])[:, :2]
    ode = ode_function(SEED_PARAMS)
    pipeline_secs = median_secs(args.repeats, lambda: solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9))
    dense = solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9, t_eval=seed["t"])
    params = twolinks.Params()
    run = lambda: twolinks.simulate(params, SEED_STATE[:2], SEED_STATE[2:], t_eval=seed["t"], rtol=1e-10, atol=1e-10)  # noqa: E731
    run()
    twolinks_secs = median_secs(max(args.repeats, 200), run)
    print(json.dumps({
        "seed_pipeline_secs": pipeline_secs,
        "seed_pipeline_angle_error_rad": float(np.abs(dense.y[:2].T - expected).max()),
        "twolinks_simulate_secs": twolinks_secs,
        "twolinks_angle_error_rad": float(np.abs(run().y[:2].T - expected).max()),
        "ratio": pipeline_secs / twolinks_secs,
    }))


if __name__ == "__main__":
    main()
