"""`twolinks.Widget`'s Python side: what it accepts and refuses, what a view's messages do to it,
and that the package works without the widget's extra. tests/jupyter runs it in JupyterLab."""

import asyncio
import math
import subprocess
import sys

import numpy as np
import pytest

import twolinks
import twolinks.widget

PNG = b"\x89PNG\r\n\x1a\n" + b"\0" * 64


def test_starts_from_the_seed():
    widget = twolinks.Widget()
    assert widget.params == {"l_a": 0.2, "l_b": 0.15, "m_a": 0.1, "m_b": 0.1, "I_a": 5e-6,
                             "I_b": 5e-6, "x_a": 0.1, "x_b": 0.075, "x_p": 0.2}
    assert widget.gravity == (0.0, -9.8)
    assert widget.running and widget.time_rate == 1.0 and widget.mode == "live"
    # Nothing reported yet: no view.
    assert widget.state is None and widget.backend == ""


def test_a_params_dict_changes_the_keys_it_names():
    widget = twolinks.Widget(params={"l_b": 0.25})
    widget.params = {"m_a": 0.3}
    assert widget.params["l_b"] == 0.25 and widget.params["m_a"] == 0.3 and widget.params["l_a"] == 0.2


@pytest.mark.parametrize(
    "bad, error, words",
    [
        ({"l_a": -0.1}, ValueError, "l_a must be > 0"),
        ({"m_b": "heavy"}, TypeError, "'m_b'"),
        ({"x_p": 0.0}, ValueError, "x_p must be > 0"),
        ({"g_x": 1.0}, ValueError, "Widget.gravity"),
        ({"length": 1.0}, ValueError, "'length'"),
    ],
)
def test_a_refused_constant_names_its_field_and_keeps_the_last_good_ones(bad, error, words):
    widget = twolinks.Widget(params={"l_a": 0.3})
    with pytest.raises(error, match=words):
        widget.params = bad
    assert widget.params["l_a"] == 0.3 and widget.params["m_b"] == 0.1


def test_a_refused_constant_carries_the_cores_field():
    widget = twolinks.Widget()
    with pytest.raises(twolinks.ParameterError) as refused:
        widget.params = {"I_b": -1.0}
    assert refused.value.field == "I_b"


def test_gravity_is_two_finite_numbers():
    widget = twolinks.Widget()
    widget.gravity = [9.8, 0]
    assert widget.gravity == (9.8, 0.0)
    for bad, error in [("down", TypeError), ((1.0,), TypeError), ((math.inf, 0.0), ValueError), ((True, 0.0), TypeError)]:
        with pytest.raises(error, match="gravity"):
            widget.gravity = bad
    assert widget.gravity == (9.8, 0.0)


def test_time_rate_keeps_the_pages_range():
    widget = twolinks.Widget(time_rate=0.5)
    assert widget.time_rate == 0.5
    with pytest.raises(ValueError, match="time_rate must be from 0.1 to 2"):
        widget.time_rate = 3
    with pytest.raises(TypeError, match="time_rate"):
        widget.time_rate = "fast"
    assert widget.time_rate == 0.5


@pytest.mark.parametrize("mode", ["butterfly", "map", "live"])
def test_the_pages_modes_are_taken(mode):
    widget = twolinks.Widget(mode=mode)
    assert widget.mode == mode


def test_another_mode_is_refused_by_name():
    widget = twolinks.Widget(mode="map")
    with pytest.raises(twolinks.ParameterError, match="mode must be one of 'live', 'butterfly', 'map'") as refused:
        widget.mode = "icon"
    assert refused.value.field == "mode" and widget.mode == "map"


def test_mode_settings_start_at_the_pages_defaults():
    from twolinks.widget import MODE_SETTINGS

    widget = twolinks.Widget()
    assert list(widget.mode_settings) == list(MODE_SETTINGS)
    assert widget.mode_settings == {
        "butterfly.copies": 100,
        "butterfly.epsilon": 1e-6,
        "map.size": None,
        "map.gravity": "follow",
        "map.quantity": "flip",
        "map.window": None,
    }


def test_a_mode_settings_dict_changes_the_keys_it_names():
    widget = twolinks.Widget(mode_settings={"map.size": 64})
    widget.mode_settings = {"butterfly.copies": 500, "map.window": (0.5, -0.25, 1)}
    assert widget.mode_settings["map.size"] == 64 and widget.mode_settings["butterfly.copies"] == 500
    # The window as the page's link writes it.
    assert widget.mode_settings["map.window"] == "0.5,-0.25,1"
    widget.mode_settings = {"map.size": None, "map.window": None}
    assert widget.mode_settings["map.size"] is None and widget.mode_settings["map.window"] is None


