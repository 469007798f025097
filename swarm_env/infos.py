"""The info schema: every key of the engine's step and reset ``info``, declared once.

``SwarmVectorEnv`` builds its info arrays in this order with these dtypes (``info_keys``),
``SwarmEnv`` splits them into per-agent dicts (per-robot keys as the robot's own value, per-copy
keys as its copy's), and the TorchRL env builds its info specs from it.  The reward-term keys
``reward_<term>`` come first, one per term of :func:`swarm_env.rewards.reward_terms` (the terms
the reward config yields), then one per term of the task (:mod:`swarm_env.tasks`); the fixed keys
follow in :data:`METRIC_KEYS` order.

A reset writes each key's rows of the reset copies as ``on_reset`` says: ``"zero"`` (the key
counts or sums what a step did) or ``"measured"`` (the value the key has in the state the reset
started, e.g. the slot distances of sample 0).
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np

from .config import RewardConfig
from .rewards import reward_terms


class InfoKey(NamedTuple):
    """One info key."""

    name: str
    """The key in ``info`` and in each agent's info dict."""
    dtype: type
    """numpy dtype of the engine's arrays (``np.float64``, ``np.int64``, or ``np.bool_`` for flags)."""
    per_robot: bool
    """True: one value per robot, (M, N); False: one per copy, (M,) (the ``team_*`` keys)."""
    on_reset: Literal["zero", "measured"]
    """What a reset writes in the reset copies' rows: 0, or the value of the state after the reset."""
    meaning: str
    """Unit and meaning, one line."""


METRIC_KEYS: tuple[InfoKey, ...] = (
    InfoKey("slot_distance_m", np.float64, True, "measured", "the robot's distance to its slot, m"),
    InfoKey("near_miss_events", np.int64, True, "zero", "near-miss events the robot took part in this step, count"),
    InfoKey("contacts", np.int64, True, "zero", "robot-robot contacts the robot began this step, count"),
    InfoKey("packets_sent", np.int64, True, "measured", "packets the robot sent this step, count"),
    InfoKey("packets_received", np.int64, True, "measured", "packets the robot heard this step, count"),
    InfoKey("energy_j", np.float64, True, "measured", "energy the robot used since its copy's reset, J"),
    InfoKey("battery_frac", np.float64, True, "measured", "the robot's battery left, fraction of capacity"),
    InfoKey("team_deviation_m", np.float64, False, "measured", "fixed-assignment formation deviation, m"),
    InfoKey("team_min_separation_m", np.float64, False, "measured", "smallest centre distance between two robots, m"),
    InfoKey("team_near_miss_events", np.int64, False, "zero", "near-miss pair events this step, count"),
    InfoKey("team_collisions", np.int64, False, "zero", "robot-robot contacts begun this step, count"),
    InfoKey("team_packet_delivery_ratio", np.float64, False, "measured",
            "packets heard / packets sent on the listed links this step (1 with none sent or the ideal channel)"),
    InfoKey("team_age_of_information_s", np.float64, False, "measured",
            "mean packet age over the links in the robots' tables, s (0 on the ideal channel)"),
    InfoKey("team_energy_j", np.float64, False, "measured", "energy the copy's robots used since its reset, J"),
)
"""The fixed keys, after the reward terms."""


def reward_term_names(config: RewardConfig) -> tuple[str, ...]:
    """The names of the reward terms ``config`` yields, in :func:`reward_terms` order."""
    zeros = np.zeros(1)
    return tuple(
        reward_terms(config, slot_distance_before_m=zeros, slot_distance_m=zeros, path_increment_m=zeros,
                     near_miss_events=zeros, contacts=zeros, success=zeros.astype(bool), dt_s=1.0)
    )


SAFETY_KEYS: tuple[InfoKey, ...] = (
    InfoKey("safety_correction", np.float64, True, "zero",
            "how far the safety filter moved the robot's action this step, normalised action units"),
    InfoKey("safety_relaxed", np.bool_, True, "zero", "the robot's safety QP was infeasible and relaxed this step"),
)
"""The keys of an env with the safety filter on (``SafetyConfig.safety_filter = "cbf"``), last."""


def info_schema(config: RewardConfig, *, safety_filter: bool = False, task_terms: tuple[str, ...] = ()
                ) -> tuple[InfoKey, ...]:
    """Every info key of an env with reward config ``config``, in order: the reward terms
    (per robot, float64, 0 at a reset), the task's after the engine's (``task_terms``: the
    task's ``reward_terms``, :mod:`swarm_env.tasks`), then :data:`METRIC_KEYS`, then
    :data:`SAFETY_KEYS` when ``safety_filter`` (the env filters its actions)."""
    engine_terms = reward_term_names(config)
    clash = sorted(set(engine_terms) & set(task_terms))
    if clash:
        raise ValueError(f"task reward terms {clash} have the names of engine terms {list(engine_terms)}")
    terms = tuple(
        InfoKey(f"reward_{name}", np.float64, True, "zero", f"the robot's reward term {name!r} this step")
        for name in (*engine_terms, *task_terms)
    )
    return terms + METRIC_KEYS + (SAFETY_KEYS if safety_filter else ())
