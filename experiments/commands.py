"""``swarm-eval``'s commands: each experiment module registers its own with :func:`add_command`
(from a ``register(subparsers)`` function), and :mod:`experiments.evaluate` dispatches to it.

A command keeps its own parser and ``main(argv)``: ``swarm-eval NAME ARGS...`` calls
``main(ARGS)``, so the command's options, help and errors are those of its parser alone."""

from __future__ import annotations

import argparse
import difflib
from collections.abc import Callable, Sequence
from typing import NoReturn

__all__ = ["Main", "SuggestingParser", "add_command", "command_main", "did_you_mean"]

Main = Callable[[Sequence[str]], int]
"""A command's entry point: its arguments (without the command name) -> exit status."""

_MAIN = "command_main"
"""Where a command's subparser keeps its :data:`Main` (an argparse default)."""


def add_command(subparsers: argparse._SubParsersAction, name: str, main: Main, help: str) -> argparse.ArgumentParser:
    """Register ``name`` as a command whose arguments ``main`` parses (``swarm-eval NAME -h``
    shows that parser's own help); ``help`` is its line in ``swarm-eval -h``."""
    parser = subparsers.add_parser(name, help=help, add_help=False,
                                   description=f"{help}. Run 'swarm-eval {name} -h' for its options.")
    parser.set_defaults(**{_MAIN: main})
    return parser


def command_main(subparsers: argparse._SubParsersAction, name: str) -> Main:
    """The entry point registered for ``name`` (KeyError when none is)."""
    return subparsers.choices[name].get_default(_MAIN)


def did_you_mean(word: str, choices: Sequence[str]) -> str:
    """``"; did you mean 'X'?"`` for the closest of ``choices`` to a mistyped ``word``, or ``""``."""
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


class SuggestingParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose "unrecognized arguments" error names the closest option
    (``--polcy`` -> ``did you mean '--policy'?``)."""

    def error(self, message: str) -> NoReturn:
        prefix = "unrecognized arguments: "
        if message.startswith(prefix):
            first = message[len(prefix):].split(" ")[0].split("=")[0]
            if first.startswith("--"):
                message += did_you_mean(first, [o for a in self._actions for o in a.option_strings if o.startswith("--")])
        super().error(message)
