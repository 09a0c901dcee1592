"""The pendulum in a notebook cell: the page's own wasm, renderer and modes, through anywidget.

Needs the ``widget`` extra (``pip install 'twolinks[widget]'``: anywidget).
The front end is ``static/widget.js``, built from the page's sources (``web/src/widget/``) by
``scripts/build-widget.sh`` and shipped in the wheel. ``mode_settings.json`` is the page's
settings table for the butterfly and the map as Python checks it (``tests/unit`` holds it to the
page's entries).
"""

from __future__ import annotations

import asyncio
import itertools
import json
import math
import pathlib
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple, Union

import anywidget
import numpy as np
import traitlets

from . import FlipMap
from ._core import Params
from ._errors import ParameterError

__all__ = ["Widget", "WIDGET_MODES", "LINK_SYMBOLS", "MODE_SETTINGS", "LyapunovMap"]

_ESM = pathlib.Path(__file__).parent / "static" / "widget.js"
#: The butterfly's and the map's settings by their link keys: each one's default, rule and meaning.
MODE_SETTINGS: Dict[str, Dict[str, Any]] = json.loads(
    (pathlib.Path(__file__).parent / "mode_settings.json").read_text(encoding="utf-8")
)

#: The link constants ``params`` holds, the seed's symbols (gravity is ``gravity``).
LINK_SYMBOLS: Tuple[str, ...] = ("l_a", "l_b", "m_a", "m_b", "I_a", "I_b", "x_a", "x_b", "x_p")
#: What the canvas may show: the live pendulum, the page's butterfly and its chaos map.
WIDGET_MODES: Tuple[str, ...] = ("live", "butterfly", "map")
#: The page's time-rate range, simulated seconds per wall-clock second.
_TIME_RATE_RANGE = (0.1, 2.0)
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: The traits a view sets and reports to Python in a message of its own (kind "report").
_VIEW_TRAITS: Tuple[str, ...] = ("state", "mode_state", "notice", "backend", "gravity", "mode", "mode_settings")


def _seed_links() -> Dict[str, float]:
    seed = Params().to_dict()
    return {symbol: float(seed[symbol]) for symbol in LINK_SYMBOLS}


def _finite_pair(field: str, value: Any) -> Tuple[float, float]:
    """``value`` as two finite floats, else a TypeError or ParameterError naming ``field``."""
    try:
        x, y = value
    except (TypeError, ValueError):
        raise TypeError(f"{field} must be a pair (g_x, g_y) of numbers, m/s² (got {value!r})") from None
    pair = []
    for number in (x, y):
        if isinstance(number, (bool, str, bytes)) or not hasattr(number, "__float__"):
            raise TypeError(f"{field} must be a pair of numbers, m/s² (got {value!r})")
        pair.append(float(number))
    if not all(math.isfinite(number) for number in pair):
        raise ParameterError(field, f"{field} must be finite, m/s² (got {value!r})")
    return pair[0], pair[1]


def _is_number(value: Any) -> bool:
    return not isinstance(value, (bool, str, bytes)) and isinstance(value, (int, float, np.integer, np.floating))


def _mode_setting(key: str, value: Any) -> Union[int, float, str, None]:
    """``value`` for the link key ``key`` as the page's settings table takes it, else an error naming the key."""
    row = MODE_SETTINGS.get(key)
    if row is None:
        raise ParameterError(key, f"mode_settings has no key {key!r}: the keys are {', '.join(MODE_SETTINGS)}")
    if value is None:
        return row["default"]
    rule = row["rule"]
    kind = rule["kind"]
    shown = f"(got {value!r})"
    if kind == "whole":
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not rule["min"] <= int(value) <= rule["max"]:
            raise ParameterError(key, f"{key} must be a whole number from {rule['min']} to {rule['max']} {shown}")
        return int(value)
    if kind == "number":
        if not _is_number(value) or not math.isfinite(float(value)):
            raise ParameterError(key, f"{key} must be a finite number, {rule['unit']} {shown}")
        if not rule["above"] < float(value) <= rule["max"]:
            raise ParameterError(key, f"{key} must be > {rule['above']} and at most {rule['max']} {rule['unit']} {shown}")
        return float(value)
    if kind == "choice":
        if value not in rule["choices"]:
            raise ParameterError(key, f"{key} must be one of {', '.join(map(repr, rule['choices']))} {shown}")
        return str(value)
    if kind == "window":
        return _map_window(key, value, rule)
    raise ParameterError(key, f"{key}: this twolinks does not know the rule {kind!r} (reinstall the package)")


