"""Paper-style figures of a flight (Zhong, Fan, Wu 2022, Figs 5 and 8-11), matplotlib Agg.

Degrees in the figures; the analysis itself is SI. Separation phases are shaded. Long series
are reduced to a min/max envelope per pixel column before plotting, which keeps every peak and
makes rendering cost independent of the run length. Figures are laid out with fixed margins
(no ``tight_layout``, which draws each figure once more) and drawn without pyplot.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import LogFormatter, NullLocator
from numpy.typing import NDArray

__all__ = ["FIGURES", "write_figures", "write_some_figures"]

DPI = 100
#: Radians to degrees (the figures' unit for angles).
DEG = math.degrees(1.0)
#: zlib level of the PNGs: 1 encodes several times faster than the default 6, files ~1.3 x.
PNG_COMPRESS_LEVEL = 1
#: Points kept per series: two per pixel column of the widest axes.
ENVELOPE_POINTS = 1600
_PHASE_COLOURS = ("#fde0c5", "#facba6", "#f8b58b", "#f59e72", "#f2855d")
_RUN_STYLES = ({"color": "C0"}, {"color": "C3", "linestyle": "--"})


def _envelope(t: NDArray[np.float64], y: NDArray[np.float64]) -> tuple[Any, Any]:
    """Min/max per bucket, in time order, so peaks survive decimation."""
    n = t.size
    if n <= ENVELOPE_POINTS:
        return t, y
    buckets = ENVELOPE_POINTS // 2
    size = n // buckets
    usable = size * buckets
    tt = t[:usable].reshape(buckets, size)
    yy = y[:usable].reshape(buckets, size)
    finite = np.where(np.isfinite(yy), yy, np.nan)
    with np.errstate(invalid="ignore"):
        low = np.nanargmin(np.where(np.isnan(finite), np.inf, finite), axis=1)
        high = np.nanargmax(np.where(np.isnan(finite), -np.inf, finite), axis=1)
    rows = np.arange(buckets)
    first = np.minimum(low, high)
    second = np.maximum(low, high)
    t_out = np.stack([tt[rows, first], tt[rows, second]], axis=1).reshape(-1)
    y_out = np.stack([yy[rows, first], yy[rows, second]], axis=1).reshape(-1)
    return np.concatenate([t_out, t[usable:]]), np.concatenate([y_out, y[usable:]])


def _shade(ax: Any, events: Sequence[tuple[int, float]], t_end: float, origin: float = 0.0) -> None:
    times = sorted({phase: t for phase, t in events if phase >= 1}.items())
    for index, (_phase, start) in enumerate(times):
        end = times[index + 1][1] if index + 1 < len(times) else None
        if end is None:
            ax.axvline(start - origin, color="0.5", linewidth=0.8, linestyle=":")
            continue
        ax.axvspan(start - origin, end - origin, color=_PHASE_COLOURS[index % 5], alpha=0.6, lw=0)
    if times:
        ax.axvline(times[0][1] - origin, color="0.3", linewidth=0.8)


def _t0(series: dict[str, Any]) -> float:
    times = [t for phase, t in series["events"] if phase == 1]
    return min(times) if times else float(series["t_s"][0])


def _plot(ax: Any, series: dict[str, Any], key: str, scale: float, trace: tuple[str, Any], *,
          origin: float = 0.0, window: tuple[float, float] | None = None,
          t_scale: float = 1.0) -> None:  # fmt: skip
    """Plot one series; ``window`` is in the plotted time units ((t - origin) * t_scale)."""
    t = (series["t_s"] - origin) * t_scale
    y = series[key] * scale
    if window is not None:
        keep = (t >= window[0]) & (t <= window[1])
        t, y = t[keep], y[keep]
    tt, yy = _envelope(t, y)
    label, style = trace
    ax.plot(tt, yy, linewidth=1.0, label=label, **style)


def _figure(width: float, height: float, **margins: float) -> Any:
    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    fig.subplots_adjust(**{"left": 0.08, "right": 0.98, "bottom": 0.1, "top": 0.92, **margins})
    return fig


def _finish(fig: Any, path: Path) -> str:
    fig.savefig(path, dpi=DPI, pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL})
    return path.name


def write_figures(
    out_dir: Path, runs: Sequence[dict[str, Any]], labels: Sequence[str]
) -> list[str]:
    """Write the PNG figures for one run (or two overlaid); return their file names.

    Titles sit at a fixed height above their axes (``axes.titley``): matplotlib's automatic
    title placement measures every axis' tick labels once more per draw.
    """
    return write_some_figures(out_dir, runs, labels, range(len(FIGURES)))


def write_some_figures(
    out_dir: Path, runs: Sequence[dict[str, Any]], labels: Sequence[str], which: Iterable[int]
) -> list[str]:
    """Write the figures ``FIGURES[i]`` for i in ``which``; return their file names."""
    context = _Context(runs, labels)
    with matplotlib.rc_context({"axes.titley": 1.0}):
        return [FIGURES[index][1](out_dir, context) for index in which]


class _Context:
    """What every figure draws from: the runs, their labels, the base run's t0 and end."""

    def __init__(self, runs: Sequence[dict[str, Any]], labels: Sequence[str]) -> None:
        self.runs = runs
        self.labels = labels
        self.base = runs[0]
        self.t0 = _t0(self.base)
        self.t_end = float(self.base["t_s"][-1])


