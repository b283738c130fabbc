"""The paper's Fig. 6(a)-(d): training curves, queue, delay and accumulated flow per controller; and a
comparison's per-light delay heat-map (fixed-time against the best learner, with its worst approaches).

Figures are drawn on matplotlib's Agg canvas directly (no pyplot), so plotting never changes the
backend of a notebook or script that imports this module. Each controller keeps one colour in
every figure: known names have a fixed colour, others take the remaining palette colours in the
order given.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import matplotlib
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
PER_LIGHT_FIGURE = "per_light_delay.png"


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
    return _write(fig, path)


def _write(fig: Figure, path: Path, description: str | None = None) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.png")
    fig.savefig(tmp, metadata={"Description": description} if description else None)  # a PNG text chunk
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


def _nanmean(values: Sequence[float | None]) -> float:
    finite = [float(v) for v in values if v is not None and not math.isnan(float(v))]  # NaN is null in the JSON
    return float(np.mean(finite)) if finite else math.nan


def per_light_means(runs: Sequence[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per light: the mean over seeds of its ``delay_mean`` and of each approach's, and its worst
    approach, the one of highest mean delay (None where no approach saw a vehicle).

    :param runs: per seed, the ``per_light`` entry of an evaluation's result
        (:mod:`sb3_maddpg.evaluation.per_light`)
    """
    means: dict[str, dict[str, Any]] = {}
    for tls in dict.fromkeys(t for run in runs for t in run):
        seen = [run[tls] for run in runs if tls in run]
        edges = dict.fromkeys(e for light in seen for e in light.get("approaches", {}))
        approaches = {e: _nanmean([li["approaches"][e]["delay_mean"] for li in seen if e in li["approaches"]]) for e in edges}
        delays = {e: d for e, d in approaches.items() if not math.isnan(d)}
        means[tls] = {
            "delay_mean": _nanmean([li["delay_mean"] for li in seen]),
            "approaches": approaches,
            "worst_approach": max(delays, key=delays.get) if delays else None,
        }
    return means


def _short(name: str, width: int) -> str:
    """A SUMO id cut to ``width`` characters in its middle (joined clusters' ids run to hundreds; their ends differ)."""
    head = (width - 1) // 2
    return name if len(name) <= width else f"{name[:head]}\u2026{name[len(name) - (width - 1 - head) :]}"


def plot_per_light_delay(
    path: Path,
    per_light: Mapping[str, Sequence[Mapping[str, Any]]],
    *,
    worst_of: str | None,
    best_label: str,
    scenario: str,
) -> Path:
    """A heat-map of each light's average delay (rows) per controller (columns), mean over seeds and
    annotated, with a last column of ``worst_of``'s worst approach per light (its edge and delay, on the
    same colour scale): an approach starved while the light's mean looks fine stands out. The PNG's
    ``Description`` names the rows and columns (``rows: A0, A1; columns: fixed, ...``).

    :param path: the PNG to write
    :param per_light: controller -> per seed the ``per_light`` entry of its evaluation (controllers
        without any, e.g. evaluations made before they were recorded, are left out)
    :param worst_of: the controller whose worst approaches get the last column (None: no such column)
    :param best_label: what ``worst_of`` is, for its column (``"best learner"``, ``"best controller"``)
    :param scenario: for the title
    """
    means = {c: per_light_means(runs) for c, runs in per_light.items() if runs}
    lights = list(dict.fromkeys(t for m in means.values() for t in m))
    columns = [
        (f"{c}\n({best_label}, n={len(per_light[c])})" if c == worst_of else f"{c}\n(n={len(per_light[c])})") for c in means
    ]
    values = [[means[c].get(t, {}).get("delay_mean", math.nan) for c in means] for t in lights]
    worst = means.get(worst_of, {}) if worst_of is not None else {}
    if worst:
        columns.append(f"{worst_of}:\nworst approach")
        for row, tls in zip(values, lights):
            edge = worst.get(tls, {}).get("worst_approach")
            row.append(worst[tls]["approaches"][edge] if edge is not None else math.nan)
    fig = Figure(figsize=(2.4 + 2.0 * max(len(columns), 1), max(3.0, 1.8 + 0.42 * len(lights))), dpi=120, layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.set_title(f"Average delay per light on {scenario}\n(s/veh, mean over seeds)", fontsize=11)
    if not lights:
        ax.set_axis_off()
        ax.text(
            0.5,
            0.5,
            "no per-light figures in these evaluations (made before they were recorded):\ndelete evals/ to evaluate again",
            ha="center",
            va="center",
            transform=ax.transAxes,
            color="#555555",
        )
        return _write(fig, path, "rows: none; columns: none")
    grid = np.ma.masked_invalid(np.array(values, dtype=np.float64))
    cmap = matplotlib.colormaps["YlOrRd"].with_extremes(bad="#dddddd")  # grey: no vehicle on that light
    top = float(grid.max()) if grid.count() else 1.0
    image = ax.imshow(grid, cmap=cmap, vmin=0.0, vmax=max(top, 1e-9), aspect="auto")
    fig.colorbar(image, ax=ax, label="average delay (s/veh)", shrink=0.9)
    ax.set_xticks(range(len(columns)), columns, fontsize=8)
    ax.set_yticks(range(len(lights)), [_short(t, 30) for t in lights], fontsize=8)
    ax.set_ylabel("traffic light")
    ax.tick_params(top=True, bottom=False, labeltop=True, labelbottom=False)
    for i, tls in enumerate(lights):
        for j, value in enumerate(values[i]):
            text = "\u2013" if math.isnan(value) else f"{value:.1f}"
            if worst and j == len(columns) - 1 and not math.isnan(value):
                text = f"{_short(worst[tls]['worst_approach'], 22)}\n{value:.1f}"
            dark = not math.isnan(value) and value > 0.6 * top
            ax.text(j, i, text, ha="center", va="center", fontsize=7, color="white" if dark else "black")
    if worst:
        ax.axvline(len(columns) - 1.5, color="white", lw=4)  # the worst approaches apart from the lights' means
    names = [*means, *([f"{worst_of} worst approach"] if worst else [])]
    return _write(fig, path, f"rows: {', '.join(lights)}; columns: {', '.join(names)}")
