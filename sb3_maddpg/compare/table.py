"""The comparison's tables: mean, std and bootstrap confidence interval over seeds of each metric, written as
results.csv and results.md; every seed's value, written as results_long.csv; and the best controller of a
comparison (the one the per-light heat-map sets against fixed-time)."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sb3_maddpg.common.utils import write_text_atomic
from sb3_maddpg.compare.folder import ComparisonFolder
from sb3_maddpg.compare.statistics import BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, CONFIDENCE, bootstrap_ci, mean_std
from sb3_maddpg.validation import BEST_MODEL

# (evaluate()'s key, results.csv prefix, results.md header, number format)
METRICS = (
    ("queue_mean", "queue", "average queue (veh/lane)", ".2f"),
    ("delay_mean", "delay", "average delay (s/veh)", ".2f"),
    ("trips_completed", "trips_completed", "trips completed", ".1f"),
    ("duration_mean", "duration", "trip time (s)", ".1f"),
    ("waiting_mean", "waiting", "waiting time (s)", ".1f"),
)
# SUMO's emission device, in the same format, after the columns above. Evaluations made before it was
# on lack them: their cells show MISSING, and a seed without them still counts (they decide no divergence).
EMISSION_METRICS = (
    ("co2_g_per_veh", "co2", "CO2 (g/veh)", ".1f"),
    ("fuel_ml_per_veh", "fuel", "fuel (ml/veh)", ".1f"),
    ("nox_mg_per_veh", "nox", "NOx (mg/veh)", ".1f"),
)
CSV_FIELDS = (
    "controller",
    "n_seeds",
    *(f"{p}_{s}" for _, p, _, _ in METRICS for s in ("mean", "std")),
    "status",
    *(f"{p}_{s}" for _, p, _, _ in EMISSION_METRICS for s in ("mean", "std")),  # appended: older readers keep their columns
)
RESULTS_CSV, RESULTS_LONG_CSV, RESULTS_MD = "results.csv", "results_long.csv", "results.md"
# results_long.csv: one row per controller, seed and metric (evaluate()'s key), in the table's order.
LONG_FIELDS = ("scenario", "controller", "seed", "metric", "value", "status")
MISSING = "\u2013"  # an en dash, as the docs' tables show a missing number


def _finite(value: Any) -> float:
    return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else math.nan


def is_scored(result: Mapping[str, Any] | None) -> bool:
    """Whether an evaluation counts in the table: it exists (the training did not diverge) and every
    :data:`METRICS` entry is a finite number.

    :param result: evaluate()'s result (as read back from JSON), or None
    """
    return result is not None and all(math.isfinite(_finite(result.get(k))) for k, *_ in METRICS)


def summarize(results: Mapping[str, Mapping[int, Mapping[str, Any] | None]]) -> list[dict[str, Any]]:
    """The rows of the table: mean, std and confidence interval over the seeds that did not diverge.

    A seed counts as diverged when its result is None (the training diverged) or any of
    :data:`METRICS` is missing or NaN. std is the sample standard deviation (0 for a single seed);
    ``<prefix>_ci_low`` and ``<prefix>_ci_high`` bound the mean's
    :func:`~sb3_maddpg.compare.statistics.bootstrap_ci` (the mean itself for a single seed).
    An :data:`EMISSION_METRICS` entry is NaN unless every seed that counts has it (older evaluations
    lack them), so that each column covers the row's seeds.

    :param results: controller -> seed -> evaluate()'s result (as read back from JSON) or None
    """
    rows = []
    for controller, per_seed in results.items():
        good = {s: r for s, r in per_seed.items() if is_scored(r)}
        bad = [s for s in per_seed if s not in good]
        row: dict[str, Any] = {"controller": controller, "n_seeds": len(good)}
        for key, prefix, _, _ in (*METRICS, *EMISSION_METRICS):
            values = np.array([_finite(r.get(key)) for r in good.values()])
            complete = np.isfinite(values).all()
            row[f"{prefix}_mean"], row[f"{prefix}_std"] = mean_std(values) if complete else (math.nan,) * 2
            row[f"{prefix}_ci_low"], row[f"{prefix}_ci_high"] = bootstrap_ci(values) if complete else (math.nan,) * 2
        row["status"] = _row_status(per_seed, bad, good)
        rows.append(row)
    return rows


FAILED = "failed"  # the key of a failed task's result: {"failed": "what went wrong"}


def is_failed(result: Mapping[str, Any] | None) -> bool:
    """Whether a seed's result is a task that failed in a parallel run (``{"failed": message}``: a worker
    raised or was killed; the next call runs it again), rather than an evaluation.

    :param result: as :func:`summarize` takes it
    """
    return isinstance(result, Mapping) and FAILED in result


def _seed_status(result: Mapping[str, Any] | None) -> str:
    return "ok" if is_scored(result) else ("failed" if is_failed(result) else "diverged")


def _row_status(per_seed: Mapping[int, Mapping[str, Any] | None], bad: list[int], good: Mapping[int, Any]) -> str:
    """``ok``; ``diverged`` or ``failed`` (every seed); else what went wrong on which seeds, ``; ``-joined."""
    parts = []
    for what in ("diverged", "failed"):
        seeds = [s for s in bad if _seed_status(per_seed[s]) == what]
        if seeds and not good and len(seeds) == len(bad):
            return what
        if seeds:
            parts.append(f"{what} on seed{'s' if len(seeds) > 1 else ''} {', '.join(map(str, seeds))}")
    return "; ".join(parts) or "ok"


def _csv_value(value: Any) -> Any:
    return "" if isinstance(value, float) and math.isnan(value) else (f"{value:.6g}" if isinstance(value, float) else value)


def format_cell(row: Mapping[str, Any], prefix: str, fmt: str) -> str:
    """``mean ± std`` of one metric of a table row; ``diverged`` when no seed gave a value, :data:`MISSING` when
    the seeds that count lack it (an emission metric of older evaluations).

    :param row: from :func:`summarize`
    :param prefix: the metric's results.csv prefix (``queue``, ``delay``, ``co2``, ...)
    :param fmt: the number format
    """
    mean, std = row[f"{prefix}_mean"], row[f"{prefix}_std"]
    if math.isnan(mean):
        return ("failed" if row["status"] == "failed" else "diverged") if not row["n_seeds"] else MISSING
    return f"{mean:{fmt}} ± {std:{fmt}}"


def format_interval(row: Mapping[str, Any], prefix: str, fmt: str) -> str:
    """``mean [low, high]`` of one metric of a table row, the bracket its bootstrap confidence interval;
    ``mean [n/a]`` for a single seed (whose interval would be the mean itself: no measure of the spread);
    ``diverged`` and :data:`MISSING` as :func:`format_cell` gives them.

    :param row: from :func:`summarize`
    :param prefix: the metric's results.csv prefix (``queue``, ``delay``, ``co2``, ...)
    :param fmt: the number format
    """
    mean = row[f"{prefix}_mean"]
    if math.isnan(mean):
        return ("failed" if row["status"] == "failed" else "diverged") if not row["n_seeds"] else MISSING
    if row["n_seeds"] < 2:
        return f"{mean:{fmt}} [n/a]"
    return f"{mean:{fmt}} [{row[f'{prefix}_ci_low']:{fmt}}, {row[f'{prefix}_ci_high']:{fmt}}]"


def interval_caption() -> str:
    """What the brackets of :func:`table_markdown` are, for the line above the table."""
    return (
        f"Mean over seeds [{CONFIDENCE:.0%} confidence interval: percentile bootstrap of the mean over seeds, "
        f"{BOOTSTRAP_RESAMPLES:,} resamples, numpy seed {BOOTSTRAP_SEED}; n/a: a single seed]"
    )


def table_markdown(rows: Sequence[Mapping[str, Any]]) -> str:
    """The table as Markdown: one row per controller, each metric as ``mean [95% CI]`` (:func:`format_interval`).

    :param rows: from :func:`summarize`
    """
    metrics = (*METRICS, *EMISSION_METRICS)
    header = ["controller", *(title for _, _, title, _ in metrics), "seeds", "status"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row["controller"], *(format_interval(row, prefix, fmt) for _, prefix, _, fmt in metrics)]
        cells += [str(row["n_seeds"]), row["status"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _models_played(folder: ComparisonFolder, settings: Mapping[str, Any]) -> str:
    """Which model file of each learner's runs was evaluated, as a sentence."""
    if not settings.get("load_best"):
        return "Each learner is evaluated by its final model (model.zip). "
    best = {
        algo: [seed for seed in settings["seeds"] if folder.policy(algo, seed, True).name == BEST_MODEL]
        for algo in settings["learners"]
    }
    chosen = [f"{a} (seeds {', '.join(map(str, s))})" for a, s in best.items() if s]
    if not chosen:
        return "Each learner is evaluated by its final model (model.zip). "
    return f"Validated best models (best_model.zip) are evaluated for {'; '.join(chosen)}, final models for the rest. "