def _disturbance_figure(out_dir: Path, c: _Context) -> str:
    """Fig. 5: coefficient increments during the separation, and alpha with interference."""
    runs, labels, base, t0, t_end = c.runs, c.labels, c.base, c.t0, c.t_end
    fig = _figure(10, 9, bottom=0.06, top=0.96, hspace=0.45, wspace=0.2)
    axes = fig.subplots(3, 2)
    window_ms = (-20.0, 320.0)
    for ax, key, title in zip(
        axes.flat,
        ("delta_c_l", "delta_c_y", "delta_c_d", "delta_c_mz"),
        ("(a) lift coefficient increment", "(b) lateral force coefficient increment",
         "(c) drag coefficient increment", "(d) pitching moment coefficient increment"),
        strict=False,
    ):  # fmt: skip
        for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
            _plot(
                ax,
                series,
                key,
                1.0,
                (label, style),
                origin=_t0(series),
                window=window_ms,
                t_scale=1e3,
            )
        _shade(ax, [(p, (t - t0) * 1e3) for p, t in base["events"]], t_end)
        ax.set_title(title)
        ax.set_xlabel("time since t0 [ms]")
        ax.set_xlim(*window_ms)
        ax.grid(alpha=0.3)
    alpha_ax = axes.flat[4]
    for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
        _plot(
            alpha_ax,
            series,
            "alpha_rad",
            DEG,
            (label, style),
            origin=_t0(series),
            window=(-0.2, 2.0),
        )
    _shade(alpha_ax, [(p, t - t0) for p, t in base["events"]], t_end)
    alpha_ax.set_title("(e) angle of attack with interference")
    alpha_ax.set_xlabel("time since t0 [s]")
    alpha_ax.set_ylabel("alpha [deg]")
    alpha_ax.grid(alpha=0.3)
    axes.flat[5].axis("off")
    if len(runs) > 1:
        axes.flat[0].legend()
    return _finish(fig, out_dir / "fig5_disturbance.png")


def _response_figure(out_dir: Path, c: _Context) -> str:
    """Figs 8-10: state responses over the whole run."""
    runs, labels, base, t_end = c.runs, c.labels, c.base, c.t_end
    fig = _figure(10, 7, bottom=0.08, top=0.95, hspace=0.2)
    axes = fig.subplots(2, 1, sharex=True)
    for ax, key, ylabel, title in (
        (axes[0], "omega_z_rad_s", "omega_z [deg/s]", "(a) pitch rate"),
        (axes[1], "alpha_rad", "alpha [deg]", "(b) angle of attack"),
    ):
        for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
            _plot(ax, series, key, DEG, (label, style))
        _shade(ax, base["events"], t_end)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(alpha=0.3)
    axes[1].set_xlabel("t [s]")
    axes[0].legend(loc="upper right")
    return _finish(fig, out_dir / "fig8_response.png")


