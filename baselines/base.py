"""The controller interface every baseline implements, and the helpers around it.

A controller is decentralised: it maps a batch of observations (one row per robot, read through
:class:`swarm_env.ObsLayout`) to a batch of actions in ``[-1, 1]^2``.  It may keep per-robot
state between steps (e.g. hysteresis flags); ``reset`` clears it at the start of an episode.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from swarm_env import ObsLayout, SwarmConfig


class Controller(Protocol):
    """Observations (N, obs_size) in, actions (N, 2) in [-1, 1] out."""

    name: str

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        """Clear per-episode state for ``n_robots`` robots (``seed`` for stochastic ones)."""
        ...

    def act(self, obs: np.ndarray) -> np.ndarray:
        """(N, 2) float32 actions for the (N, obs_size) observations."""
        ...


class ControllerFactory(Protocol):
    """Builds a controller for an environment's observation layout and configuration."""

    def __call__(self, layout: ObsLayout, config: SwarmConfig) -> Controller: ...


def act_on_dicts(controller: Controller, observations: dict[str, np.ndarray], agents: list[str]) -> dict[str, Any]:
    """Run ``controller`` on PettingZoo per-agent observation dicts; returns the action dict."""
    batch = np.stack([observations[a] for a in agents])
    actions = controller.act(batch)
    return dict(zip(agents, actions))