@pytest.mark.parametrize(
    "key, bad, words",
    [
        ("butterfly.copies", 0, "from 1 to 100000"),
        ("butterfly.copies", 100001, "from 1 to 100000"),
        ("butterfly.copies", 2.5, "whole number"),
        ("butterfly.copies", True, "whole number"),
        ("butterfly.epsilon", 0.0, "> 0 and at most 0.1 rad"),
        ("butterfly.epsilon", 0.2, "> 0 and at most 0.1 rad"),
        ("butterfly.epsilon", math.nan, "finite"),
        ("butterfly.epsilon", "tiny", "finite"),
        ("map.size", 8, "from 16 to 2048"),
        ("map.size", 4096, "from 16 to 2048"),
        ("map.size", "256", "whole number"),
        ("map.gravity", "tilt", "'follow', 'hold'"),
        ("map.quantity", "energy", "'flip', 'lyapunov'"),
        ("map.window", "0,0,0", "width must be > 0"),
        ("map.window", (0, 0, 7), "width must be > 0"),
        ("map.window", (7, 0, 1), "centreA must be within"),
        ("map.window", "0,0", "centreA, centreB, width"),
        ("map.window", "a,b,c", "centreA, centreB, width"),
        ("map.nothing", 1, "has no key 'map.nothing'"),
    ],
)
def test_a_refused_mode_setting_names_its_key_and_changes_nothing(key, bad, words):
    widget = twolinks.Widget(mode_settings={"map.size": 64, "butterfly.copies": 300})
    before = dict(widget.mode_settings)
    with pytest.raises(twolinks.ParameterError, match=words) as refused:
        widget.mode_settings = {"map.quantity": "lyapunov", key: bad}
    assert refused.value.field == key and key in str(refused.value)
    assert widget.mode_settings == before


def test_the_settings_table_bounds_are_taken():
    from twolinks.widget import MODE_SETTINGS

    widget = twolinks.Widget()
    for key, row in MODE_SETTINGS.items():
        rule = row["rule"]
        if rule["kind"] == "whole":
            for value in (rule["min"], rule["max"]):
                widget.mode_settings = {key: value}
                assert widget.mode_settings[key] == value
        elif rule["kind"] == "number":
            widget.mode_settings = {key: rule["max"]}
            assert widget.mode_settings[key] == rule["max"]
        elif rule["kind"] == "choice":
            for choice in rule["choices"]:
                widget.mode_settings = {key: choice}
                assert widget.mode_settings[key] == choice


def _report(widget, **traits):
    """What a view sends of the traits it set (web/src/widget/view.ts's `tell`)."""
    widget._handle_custom_msg({"kind": "report", "traits": traits}, [])


def test_what_a_view_reports_reaches_python():
    widget = twolinks.Widget()
    # A drag's gravity and the state, as the view reports them.
    _report(widget, gravity=[-9.8, 0.0], state=[0.1, 0.2, 0.3, 0.4, 5.0], backend="webgl2")
    assert widget.gravity == (-9.8, 0.0)
    assert widget.state == [0.1, 0.2, 0.3, 0.4, 5.0] and widget.backend == "webgl2"


def test_a_views_mode_and_settings_reach_python():
    widget = twolinks.Widget(mode="map")
    settings = {**widget.mode_settings, "map.window": "0.5,0.5,1"}
    # A click on a map pixel opened its start live; a zoom came back as the window.
    _report(widget, mode="live", mode_settings=settings, notice="the CPU computes the map",
            mode_state={"mode": "live", "readout": ""})
    assert widget.mode == "live" and widget.mode_settings["map.window"] == "0.5,0.5,1"
    assert widget.notice == "the CPU computes the map" and widget.mode_state["mode"] == "live"


def test_what_a_view_reports_is_not_sent_back_to_it(monkeypatch):
    widget = twolinks.Widget()
    sent = []
    monkeypatch.setattr(widget, "send_state", lambda key=None: sent.append(key))
    _report(widget, gravity=[0.0, -3.71], mode="map", state=[0.1, 0.2, 0.0, 0.0, 1.0])
    assert widget.gravity == (0.0, -3.71) and widget.mode == "map"
    assert sent == []
    # Set from Python, it goes to the views.
    widget.mode = "butterfly"
    assert sent != []


def test_a_refused_report_names_the_trait_and_keeps_the_rest():
    widget = twolinks.Widget()
    # Raised in the message's handler (the kernel logs it, as a refused widget sync).
    with pytest.raises(twolinks.ParameterError, match="mode must be one of") as refused:
        widget._take_report({"mode": "icon", "gravity": [1.0, -9.8]})
    assert refused.value.field == "mode"
    assert widget.mode == "live" and widget.gravity == (1.0, -9.8)


def test_snapshot_needs_a_displayed_widget():
    with pytest.raises(RuntimeError, match="needs a displayed widget"):
        asyncio.run(twolinks.Widget().snapshot())


