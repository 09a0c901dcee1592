"""The seed's scenario in one Python process: `twolinks.simulate` (DOP853 at rtol = atol =
1e-10, the fixture's 101 sample times) against the seed notebook's own pipeline (lambdified
sympy M and F, numpy.linalg.solve, solve_ivp RK45 at rtol = 1e-9, as
tests/reference/seed_pipeline.py times it), each the least time per call over repeats of
timeit; then a batch of 10⁴ starts through one `twolinks.simulate` call, its wall time and the
cores it kept busy, (user + system) / wall of this process. Prints one row per figure, then
one JSON line with them all.

    .venv-python/bin/python python/bench_seed.py [--repeats N] [--batch N]
"""

import argparse
import json
import os
import sys
import time
import timeit
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

import twolinks

REFERENCE = Path(__file__).resolve().parents[1] / "tests" / "reference"
sys.path.insert(0, str(REFERENCE))
from seed_model import SEED_DURATION, SEED_PARAMS, SEED_STATE, ode_function  # noqa: E402


def least_secs_per_call(work, repeats, calls):
    """The least of `repeats` timeit runs of `calls` calls each, per call, s."""
    return min(timeit.Timer(work).repeat(repeat=repeats, number=calls)) / calls


def cpu_secs():
    """User + system CPU time of this process so far (every thread), s."""
    times = os.times()
    return times.user + times.system


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeats", type=int, default=15, help="timeit repeats of each (default 15)")
    parser.add_argument("--batch", type=int, default=10_000, help="starts in the batch (default 10000)")
    args = parser.parse_args()
    seed = next(r for r in json.loads((REFERENCE / "fixtures" / "trajectories.json").read_text())["runs"] if r["name"] == "seed")
    expected = np.array(seed["y"])[:, :2]
    times = np.array(seed["t"])
    ode = ode_function(SEED_PARAMS)
    pipeline = lambda: solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9)  # noqa: E731
    params = twolinks.Params()
    theta0, omega0 = np.array(SEED_STATE[:2]), np.array(SEED_STATE[2:])
    run = lambda: twolinks.simulate(params, theta0, omega0, t_eval=times, rtol=1e-10, atol=1e-10)  # noqa: E731
    pipeline()
    run()
    load_before = os.getloadavg()
    # Interleaved, so a change of load touches both: the seed's a call a run, ours 200.
    pipeline_secs, twolinks_secs = [], []
    for _ in range(max(args.repeats, 1)):
        pipeline_secs.append(least_secs_per_call(pipeline, 1, 1))
        twolinks_secs.append(least_secs_per_call(run, 1, 200))
    pipeline_secs, twolinks_secs = min(pipeline_secs), min(twolinks_secs)
    dense = solve_ivp(ode, [0, SEED_DURATION], SEED_STATE, rtol=1e-9, t_eval=times)
    pipeline_error = float(np.abs(dense.y[:2].T - expected).max())
    twolinks_error = float(np.abs(run().y[:2].T - expected).max())
    ratio = pipeline_secs / twolinks_secs
    verdict = "✔" if ratio >= 1000 and twolinks_error < pipeline_error else "✘"
    print(f"seed pipeline (sympy lambdify + solve_ivp RK45 rtol=1e-9)  {pipeline_secs * 1e3:8.2f} ms a call (least of {args.repeats})   angle error {pipeline_error:.1e} rad")
    print(f"twolinks.simulate (dop853 rtol=atol=1e-10, 101 samples)  {twolinks_secs * 1e6:8.1f} µs a call (least of {args.repeats} × 200)   angle error {twolinks_error:.1e} rad")
    print(f"  ratio per simulated second {ratio:7.0f}x, more accurate: {twolinks_error < pipeline_error} (target ≥ 1000x and more accurate {verdict})")

    # The batch: starts around the seed's, every one integrated over the seed's 1.75 s.
    rng = np.random.default_rng(1)
    starts = np.array(SEED_STATE[:2]) + rng.uniform(-0.5, 0.5, size=(args.batch, 2))
    twolinks.simulate(params, starts[:16], t_eval=times)
    cpu_before, wall_before = cpu_secs(), time.perf_counter()
    batch = twolinks.simulate(params, starts, t_eval=times, rtol=1e-10, atol=1e-10)
    wall_secs = time.perf_counter() - wall_before
    busy = (cpu_secs() - cpu_before) / wall_secs
    cores = len(os.sched_getaffinity(0))
    print(f"twolinks.simulate, a batch of {args.batch} starts ({batch.y.shape}), one call  {wall_secs:7.3f} s wall   {args.batch / wall_secs:8.0f} starts/s   {busy:4.2f} of {cores} cores busy ((user + sys) / wall)")
    print(json.dumps({
        "seed_pipeline_secs": pipeline_secs,
        "seed_pipeline_angle_error_rad": pipeline_error,
        "twolinks_simulate_secs": twolinks_secs,
        "twolinks_angle_error_rad": twolinks_error,
        "ratio": ratio,
        "batch_starts": args.batch,
        "batch_wall_secs": wall_secs,
        "batch_cores_busy": busy,
        "cores": cores,
        "load_average_before": load_before,
        "load_average_after": os.getloadavg(),
    }))


if __name__ == "__main__":
    main()
