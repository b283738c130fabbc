"""mkdocs hook: the CLI reference page, generated from ``sb3_maddpg.cli.build_parser()`` at build time.

The page ``cli.md`` holds the marker ``<!-- cli-reference -->``; every build replaces it with one
section per subcommand (its usage line and a table of its options), read from the argparse parser
the ``sb3-maddpg`` command itself uses, so that the reference cannot drift from the code.
``python docs/hooks/cli_reference.py`` prints the generated Markdown.
"""

from __future__ import annotations

import argparse
from typing import Any

MARKER = "<!-- cli-reference -->"


def _cell(text: str) -> str:
    """Text for one Markdown table cell: one line, pipes escaped, ``%(default)s`` and friends expanded by argparse."""
    return " ".join(text.split()).replace("|", "\\|")


def _option_name(action: argparse.Action) -> str:
    if action.option_strings:
        names = ", ".join(f"`{name}`" for name in action.option_strings)
        if action.nargs != 0:
            metavar = action.metavar or (
                "{" + ",".join(map(str, action.choices)) + "}" if action.choices else action.dest.upper()
            )
            names += f" `{metavar}`"
        return names
    return f"`{action.metavar or action.dest}`"


def _help(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    text = parser._get_formatter()._expand_help(action) if action.help else ""  # %(default)s etc.
    extra = []
    if action.choices and action.option_strings and f"{{{','.join(map(str, action.choices))}}}" not in _option_name(action):
        extra.append("one of " + ", ".join(f"`{c}`" for c in action.choices))
    if action.required and action.option_strings:
        extra.append("**required**")
    return _cell("; ".join([t for t in (text, *extra) if t]))


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, str, argparse.ArgumentParser]]:
    """(name, one-line help, parser) of every subcommand, in the order the parser lists them."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {choice.dest: choice.help or "" for choice in action._choices_actions}
            return [(name, helps.get(name, ""), sub) for name, sub in action.choices.items()]
    return []


def _usage(parser: argparse.ArgumentParser) -> str:
    """The usage line, wrapped at 100 columns whatever the terminal."""
    formatter = argparse.HelpFormatter(parser.prog, width=100)
    formatter.add_usage(parser.usage, parser._actions, parser._mutually_exclusive_groups)
    return formatter.format_help().strip()


def render(parser: argparse.ArgumentParser | None = None) -> str:
    """The reference as Markdown: the program's description, then one section per subcommand.

    :param parser: the parser to describe (default: ``sb3_maddpg.cli.build_parser()``)
    """
    if parser is None:
        from sb3_maddpg.cli import build_parser

        parser = build_parser()
    commands = _subcommands(parser)
    lines = [
        "| command | what it does |",
        "|---|---|",
        *(f"| [`{parser.prog} {name}`](#{parser.prog}-{name}) | {_cell(text)} |" for name, text, _ in commands),
        "",
    ]
    for name, text, sub in commands:
        lines += [f"## `{parser.prog} {name}`", "", f"{text[:1].upper()}{text[1:]}." if text else "", ""]
        lines += ["```text", _usage(sub), "```", ""]
        for group in sub._action_groups:  # positionals, options, then e.g. the network options
            actions = [a for a in group._group_actions if not isinstance(a, argparse._HelpAction)]
            if not actions:
                continue
            if group.title not in ("options", "optional arguments", "positional arguments"):
                lines += [f"{group.title[:1].upper()}{group.title[1:]}:", ""]
            kind = "argument" if group.title == "positional arguments" else "option"
            lines += [f"| {kind} | description |", "|---|---|"]
            lines += [f"| {_option_name(a)} | {_help(sub, a)} |" for a in actions]
            lines.append("")
    return "\n".join(lines)


def on_page_markdown(markdown: str, page: Any, **kwargs: Any) -> str:
    """mkdocs event: fill the CLI reference page."""
    if MARKER not in markdown:
        return markdown
    return markdown.replace(MARKER, render())


if __name__ == "__main__":
    print(render())
