"""Tasks: extra reward terms, observation fields and a termination rule on top of the engine.

A task is one small class (a :class:`Task` subclass), like a VMAS scenario but for this engine:
the engine keeps its world, sensors, observation, metrics and reward; the task adds to them.
Select it with the config field ``task`` (``swarm_env.parallel_env(task="hold_heading")``); the
default, ``"formation"``, is the engine alone.  A task is found by name in this order:

1. registered in the process with :func:`register_task` (``swarm_env.register_task``);
2. an entry point of the group ``swarm_env.tasks`` of an installed package (``pyproject.toml``:
   ``[project.entry-points."swarm_env.tasks"]`` ``hold_heading = "my_pkg.tasks:HoldHeading"``),
   loaded when first named;
3. an import path ``"package.module:ClassName"``, imported when first named.

Worker processes (``vector_env(n_workers=...)``, RLlib's env runners) rebuild the config from
its dict, so there the name must resolve too: use an entry point or an import path for them (a
:func:`register_task` call reaches only processes forked after it, or ones that import the
module making it).

The hooks are vectorised: they see arrays of C copies x N robots and return arrays; no hook
loops over robots or copies.  Per step the engine calls, in its stage order:

- :meth:`Task.observe` while sensing (after each reset too, for the copies reset): the values
  of the task's :attr:`Task.observation_fields`, written after the engine's fields (the layout,
  ``swarm_env.obs_layout(config)``, names them) and clipped to their bounds;
- :meth:`Task.terminated` where the episode's end is decided: (M,) flags OR-ed into the engine's
  ``terminated`` (success, when ``terminate_on_success``);
- :meth:`Task.rewards` in the reward stage: the task's :attr:`Task.reward_terms`, added after
  the engine's terms to each robot's reward (mixed by ``team_mix`` like them) and logged in the
  infos as ``reward_<term>``.  ``success_bonus`` stays tied to the engine's success.

See docs/tasks.md for a worked example.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import math
import re
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

if TYPE_CHECKING:  # annotations only: the config and the layout import this module
    from .config import SwarmConfig
    from .observation import ObsLayout

__all__ = [
    "DEFAULT_TASK",
    "ENTRY_POINT_GROUP",
    "ObsField",
    "Task",
    "TaskObservation",
    "TaskStep",
    "find_task",
    "known_task_names",
    "register_task",
]

DEFAULT_TASK = "formation"
"""The default task: the engine's own observation, reward and episode end, nothing added."""
ENTRY_POINT_GROUP = "swarm_env.tasks"
"""The entry-point group installed packages register their tasks in."""
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class ObsField(NamedTuple):
    """One scalar observation field a task adds: one value per robot."""

    name: str
    """Field name in the layout (an identifier, not starting with ``nbr_``)."""
    low: float
    """Lower bound of the field (the value is clipped to it), in the field's unit."""
    high: float
    """Upper bound of the field (the value is clipped to it), in the field's unit."""
    description: str
    """Unit and meaning, one line."""


class TaskObservation(NamedTuple):
    """What :meth:`Task.observe` sees: the C copies being sensed (all M at a step, the reset
    ones at a partial reset), N robots each."""

    obs: np.ndarray
    """(C, N, engine size) float32 the engine's observation fields; read them by name with
    ``layout.get(obs, "heading_sin")`` -> (C, N)."""
    layout: ObsLayout
    """The observation layout (the task's fields included; they come after ``obs``'s columns)."""
    positions_m: np.ndarray
    """(C, N, 2) true robot positions, m."""
    headings_rad: np.ndarray
    """(C, N) true headings wrapped to (-pi, pi], rad."""
    slots_m: np.ndarray
    """(C, N, 2) each robot's target slot, m."""
    time_s: np.ndarray
    """(C,) simulated time since each copy's reset, s (0 right after a reset)."""


