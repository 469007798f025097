"""Optional extras of ``training``: :mod:`swarm_env.extras` (one exception, one message),
re-exported here for the backends and loaders."""

from __future__ import annotations

from swarm_env.extras import MissingExtraError, install_command, require_extra

__all__ = ["MissingExtraError", "install_command", "require_extra"]