def _map_window(key: str, value: Any, rule: Dict[str, float]) -> str:
    """A map window as the link writes it, ``"centreA,centreB,width"`` (rad), from that string or three numbers."""
    parts = value.split(",") if isinstance(value, str) else value
    try:
        centre_a, centre_b, width = (float(part) if not isinstance(part, bool) else math.nan for part in parts)
    except (TypeError, ValueError):
        raise ParameterError(key, f"{key} must be (centreA, centreB, width) in rad, from down (got {value!r})") from None
    if not all(math.isfinite(number) for number in (centre_a, centre_b, width)):
        raise ParameterError(key, f"{key} must be three finite numbers, rad (got {value!r})")
    for name, centre in (("centreA", centre_a), ("centreB", centre_b)):
        if abs(centre) > rule["centre_max_rad"]:
            raise ParameterError(key, f"{key}'s {name} must be within ±{rule['centre_max_rad']} rad (got {centre})")
    if not 0 < width <= rule["width_max_rad"]:
        raise ParameterError(key, f"{key}'s width must be > 0 and at most 2π rad (got {width})")
    return ",".join(_link_number(number) for number in (centre_a, centre_b, width))


def _link_number(number: float) -> str:
    """``number`` as the page writes it in a link (JavaScript's ``String``: ``1``, not ``1.0``)."""
    return repr(int(number)) if number.is_integer() else repr(number)


def _default_mode_settings() -> Dict[str, Any]:
    return {key: row["default"] for key, row in MODE_SETTINGS.items()}


@dataclass(frozen=True, eq=False)
class LyapunovMap(FlipMap):
    """A map of λ_T, the finite-time Lyapunov exponent of each start at rest, as the widget showed it.

    Its axes and ``flip_time_secs`` are :class:`twolinks.FlipMap`'s; ``duration_secs`` is the
    map's time T when it was read.

    Attributes
    ----------
    lyapunov_per_s : numpy.ndarray
        Shape ``(size, size)``, indexed ``[j, i]`` as ``flip_time_secs``: λ_T, 1/s (NaN before
        a pixel's first step). The driven pendulum's where gravity moved during the run.
    """

    lyapunov_per_s: np.ndarray