def write_table(folder: ComparisonFolder, rows: Sequence[Mapping[str, Any]], settings: Mapping[str, Any]) -> tuple[Path, Path]:
    """Write results.csv and results.md; return their paths.

    :param folder: the comparison's files
    :param rows: from :func:`summarize`
    :param settings: from :func:`~sb3_maddpg.compare.settings.resolve_settings`
    """
    buf = io.StringIO()  # written in one piece, atomically
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_FIELDS)
    writer.writerows([_csv_value(row[f]) for f in CSV_FIELDS] for row in rows)
    csv_path = write_text_atomic(folder.root / RESULTS_CSV, buf.getvalue())
    seeds = ", ".join(map(str, settings["seeds"]))
    learners = ", ".join(settings["learners"]) or "none"
    env = ", ".join(f"{k}={v}" for k, v in settings["env_kwargs"].items()) or "the scenario's defaults"
    rule = settings["seed_rule"]
    md = (
        f"# Comparison on {settings['scenario']}\n\n"
        f"Seeds {seeds}. {rule[0].upper()}{rule[1:]}. "
        f"Learners ({learners}) trained for {settings['timesteps']} timesteps each. {_models_played(folder, settings)}"
        f"Every controller runs under the same env settings: {env} ({settings['env_kwargs_source']}). "
        f"The sample standard deviations are in {RESULTS_CSV}, every seed's value in {RESULTS_LONG_CSV}.\n\n"
        f"{interval_caption()}:\n\n"
        + table_markdown(rows)
        + "\naverage queue: halting vehicles per controlled incoming lane, over every second; average delay: "
        "tripinfo timeLoss + departDelay per vehicle, unfinished trips and vehicles that never entered included; "
        "trips completed: vehicles arrived in the episode; trip time and waiting time: tripinfo duration and "
        "waitingTime of the vehicles that entered; CO2, fuel and NOx: what SUMO's emission device (HBEFA classes) "
        f"reports per vehicle that entered (`{MISSING}`: evaluations made before it was on; delete their evals/ files "
        "to measure it). `diverged`: the training produced NaN, or the metrics are NaN; those seeds are left out of "
        "the mean and its interval (column `seeds`). With few seeds a bootstrap interval is too narrow rather than "
        "too wide (with two it runs from the one seed's value to the other's): read it as the seeds' spread, not as "
        "a test.\n"
    )
    return csv_path, write_text_atomic(folder.root / RESULTS_MD, md)


