"""Run folders: the records ``swarm-train`` writes beside a model, and reading them back.

A run folder (``--out``) holds ``config.yml`` (the env's ``SwarmConfig``), ``args.yml`` (the
resolved arguments), ``command.txt``, ``hyperparams.yml``, ``policy.yml`` (the observation layout
and action semantics the model depends on), ``mix.yml`` (mixed runs), ``evaluations.yml``,
``timing.yml``, ``bc.yml`` (behaviour cloning), the models with their ``VecNormalize``
statistics and ``tb/``.  This module writes and reads the records; it imports neither torch nor
SB3.  Loading a model as a controller is :mod:`training.policies`.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from swarm_env import ObsLayout, SwarmConfig, SwarmEnv

__all__ = [
    "POLICY_FILE",
    "PolicyLayoutError",
    "check_layout",
    "config_label",
    "expected_layout",
    "layout_record",
    "mix_record",
    "model_file",
    "policy_record",
    "read_yaml",
    "run_args",
    "stats_path_for",
    "timing_record",
    "write_start_records",
    "write_yaml",
]

POLICY_FILE = "policy.yml"
"""Run-folder file with the observation layout (and action semantics) the model expects."""


class PolicyLayoutError(ValueError):
    """The env's observation layout differs from the one a saved model was trained on."""


def layout_record(layout: ObsLayout) -> dict[str, Any]:
    """What a model depends on in the observation layout (written to ``policy.yml``)."""
    return {
        "obs_size": int(layout.size),
        "n_neighbours": int(layout.n_neighbours),
        "obs_fields": list(layout.names),
        "range_bound_m": float(layout.range_bound_m),
        "vector_bound_m": float(layout.vector_bound_m),
    }


def stats_path_for(model_path: Path) -> Path:
    """The ``VecNormalize`` statistics saved with ``model_path`` (``<prefix>vecnormalize.pkl``)."""
    name = model_path.name
    prefix = name[: -len("model.zip")] if name.endswith("model.zip") else f"{model_path.stem}_"
    return model_path.with_name(f"{prefix}vecnormalize.pkl")


def check_layout(expected: dict[str, Any], layout: ObsLayout, model_path: Path | str) -> None:
    """Raise :class:`PolicyLayoutError` unless ``layout`` matches the stored ``expected`` one."""
    actual = layout_record(layout)
    problems = []
    for key in ("obs_size", "n_neighbours"):
        if int(expected[key]) != actual[key]:
            problems.append(f"{key} {expected[key]} (model) != {actual[key]} (env)")
    if list(expected["obs_fields"]) != actual["obs_fields"]:
        problems.append("observation field names/order differ")
    if problems:
        raise PolicyLayoutError(
            f"cannot run the model {str(model_path)!r} on this env: it was trained on observations of size "
            f"{expected['obs_size']} with n_neighbours={expected['n_neighbours']}, but the env gives size "
            f"{actual['obs_size']} with n_neighbours={actual['n_neighbours']} ({'; '.join(problems)}). "
            f"Build the env with n_neighbours={expected['n_neighbours']} (e.g. --set n_neighbours="
            f"{expected['n_neighbours']}); a different robot count with the same layout is fine."
        )


def config_label(config: SwarmConfig) -> str:
    """``SCENARIO:N_ROBOTS``, the name of one config of a mixed run."""
    return f"{config.scenario}:{config.n_robots}"


def read_yaml(path: Path) -> dict[str, Any]:
    """A YAML record as a dict ({} for an empty file)."""
    with open(path, encoding="utf-8") as handle:
        return yaml.safe_load(handle) or {}


def write_yaml(path: Path, data: Any) -> None:
    """Write a YAML record (keys in the order given)."""
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


def model_file(path: str | Path) -> Path:
    """The model file ``path`` names (a run folder means its ``model.zip``); FileNotFoundError if absent."""
    model_path = Path(path)
    if model_path.is_dir():
        model_path = model_path / "model.zip"
    if not model_path.is_file():
        raise FileNotFoundError(f"no model file at {str(model_path)!r}")
    return model_path


def run_args(folder: Path) -> dict[str, Any]:
    """The run folder's ``args.yml`` ({} for folders without one)."""
    return read_yaml(folder / "args.yml") if (folder / "args.yml").exists() else {}


