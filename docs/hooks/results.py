"""Result tables rendered from committed result files, so that the pages cannot drift from the runs.

A page (or README.md) holds blocks ``<!-- results:NAME -->`` ... ``<!-- /results:NAME -->``; the
text between the markers is the rendering of NAME from the files in ``docs/results/data/``:

- ``rule-based``: ``evaluate/<scenario>-<controller>-seed0.json`` of the rule-based controllers, each
  written by ``sb3-maddpg evaluate --scenario S --controller C --seed 0 --json FILE``;
- ``network:<scenario>``: the comparison table of one network: fixed-time and max-pressure from
  ``compare/<scenario>/results.csv`` (``sb3-maddpg compare ... --algos fixed,max-pressure``), MADDPG
  from the shipped policies' evaluations ``evaluate/<scenario>-pretrained-maddpg-seed<S>.json``, and
  the other learners from ``recorded/<scenario>.csv`` (numbers of trainings that are not kept);
- ``pretrained:<scenario>``: each shipped seed's delay as its manifest (``pretrained/<scenario>/maddpg.yml``)
  recorded it beside today's evaluation;
- ``summary``: README's table, MADDPG against the best of our other controllers and RESCO's best;
- ``resco``: RESCO's published delays, ``resco.csv``;
- ``notebook``: Fig. 6 as the executed ``notebooks/compare.ipynb`` shows it (the images are taken out of
  the notebook at build time, by ``on_files``).

The mkdocs build (this module is a hook) renders every block afresh; ``python docs/hooks/results.py``
writes the renderings into README.md and docs/*.md, and ``tests/test_docs.py`` checks that the
committed text equals them. Only the standard library and PyYAML are used.
"""

from __future__ import annotations

import csv
import json
import math
import re
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "results" / "data"
PRETRAINED = ROOT / "pretrained"
BLOCK = re.compile(r"(<!-- results:(?P<name>[\w:-]+) -->\n)(?P<body>.*?)(<!-- /results:(?P=name) -->)", re.S)

RULE_BASED = ("fixed", "max-pressure", "random")
LEARNERS = ("dqn", "idqn", "ddpg")
SEEDS = (0, 1, 2)
# (key in evaluate's JSON, prefix in compare's results.csv, column title, format, lower is better)
METRICS = (
    ("queue_mean", "queue", "average queue (veh/lane)", ".2f", True),
    ("delay_mean", "delay", "average delay (s/veh)", ".2f", True),
    ("trips_completed", "trips_completed", "trips completed", ".1f", False),
    ("duration_mean", "duration", "trip time (s)", ".1f", True),
    ("waiting_mean", "waiting", "waiting time (s)", ".1f", True),
)
LABELS = {"dqn": "dqn (centralized)", "idqn": "idqn (shared)", "ddpg": "ddpg (shared)"}
NO_NUMBER = "\u2013"  # an en dash, where a table has no number
NAMES = {"fixed": "fixed-time", "max-pressure": "max-pressure", "dqn": "DQN", "idqn": "IDQN", "ddpg": "DDPG"}
# Where each kind of row comes from, as the note under a network's table says it.
SOURCE_NOTE = {
    "compare": "`sb3-maddpg compare --scenario {s} --algos fixed,max-pressure --seeds 0,1,2 "
    "--out docs/results/data/compare/{s}` ([results.csv](results/data/compare/{s}/results.csv))",
    "pretrained": "the shipped policies, `sb3-maddpg evaluate --scenario {s} --controller pretrained:maddpg --seed S "
    "--json docs/results/data/evaluate/{s}-pretrained-maddpg-seedS.json` for S in 0, 1, 2",
    "recorded": "the learners of the recorded comparison (its command is below the table); their trainings are not kept "
    "([recorded/{s}.csv](results/data/recorded/{s}.csv))",
}


def _rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def read_evaluation(scenario: str, controller: str, seed: int) -> dict[str, Any]:
    """One ``sb3-maddpg evaluate --json`` file.

    :param scenario: the scenario's name
    :param controller: ``fixed``, ``max-pressure``, ``random`` or ``pretrained:maddpg``
    :param seed: the episode's seed
    """
    path = DATA / "evaluate" / f"{scenario}-{controller.replace(':', '-')}-seed{seed}.json"
    result = json.loads(path.read_text())
    if (result["scenario"], result["controller"], result["seed"]) != (scenario, controller, seed):
        raise ValueError(f"{_rel(path)} holds {result['controller']} on {result['scenario']}, seed {result['seed']}")
    return result


def read_csv_rows(path: Path) -> dict[str, dict[str, Any]]:
    """controller -> row of a results.csv (``sb3-maddpg compare``'s format), numbers as floats."""
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for row in rows:
        out[row["controller"]] = {
            k: (v if k in ("controller", "status") else float(v) if v != "" else math.nan) for k, v in row.items()
        }
    return out


