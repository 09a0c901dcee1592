"""The seed notebook's double pendulum from TwoLinks' Rust core.

Two compound links in a vertical plane under gravity ``(g_x, g_y)``, with the seed's
symbols and conventions: angles in rad from the inertial +x axis, counter-clockwise; rates
in rad/s; SI units throughout. The Rust core does the work with the GIL released.

- :class:`Params`: the seed's eleven constants (and optional joint damping), validated.
- :func:`simulate`: trajectories at ``t_eval`` times, like ``scipy.integrate.solve_ivp``;
  many starts at once run on every core.
- :func:`flip_map`: ``twolinks map``'s flip-time map as a numpy array.
- :func:`butterfly`: how fast copies started a hair apart separate.
- :func:`lyapunov`: the four Lyapunov exponents of a start, and its finite-time exponent.
- :class:`Widget`: the live pendulum in a notebook cell (the ``widget`` extra: anywidget).
- :func:`section`: a Poincaré section at one energy, each orbit with its λ_T.
- :func:`chaos_by_energy`: the chaotic fraction of the energy surface against energy.

Examples
--------
>>> import numpy as np, twolinks
>>> run = twolinks.simulate(twolinks.Params(), theta0=np.radians([44, 44]),
...                         t_eval=np.linspace(0, 1.75, 8))
>>> run.y.shape
(4, 8)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable, Optional, Sequence, Tuple

import numpy as np

from . import _core
from ._core import Params
from ._errors import IntegrationError, ParameterError

if TYPE_CHECKING:
    from .widget import Widget

__all__ = [
    "Params",
    "ParameterError",
    "IntegrationError",
    "Trajectory",
    "FlipMap",
    "Butterfly",
    "LyapunovSpectrum",
    "PoincareSection",
    "ChaosByEnergy",
    "simulate",
    "flip_map",
    "butterfly",
    "lyapunov",
    "Widget",
    "section",
    "chaos_by_energy",
    "SEED_THETA0_RAD",
    "SEED_DURATION_SECS",
]

#: The seed's start: both links at 44°, rad.
SEED_THETA0_RAD: Tuple[float, float] = _core.SEED_THETA0_RAD
#: The seed's simulated span, ``solve_ivp(ode, [0, 1.75], ...)``, s.
SEED_DURATION_SECS: float = _core.SEED_DURATION_SECS

_DEFAULT_SAMPLES = 101


def __getattr__(name: str):
    # The widget needs anywidget (the optional ``widget`` extra): imported on first use, so
    # ``import twolinks`` works without it.
    if name == "Widget":
        try:
            from .widget import Widget
        except ImportError as error:
            if error.name not in ("anywidget", "traitlets", "ipywidgets"):
                raise
            raise ImportError(
                f"twolinks.Widget needs anywidget ({error.name} is missing): "
                "pip install 'twolinks[widget]'",
                name=error.name,
            ) from error
        return Widget
    raise AttributeError(f"module 'twolinks' has no attribute {name!r}")


@dataclass(frozen=True, eq=False)
class Trajectory:
    """Samples of one run, or of a batch of runs, like scipy's ``OdeResult``.

    Attributes
    ----------
    t : numpy.ndarray
        The sample times, shape ``(m,)``, s.
    y : numpy.ndarray
        The states ``(θa, θb, ωa, ωb)`` at those times: shape ``(4, m)`` for one start,
        ``(n, 4, m)`` for a batch of ``n``. Angles in rad from +x counter-clockwise, never
        wrapped; rates in rad/s.
    energy : numpy.ndarray
        Total energy ``T + V`` at each sample, J: shape ``(m,)`` or ``(n, m)``.
    nfev : int or numpy.ndarray
        Right-hand-side evaluations of the run (an array of ``n`` for a batch).
    method : str
        The integrator used.
    """

    t: np.ndarray
    y: np.ndarray
    energy: np.ndarray
    nfev: "int | np.ndarray"
    method: str

    @property
    def theta_a(self) -> np.ndarray:
        """θa, rad: shape ``(m,)`` or ``(n, m)``."""
        return self.y[..., 0, :]

    @property
    def theta_b(self) -> np.ndarray:
        """θb, rad: shape ``(m,)`` or ``(n, m)``."""
        return self.y[..., 1, :]

    @property
    def omega_a(self) -> np.ndarray:
        """ωa, rad/s: shape ``(m,)`` or ``(n, m)``."""
        return self.y[..., 2, :]

    @property
    def omega_b(self) -> np.ndarray:
        """ωb, rad/s: shape ``(m,)`` or ``(n, m)``."""
        return self.y[..., 3, :]

    @property
    def success(self) -> bool:
        """Always True: a failed run raises :class:`IntegrationError` instead."""
        return True


def _pairs(name: str, value, count: Optional[int] = None) -> np.ndarray:
    """``value`` as float64 of shape ``(2,)`` or ``(n, 2)``, else a ParameterError naming it."""
    array = np.asarray(value, dtype=np.float64)
    if array.shape == (2,) or (array.ndim == 2 and array.shape[1] == 2 and array.shape[0] >= 1):
        if count is not None and array.ndim == 2 and array.shape[0] != count:
            raise ParameterError(name, f"{name} must have shape (2,) or ({count}, 2) to match theta0 (got {array.shape})")
        return array
    raise ParameterError(name, f"{name} must have shape (2,) or (n, 2) (got {array.shape})")


def _params_or_seed(params: Optional[Params]) -> Params:
    """``params``, or the seed's when None; else a ParameterError naming it."""
    if params is None:
        return Params()
    if not isinstance(params, Params):
        raise ParameterError("params", f"params must be a twolinks.Params (got {type(params).__name__})")
    return params


