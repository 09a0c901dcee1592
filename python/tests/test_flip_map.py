"""`twolinks.flip_map` gives `twolinks map`'s numbers, releases the GIL, and stops on Ctrl-C."""

import json
import math
import subprocess
import sys
import types

import numpy as np
import pytest

import twolinks
from conftest import assert_gil_released, interrupted_soon


def cli_map(cli, tmp_path, *flags):
    out = tmp_path / "map.csv"
    subprocess.run([str(cli), "map", "--format", "csv", "--out", str(out), *flags], check=True, capture_output=True)
    lines = out.read_text().splitlines()
    assert lines[0] == "i,j,theta_a0,theta_b0,flip_time"
    rows = [line.split(",") for line in lines[1:]]
    return [(int(i), int(j), float(a), float(b), float(t) if t else None) for i, j, a, b, t in rows]


def assert_same_as_cli(result, cells, size):
    assert len(cells) == size * size
    flips = result.flip_time_secs
    assert flips.shape == (size, size)
    for i, j, theta_a0, theta_b0, flip in cells:
        assert result.theta_a_rad[i] == theta_a0 and result.theta_b_rad[j] == theta_b0
        if flip is None:
            assert not math.isfinite(flips[j, i]), (i, j, flips[j, i])
        else:
            assert flips[j, i] == flip, (i, j)


def test_equals_the_cli_csv_for_the_seed(twolinks_cli, tmp_path):
    size, duration = 24, 4.0
    cells = cli_map(twolinks_cli, tmp_path, "--size", str(size), "--duration", str(duration))
    result = twolinks.flip_map(size=size, duration_secs=duration, progress=False)
    assert_same_as_cli(result, cells, size)
    flips = result.flip_time_secs
    # Every kind of pixel is there: flipped, not yet (NaN) and never (+inf).
    assert result.flipped.any() and np.isnan(flips).any() and result.never.any()
    np.testing.assert_allclose(result.theta_a_deg, np.degrees(result.theta_a_rad))
    assert result.down_deg == -90.0


def test_equals_the_cli_csv_with_params_and_gravity(twolinks_cli, tmp_path):
    values = {"l_a": 0.3, "l_b": 0.2, "m_a": 0.2, "m_b": 0.05, "I_a": 1e-4, "I_b": 2e-5,
              "x_a": 0.12, "x_b": 0.1, "x_p": 0.25, "g_x": 0.0, "g_y": -9.8}
    (tmp_path / "params.json").write_text(json.dumps(values))
    size, duration = 16, 3.0
    cells = cli_map(twolinks_cli, tmp_path, "--size", str(size), "--duration", str(duration),
                    "--params", str(tmp_path / "params.json"), "--gravity", "4,-7")
    params = twolinks.Params(**{k: v for k, v in values.items() if not k.startswith("g_")})
    result = twolinks.flip_map(params, size=size, duration_secs=duration, gravity=(4.0, -7.0), progress=False)
    assert_same_as_cli(result, cells, size)
    assert result.down_deg == pytest.approx(math.degrees(math.atan2(-7, 4)))


def test_a_window_is_measured_from_down_and_the_full_window_is_the_default():
    full = twolinks.flip_map(size=8, duration_secs=1.0, progress=False)
    same = twolinks.flip_map(size=8, duration_secs=1.0, window_deg=((-180, 180), (-180, 180)), progress=False)
    np.testing.assert_array_equal(full.flip_time_secs, same.flip_time_secs)
    zoom = twolinks.flip_map(size=4, duration_secs=1.0, window_deg=((0, 40), (-20, 20)), progress=False)
    np.testing.assert_allclose(zoom.theta_a_deg, -90 + np.array([5, 15, 25, 35]))
    np.testing.assert_allclose(zoom.theta_b_deg, -90 + np.array([-15, -5, 5, 15]))


def test_progress_is_reported_in_rows():
    counts = []
    twolinks.flip_map(size=40, duration_secs=0.5, progress=counts.append)
    assert sum(counts) == 40 and len(counts) >= 1


def test_progress_goes_to_tqdm_where_it_is_installed(monkeypatch):
    updates = []

    class Bar:
        def __init__(self, total, **options):
            updates.append(("total", total))

        def update(self, rows):
            updates.append(rows)

        def close(self):
            updates.append("closed")

    auto = types.ModuleType("tqdm.auto")
    auto.tqdm = Bar
    monkeypatch.setitem(sys.modules, "tqdm", types.ModuleType("tqdm"))
    monkeypatch.setitem(sys.modules, "tqdm.auto", auto)
    twolinks.flip_map(size=20, duration_secs=0.2)
    assert updates[0] == ("total", 20) and updates[-1] == "closed"
    assert sum(updates[1:-1]) == 20


def test_without_tqdm_a_map_is_silent(monkeypatch, capfd):
    monkeypatch.setitem(sys.modules, "tqdm", None)  # `import tqdm` raises ImportError
    monkeypatch.setitem(sys.modules, "tqdm.auto", None)
    twolinks.flip_map(size=8, duration_secs=0.2)
    assert capfd.readouterr() == ("", "")


def test_another_python_thread_runs_while_a_map_computes():
    assert_gil_released(lambda: twolinks.flip_map(size=192, duration_secs=10.0, progress=False))


def test_keyboard_interrupt_stops_a_long_map():
    with interrupted_soon():
        # About a minute of work on two cores; the interrupt lands between bands of rows.
        twolinks.flip_map(size=1024, duration_secs=10.0, progress=False)


def test_bad_input_names_the_field():
    for call, field in [
        (lambda: twolinks.flip_map(size=0), "size"),
        (lambda: twolinks.flip_map(size=5000), "size"),
        (lambda: twolinks.flip_map(size=4, duration_secs=0), "duration_secs"),
        (lambda: twolinks.flip_map(size=4, window_deg=((10, 0), (0, 10))), "window_deg"),
        (lambda: twolinks.flip_map(size=4, window_deg=((0, 10), (0, np.nan))), "window_deg"),
        (lambda: twolinks.flip_map(size=4, window_deg=(1, 2, 3)), "window_deg"),
        (lambda: twolinks.flip_map(size=4, gravity=(np.inf, 0)), "g_x"),
    ]:
        with pytest.raises(twolinks.ParameterError) as caught:
            call()
        assert caught.value.field == field, (field, str(caught.value))
