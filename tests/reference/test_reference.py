"""The committed fixtures still follow from the seed's derivation, and the `twolinks` CLI
reproduces scipy's solve_ivp trajectories. Run by scripts/test.sh (after `cargo build -p twolinks-cli`)."""

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from seed_model import PARAM_NAMES, SEED_PARAMS, evaluate

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = Path(__file__).parent / "fixtures"
TWOLINKS = ROOT / "target" / "debug" / "twolinks"


def load(name):
    return json.loads((FIXTURES / f"{name}.json").read_text())


def test_equation_fixtures_follow_from_kanes_method():
    for case in load("equations")["cases"]:
        mass, forcing, energy, ends = evaluate(case["params"], case["state"])
        np.testing.assert_allclose(mass, case["mass_matrix_full"], rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(forcing, case["forcing_full"], rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(ends, case["ends"], rtol=1e-13, atol=1e-15)
        assert energy == pytest.approx(case["energy"], rel=1e-12, abs=1e-15)


def run_cli(*args):
    if not TWOLINKS.exists():
        pytest.fail(f"{TWOLINKS} is missing: cargo build -p twolinks-cli")
    result = subprocess.run([str(TWOLINKS), "simulate", "--format", "json", *args], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def angles(document):
    return np.array([[s["theta_a"], s["theta_b"]] for s in document["samples"]])


def test_cli_default_run_is_the_seed_scenario_and_matches_scipy():
    seed = next(r for r in load("trajectories")["runs"] if r["name"] == "seed")
    document = run_cli()
    assert document["params"] == SEED_PARAMS
    assert [s["t"] for s in document["samples"]] == pytest.approx(seed["t"], abs=1e-15)
    assert np.abs(angles(document) - np.array(seed["y"])[:, :2]).max() < 1e-8
    energies = [s["energy"] for s in document["samples"]]
    np.testing.assert_allclose(energies, seed["energy"], rtol=1e-9)


@pytest.mark.parametrize("name", ["random-0", "random-1", "seed-sideways-gravity"])
def test_cli_with_params_file_and_state_matches_scipy(tmp_path, name):
    run = next(r for r in load("trajectories")["runs"] if r["name"] == name)
    params_file = tmp_path / "params.json"
    params_file.write_text(json.dumps({k: run["params"][k] for k in PARAM_NAMES}))
    document = run_cli(
        "--params", str(params_file),
        "--state", ",".join(repr(v) for v in run["state"]),
        "--duration", repr(run["duration"]),
        "--samples", str(len(run["t"])),
    )
    # These runs are chaotic: 1e-12 local tolerances grow to ~1e-7 rad over 3 s.
    assert np.abs(angles(document) - np.array(run["y"])[:, :2]).max() < 3e-7