def _one_start(theta0, omega0, why: str) -> list:
    """``[θa, θb, ωa, ωb]`` from one pair each, else a ParameterError naming theta0 (``why``)."""
    theta = _pairs("theta0", theta0)
    omega = _pairs("omega0", omega0)
    if theta.ndim != 1 or omega.ndim != 1:
        raise ParameterError("theta0", f"{why}: theta0 and omega0 must have shape (2,)")
    return [float(theta[0]), float(theta[1]), float(omega[0]), float(omega[1])]


def _sample_times(t_eval, duration_secs: Optional[float], samples: int) -> np.ndarray:
    if t_eval is None:
        duration = SEED_DURATION_SECS if duration_secs is None else float(duration_secs)
        if not (math.isfinite(duration) and duration > 0):
            raise ParameterError("duration_secs", f"duration_secs must be a finite number > 0 (got {duration})")
        if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 2:
            raise ParameterError("samples", f"samples must be a whole number of at least 2 (got {samples!r})")
        # The same times as `twolinks simulate --samples N` (and the last exactly T).
        times = duration * np.arange(samples, dtype=np.float64) / (samples - 1)
        times[-1] = duration
        return times
    if duration_secs is not None:
        raise ParameterError("duration_secs", "give duration_secs or t_eval, not both (t_eval's last time is the end)")
    times = np.ascontiguousarray(t_eval, dtype=np.float64)
    if times.ndim != 1 or times.size == 0:
        raise ParameterError("t_eval", f"t_eval must be a non-empty 1-D sequence of times (got shape {times.shape})")
    return times