class Widget(anywidget.AnyWidget):
    """The double pendulum in a notebook cell, live or in the page's other modes, synced both ways.

    The canvas is the page's: its wasm core steps the seed's model, its renderer (WebGPU, or
    WebGL2 where the browser gives no WebGPU adapter) draws the links, the rainbow trace of the
    outer link's end and the gravity arrow. A drag on the background steers gravity (toward the
    pointer, at the same ``|g|``); a press on a link grabs it, and letting go while moving flings
    it. The last line of a cell, ``w``, shows it; each view runs its own pendulum.

    ``mode = "butterfly"`` shows the page's butterfly: copies of the pendulum started within ε
    of it, fanning out (a worker steps up to 10 000 on the CPU, more on the GPU).
    ``mode = "map"`` shows its chaos map: one pendulum per pixel, started at rest over the grid
    of start angles, coloured by the time of its first flip (or by λ_T). ``mode_settings`` holds both modes' settings, by the page's link
    keys, and ``await w.map_values()`` reads the map back as numbers.

    Parameters
    ----------
    params : dict, optional
        Link constants by the seed's symbols (see :attr:`params`); missing keys take the seed's.
    gravity : (float, float)
        ``(g_x, g_y)``, m/s², y up. Default the seed's ``(0, -9.8)``.
    running : bool
        Whether time runs (default True).
    time_rate : float
        Simulated seconds per wall-clock second, 0.1 to 2 (default 1).
    mode : str
        What the canvas shows: ``"live"`` (default), ``"butterfly"`` or ``"map"``.
    mode_settings : dict, optional
        The butterfly's and the map's settings to change (see :attr:`mode_settings`).

    Attributes
    ----------
    params : dict
        The nine link constants ``l_a l_b m_a m_b I_a I_b x_a x_b x_p`` (m, kg, kg·m²).
        Assigning a dict replaces the keys it names; the whole is validated by
        :class:`twolinks.Params` first: a refused value raises (``ParameterError``, a
        ``ValueError``, or ``TypeError``, naming the field) and the widget keeps its last good
        constants. Python → page.
    gravity : (float, float)
        ``(g_x, g_y)``, m/s², both ways: set it from Python, or drag on the canvas and Python
        sees the new vector (at most 20 times a second while dragging).
    running : bool
        Play (True) or pause (False), Python → page. A grab while paused poses the pendulum.
    time_rate : float
        Simulated seconds per wall-clock second, Python → page.
    mode : str
        ``"live"``, ``"butterfly"`` or ``"map"``, both ways (a mode that stops working goes
        back to ``"live"``). Another name raises
        ``ParameterError``. A switch shows in the next frame of each view.
    mode_settings : dict
        Every setting of the butterfly and the map by the page's link keys, with the value a
        link writes: ``butterfly.copies`` (1 to 100 000), ``butterfly.epsilon`` (rad, > 0, at
        most 0.1), ``map.size`` (cells a side, 16 to 2048; None: the largest the device keeps
        up), ``map.gravity`` (``"follow"`` the widget's gravity or ``"hold"`` it),
        ``map.quantity`` (``"flip"`` or ``"lyapunov"``) and ``map.window`` (``"centreA,centreB,
        width"`` in rad from down, or three numbers; None: every start). :data:`MODE_SETTINGS`
        lists them with their defaults. Assigning a dict changes the keys it names (None: the
        default); a bad value raises ``ParameterError`` naming the key and nothing changes.
        The view reads each value through the page's own settings entries; a change to a
        widget already shown starts the mode shown over with it, as the page's link does.
        The view sends back what it uses (the page may lower
        the copies on a slow device, and a zoom or pan of the map moves ``map.window``).
    mode_state : dict
        What the mode shown reports, page → Python about 10 times a second: ``mode``,
        ``readout`` (its read-out line), for the butterfly ``count``, ``engine`` (``"gpu"``,
        ``"cpu-simd"``, ``"cpu"``) and ``spread_rad`` (the copies' largest angle distance from
        the pendulum's twin), for the map ``size``, ``level``, ``t_secs``,
        ``flipped_fraction``, ``engine``, ``quantity`` and ``square_css`` (``left``, ``top``,
        ``side``: where its pixels lie on the canvas, CSS px; the legend is right of them).
    notice : str
        The view's last notice (a setting refused, a map the GPU left to the CPU); page → Python.
    state : (float, float, float, float, float) or None
        ``(θa, θb, ωa, ωb, t)`` (rad from +x counter-clockwise, rad/s, s), page → Python about
        10 times a second while a view runs; None until a view has reported. A cell reads the
        value the kernel last received: it is fresh in a later cell, not inside a long one.
    backend : str
        ``"webgpu"`` or ``"webgl2"``, the renderer's backend in the view that reported last;
        empty until then.

    Examples
    --------
    >>> import twolinks
    >>> w = twolinks.Widget(gravity=(0.0, -3.71))  # Mars
    >>> w.params = {"l_b": 0.2}
    >>> w.params["l_b"]
    0.2
    """

    _esm = _ESM

    params = traitlets.Dict().tag(sync=True)
    gravity = traitlets.Any((0.0, -9.8)).tag(sync=True)
    running = traitlets.Bool(True).tag(sync=True)
    time_rate = traitlets.Any(1.0).tag(sync=True)
    mode = traitlets.Unicode("live").tag(sync=True)
    mode_settings = traitlets.Dict().tag(sync=True)
    state = traitlets.Any(None, allow_none=True, read_only=True).tag(sync=True)
    mode_state = traitlets.Dict(read_only=True).tag(sync=True)
    notice = traitlets.Unicode("", read_only=True).tag(sync=True)
    backend = traitlets.Unicode("", read_only=True).tag(sync=True)

    def __init__(self, **kwargs: Any) -> None:
        if not _ESM.is_file():
            raise RuntimeError(
                f"the widget's front end {_ESM} is missing: build it with scripts/build-widget.sh "
                "(scripts/build-python.sh runs it), or install the wheel"
            )
        params = kwargs.pop("params", None)
        super().__init__(**kwargs)
        self.params = _seed_links() if params is None else {**_seed_links(), **dict(params)}
        self._request_ids = itertools.count(1)
        self._answers: "Dict[int, asyncio.Future[Tuple[Optional[str], Any, Any]]]" = {}
        self.on_msg(self._on_custom_message)

    @traitlets.default("params")
    def _default_params(self) -> Dict[str, float]:
        return _seed_links()

    @traitlets.default("mode_settings")
    def _default_mode_settings(self) -> Dict[str, Any]:
        return _default_mode_settings()

    @traitlets.validate("mode_settings")
    def _validate_mode_settings(self, proposal: Dict[str, Any]) -> Dict[str, Any]:
        given = proposal["value"]
        merged = dict(self._trait_values.get("mode_settings") or _default_mode_settings())
        for key, value in given.items():
            merged[key] = _mode_setting(key, value)
        return merged

    @traitlets.validate("params")
    def _validate_params(self, proposal: Dict[str, Any]) -> Dict[str, float]:
        given = proposal["value"]
        for key in given:
            if key in ("g_x", "g_y", "g"):
                raise ParameterError(key, f"params holds the link constants: set gravity through Widget.gravity (got {key})")
            if key not in LINK_SYMBOLS:
                raise ParameterError(key, f"params has no constant {key!r}: the link constants are {', '.join(LINK_SYMBOLS)}")
        for key, value in given.items():
            try:
                Params(**{key: value})
            except TypeError as error:
                # PyO3's message names the type, not the field: say which field it was.
                raise TypeError(f"params {key!r}: {error} (got {value!r})") from None
        merged = {**(self._trait_values.get("params") or _seed_links()), **given}
        # The core's rules and messages (ParameterError naming the field), the fields together.
        Params(**merged)
        return {symbol: float(merged[symbol]) for symbol in LINK_SYMBOLS}

    @traitlets.validate("gravity")
    def _validate_gravity(self, proposal: Dict[str, Any]) -> Tuple[float, float]:
        return _finite_pair("gravity", proposal["value"])

    @traitlets.validate("time_rate")
    def _validate_time_rate(self, proposal: Dict[str, Any]) -> float:
        value = proposal["value"]
        if isinstance(value, (bool, str, bytes)) or not hasattr(value, "__float__"):
            raise TypeError(f"time_rate must be a number (got {value!r})")
        rate = float(value)
        low, high = _TIME_RATE_RANGE
        if not (low <= rate <= high):
            raise ParameterError("time_rate", f"time_rate must be from {low} to {high}, simulated s per s (got {value!r})")
        return rate

    @traitlets.validate("mode")
    def _validate_mode(self, proposal: Dict[str, Any]) -> str:
        mode = proposal["value"]
        if mode not in WIDGET_MODES:
            raise ParameterError("mode", f"mode must be one of {', '.join(map(repr, WIDGET_MODES))} (got {mode!r})")
        return mode

    def reset(self) -> None:
        """Every view goes back to the start (both links at 44°, at rest, t = 0), trace cleared."""
        self.send({"kind": "reset"})

    async def snapshot(self, timeout_secs: float = 10.0) -> bytes:
        """A PNG of what the canvas shows, from the view's next frame: ``png = await w.snapshot()``.

        A round trip: the request goes to the front end, which answers with the PNG. It needs
        a displayed widget in a live notebook (JupyterLab, Notebook 7) and is awaited in a cell
        (IPython runs top-level ``await``): while the cell awaits, the kernel (ipykernel 7.4 or
        later) hands it the front end's answer. A blocking wait could never see the answer,
        since a running cell holds the kernel's only channel for it.

        Parameters
        ----------
        timeout_secs : float
            How long to wait for the picture, s.

        Returns
        -------
        bytes
            The PNG file, at the canvas's drawing-buffer size.

        Raises
        ------
        RuntimeError
            No view has reported yet (the widget was never displayed, or it runs outside a
            notebook), or the view could not make the picture (its message says why).
        TimeoutError
            No picture came within ``timeout_secs`` (the view was closed, or its tab hidden:
            a hidden tab draws no frames).
        """
        error, _header, buffers = await self._ask("snapshot", timeout_secs)
        png = bytes(buffers[0]) if error is None and buffers else None
        if error is not None or png is None:
            raise RuntimeError(f"the widget could not make a snapshot: {error}")
        if not png.startswith(_PNG_SIGNATURE):
            raise RuntimeError("the widget's snapshot is not a PNG")
        return png

    async def map_values(self, timeout_secs: float = 10.0) -> FlipMap:
        """The chaos map the view shows, as numbers: ``m = await w.map_values()``.

        Like :meth:`snapshot`, a round trip to the front end, awaited in a cell. The map is the
        one on the canvas (``mode = "map"``): the picture shown, at the map's time then.

        Parameters
        ----------
        timeout_secs : float
            How long to wait for the answer, s.

        Returns
        -------
        FlipMap or LyapunovMap
            As :func:`twolinks.flip_map` returns it: ``flip_time_secs[j, i]`` (s; NaN: not
            flipped yet; +inf: never, the energy bound of a map under held gravity), the axes
            ``theta_a_deg`` / ``theta_b_deg`` (and ``_rad``; the seed's absolute angles),
            ``down_deg``, and ``duration_secs``, the map's time T when it was read. A map of
            ``map.quantity = "lyapunov"`` is a :class:`LyapunovMap`, with ``lyapunov_per_s`` too.
            The page steps f32 on the GPU (f64 in the CPU's worker) at the map's step
            (``twolinks.flip_map`` steps f64 at 1 ms): early flips agree to about 0.01 s.

        Raises
        ------
        RuntimeError
            No view has reported yet, the widget does not show the map, or the map has not
            started (its message says which).
        TimeoutError
            No answer within ``timeout_secs``.
        """
        error, header, buffers = await self._ask("map_values", timeout_secs)
        if error is not None:
            raise RuntimeError(f"the widget could not read its map: {error}")
        if not isinstance(header, dict) or not buffers:
            raise RuntimeError("the widget's map came back without its values")
        size = int(header["size"])
        flips = np.frombuffer(bytes(buffers[0]), dtype="<f4").astype(np.float64)
        if flips.size != size * size:
            raise RuntimeError(f"the widget's map has {flips.size} values for {size} × {size} pixels")
        # The page marks "never" (the energy bound) −1: +inf, as flip_map.
        flips[flips < 0] = np.inf
        fields = dict(
            flip_time_secs=flips.reshape(size, size),
            theta_a_rad=np.asarray(header["theta_a0_rad"], dtype=np.float64),
            theta_b_rad=np.asarray(header["theta_b0_rad"], dtype=np.float64),
            down_deg=math.degrees(float(header["down_rad"])),
            duration_secs=float(header["t_secs"]),
        )
        if header.get("lyapunov") and len(buffers) > 1:
            exponents = np.frombuffer(bytes(buffers[1]), dtype="<f4").astype(np.float64)
            return LyapunovMap(**fields, lyapunov_per_s=exponents.reshape(size, size))
        return FlipMap(**fields)

    async def _ask(self, kind: str, timeout_secs: float) -> Tuple[Optional[str], Any, Any]:
        """Sends request ``kind`` to the views and awaits the first answer: (error, header, buffers)."""
        if self.state is None:
            raise RuntimeError(
                f"Widget.{kind} needs a displayed widget: show it first (a cell ending in the "
                f"widget), and await {kind}() once it has started; no view has reported yet"
            )
        if isinstance(timeout_secs, bool) or not isinstance(timeout_secs, (int, float)) or not timeout_secs > 0:
            raise ParameterError("timeout_secs", f"timeout_secs must be a number > 0 (got {timeout_secs!r})")
        ident = next(self._request_ids)
        answer: "asyncio.Future[Tuple[Optional[str], Any, Any]]" = asyncio.get_running_loop().create_future()
        self._answers[ident] = answer
        try:
            self.send({"kind": kind, "id": ident})
            return await asyncio.wait_for(answer, float(timeout_secs))
        except asyncio.TimeoutError:
            raise TimeoutError(
                f"no {kind.replace('_', ' ')} came back within {timeout_secs} s: is the widget still "
                "displayed in an open, visible notebook tab?"
            ) from None
        finally:
            self._answers.pop(ident, None)

    def _take_report(self, traits: Any) -> None:
        """The traits a view set (its state, a drag's gravity, the mode a map pixel opened...), applied here.

        They come as a message, not as a widget sync: JupyterLab's widget manager sends a model's
        next sync only after the kernel's idle for its last, which a sync handled while a cell
        awaited never got. Each is validated as if set here, and not sent back to the view,
        which holds it already; a refused one leaves the trait as it was and is raised once the
        others are applied.
        """
        if not isinstance(traits, dict):
            return
        refused: Optional[Exception] = None
        for name in _VIEW_TRAITS:
            if name not in traits:
                continue
            value = traits[name]
            try:
                with self._lock_property(**{name: value}):
                    self.set_trait(name, value)
            except (traitlets.TraitError, ParameterError, TypeError, ValueError) as error:
                refused = refused or error
        if refused is not None:
            raise refused

    def _on_custom_message(self, _widget: "Widget", content: Any, buffers: Any) -> None:
        if isinstance(content, dict) and content.get("kind") == "report":
            self._take_report(content.get("traits"))
            return
        if not isinstance(content, dict) or content.get("kind") not in ("snapshot", "map_values"):
            return
        ident = content.get("id")
        if not isinstance(ident, int):
            return
        answer = self._answers.get(ident)
        if answer is None or answer.done():
            return
        error = content.get("error")
        answer.set_result((None if error is None else str(error), content.get("map"), list(buffers or [])))