def _separation_figure(out_dir: Path, c: _Context) -> str:
    """Fig. 11: the separation enlarged."""
    runs, labels, base, t0, t_end = c.runs, c.labels, c.base, c.t0, c.t_end
    fig = _figure(10, 4.5, left=0.1)
    ax = fig.subplots()
    for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
        _plot(ax, series, "omega_z_rad_s", DEG, (label, style), window=(t0 - 0.2, t0 + 2.0))
    _shade(ax, base["events"], t_end)
    ax.set_xlim(t0 - 0.2, t0 + 2.0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("omega_z [deg/s]")
    ax.set_title("pitch rate through the fairing separation (enlarged)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    return _finish(fig, out_dir / "fig11_separation.png")


def _elevator_figure(out_dir: Path, c: _Context) -> str:
    """The elevator: actuator, command and the saturation limit."""
    runs, labels, base, t_end = c.runs, c.labels, c.base, c.t_end
    fig = _figure(10, 4.5, left=0.1)
    ax = fig.subplots()
    for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
        _plot(ax, series, "delta_e_rad", DEG, (f"{label}: actuator", style))
        _plot(ax, series, "command_rad", DEG, (f"{label}: command", {**style, "alpha": 0.5}))
    limit = base["u_limit_rad"]
    if math.isfinite(limit):
        for sign in (-1, 1):
            ax.axhline(sign * limit * DEG, color="k", linewidth=0.8, linestyle="--")
    _shade(ax, base["events"], t_end)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("delta_e [deg]")
    ax.set_title("elevator deflection (dashed: saturation)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize="small")
    return _finish(fig, out_dir / "elevator.png")


def _lyapunov_figure(out_dir: Path, c: _Context) -> str:
    """V(x), log scale, with the decay bound on the checked stretches and the ISS bounds."""
    runs, labels, base, t_end = c.runs, c.labels, c.base, c.t_end
    fig = _figure(10, 4.5, left=0.1)
    ax = fig.subplots()
    for series, label, style in zip(runs, labels, _RUN_STYLES, strict=False):
        v = np.where(series["lyapunov"] > 0, series["lyapunov"], np.nan)
        _plot(ax, {**series, "v": v}, "v", 1.0, (f"{label}: V(x)", style))
        bound = np.where(series["bound"] > 0, series["bound"], np.nan)
        _plot(ax, {**series, "b": bound}, "b", 1.0, (f"{label}: decay bound",
              {"color": style["color"], "linestyle": ":", "alpha": 0.8}))  # fmt: skip
        iss = series.get("iss_bound")
        if iss is not None and np.any(iss > 0):
            iss_v = np.where(iss > 0, iss, np.nan)
            _plot(ax, {**series, "i": iss_v}, "i", 1.0, (f"{label}: ISS bound (loads + drift)",
                  {"color": style["color"], "linestyle": "--", "alpha": 0.6}))  # fmt: skip
        drift = series.get("iss_drift_bound")
        if drift is not None and np.any(drift > 0):
            drift_v = np.where(drift > 0, drift, np.nan)
            _plot(ax, {**series, "d": drift_v}, "d", 1.0, (f"{label}: ISS bound (drift only)",
                  {"color": style["color"], "linestyle": "-.", "alpha": 0.6}))  # fmt: skip
        bad = series["violation"]
        if np.any(bad):
            ax.plot(series["t_s"][bad], v[bad], ".", color="red", markersize=2,
                    label=f"{label}: decay-bound violation")  # fmt: skip
        iss_bad = series.get("iss_violation")
        if iss_bad is not None and np.any(iss_bad):
            ax.plot(series["t_s"][iss_bad], v[iss_bad], "x", color="black", markersize=3,
                    label=f"{label}: ISS-bound violation")  # fmt: skip
    _shade(ax, base["events"], t_end)
    ax.set_yscale("log")
    # decade labels as 1e-05 (no mathtext to parse) and no minor ticks: a log axis over many
    # decades otherwise makes ~100 minor tick artists, most of the figure's drawing time
    ax.yaxis.set_major_formatter(LogFormatter(labelOnlyBase=True))
    ax.yaxis.set_minor_locator(NullLocator())
    ax.set_xlabel("t [s]")
    ax.set_ylabel("V = z^T P z, z = [x - x0, xi]")
    ax.set_title("Lyapunov function along the flight")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    return _finish(fig, out_dir / "lyapunov.png")


#: The figures, in report order: (file name, drawing function).
FIGURES: tuple[tuple[str, Callable[[Path, _Context], str]], ...] = (
    ("fig5_disturbance.png", _disturbance_figure),
    ("fig8_response.png", _response_figure),
    ("fig11_separation.png", _separation_figure),
    ("elevator.png", _elevator_figure),
    ("lyapunov.png", _lyapunov_figure),
)