def simulate(
    params: Optional[Params] = None,
    theta0=SEED_THETA0_RAD,
    omega0=(0.0, 0.0),
    t_eval=None,
    method: str = "dop853",
    rtol: float = 1e-10,
    atol: float = 1e-10,
    *,
    duration_secs: Optional[float] = None,
    samples: int = _DEFAULT_SAMPLES,
    dt_secs: float = 1e-4,
) -> Trajectory:
    """Integrates the pendulum from ``(theta0, omega0)`` and samples it at ``t_eval``.

    Parameters
    ----------
    params : Params, optional
        The model; the seed's constants by default.
    theta0 : array_like, shape (2,) or (n, 2)
        Start angles ``(θa, θb)``, rad from +x counter-clockwise (the seed's: 44°, 44°).
        ``n`` rows run ``n`` starts at once, on every core.
    omega0 : array_like, shape (2,) or (n, 2)
        Start rates ``(ωa, ωb)``, rad/s; one pair applies to every start.
    t_eval : array_like, shape (m,), optional
        Sample times, s: finite, ≥ 0, increasing; integration runs from t = 0 to the last.
        Without it: ``samples`` times evenly spaced over ``[0, duration_secs]``, as
        ``twolinks simulate`` prints them.
    method : {"dop853", "dopri5", "rk4", "gl4"}
        Adaptive DOP853 or Dormand–Prince 5(4) (scipy's ``RK45``, same error norm and step
        control), or fixed-step RK4 or 2-stage Gauss–Legendre at steps of at most ``dt_secs``.
    rtol, atol : float
        Tolerances of the adaptive methods, with scipy's meaning.
    duration_secs : float, optional
        End time without ``t_eval``, s (default: the seed's 1.75).
    samples : int
        Sample count without ``t_eval`` (default 101, both ends included).
    dt_secs : float
        Largest step of the fixed-step methods, s.

    Returns
    -------
    Trajectory
        ``t``, ``y`` (shape ``(4, m)``, or ``(n, 4, m)`` for a batch), ``energy`` and the
        named rows ``theta_a``, ``theta_b``, ``omega_a``, ``omega_b``.

    Raises
    ------
    ParameterError
        A parameter or argument broke its rule; ``.field`` names it.
    IntegrationError
        The integrator failed part-way.
    """
    params = _params_or_seed(params)
    theta = _pairs("theta0", theta0)
    batch = theta.ndim == 2
    omega = _pairs("omega0", omega0, count=theta.shape[0] if batch else None)
    if omega.ndim == 2 and not batch:
        raise ParameterError("omega0", f"omega0 must have shape (2,) for a single theta0 (got {omega.shape})")
    # Filled in place: one array made, where stacking made four.
    starts = np.empty((theta.shape[0] if batch else 1, 4))
    starts[:, :2] = theta
    starts[:, 2:] = omega
    times = _sample_times(t_eval, duration_secs, samples)
    if not isinstance(method, str):
        raise ParameterError("method", f"method must be a string (got {type(method).__name__})")
    states, energies, nfev = _core.simulate(
        params, starts, times, method, float(rtol), float(atol), float(dt_secs)
    )
    if batch:
        return Trajectory(t=times, y=states, energy=energies, nfev=nfev, method=method)
    return Trajectory(t=times, y=states[0], energy=energies[0], nfev=int(nfev[0]), method=method)


@dataclass(frozen=True, eq=False)
class FlipMap:
    """The time each start at rest takes to first bring a link over its pivot.

    Attributes
    ----------
    flip_time_secs : numpy.ndarray
        Shape ``(size, size)``, indexed ``[j, i]``: row ``j`` is θb₀ (``theta_b_deg[j]``),
        column ``i`` is θa₀ (``theta_a_deg[i]``), so ``imshow(..., origin="lower")`` draws
        it as ``twolinks map`` does. Values: the flip time, s; **NaN** where no link flipped
        within ``duration_secs`` (not yet); **+inf** where the energy bound proves no link
        can ever flip (never; those starts are not integrated). ``twolinks map --format csv``
        writes an empty flip_time for both.
    theta_a_deg, theta_b_deg : numpy.ndarray
        The columns' θa₀ and the rows' θb₀, degrees, the seed's absolute angles.
    theta_a_rad, theta_b_rad : numpy.ndarray
        The same in rad, exactly as the CSV's ``theta_a0``, ``theta_b0``.
    down_deg : float
        The direction of gravity, ``atan2(g_y, g_x)``, degrees: the window is measured from it.
    duration_secs : float
        Simulated time per start, s.
    """

    flip_time_secs: np.ndarray
    theta_a_rad: np.ndarray
    theta_b_rad: np.ndarray
    down_deg: float
    duration_secs: float

    @property
    def theta_a_deg(self) -> np.ndarray:
        """θa₀ of each column, degrees."""
        return np.degrees(self.theta_a_rad)

    @property
    def theta_b_deg(self) -> np.ndarray:
        """θb₀ of each row, degrees."""
        return np.degrees(self.theta_b_rad)

    @property
    def flipped(self) -> np.ndarray:
        """Boolean mask of the starts that flipped within the duration."""
        return np.isfinite(self.flip_time_secs)

    @property
    def never(self) -> np.ndarray:
        """Boolean mask of the starts that can never flip (the energy bound)."""
        return np.isposinf(self.flip_time_secs)


def _progress_bar(total: int, enabled: bool):
    """A tqdm bar over map rows when tqdm is importable and wanted, else None."""
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, unit="row", desc="flip_map", leave=False)