def summarize(results: Sequence[Mapping[str, Any]], controller: str) -> dict[str, Any]:
    """A results.csv-style row from evaluations: mean and sample std of each metric over the seeds."""
    row: dict[str, Any] = {"controller": controller, "n_seeds": float(len(results)), "status": "ok"}
    for key, prefix, *_ in METRICS:
        values = [float(r[key]) for r in results]
        mean = sum(values) / len(values)
        row[f"{prefix}_mean"] = mean
        row[f"{prefix}_std"] = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return row


def network_rows(scenario: str) -> list[tuple[str, dict[str, Any]]]:
    """(source, row) of every controller of a network's comparison, in the table's order."""
    rows: list[tuple[str, dict[str, Any]]] = []
    fresh = read_csv_rows(DATA / "compare" / scenario / "results.csv")
    rows += [("compare", fresh[c]) for c in RULE_BASED if c in fresh]
    recorded = read_csv_rows(DATA / "recorded" / f"{scenario}.csv")
    rows += [("recorded", recorded[c]) for c in LEARNERS if c in recorded]
    maddpg = [read_evaluation(scenario, "pretrained:maddpg", s) for s in SEEDS]
    rows.append(("pretrained", summarize(maddpg, "maddpg")))
    return rows


def _cell(row: Mapping[str, Any], prefix: str, fmt: str) -> str:
    mean, std = row[f"{prefix}_mean"], row[f"{prefix}_std"]
    return "diverged" if math.isnan(mean) else f"{mean:{fmt}} ± {std:{fmt}}"


