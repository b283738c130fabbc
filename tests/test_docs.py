"""The docs: README's length, the site's navigation, relative links, and result tables that match their files."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path
from types import ModuleType

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
README_MAX_LINES = 250


def _hook(name: str) -> ModuleType:
    """A docs hook (docs/hooks/NAME.py), imported as a plain module: it needs no mkdocs."""
    spec = importlib.util.spec_from_file_location(f"docs_hook_{name}", DOCS / "hooks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _mkdocs_config() -> dict:
    return yaml.safe_load((ROOT / "mkdocs.yml").read_text())


def _nav_pages(nav: list) -> list[str]:
    pages = []
    for entry in nav:
        for value in entry.values() if isinstance(entry, dict) else [entry]:
            pages += _nav_pages(value) if isinstance(value, list) else [value]
    return pages


def _pages() -> list[Path]:
    """Every Markdown page of the site (docs/, less the hooks)."""
    return sorted(p for p in DOCS.rglob("*.md") if "hooks" not in p.relative_to(DOCS).parts)


def _without_code(text: str) -> str:
    """The text less fenced code blocks and inline code, where a link is not a link."""
    text = re.sub(r"^(```|~~~).*?^\1", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "", text)


LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def test_readme_is_at_most_250_lines():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= README_MAX_LINES, f"README.md has {len(lines)} lines; move the rest into docs/"


def test_every_page_is_in_the_nav_and_every_nav_entry_exists():
    nav = _nav_pages(_mkdocs_config()["nav"])
    pages = {p.relative_to(DOCS).as_posix() for p in _pages()}
    assert sorted(pages - set(nav)) == [], "pages missing from mkdocs.yml's nav"
    assert sorted(set(nav) - pages) == [], "nav entries without a page"


def test_the_hooks_that_mkdocs_yml_names_exist():
    for hook in _mkdocs_config()["hooks"]:
        assert (ROOT / hook).is_file(), hook


@pytest.mark.parametrize(
    "page",
    [ROOT / "README.md", ROOT / "CHANGELOG.md", *_pages()],
    ids=lambda p: p.relative_to(ROOT).as_posix(),
)
def test_relative_links_resolve(page):
    generated = {f"results/{key}.png" for key in _hook("results").FIGURES}  # made by the build (on_files)
    broken = []
    for target in LINK.findall(_without_code(page.read_text())):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue  # a URL, or an anchor of the same page
        path = target.split("#", 1)[0]
        if page.parent == DOCS and path in generated:
            continue
        if not (page.parent / path).exists():
            broken.append(target)
    assert broken == [], f"{page.relative_to(ROOT)}: links to missing files"


def test_committed_result_tables_match_their_files():
    results = _hook("results")
    stale = [
        p.relative_to(ROOT).as_posix() for p in results.files_with_blocks() if results.fill(p.read_text()) != p.read_text()
    ]
    assert stale == [], "result tables differ from docs/results/data: run python docs/hooks/results.py"
    assert (ROOT / "README.md") in results.files_with_blocks()


def test_shipped_policies_evaluations_reproduce_their_manifests():
    results = _hook("results")
    for scenario in results.SUMMARY_NETWORKS:
        manifest = results.manifest(scenario)
        for seed in manifest["seeds"]:
            evaluated = results.read_evaluation(scenario, "pretrained:maddpg", seed)["delay_mean"]
            assert evaluated == pytest.approx(manifest["delay_mean"][seed], abs=0.005), (scenario, seed)


def test_the_cli_reference_covers_every_subcommand():
    from sb3_maddpg.cli import build_parser

    text = _hook("cli_reference").render()
    parser = build_parser()
    commands = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction").choices
    for name, sub in commands.items():
        assert f"## `sb3-maddpg {name}`" in text
        for action in sub._actions:
            for option in action.option_strings:
                if option not in ("-h", "--help"):
                    assert f"`{option}`" in text, (name, option)
    assert "<!-- cli-reference -->" in (DOCS / "cli.md").read_text()


@pytest.mark.parametrize("controller", ["fixed", "max-pressure", "random"])
def test_tiny_rule_based_results_are_todays(controller):
    """The committed evaluation files of the cheapest scenario still come out of the code (seconds each)."""
    from sb3_maddpg.evaluation import evaluate

    recorded = _hook("results").read_evaluation("tiny", controller, 0)
    result = evaluate(controller, "tiny", seed=0)
    for key in ("trips_completed", "delay_mean", "timeloss_mean", "duration_mean", "waiting_mean", "queue_mean", "teleports"):
        assert result[key] == pytest.approx(recorded[key], rel=1e-9), key