class TaskStep(NamedTuple):
    """What :meth:`Task.terminated` and :meth:`Task.rewards` see after a step: M copies, N robots."""

    obs: np.ndarray
    """(M, N, size) float32 observations after the step, the task's fields included."""
    layout: ObsLayout
    """The observation layout: ``layout.get(obs, name)``."""
    positions_m: np.ndarray
    """(M, N, 2) true robot positions after the step, m."""
    headings_rad: np.ndarray
    """(M, N) true headings after the step wrapped to (-pi, pi], rad."""
    slots_m: np.ndarray
    """(M, N, 2) each robot's target slot, m."""
    time_s: np.ndarray
    """(M,) simulated time since each copy's reset, after the step, s."""
    slot_distance_before_m: np.ndarray
    """(M, N) each robot's distance to its slot before the step, m."""
    slot_distance_m: np.ndarray
    """(M, N) each robot's distance to its slot after the step, m."""
    path_increment_m: np.ndarray
    """(M, N) path length each robot drove this step, m."""
    near_miss_events: np.ndarray
    """(M, N) int near-miss events each robot took part in this step, count."""
    contacts: np.ndarray
    """(M, N) int robot-robot contacts each robot began this step, count."""
    energy_j: np.ndarray
    """(M, N) energy each robot used this step, J."""
    team_deviation_m: np.ndarray
    """(M,) fixed-assignment formation deviation after the step, m."""
    team_min_separation_m: np.ndarray
    """(M,) smallest centre distance between two robots, m."""
    terminated: np.ndarray
    """(M,) bool: the copy's episode terminates this step; in :meth:`Task.terminated` the
    engine's flags (success), in :meth:`Task.rewards` those OR the task's rule."""
    dt_s: float
    """The control period, s."""


class Task:
    """The default task (``"formation"``) and the base class of every task.

    Subclass it, declare :attr:`observation_fields` and :attr:`reward_terms`, and override the
    hooks you need.  The engine builds one instance per env (``cls(config)``); the hooks must
    return arrays, computed on the arrays they are given (vectorised, no loops over robots).
    """

    observation_fields: tuple[ObsField, ...] = ()
    """The scalar observation fields :meth:`observe` returns, in layout order (after the engine's)."""
    reward_terms: tuple[str, ...] = ()
    """The names of the reward terms :meth:`rewards` returns, in order (after the engine's)."""

    def __init__(self, config: SwarmConfig) -> None:
        self.config = config

    def observe(self, view: TaskObservation) -> dict[str, np.ndarray]:
        """Each of :attr:`observation_fields` by name: (C, N) values, or anything that
        broadcasts to (C, N) (e.g. (C, 1) for one value per copy)."""
        return {}

    def terminated(self, step: TaskStep) -> np.ndarray | None:
        """(M,) bool: the copies whose episode the task ends this step (None: none)."""
        return None

    def rewards(self, step: TaskStep) -> dict[str, np.ndarray]:
        """Each of :attr:`reward_terms` by name: (M, N) per-robot values, or anything that
        broadcasts to (M, N)."""
        return {}


_REGISTRY: dict[str, type[Task]] = {DEFAULT_TASK: Task}


def register_task(name: str, cls: type[Task], *, replace: bool = False) -> type[Task]:
    """Register the task class ``cls`` under ``name`` (select it with ``task=name``); returns ``cls``.

    ValueError if the name is not an identifier, is ``"formation"``, or is taken (unless
    ``replace``), or if ``cls`` is not a :class:`Task` subclass with valid declarations.
    """
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"task name {name!r} is invalid: must be an identifier (letters, digits, _)")
    if name == DEFAULT_TASK:
        raise ValueError(f"task name {DEFAULT_TASK!r} is the engine's own task and cannot be replaced")
    if name in _REGISTRY and not replace and _REGISTRY[name] is not cls:
        raise ValueError(f"task {name!r} is already registered ({_REGISTRY[name].__qualname__}); "
                         "pass replace=True to replace it")
    _REGISTRY[name] = checked_task_class(cls, name)
    return cls