def _long_value(value: Any) -> Any:
    """A metric's value as the evaluation's JSON holds it (floats in full, by repr); empty where there is none."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return ""
    return value if isinstance(value, int) else repr(float(value))


def long_rows(results: Mapping[str, Mapping[int, Mapping[str, Any] | None]], scenario: str) -> list[list[Any]]:
    """Every seed's value of every table metric, in long form (:data:`LONG_FIELDS`).

    One row per controller, seed and metric (:data:`METRICS` then :data:`EMISSION_METRICS`, by evaluate()'s
    key), in the table's order. ``value`` is the evaluation's, empty where it has none (a diverged training,
    a NaN, an emission an older evaluation lacks); ``status`` is ``ok`` where the seed counts in the table
    (:func:`is_scored`), ``failed`` where its task failed (:func:`is_failed`), else ``diverged``.

    :param results: controller -> seed -> evaluate()'s result (as read back from JSON) or None
    :param scenario: the comparison's network, as its table names it
    """
    rows = []
    for controller, per_seed in results.items():
        for seed, result in per_seed.items():
            status = _seed_status(result)
            for key, *_ in (*METRICS, *EMISSION_METRICS):
                rows.append([scenario, controller, seed, key, _long_value((result or {}).get(key)), status])
    return rows


def write_long_table(
    folder: ComparisonFolder, results: Mapping[str, Mapping[int, Mapping[str, Any] | None]], settings: Mapping[str, Any]
) -> Path:
    """Write results_long.csv (:func:`long_rows`); return its path.

    :param folder: the comparison's files
    :param results: controller -> seed -> evaluate()'s result (as read back from JSON) or None
    :param settings: from :func:`~sb3_maddpg.compare.settings.resolve_settings`
    """
    buf = io.StringIO()  # written in one piece, atomically
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(LONG_FIELDS)
    writer.writerows(long_rows(results, settings["scenario"]))
    return write_text_atomic(folder.root / RESULTS_LONG_CSV, buf.getvalue())


def best_controller(rows: Sequence[Mapping[str, Any]], learners: Sequence[str]) -> str | None:
    """The learner of lowest mean delay among those with a seed that counts; without one, the controller
    of lowest mean delay other than fixed-time (its match); None if there is none.

    :param rows: from :func:`summarize`
    :param learners: the comparison's learners
    """
    scored = [r for r in rows if r["n_seeds"] and not math.isnan(r["delay_mean"])]
    candidates = [r for r in scored if r["controller"] in learners] or [r for r in scored if r["controller"] != "fixed"]
    return min(candidates, key=lambda r: r["delay_mean"])["controller"] if candidates else None