def reported(widget):
    _report(widget, state=[0.1, 0.2, 0.0, 0.0, 1.0])
    return widget


def test_snapshot_gives_the_png_a_view_sends_back():
    widget = reported(twolinks.Widget())

    async def view_answers():
        task = asyncio.ensure_future(widget.snapshot(timeout_secs=5))
        await asyncio.sleep(0.05)
        # The view's answer to request 1, as the comm delivers it.
        widget._handle_custom_msg({"kind": "snapshot", "id": 1, "error": None}, [memoryview(PNG)])
        return await task

    assert asyncio.run(view_answers()) == PNG


def test_snapshot_says_why_a_view_could_not_make_one():
    widget = reported(twolinks.Widget())

    async def view_refuses():
        task = asyncio.ensure_future(widget.snapshot(timeout_secs=5))
        await asyncio.sleep(0.05)
        widget._handle_custom_msg({"kind": "snapshot", "id": 1, "error": "the browser gave no PNG"}, [])
        return await task

    with pytest.raises(RuntimeError, match="the browser gave no PNG"):
        asyncio.run(view_refuses())


def test_snapshot_times_out_in_words_when_no_view_answers():
    widget = reported(twolinks.Widget())
    with pytest.raises(TimeoutError, match="no snapshot came back within 0.2 s"):
        asyncio.run(widget.snapshot(timeout_secs=0.2))


def map_answer(size, lyapunov=False):
    """A view's answer to map_values request 1: a size² map, "never" (−1) at (0, 0), none yet at (1, 0)."""
    flips = np.arange(size * size, dtype="<f4") / 10
    flips[0], flips[1] = -1, np.nan
    header = {"size": size, "t_secs": 2.5, "quantity": "lyapunov" if lyapunov else "flip", "down_rad": -math.pi / 2,
              "theta_a0_rad": list(np.linspace(-3, 0, size)), "theta_b0_rad": list(np.linspace(-2, 1, size)),
              "lyapunov": lyapunov}
    buffers = [memoryview(flips.tobytes())] + ([memoryview(np.full(size * size, 0.5, "<f4").tobytes())] if lyapunov else [])
    return {"kind": "map_values", "id": 1, "error": None, "map": header}, buffers


def answered(widget, content, buffers):
    async def view_answers():
        task = asyncio.ensure_future(widget.map_values(timeout_secs=5))
        await asyncio.sleep(0.05)
        widget._handle_custom_msg(content, buffers)
        return await task

    return asyncio.run(view_answers())


def test_map_values_are_flip_maps_conventions():
    widget = reported(twolinks.Widget(mode="map"))
    result = answered(widget, *map_answer(4))
    assert isinstance(result, twolinks.FlipMap) and result.flip_time_secs.shape == (4, 4)
    assert np.isposinf(result.flip_time_secs[0, 0]) and np.isnan(result.flip_time_secs[0, 1])
    # Row j, column i: the value the page keeps at j·size + i.
    assert result.flip_time_secs[2, 3] == pytest.approx(np.float32(11 / 10))
    assert result.never[0, 0] and not result.flipped[0, 1] and result.flipped[2, 3]
    assert result.theta_a_deg == pytest.approx(np.degrees(np.linspace(-3, 0, 4)))
    assert result.down_deg == pytest.approx(-90) and result.duration_secs == 2.5


def test_a_lyapunov_maps_values_carry_lambda():
    widget = reported(twolinks.Widget(mode="map"))
    result = answered(widget, *map_answer(3, lyapunov=True))
    assert isinstance(result, twolinks.widget.LyapunovMap) and result.lyapunov_per_s.shape == (3, 3)
    assert np.all(result.lyapunov_per_s == 0.5) and np.isposinf(result.flip_time_secs[0, 0])


def test_map_values_say_why_a_view_has_none():
    widget = reported(twolinks.Widget())
    with pytest.raises(RuntimeError, match="not the map"):
        answered(widget, {"kind": "map_values", "id": 1, "error": "the widget shows live, not the map"}, [])
    with pytest.raises(RuntimeError, match="needs a displayed widget"):
        asyncio.run(twolinks.Widget().map_values())
    with pytest.raises(TimeoutError, match="no map values came back within 0.2 s"):
        asyncio.run(widget.map_values(timeout_secs=0.2))


def test_the_package_works_without_anywidget():
    # anywidget unimportable, as in an install without the widget extra.
    script = (
        "import sys; sys.modules['anywidget'] = None\n"
        "import twolinks\n"
        "assert twolinks.Params().l_a == 0.2\n"
        "try:\n"
        "    twolinks.Widget\n"
        "except ImportError as error:\n"
        "    print(error)\n"
    )
    done = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True, text=True)
    assert "pip install 'twolinks[widget]'" in done.stdout