def render_network(scenario: str) -> str:
    """The comparison table of one network, each row's source named under it."""
    rows = network_rows(scenario)
    best = {}
    for _, prefix, _, _, lower in METRICS:
        values = [round(r[f"{prefix}_mean"], 2) for _, r in rows if not math.isnan(r[f"{prefix}_mean"])]
        best[prefix] = min(values) if lower else max(values)
    header = ["controller", *(title for _, _, title, _, _ in METRICS), "source"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for source, row in rows:
        name = row["controller"]
        cells = [f"**{name}**" if name == "maddpg" else LABELS.get(name, name)]
        for _, prefix, _, fmt, _ in METRICS:
            text = _cell(row, prefix, fmt)
            cells.append(f"**{text}**" if round(row[f"{prefix}_mean"], 2) == best[prefix] else text)
        cells.append(source)
        lines.append("| " + " | ".join(cells) + " |")
    used = dict.fromkeys(source for source, _ in rows)
    lines.append("")
    lines += [f"- {source}: {SOURCE_NOTE[source].format(s=scenario)}" for source in used]
    return "\n".join(lines)


def render_rule_based() -> str:
    """Every rule-based evaluation file in one table, in the catalogue's order of the scenarios."""
    catalogue = yaml.safe_load((ROOT / "envs" / "scenarios.yml").read_text())
    order = list(catalogue)  # scenario name -> entry
    lines = [
        "| scenario | controller | delay (s/veh) | queue (veh/lane) | trips | trip time (s) | wait (s) | teleports |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for scenario in order:
        for controller in RULE_BASED:
            if not (DATA / "evaluate" / f"{scenario}-{controller}-seed0.json").exists():
                continue
            r = read_evaluation(scenario, controller, 0)
            lines.append(
                f"| {scenario} | {controller} | {r['delay_mean']:.2f} | {r['queue_mean']:.2f} | {r['trips_completed']} "
                f"| {r['duration_mean']:.1f} | {r['waiting_mean']:.1f} | {r['teleports']} |"
            )
    return "\n".join(lines)


def manifest(scenario: str) -> dict[str, Any]:
    """The shipped policies' manifest of a scenario."""
    return yaml.safe_load((PRETRAINED / scenario / "maddpg.yml").read_text())


def render_pretrained(scenario: str) -> str:
    """Each shipped seed's recorded delay (its manifest) beside today's evaluation of it."""
    recorded = manifest(scenario)
    lines = [
        "| seed | recorded in `maddpg.yml` (s/veh) | evaluated now (s/veh) | queue (veh/lane) | trips |",
        "|---|---|---|---|---|",
    ]
    for seed in recorded["seeds"]:
        r = read_evaluation(scenario, "pretrained:maddpg", seed)
        cells = [
            seed,
            f"{recorded['delay_mean'][seed]:.2f}",
            f"{r['delay_mean']:.2f}",
            f"{r['queue_mean']:.2f}",
            r["trips_completed"],
        ]
        lines.append("| " + " | ".join(map(str, cells)) + " |")
    lines += ["", f"Trained by: `{' '.join(str(recorded['command']).split())}`."]
    return "\n".join(lines)


def resco() -> dict[str, dict[str, float]]:
    """network -> controller -> RESCO's published average delay (``resco.csv``)."""
    with (DATA / "resco.csv").open(newline="") as f:
        return {row.pop("network"): {k: float(v) for k, v in row.items() if v not in ("", "-")} for row in csv.DictReader(f)}


SUMMARY_NETWORKS = ("cologne8", "grid4x4", "ingolstadt21", "paper-standin")


def render_summary() -> str:
    """README's table: per network, MADDPG, the best of our other controllers, and RESCO's best."""
    published = resco()
    lines = [
        "| network | MADDPG (ours) | best other controller (ours) | RESCO's best published |",
        "|---|---|---|---|",
    ]
    for scenario in SUMMARY_NETWORKS:
        rows = dict((r["controller"], r) for _, r in network_rows(scenario))
        maddpg = rows.pop("maddpg")
        name, other = min(rows.items(), key=lambda kv: kv[1]["delay_mean"])
        theirs = published.get(scenario)
        if theirs:
            best = min(theirs, key=theirs.__getitem__)
            theirs_text = f"{theirs[best]:.2f} ({best})"
        else:
            theirs_text = f"{NO_NUMBER} (not a RESCO network)"
        ours, base = _cell(maddpg, "delay", ".2f"), _cell(other, "delay", ".2f")
        if maddpg["delay_mean"] < other["delay_mean"]:
            ours = f"**{ours}**"
        else:
            base = f"**{base}**"
        lines.append(f"| {scenario} | {ours} | {base} ({NAMES.get(name, name)}) | {theirs_text} |")
    return "\n".join(lines)


def render_resco() -> str:
    """RESCO's published delays, ``resco.csv``."""
    with (DATA / "resco.csv").open(newline="") as f:
        rows = list(csv.reader(f))
    lines = ["| " + " | ".join(rows[0]) + " |", "|" + "---|" * len(rows[0])]
    lines += ["| " + " | ".join(cell if cell != "-" else NO_NUMBER for cell in row) + " |" for row in rows[1:]]
    return "\n".join(lines)


def render_notebook() -> str:
    """Fig. 6 as the executed notebook shows it, with the run it comes from."""
    titles = {
        "fig6a": "(a) episode team reward per training episode, mean over seeds ± 1 std",
        "fig6b": "(b) average queue per minute of the evaluation episode",
        "fig6c": "(c) mean delay of the vehicles that finished in each minute",
        "fig6d": "(d) accumulated finished trips",
    }
    lines = [f"From `notebooks/compare.ipynb` as committed; its run: {notebook_run()}.", ""]
    for key in notebook_figures():
        lines += [f"![Fig. 6{titles[key]}](results/{key}.png)", "", f"*Fig. 6{titles[key]}.*", ""]
    return "\n".join(lines).rstrip()


def render(name: str) -> str:
    """The Markdown of one block.

    :param name: ``rule-based``, ``summary``, ``resco``, ``notebook``, ``network:<scenario>`` or ``pretrained:<scenario>``
    """
    kind, _, arg = name.partition(":")
    if kind == "rule-based":
        return render_rule_based()
    if kind == "summary":
        return render_summary()
    if kind == "network":
        return render_network(arg)
    if kind == "pretrained":
        return render_pretrained(arg)
    if kind == "resco":
        return render_resco()
    if kind == "notebook":
        return render_notebook()
    raise ValueError(f"unknown results block {name!r}")


def fill(markdown: str) -> str:
    """The text with every results block rendered afresh."""
    return BLOCK.sub(lambda m: m.group(1) + render(m.group("name")) + "\n" + m.group(4), markdown)


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    """mkdocs event: render the page's results blocks from the files."""
    return fill(markdown)


NOTEBOOK = ROOT / "notebooks" / "compare.ipynb"
FIGURES = ("fig6a", "fig6b", "fig6c", "fig6d")


def notebook_figures() -> dict[str, bytes]:
    """Fig. 6 (a)-(d) as the executed notebooks/compare.ipynb shows them: figure key -> PNG bytes.

    A cell that displays ``result["files"]["fig6a"]`` holds that figure as its image output.
    """
    import base64

    cells = json.loads(NOTEBOOK.read_text())["cells"]
    figures = {}
    for cell in cells:
        source = "".join(cell.get("source", ""))
        for key in FIGURES:
            if f'"{key}"' in source:
                for output in cell.get("outputs", []):
                    png = output.get("data", {}).get("image/png")
                    if png:
                        figures[key] = base64.b64decode("".join(png) if isinstance(png, list) else png)
    return figures


def notebook_run() -> str:
    """The first line the executed notebook printed: the scenario, controllers, seeds and budget it ran."""
    for cell in json.loads(NOTEBOOK.read_text())["cells"]:
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream":
                text = "".join(output["text"])
                return text.splitlines()[0] if text.strip() else ""
    return ""


def on_files(files: Any, config: Any) -> Any:
    """mkdocs event: the notebook's Fig. 6 images become ``results/fig6*.png`` of the site (not committed twice)."""
    from mkdocs.structure.files import File

    for key, png in notebook_figures().items():
        files.append(File.generated(config, f"results/{key}.png", content=png))
    return files


def files_with_blocks() -> list[Path]:
    """README.md and the docs pages that hold results blocks."""
    candidates = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    return [p for p in candidates if BLOCK.search(p.read_text())]


if __name__ == "__main__":
    for path in files_with_blocks():
        text = path.read_text()
        new = fill(text)
        if new != text:
            path.write_text(new)
            print(f"updated {_rel(path)}")
    sys.exit(0)