def checked_task_class(cls: Any, name: str) -> type[Task]:
    """``cls`` if it is a valid task class, else ValueError naming the task ``name`` and the problem."""
    if not (isinstance(cls, type) and issubclass(cls, Task)):
        raise ValueError(f"task {name!r}: {cls!r} is not a subclass of swarm_env.tasks.Task")
    fields = cls.observation_fields
    if not isinstance(fields, tuple) or not all(isinstance(f, ObsField) for f in fields):
        raise ValueError(f"task {name!r}: observation_fields must be a tuple of swarm_env.tasks.ObsField")
    terms = cls.reward_terms
    if not isinstance(terms, tuple) or not all(isinstance(t, str) for t in terms):
        raise ValueError(f"task {name!r}: reward_terms must be a tuple of names (str)")
    for kind, names in (("observation field", [f.name for f in fields]), ("reward term", list(terms))):
        for item in names:
            if not _NAME.match(item):
                raise ValueError(f"task {name!r}: {kind} name {item!r} is not an identifier")
        doubled = sorted({item for item in names if names.count(item) > 1})
        if doubled:
            raise ValueError(f"task {name!r}: {kind} names {doubled} are declared twice")
    for f in fields:
        if f.name.startswith("nbr_"):
            raise ValueError(f"task {name!r}: observation field {f.name!r}: the prefix 'nbr_' is the engine's "
                             "(per-neighbour fields)")
        low, high = f.low, f.high
        if not (isinstance(low, (int, float)) and isinstance(high, (int, float)) and math.isfinite(low)
                and math.isfinite(high) and low < high):
            raise ValueError(f"task {name!r}: observation field {f.name!r} needs finite bounds low < high, "
                             f"got ({low!r}, {high!r})")
    return cls


def _entry_points() -> dict[str, Any]:
    """The installed entry points of :data:`ENTRY_POINT_GROUP` by name (not loaded)."""
    return {ep.name: ep for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)}


def find_task(name: str) -> type[Task] | None:
    """The task class named ``name`` (registered, an entry point, or ``"module:Class"``), or
    None when no task has that name.  Entry points and import paths are loaded once, then
    registered; an import that fails raises ValueError naming the task."""
    cls = _REGISTRY.get(name)
    if cls is not None:
        return cls
    if ":" in name:
        module_name, _, attribute = name.partition(":")
        try:
            cls = getattr(importlib.import_module(module_name), attribute)
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"task = {name!r}: cannot import the task class ({exc})") from exc
    else:
        entry = _entry_points().get(name)
        if entry is None:
            return None
        try:
            cls = entry.load()
        except (ImportError, AttributeError) as exc:
            raise ValueError(f"task = {name!r}: the entry point {entry.value!r} of {ENTRY_POINT_GROUP!r} "
                             f"does not load ({exc})") from exc
    _REGISTRY[name] = checked_task_class(cls, name)
    return cls


def known_task_names() -> list[str]:
    """Every task name known now, sorted: the registered ones and the installed entry points."""
    return sorted({*_REGISTRY, *_entry_points()})


def task_class(name: str) -> type[Task]:
    """The task class named ``name``; ValueError if there is none (the config checks names first)."""
    cls = find_task(name)
    if cls is None:
        raise ValueError(f"task = {name!r} is not a known task; known tasks: {', '.join(known_task_names())}")
    return cls


def make_task(config: SwarmConfig) -> Task | None:
    """The task instance of an env with ``config``, or None for the default task (the engine
    then calls no hook at all)."""
    name = config.task.task
    return None if name == DEFAULT_TASK else task_class(name)(config)


def checked_values(values: Any, names: tuple[str, ...], shape: tuple[int, ...], hook: str) -> list[np.ndarray]:
    """The arrays of ``values`` (a dict by name) in ``names`` order, each as a new float64 array
    of ``shape``; ValueError naming the hook and the problem if keys or shapes do not match."""
    if not isinstance(values, dict) or set(values) != set(names):
        given = sorted(values) if isinstance(values, dict) else type(values).__name__
        raise ValueError(f"Task.{hook} must return a dict with exactly the keys {list(names)}, got {given}")
    arrays = []
    for name in names:
        try:
            # a new array: the infos keep it, whatever the task later does with its own
            arrays.append(np.array(np.broadcast_to(np.asarray(values[name], dtype=np.float64), shape)))
        except ValueError:
            raise ValueError(f"Task.{hook}: {name!r} has shape {np.shape(values[name])}, which does not broadcast "
                             f"to {shape}") from None
    return arrays


def checked_flags(flags: Any, n_copies: int) -> np.ndarray:
    """``Task.terminated``'s answer as a (M,) bool array (None: all False), or ValueError."""
    if flags is None:
        return np.zeros(n_copies, dtype=bool)
    array = np.asarray(flags)
    if array.shape != (n_copies,) or array.dtype != bool:
        raise ValueError(f"Task.terminated must return a bool array of shape ({n_copies},), "
                         f"got dtype {array.dtype} and shape {array.shape}")
    return array
