"""Hyperparameters of ``swarm-train``: the YAML table (``training/hyperparams/ppo.yml``), its
merge per scenario, dotted overrides (``--hp ppo.n_steps=64``) and their validation.

``load_hyperparams`` returns plain data; the few names in it that stand for objects (the
activation function) are resolved with :func:`activations` by the trainer.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from .residual import ParkedGate

__all__ = ["ACTIVATION_NAMES", "HYPERPARAMS_FILE", "activations", "apply_overrides", "deep_merge", "load_hyperparams", "read_table",
           "residual_gate"]

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "ppo.yml"
"""The packaged hyperparameter table."""


def activations() -> dict[str, Any]:
    """``policy.activation_fn`` names -> ``torch.nn`` classes (imports torch)."""
    from torch import nn

    return {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU, "silu": nn.SiLU}


ACTIVATION_NAMES = ("tanh", "relu", "elu", "leaky_relu", "silu")
"""Names accepted for ``policy.activation_fn`` (mapped to ``torch.nn`` classes)."""


def deep_merge(base: dict[str, Any], update: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in (update or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_hyperparams(path: str | Path, scenario: str, overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """``default`` merged with ``scenario``'s entry, then dotted ``overrides`` applied."""
    with open(path, encoding="utf-8") as handle:
        table = yaml.safe_load(handle) or {}
    if "default" not in table:
        raise ValueError(f"{path}: hyperparameter file needs a 'default' key")
    hp = apply_overrides(deep_merge(table["default"], table.get(scenario) or {}), overrides)
    activation = hp["policy"].get("activation_fn", "tanh")
    if activation not in ACTIVATION_NAMES:
        raise ValueError(f"policy.activation_fn = {activation!r}; allowed: {', '.join(ACTIVATION_NAMES)}")
    residual_gate(hp.get("residual") or {})  # validated here, before any training
    for key in ("learning_rate", "clip_range"):
        if not isinstance(hp["ppo"][key], (int, float)) or isinstance(hp["ppo"][key], bool):
            raise ValueError(f"ppo.{key} = {hp['ppo'][key]!r}: must be a plain number")
    return hp


def read_table(path: str | Path, scenario: str) -> dict[str, Any]:
    """A hyperparameter table's ``default`` merged with ``scenario``'s entry (any backend's file)."""
    with open(path, encoding="utf-8") as handle:
        table = yaml.safe_load(handle) or {}
    if "default" not in table:
        raise ValueError(f"{path}: hyperparameter file needs a 'default' key")
    return deep_merge(table["default"], table.get(scenario) or {})


def apply_overrides(hp: dict[str, Any], overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """``hp`` with dotted ``--hp`` overrides applied (in place; returned): ``section.key=value``
    must name an existing key; ValueError naming the known keys otherwise."""
    for dotted, value in overrides:
        node = hp
        *parents, leaf = dotted.split(".")
        for key in parents:
            if not isinstance(node.get(key), dict):
                raise ValueError(f"--hp {dotted}: {key!r} is not a section; sections: {sorted(k for k, v in node.items() if isinstance(v, dict))}")
            node = node[key]
        if leaf not in node:
            raise ValueError(f"--hp {dotted}: unknown key {leaf!r}; known here: {sorted(node)}")
        node[leaf] = value
    return hp


def residual_gate(residual: dict[str, Any]) -> ParkedGate | None:
    """The parked gate that the ``residual`` hyperparameters ask for (None without
    ``gate_parked``); ValueError naming the key for a bad value."""
    parked = residual.get("gate_parked", False)
    if not isinstance(parked, bool):
        raise ValueError(f"residual.gate_parked = {parked!r}: must be true or false")
    clearance = residual.get("gate_clearance_m", 0.0)
    try:
        ParkedGate(clearance)
    except ValueError:
        raise ValueError(f"residual.gate_clearance_m = {clearance!r}: must be a finite number of metres >= 0") from None
    if not parked:
        if clearance:
            raise ValueError(f"residual.gate_clearance_m = {clearance!r} needs residual.gate_parked: true")
        return None
    return ParkedGate(float(clearance))