def expected_layout(folder: Path) -> dict[str, Any]:
    """The :func:`layout_record` a run folder's model was trained on (``policy.yml``, or from ``config.yml``)."""
    record = folder / POLICY_FILE
    if record.exists():
        return read_yaml(record)["observation"]
    config_file = folder / "config.yml"
    if not config_file.exists():
        raise FileNotFoundError(
            f"run folder {str(folder)!r} has neither {POLICY_FILE} nor config.yml: cannot tell which "
            "observation layout the model expects"
        )
    config = SwarmConfig.from_yaml(config_file.read_text(encoding="utf-8"))
    return layout_record(SwarmEnv(config).obs_layout)


def write_start_records(out: Path, config: SwarmConfig, args: dict[str, Any], command: str, hp: dict[str, Any]) -> None:
    """The records a run writes before it trains: config, arguments, command, hyperparameters."""
    (out / "config.yml").write_text(config.to_yaml(), encoding="utf-8")
    write_yaml(out / "args.yml", args)
    (out / "command.txt").write_text(command + "\n", encoding="utf-8")
    write_yaml(out / "hyperparams.yml", hp)


def policy_record(algo: str, layout: ObsLayout, configs: list[SwarmConfig], reference: str | None,
                  residual_scale: float | None, gate: Any) -> dict[str, Any]:
    """``policy.yml``: what the model's inputs and outputs mean (checked when it is loaded)."""
    config = configs[0]
    return {
        "algo": algo,
        "observation": layout_record(layout),
        "action": "per robot (forward speed, turn rate) fractions in [-1, 1]"
        + (f"; residual on {reference} scaled by {residual_scale}" if reference is not None else "")
        + ("" if gate is None else "; none where the reference parked the robot"
           + (f" unless a neighbour is within {gate.clearance_m} m" if gate.clearance_m else "")),
        "residual": reference is not None,
        "reference": reference,
        "residual_scale": residual_scale,
        "trained_scenario": config.scenario,
        "trained_n_robots": config.n_robots,
        "also_trained_on": [config_label(c) for c in configs[1:]],
    }


def mix_record(configs: list[SwarmConfig], copy_config: tuple[int, ...]) -> list[dict[str, Any]]:
    """``mix.yml``: each config of a mixed run with its number of env copies."""
    return [
        {"label": config_label(c), "copies": copy_config.count(k), "config": c.to_dict()} for k, c in enumerate(configs)
    ]


TIMING_DEFINITIONS = (
    "env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s excludes "
    "reference_time_s, the reference controller's calls (residual mode); env_steps = steps of one env copy"
)


def timing_record(*, wall_s: float, learn_wall_s: float, eval_time_s: float, bc_time_s: float, env_time_s: float,
                  reference_time_s: float, env_steps: int, agent_steps: int, n_copies: int,
                  robots_per_copy: list[int], workers: int, torch_threads: int) -> dict[str, Any]:
    """``timing.yml``: wall times, the env's and the reference controller's shares, throughput."""
    loop_s = max(learn_wall_s - eval_time_s, 1e-9)
    return {
        "wall_time_s": round(wall_s, 3),
        "learn_wall_s": round(learn_wall_s, 3),
        "eval_time_s": round(eval_time_s, 3),
        "bc_time_s": bc_time_s,
        "env_time_s": round(env_time_s, 3),
        "reference_time_s": round(reference_time_s, 3),
        "env_fraction": round(env_time_s / loop_s, 4),
        "reference_fraction": round(reference_time_s / loop_s, 4),
        "env_and_reference_fraction": round((env_time_s + reference_time_s) / loop_s, 4),
        "env_fraction_of_learn_wall": round(env_time_s / learn_wall_s, 4),
        "agent_steps": int(agent_steps),
        "env_steps": int(env_steps),
        "agent_steps_per_s": round(agent_steps / learn_wall_s, 1),
        "env_steps_per_s": round(env_steps / learn_wall_s, 1),
        "env_steps_per_s_inside_env": round(env_steps / max(env_time_s, 1e-9), 1),
        "env_steps_per_s_inside_env_and_reference": round(env_steps / max(env_time_s + reference_time_s, 1e-9), 1),
        "n_copies": n_copies,
        "robots_per_copy": robots_per_copy,
        "workers": workers,
        "torch_threads": torch_threads,
        "cpu_count": os.cpu_count(),
        "definitions": TIMING_DEFINITIONS,
    }