def flip_map(
    params: Optional[Params] = None,
    size: int = 256,
    duration_secs: float = 10.0,
    window_deg: Optional[Tuple[Tuple[float, float], Tuple[float, float]]] = None,
    gravity: Optional[Tuple[float, float]] = None,
    *,
    progress: "bool | Callable[[int], object]" = True,
) -> FlipMap:
    """``twolinks map``'s flip-time map: a ``size × size`` grid of starts at rest.

    Every start is integrated by RK4 at 1 ms (f64) until a link first passes over its
    pivot, exactly as ``twolinks map`` computes it, on every core with the GIL released.
    Ctrl-C (``KeyboardInterrupt``) stops it between bands of rows.

    Parameters
    ----------
    params : Params, optional
        The model; the seed's constants by default.
    size : int
        Cells along each side, 1 to 4096.
    duration_secs : float
        Simulated time per start, s (``twolinks map --duration``, default 10).
    window_deg : ((float, float), (float, float)), optional
        ``((φa_min, φa_max), (φb_min, φb_max))``: the start angles' range, degrees measured
        from down (the direction of gravity). Default ``((-180, 180), (-180, 180))``: every
        start, the rest pose in the middle, as ``twolinks map``.
    gravity : (float, float), optional
        ``(g_x, g_y)``, m/s², in place of the params' (``twolinks map --gravity``).
    progress : bool or callable
        True: a tqdm bar if tqdm is importable, silence otherwise. False: silence. A
        callable is called with the number of rows finished since its last call.

    Returns
    -------
    FlipMap
        ``flip_time_secs`` (NaN: not yet; +inf: never) with its axes.

    Raises
    ------
    ParameterError
        A parameter or argument broke its rule; ``.field`` names it.
    KeyboardInterrupt
        Interrupted; nothing is returned.
    """
    params = _params_or_seed(params)
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or not 1 <= size <= _core.MAP_SIZE_MAX:
        raise ParameterError("size", f"size must be a whole number from 1 to {_core.MAP_SIZE_MAX} (got {size!r})")
    window_rad = None
    if window_deg is not None:
        window = np.asarray(window_deg, dtype=np.float64)
        if window.shape != (2, 2):
            raise ParameterError("window_deg", f"window_deg must be ((φa_min, φa_max), (φb_min, φb_max)) (got shape {window.shape})")
        for axis, (low, high) in zip(("φa", "φb"), window):
            if not (math.isfinite(low) and math.isfinite(high) and high > low):
                raise ParameterError("window_deg", f"window_deg's {axis} must run from a finite angle to a larger one (got {low} to {high})")
        # Exactly ±π for the full window, so the default and ±180° give the same grid.
        (a_min, a_max), (b_min, b_max) = (tuple(_deg_to_rad(v) for v in row) for row in window)
        window_rad = ((a_min, a_max), (b_min, b_max))
    if gravity is not None:
        gravity = tuple(float(v) for v in _pairs("gravity", gravity))
        if len(gravity) != 2:
            raise ParameterError("gravity", "gravity must be (g_x, g_y)")
    bar = None
    callback = None
    if callable(progress):
        callback = progress
    else:
        bar = _progress_bar(int(size), bool(progress))
        if bar is not None:
            callback = bar.update
    try:
        flips, theta_a, theta_b, down_rad = _core.flip_map(
            params, int(size), float(duration_secs), window_rad, gravity, callback
        )
    finally:
        if bar is not None:
            bar.close()
    return FlipMap(
        flip_time_secs=flips,
        theta_a_rad=theta_a,
        theta_b_rad=theta_b,
        down_deg=math.degrees(down_rad),
        duration_secs=float(duration_secs),
    )


def _deg_to_rad(degrees: float) -> float:
    """Degrees to rad, ±180 exactly ±π."""
    if degrees == 180.0:
        return math.pi
    if degrees == -180.0:
        return -math.pi
    return math.radians(degrees)


