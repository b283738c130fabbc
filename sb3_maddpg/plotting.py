"""The paper's Fig. 6(a)-(d): training curves, queue, delay and accumulated flow per controller.

Figures are drawn on matplotlib's Agg canvas directly (no pyplot), so plotting never changes the
backend of a notebook or script that imports this module. Each controller keeps one colour in
every figure: known names have a fixed colour, others take the remaining palette colours in the
order given.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from sb3_maddpg.controllers import CONTROLLERS

# tab10 colours: learners warm/blue, rule-based controllers muted.
KNOWN_COLORS = {
    "maddpg": "#d62728",
    "dqn": "#1f77b4",
    "idqn": "#17becf",
    "ddpg": "#ff7f0e",
    "fixed": "#7f7f7f",
    "max-pressure": "#2ca02c",
    "random": "#8c564b",
}
SPARE_COLORS = ("#9467bd", "#e377c2", "#bcbd22", "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173")
RULE_BASED = tuple(CONTROLLERS)  # drawn dashed
FIGURES = ("fig6a_training.png", "fig6b_queue.png", "fig6c_delay.png", "fig6d_flow.png")


def controller_colors(names: Sequence[str]) -> dict[str, str]:
    """One colour per controller, the same in every figure.

    :param names: the controllers of a comparison
    """
    spare = iter(SPARE_COLORS)
    return {n: KNOWN_COLORS[n] if n in KNOWN_COLORS else next(spare, "#000000") for n in names}


def _mean_std(runs: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Mean and std over runs, per index (runs cut to the shortest; NaN entries ignored)."""
    n = min(len(r) for r in runs)
    stack = np.array([np.asarray(r[:n], dtype=np.float64) for r in runs]).reshape(len(runs), n)
    with warnings.catch_warnings():  # a minute without any arrival is NaN in every run
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanmean(stack, axis=0), np.nanstd(stack, axis=0)


def _draw(ax: Axes, x: np.ndarray, runs: Sequence[np.ndarray], name: str, color: str) -> None:
    mean, std = _mean_std(runs)
    style = "--" if name in RULE_BASED else "-"
    marker = "o" if len(mean) <= 30 else None  # a short curve reads better with its points shown
    ax.plot(x[: len(mean)], mean, style, color=color, lw=1.8, marker=marker, ms=3.5, label=f"{name} (n={len(runs)})")
    if len(runs) > 1:
        ax.fill_between(x[: len(mean)], mean - std, mean + std, color=color, alpha=0.18, lw=0)


def _new_axes(title: str, xlabel: str, ylabel: str) -> tuple[Figure, Axes]:
    fig = Figure(figsize=(8, 4.8), dpi=120, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # episodes and minutes
    return fig, ax


def _save(fig: Figure, ax: Axes, path: Path, empty_text: str) -> Path:
    if ax.lines:
        ax.legend(loc="best", fontsize=9, title="mean ± std over n seeds", title_fontsize=8)
    else:
        ax.text(0.5, 0.5, empty_text, ha="center", va="center", transform=ax.transAxes, color="#555555")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.png")
    fig.savefig(tmp)
    tmp.replace(path)  # never a half-written figure
    return path


def plot_training(
    curves: Mapping[str, Sequence[tuple[np.ndarray, np.ndarray]]], path: Path, colors: Mapping[str, str], scenario: str
) -> Path:
    """Fig. 6(a): episode team reward vs training episode, mean over seeds with a ±std band.

    :param curves: learner -> per seed (episode numbers, episode rewards)
    :param path: the PNG to write
    :param colors: from :func:`controller_colors`
    :param scenario: for the title
    """
    fig, ax = _new_axes(
        f"Fig. 6(a) Training curves on {scenario}", "training episode", "episode team reward (sum over agents and steps)"
    )
    for name, runs in curves.items():
        runs = [r for r in runs if len(r[0])]
        if runs:
            longest = max(runs, key=lambda r: len(r[0]))[0]
            _draw(ax, longest, [r[1] for r in runs], name, colors[name])
    return _save(fig, ax, path, "no learner in this comparison (or no finished episode)")


def plot_series(
    series: Mapping[str, Sequence[Sequence[Mapping[str, float | None]]]],
    key: str,
    path: Path,
    colors: Mapping[str, str],
    title: str,
    ylabel: str,
) -> Path:
    """A per-minute evaluation series per controller, mean over seeds with a ±std band.

    :param series: controller -> per seed the ``series`` of evaluate()'s result
    :param key: the series entry to plot (``queue_mean``, ``delay_mean``, ``arrived_cumulative``)
    :param path: the PNG to write
    :param colors: from :func:`controller_colors`
    :param title: the figure's title
    :param ylabel: the y axis label, with its unit
    """
    fig, ax = _new_axes(title, "time (min)", ylabel)
    for name, runs in series.items():
        if runs:
            values = [np.array([np.nan if m[key] is None else m[key] for m in run], dtype=np.float64) for run in runs]
            _draw(ax, np.array([m["minute"] for m in runs[0]]), values, name, colors[name])
    return _save(fig, ax, path, "no evaluation to plot")


def plot_comparison(
    out_dir: Path,
    curves: Mapping[str, Sequence[tuple[np.ndarray, np.ndarray]]],
    series: Mapping[str, Sequence[Sequence[Mapping[str, float | None]]]],
    *,
    scenario: str,
    controllers: Sequence[str],
) -> dict[str, Path]:
    """Write the four figures of a comparison into ``out_dir``; return their paths by name.

    :param out_dir: the comparison's folder
    :param curves: learner -> per seed (episode numbers, episode rewards)
    :param series: controller -> per seed evaluate()'s per-minute ``series``
    :param scenario: for the titles
    :param controllers: every controller of the comparison (fixes the colours)
    """
    colors = controller_colors(controllers)
    out = Path(out_dir)
    a, b, c, d = (out / name for name in FIGURES)
    return {
        "fig6a": plot_training(curves, a, colors, scenario),
        "fig6b": plot_series(
            series, "queue_mean", b, colors, f"Fig. 6(b) Average queue length on {scenario}", "average queue (veh/lane)"
        ),
        "fig6c": plot_series(
            series,
            "delay_mean",
            c,
            colors,
            f"Fig. 6(c) Average delay on {scenario} (vehicles arrived in each minute)",
            "average delay (s/veh)",
        ),
        "fig6d": plot_series(
            series,
            "arrived_cumulative",
            d,
            colors,
            f"Fig. 6(d) Accumulated output flow on {scenario}",
            "trips completed, accumulated (veh)",
        ),
    }
