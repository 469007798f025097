"""Scripted controllers: the paper's potential-field method and the comparison baselines.

``REGISTRY`` maps names to factories ``(layout, config) -> Controller``; ``make_controller``
builds one by name with a clear error listing the valid names.
"""

from __future__ import annotations

from swarm_env import ObsLayout, SwarmConfig

from .base import Controller, ControllerFactory, act_on_dicts
from .behavior_based import BehaviorBasedController
from .leader_follower import LeaderFollowerController
from .potential_field import CautiousPotentialFieldController, PotentialFieldController
from .trivial import RandomController, ZeroController

REGISTRY: dict[str, ControllerFactory] = {
    "zero": ZeroController,
    "random": RandomController,
    "potential-field": PotentialFieldController,
    "potential-field-cautious": CautiousPotentialFieldController,
    "behavior-based": BehaviorBasedController,
    "leader-follower": LeaderFollowerController,
}
"""Controller factories by name."""


def make_controller(name: str, layout: ObsLayout, config: SwarmConfig) -> Controller:
    """The controller registered as ``name``, built for this layout and configuration."""
    if name not in REGISTRY:
        raise ValueError(f"unknown controller {name!r}; valid names: {', '.join(sorted(REGISTRY))}")
    return REGISTRY[name](layout, config)


__all__ = ["REGISTRY", "Controller", "ControllerFactory", "act_on_dicts", "make_controller"]