@dataclass(frozen=True, eq=False)
class Butterfly:
    """A twin and ``copies`` copies started ``epsilon_rad`` from it, and how they spread.

    Attributes
    ----------
    t : numpy.ndarray
        Times ``k·dt`` (dt = 1 ms), s, from 0 to the duration.
    spread_rad : numpy.ndarray
        The largest angle distance of a copy from the twin at each time,
        ``√(Δθa² + Δθb²)`` with each Δ wrapped into (−π, π], rad; it starts at ε.
    epsilon_rad : float
        ε, each copy's start distance from the twin in (θa, θb), rad.
    copies : int
        K, the copies besides the twin.
    """

    t: np.ndarray
    spread_rad: np.ndarray
    epsilon_rad: float
    copies: int

    @property
    def ftle_per_sec(self) -> np.ndarray:
        """The finite-time Lyapunov exponent estimate ``ln(spread/ε)/t``, 1/s (NaN at t = 0)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            rates = np.log(self.spread_rad / self.epsilon_rad) / self.t
        rates[self.t == 0] = np.nan
        return rates


def butterfly(
    params: Optional[Params] = None,
    copies: int = 100,
    epsilon_rad: float = 1e-6,
    duration_secs: float = 10.0,
    *,
    theta0=SEED_THETA0_RAD,
    omega0=(0.0, 0.0),
) -> Butterfly:
    """The butterfly: the spread of ``copies`` pendulums started ``epsilon_rad`` from a twin.

    Copy ``k = 1..K`` starts at the twin's state with ``(ε·cos(2πk/K), ε·sin(2πk/K))`` added
    to ``(θa, θb)``; all are stepped together by RK4 at 1 ms, as the page's butterfly mode.

    Parameters
    ----------
    params : Params, optional
        The model; the seed's constants by default.
    copies : int
        K, 1 to 10000.
    epsilon_rad : float
        ε, rad, in (0, 0.1].
    duration_secs : float
        Simulated time, s, at most 1e4 (one sample per 1 ms step is kept).
    theta0 : array_like, shape (2,)
        The twin's start angles, rad (the seed's by default).
    omega0 : array_like, shape (2,)
        The twin's start rates, rad/s.

    Returns
    -------
    Butterfly
        ``t``, ``spread_rad`` and the ``ftle_per_sec`` estimate.

    Raises
    ------
    ParameterError
        A parameter or argument broke its rule; ``.field`` names it.
    """
    params = _params_or_seed(params)
    start = _one_start(theta0, omega0, "a butterfly has one twin")
    if isinstance(copies, bool) or not isinstance(copies, (int, np.integer)) or copies < 1:
        raise ParameterError("copies", f"copies must be a whole number from 1 to {_core.BUTTERFLY_MAX_COPIES} (got {copies!r})")
    t, spread = _core.butterfly(params, start, int(copies), float(epsilon_rad), float(duration_secs))
    return Butterfly(t=t, spread_rad=spread, epsilon_rad=float(epsilon_rad), copies=int(copies))


@dataclass(frozen=True, eq=False)
class LyapunovSpectrum:
    """The Lyapunov exponents of one start, and its finite-time exponent.

    Tangent vectors are measured in the scaled coordinates ``(θa, θb, τ·ωa, τ·ωb)``, with τ
    the swing time (1 s without gravity), so that an angle and a rate count alike.

    Attributes
    ----------
    exponents_per_sec : numpy.ndarray
        λ₁ ≥ λ₂ ≥ λ₃ ≥ λ₄, shape ``(4,)``, 1/s: the mean of ``ln Rᵢᵢ`` per second over
        repeated Gram–Schmidt renormalisations of four tangent vectors.
    exponents_per_tau : numpy.ndarray
        The same per τ, ``λᵢ·τ`` (dimensionless).
    ftle_per_sec : float
        λ_T = (1/T)·ln(‖δ(T)‖/‖δ(0)‖), 1/s, with δ(0) = (1, 1, 1, 1)/2 in the scaled
        coordinates: the finite-time exponent of one tangent vector.
    tau_secs : float
        τ, s, the time unit of the scaled coordinates.
    duration_secs : float
        T, s.
    renormalisations : int
        Gram–Schmidt renormalisations made, the last one at T included.
    """

    exponents_per_sec: np.ndarray
    exponents_per_tau: np.ndarray
    ftle_per_sec: float
    tau_secs: float
    duration_secs: float
    renormalisations: int

    @property
    def ftle_per_tau(self) -> float:
        """λ_T·τ (dimensionless)."""
        return self.ftle_per_sec * self.tau_secs


def lyapunov(
    params: Optional[Params] = None,
    theta0=SEED_THETA0_RAD,
    omega0=(0.0, 0.0),
    duration_secs: float = 1000.0,
    renorm_interval_secs: float = 0.1,
    method: str = "dop853",
    rtol: float = 1e-10,
    atol: float = 1e-10,
    dt_secs: float = 1e-3,
) -> LyapunovSpectrum:
    """The four Lyapunov exponents of a start and its finite-time exponent λ_T.

    ``twolinks lyapunov``'s numbers: the state and its tangent vectors are stepped together
    (the variational equation, exact to round-off), the spectrum's four vectors
    re-orthonormalised at least every ``renorm_interval_secs``. Without damping the flow is
    Hamiltonian: λ₁ = −λ₄, λ₂ = λ₃ = 0, and the sum falls as 1/T. The GIL is released;
    Ctrl-C (``KeyboardInterrupt``) stops the run at its next step. ``duration_secs`` is
    bounded by 1e5 s, as the CLI bounds it.

    Parameters
    ----------
    params : Params, optional
        The model, its damping included; the seed's constants by default.
    theta0 : array_like, shape (2,)
        Start angles ``(θa, θb)``, rad from +x counter-clockwise (the seed's: 44°, 44°).
    omega0 : array_like, shape (2,)
        Start rates ``(ωa, ωb)``, rad/s.
    duration_secs : float
        T, s, in (0, 1e5].
    renorm_interval_secs : float
        Longest time between Gram–Schmidt renormalisations of the spectrum's vectors, s (> 0).
    method : {"dop853", "rk4"}
        Adaptive DOP853 (the step control on the state alone) or fixed-step RK4.
    rtol, atol : float
        Tolerances of dop853, with scipy's meaning.
    dt_secs : float
        Largest step of rk4, s (at most 1e8 steps over T).

    Returns
    -------
    LyapunovSpectrum
        ``exponents_per_sec`` (sorted descending), ``exponents_per_tau``, ``ftle_per_sec``
        and ``tau_secs``.

    Raises
    ------
    ParameterError
        A parameter or argument broke its rule; ``.field`` names it.
    IntegrationError
        The integrator failed part-way.
    KeyboardInterrupt
        Interrupted; nothing is returned.

    Examples
    --------
    >>> import twolinks
    >>> result = twolinks.lyapunov(duration_secs=20)
    >>> bool(result.exponents_per_sec[0] > 1.0)
    True
    """
    params = _params_or_seed(params)
    start = _one_start(theta0, omega0, "lyapunov takes one start")
    if not isinstance(method, str):
        raise ParameterError("method", f"method must be a string (got {type(method).__name__})")
    per_sec, per_tau, ftle_per_sec, tau_secs, renormalisations = _core.lyapunov(
        params, start, float(duration_secs), float(renorm_interval_secs), method,
        float(rtol), float(atol), float(dt_secs),
    )
    return LyapunovSpectrum(
        exponents_per_sec=np.array(per_sec),
        exponents_per_tau=np.array(per_tau),
        ftle_per_sec=ftle_per_sec,
        tau_secs=tau_secs,
        duration_secs=float(duration_secs),
        renormalisations=int(renormalisations),
    )


@dataclass(frozen=True, eq=False)
class PoincareSection:
    """A Poincaré section at one energy: each orbit's passes of link A straight down.

    The surface is ``θa = down`` (the direction of gravity) with ``ωa > 0``. A point is
    ``(θb from down, p_b)``, ``p_b = M₃₄·ωa + M₄₄·ωb`` the momentum conjugate to θb, in which
    the return map keeps areas.

    Attributes
    ----------
    theta_b : list of numpy.ndarray
        Per orbit, θb from down at each crossing, rad, wrapped to (−π, π].
    p_b : list of numpy.ndarray
        Per orbit, p_b at each crossing, J·s (kg·m²/s).
    t : list of numpy.ndarray
        Per orbit, the time of each crossing from the orbit's start, s.
    energy_at_crossings_j : list of numpy.ndarray
        Per orbit, the energy of the state at each crossing, J (the run's accuracy).
    lyapunov_per_s : numpy.ndarray
        Each orbit's finite-time Lyapunov exponent λ_T over the time it ran, s⁻¹.
    duration_secs : numpy.ndarray
        The time each orbit ran: to its last crossing, or ``max_duration_secs``, s.
    energy_j : float
        The energy of every orbit, J.
    down_rad : float
        The direction of down the angles are measured from, rad from +x.
    """

    theta_b: list
    p_b: list
    t: list
    energy_at_crossings_j: list
    lyapunov_per_s: np.ndarray
    duration_secs: np.ndarray
    energy_j: float
    down_rad: float


def section(
    params: Optional[Params] = None,
    energy_j: float = -0.15,
    orbits: int = 40,
    crossings: int = 300,
    max_duration_secs: float = 3600.0,
    gravity: Optional[Tuple[float, float]] = None,
) -> PoincareSection:
    """A Poincaré section of the undamped pendulum at one energy, as ``twolinks section``.

    ``orbits`` seeds are spread over the region of ``(θb, p_b)`` that the energy allows (the
    same seeds as the CLI's for the same arguments); each runs by DOP853 (rtol = atol =
    1e-12) through its next ``crossings`` passes of ``θa = down`` with ``ωa > 0``, each pass
    located on the step's dense output. Runs on every core with the GIL released; Ctrl-C
    stops it between bands of orbits.

    Parameters
    ----------
    params : Params, optional
        The model (default: the seed's). It must be undamped: damping spends the energy.
    energy_j : float
        The energy of every orbit, J; above the section's least, ``−G·(q_a + |q_b|)``
        (−0.3675 J for the seed's links).
    orbits : int
        How many orbits, 1 to 10000.
    crossings : int
        Passes recorded per orbit, 1 to 100000.
    max_duration_secs : float
        How long an orbit may run before it stops short of ``crossings``, s (at most 1e5).
    gravity : (float, float), optional
        Replaces the params' ``(g_x, g_y)``, m/s².

    Returns
    -------
    PoincareSection
        Per-orbit arrays ``theta_b``, ``p_b``, ``t``, and each orbit's ``lyapunov_per_s``.

    Raises
    ------
    ParameterError
        An argument broke its rule (an energy at or below the least, no orbits, a
        non-finite number); ``.field`` names it.
    IntegrationError
        The integrator failed part-way.

    Examples
    --------
    >>> import twolinks
    >>> cut = twolinks.section(energy_j=-0.15, orbits=2, crossings=20)
    >>> [len(theta_b) for theta_b in cut.theta_b]
    [20, 20]
    """
    params = _params_or_seed(params)
    for name, value in (("orbits", orbits), ("crossings", crossings)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise ParameterError(name, f"{name} must be a whole number (got {value!r})")
        if value < 1:
            raise ParameterError(name, f"{name} must be at least 1 (got {value})")
    if gravity is not None:
        gravity = (float(gravity[0]), float(gravity[1]))
    arrays, lyapunov_per_s, duration_secs, down_rad = _core.section(
        params, float(energy_j), int(orbits), int(crossings), float(max_duration_secs), gravity
    )
    return PoincareSection(
        theta_b=[a[0] for a in arrays],
        p_b=[a[1] for a in arrays],
        t=[a[2] for a in arrays],
        energy_at_crossings_j=[a[3] for a in arrays],
        lyapunov_per_s=lyapunov_per_s,
        duration_secs=duration_secs,
        energy_j=float(energy_j),
        down_rad=down_rad,
    )


@dataclass(frozen=True, eq=False)
class ChaosByEnergy:
    """The chaotic fraction of the energy surface at each energy, ``twolinks chaos-by-energy``'s.

    Attributes
    ----------
    energy_j : numpy.ndarray
        The energies E, shape ``(n,)``, J.
    samples : int
        M, the starts drawn on each surface H = E (microcanonical measure).
    chaotic : numpy.ndarray
        Starts with λ_T above the threshold, per energy, shape ``(n,)``.
    chaotic_fraction : numpy.ndarray
        ``chaotic / M``, shape ``(n,)``.
    standard_error : numpy.ndarray
        The binomial standard error ``sqrt(f (1 - f) / M)``, shape ``(n,)``.
    mean_lyapunov_per_sec : numpy.ndarray
        The mean λ_T of the M starts, 1/s, shape ``(n,)``.
    threshold_per_sec : float
        λ_c, 1/s: a start is chaotic when λ_T > λ_c.
    duration_secs : float
        T, s.
    minimum_j, outer_flip_j, inner_flip_j, maximum_j : float
        The potential's minimum (the rest pose), the least energies at which the outer link B
        and the inner link A can stand over their pivots (the energy bound), and the
        potential's maximum (both links up), J.
    """

    energy_j: np.ndarray
    samples: int
    chaotic: np.ndarray
    chaotic_fraction: np.ndarray
    standard_error: np.ndarray
    mean_lyapunov_per_sec: np.ndarray
    threshold_per_sec: float
    duration_secs: float
    minimum_j: float
    outer_flip_j: float
    inner_flip_j: float
    maximum_j: float


def _starts_bar(total: int, enabled: bool):
    """A tqdm bar over starts when tqdm is importable and wanted, else None."""
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, unit="start", desc="chaos_by_energy", leave=False)


def chaos_by_energy(
    params: Optional[Params] = None,
    energies_j=(),
    samples: int = 400,
    duration_secs: float = 50.0,
    threshold_per_sec: Optional[float] = None,
    *,
    seed: Optional[int] = None,
    progress=True,
) -> ChaosByEnergy:
    """The chaotic fraction of the energy surface at each energy.

    At each energy E, ``samples`` starts are drawn uniformly on H = E with respect to the
    microcanonical (Liouville) measure: the angles with density ∝ sqrt(det M(θ)) where
    V(θ) < E, the momentum uniform in angle on the ellipse T = E − V. Each start's
    finite-time Lyapunov exponent λ_T over T (:func:`lyapunov`'s definition) is stepped by
    RK4 at 1 ms, shorter at high energy so that no angle turns more than 0.04 rad a step; a
    start is chaotic when λ_T exceeds the threshold. The numbers are
    ``twolinks chaos-by-energy``'s, bit for bit: an energy's starts depend only on the seed
    and the energy itself. The GIL is released; Ctrl-C stops it between batches of starts.

    Parameters
    ----------
    params : Params, optional
        The model, undamped, with gravity; the seed's constants by default.
    energies_j : array_like, shape (n,)
        The energies, J, each at least the potential's minimum (the rest pose).
    samples : int
        M, starts per energy, 1 to 1e6.
    duration_secs : float
        T, s, in (0, 1e4].
    threshold_per_sec : float, optional
        λ_c, 1/s. Default: 2·ln(T/τ)/T, twice the λ_T ≈ ln(T/τ)/T of a regular orbit, whose
        tangent grows about linearly (τ the swing time).
    seed : int, optional
        The sampler's seed (the CLI's default when None).
    progress : bool or callable
        True: a tqdm bar if tqdm is importable. False: silence. A callable is called with the
        number of starts finished since its last call.

    Returns
    -------
    ChaosByEnergy
        Per energy: the chaotic count and fraction, its standard error and the mean λ_T;
        the threshold used and the marks.

    Raises
    ------
    ParameterError
        An argument broke its rule (an energy below the minimum, no gravity, damping, ...);
        ``.field`` names it.

    Examples
    --------
    >>> import twolinks
    >>> result = twolinks.chaos_by_energy(energies_j=[-0.36, 0.0], samples=16,
    ...                                   duration_secs=10, progress=False)
    >>> float(result.chaotic_fraction[0]), bool(result.chaotic_fraction[1] > 0.5)
    (0.0, True)
    """
    params = _params_or_seed(params)
    energies = np.asarray(energies_j, dtype=np.float64)
    if energies.ndim != 1 or energies.size == 0:
        raise ParameterError("energies_j", f"energies_j must be a non-empty 1-D array (got shape {energies.shape})")
    if isinstance(samples, bool) or not isinstance(samples, (int, np.integer)) or samples < 1:
        raise ParameterError("samples", f"samples must be a whole number >= 1 (got {samples!r})")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                             or not 0 <= seed < 2**64):
        raise ParameterError("seed", f"seed must be a whole number from 0 to 2**64 - 1 (got {seed!r})")
    bar = None
    callback = None
    if callable(progress):
        callback = progress
    else:
        bar = _starts_bar(int(energies.size) * int(samples), bool(progress))
        callback = bar.update if bar is not None else None
    try:
        chaotic, fraction, error, mean, threshold, marks = _core.chaos_by_energy(
            params, energies.tolist(), int(samples), float(duration_secs),
            None if threshold_per_sec is None else float(threshold_per_sec),
            None if seed is None else int(seed), callback,
        )
    finally:
        if bar is not None:
            bar.close()
    minimum_j, outer_flip_j, inner_flip_j, maximum_j = marks
    return ChaosByEnergy(
        energy_j=energies.copy(),
        samples=int(samples),
        chaotic=chaotic,
        chaotic_fraction=fraction,
        standard_error=error,
        mean_lyapunov_per_sec=mean,
        threshold_per_sec=threshold,
        duration_secs=float(duration_secs),
        minimum_j=minimum_j,
        outer_flip_j=outer_flip_j,
        inner_flip_j=inner_flip_j,
        maximum_j=maximum_j,
    )


