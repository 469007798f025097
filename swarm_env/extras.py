"""Optional extras: one exception and one message for a missing one, for every layer.

Code that needs an optional extra (``pyproject.toml``'s ``[project.optional-dependencies]``:
the renderer, the TorchRL face, the training backends and policy loaders) imports it through
:func:`require_extra`; a missing package raises :class:`MissingExtraError`, an ``ImportError``
whose message names what needed it, the extra and the pip command that installs it (with the
tested pins of ``constraints.txt``).  ``swarm-train`` prints that message as one line.  It lives
in ``swarm_env`` so that the engine's optional faces can use it without an upward import;
``training.extras`` re-exports it.
"""

from __future__ import annotations

import importlib

__all__ = ["MissingExtraError", "install_command", "require_extra"]


def install_command(extra: str) -> str:
    """The pip command that installs the optional extra ``extra`` (pins from ``constraints.txt``)."""
    return f'pip install -c constraints.txt -e ".[{extra}]"'


class MissingExtraError(ImportError):
    """An optional extra is not installed.

    ``needed_by``: what needs it (``"the RLlib backend"``); ``extra``: its name in ``pyproject.toml``
    (``"rllib"``); ``cause``: the import's own message (``"No module named 'ray'"``).
    """

    def __init__(self, needed_by: str, extra: str, cause: str = "") -> None:
        self.needed_by = needed_by
        self.extra = extra
        self.cause = cause
        super().__init__(f"{needed_by} needs the optional extra [{extra}]: {install_command(extra)}"
                         + (f" ({cause})" if cause else ""))


def require_extra(needed_by: str, extra: str, *modules: str) -> None:
    """Import ``modules`` (dotted names), raising :class:`MissingExtraError` for the first that
    is missing (or fails to import)."""
    for name in modules:
        try:
            importlib.import_module(name)
        except ImportError as exc:
            raise MissingExtraError(needed_by, extra, str(exc)) from exc
