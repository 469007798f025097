"""Policy specs: the text that names a controller on the command line, and episodes of it.

``NAME``
    a scripted controller from ``baselines.REGISTRY`` (``zero``, ``random``, ``potential-field``,
    ...).
``NAME[FIELD=VALUE,FIELD=VALUE...]``
    the same controller with some of its gains changed, e.g.
    ``potential-field[cruise_speed_mps=0.08,clearance_m=0.15]`` or
    ``potential-field-cautious[clearance_m=0.09]``.  The fields are those of the controller's
    gains dataclass (``PotentialFieldGains`` for both of those, which extends
    ``baselines.perception.FrontEndGains``); each item is read by
    :func:`swarm_env.config.parse_assignment` (the rules of every ``--set``) and converted to the
    field's type (``float``: any number; ``int``: a whole number; ``bool``: ``true`` / ``false``).
    The overrides apply on top of the controller's own defaults (``default_gains()``), so
    ``potential-field-cautious[...]`` keeps its ``caution_start_m = 0.35`` unless that field is
    given, and ``potential-field[cruise_speed_mps=0.1]`` (every value at its default) runs the
    episodes of ``potential-field`` bit for bit.  Only controllers with gains take the form
    (``zero`` and ``random`` have none); :func:`gains_spec` writes it, :func:`policy_gains`
    reads it.
``NAME@PRESET``, ``NAME@PRESET[FIELD=VALUE,...]``
    the controller with a named gain setting (its factory's ``gain_presets``, e.g.
    ``potential-field@tuned``: baselines.potential_field.GAIN_PRESETS), and with some of those
    gains changed in turn; an unknown preset is an error listing the known ones
    (:func:`preset_gains`).  ``swarm-eval``'s ``SPEC@FIELD=VALUE`` config overrides still apply
    after it (``potential-field@tuned@activation=simultaneous``).
``PREFIX:PATH``
    a trained policy: the loader registered for ``PREFIX`` builds it, ``loader(PATH, env)``,
    returning an object with the :class:`baselines.base.Controller` interface.  Loaders come
    from two places, both explicit (nothing registers itself on import):

    - the entry-point group ``swarm_env.policy_loaders`` (:data:`LOADER_GROUP`) of the installed
      distributions, read on first use; this package's ``pyproject.toml`` declares
      ``ppo = "training.policies:load_policy"`` (SB3 run folders and models),
      ``rllib = "training.rllib_backend:load_policy"`` and
      ``benchmarl = "training.benchmarl_policy:load_policy"`` (run folders of those backends;
      their extras must be installed).  Being package metadata, it is found in spawned
      worker processes too;
    - :func:`register_loader` for programmatic use (tests, notebooks).  Such a loader lives in
      the calling process only: jobs run in worker processes do not see it.

:func:`run_episode` and :func:`run_episodes` resolve a spec to a controller (:func:`make_policy`)
and hand it to the recorder, :mod:`swarm_env.episodes`.

``SPEC+SUFFIX+SUFFIX...``
    any of the forms above with wrappers applied left to right (:data:`POLICY_SUFFIXES`):
    ``+cbf`` puts the control-barrier-function safety filter (:func:`swarm_env.safety.safe`,
    gains from the config's ``safety`` section) between the policy and the env, e.g.
    ``potential-field+cbf`` or ``ppo:runs/shipped/best_model.zip+cbf``; ``+cbf@PRESET`` takes a
    named filter setting instead (:data:`swarm_env.safety.CBF_PRESETS`, e.g. ``+cbf@settle``:
    the config's safety section with the preset's fields, as ``--set cbf_preset=settle``); ``+discrete`` maps each
    command to the nearest row of the config's action table (:class:`DiscreteController`,
    docs/actions.md), e.g. ``potential-field+discrete`` or ``potential-field+cbf+discrete``.  Every ``+`` outside a
    ``NAME[...]`` bracket starts a suffix, and only known suffixes are accepted (an unknown one
    is an error listing them).  A path that itself contains ``+`` writes it doubled: ``++`` is a
    literal ``+`` (``ppo:runs/a++b/model.zip+cbf`` loads ``runs/a+b/model.zip``, filtered).
    :func:`split_suffixes` reads the form, :func:`join_suffixes` writes it.

Not here: the controllers (``baselines``), the PPO loader (``training.policies``) or the
recording of an episode (:mod:`swarm_env.episodes`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
import typing
from collections.abc import Callable, Sequence
from importlib.metadata import EntryPoint, entry_points
from typing import Any

import numpy as np

from swarm_env import SwarmConfig
from swarm_env.actuation import action_table, nearest_entries
from swarm_env.config import ActionType
from swarm_env.env import SwarmEnv
from swarm_env.episodes import EpisodeResult, record_episode, record_episodes

from .configs import parse_assignments

__all__ = [
    "LOADER_GROUP",
    "PolicyLoader",
    "POLICY_SUFFIXES",
    "gain_presets",
    "gains_spec",
    "is_scripted",
    "join_suffixes",
    "loader_prefixes",
    "make_policy",
    "policy_forms",
    "policy_gains",
    "preset_gains",
    "policy_load_error",
    "policy_loader",
    "policy_spec_error",
    "register_loader",
    "split_suffixes",
    "run_episode",
    "run_episodes",
    "validate_policy_spec",
]

LOADER_GROUP = "swarm_env.policy_loaders"
"""Entry-point group of the ``PREFIX:PATH`` loaders: name = prefix, value = ``module:function``."""

PolicyLoader = Callable[[str, SwarmEnv], Any]
"""``(path, env) -> Controller``: builds a controller from a saved model for this env."""

_registered: dict[str, PolicyLoader] = {}
"""Loaders given to :func:`register_loader` in this process, by prefix."""


POLICY_SUFFIXES: dict[str, str] = {
    "cbf": "the control-barrier-function safety filter (swarm_env.safety.safe; gains: the config's safety section; "
           "+cbf@PRESET: a named filter setting, swarm_env.safety.CBF_PRESETS)",
    "discrete": "each command mapped to the nearest row of the config's action table (swarm_env.action_table)",
}
"""The wrappers a ``SPEC+SUFFIX`` may apply, by suffix, with what each does."""

_LITERAL_PLUS = "\x00"
"""Stands for an escaped ``++`` while a spec is split (no spec contains a NUL)."""


def split_suffixes(spec: str) -> tuple[str, tuple[str, ...]]:
    """``(BASE, (SUFFIX, ...))`` of ``SPEC+SUFFIX...``: the base spec, with every ``++`` read as a
    literal ``+``, and the suffixes in the order given.  A ``+`` inside the ``[...]`` of a
    ``NAME[...]`` form is part of a value.  ``ValueError`` for an unknown or empty suffix (listing
    the known ones) or an empty base."""
    if not isinstance(spec, str):
        return spec, ()
    head, tail = "", spec
    if _bracket_form(spec) and "]" in spec:
        close = spec.rfind("]") + 1
        head, tail = spec[:close], spec[close:]
    parts = tail.replace("++", _LITERAL_PLUS).split("+")
    base = (head + parts[0]).replace(_LITERAL_PLUS, "+")
    suffixes = tuple(part.replace(_LITERAL_PLUS, "+") for part in parts[1:])
    known = ", ".join(f"+{name} ({text})" for name, text in POLICY_SUFFIXES.items())
    for suffix in suffixes:
        name, at, preset = suffix.partition("@")
        if name not in POLICY_SUFFIXES:
            raise ValueError(f"policy spec {spec!r}: unknown suffix '+{suffix}'; known suffixes: {known} "
                             f"(write a literal '+' in a path as '++')")
        if at:
            _check_suffix_preset(spec, name, preset)
    if suffixes and not base:
        raise ValueError(f"policy spec {spec!r} names no policy before '+{suffixes[0]}'")
    return base, suffixes


def _check_suffix_preset(spec: str, name: str, preset: str) -> None:
    """``ValueError`` unless ``+NAME@PRESET`` names a known preset of a suffix that has them
    (``+cbf@PRESET``: :data:`swarm_env.safety.CBF_PRESETS`)."""
    from swarm_env.safety import CBF_PRESETS

    if name != "cbf":
        raise ValueError(f"policy spec {spec!r}: suffix '+{name}' takes no preset ('+{name}@{preset}'); only +cbf@PRESET does")
    if preset not in CBF_PRESETS:
        raise ValueError(f"policy spec {spec!r}: unknown filter preset '+cbf@{preset}'; known: "
                         f"{', '.join(f'+cbf@{key}' for key in sorted(CBF_PRESETS))}")


def join_suffixes(base: str, *suffixes: str) -> str:
    """The spec of ``base`` (a plain spec, ``+`` in it taken literally) with ``suffixes`` applied
    left to right: the inverse of :func:`split_suffixes`."""
    if _bracket_form(base) and "]" in base:
        close = base.rfind("]") + 1
        base = base[:close] + base[close:].replace("+", "++")
    else:
        base = base.replace("+", "++")
    spec = "".join([base, *(f"+{suffix}" for suffix in suffixes)])
    split_suffixes(spec)
    return spec


def _apply_suffixes(controller: Any, suffixes: tuple[str, ...], env: SwarmEnv) -> Any:
    """``controller`` wrapped by each suffix in turn (left to right)."""
    for suffix in suffixes:
        name, _, preset = suffix.partition("@")
        if name == "cbf":
            from swarm_env.safety import safe, with_preset

            params = with_preset(env.config.safety, preset) if preset else None
            controller = safe(controller, env.obs_layout, env.config, params)
        elif suffix == "discrete":
            controller = DiscreteController(controller, env.config)
    return controller


class DiscreteController:
    """``controller`` with each robot's command replaced by the nearest row of the action table
    (:func:`swarm_env.action_table`; nearest in fractions of the limits,
    :func:`swarm_env.actuation.nearest_entries`), for all robots at once.  In a discrete env
    (``action_type="discrete"``) it returns the (N,) indices; in a continuous one the rows
    themselves as (N, 2) normalised actions, which the engine turns into the same commands."""

    def __init__(self, controller: Any, config: SwarmConfig) -> None:
        self.inner = controller
        self.table = action_table(config)
        """(K, 2) the commands, (forward speed m/s, turn rate rad/s)."""
        self.limits = np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])
        self.indices_out = config.control.action_type is ActionType.DISCRETE
        """Return indices (a discrete env) rather than normalised table rows."""
        self.symbols = config.control.message_levels ** config.control.message_dim if self.indices_out else 1
        """Message symbols per table row of a discrete env (index ``row S + symbol``): the
        controller does not talk, so it sends symbol 0."""
        self.name = f"{getattr(controller, 'name', type(controller).__name__)}+discrete"

    @property
    def rows_independent(self) -> bool:
        """As the wrapped controller's: the mapping acts on each row alone."""
        return bool(getattr(self.inner, "rows_independent", False))

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.inner.reset(n_robots, seed)

    def reset_rows(self, rows: slice) -> None:
        self.inner.reset_rows(rows)

    def act(self, obs: np.ndarray) -> np.ndarray:
        indices = nearest_entries(self.inner.act(obs), self.table, self.limits)
        return indices * self.symbols if self.indices_out else self.table[indices] / self.limits


def register_loader(prefix: str, loader: PolicyLoader) -> None:
    """Make ``PREFIX:PATH`` specs load through ``loader(path, env)`` in this process (it takes
    precedence over an entry point of the same name)."""
    if not isinstance(prefix, str) or not prefix or ":" in prefix:
        raise ValueError(f"loader prefix {prefix!r} is invalid: a non-empty name without ':'")
    if not callable(loader):
        raise ValueError(f"loader for prefix {prefix!r} is not callable: {loader!r}")
    _registered[prefix] = loader


@functools.cache
def _entry_points() -> dict[str, EntryPoint]:
    """The declared loaders by prefix (read once per process: metadata does not change)."""
    return {point.name: point for point in entry_points(group=LOADER_GROUP)}


def loader_prefixes() -> list[str]:
    """Every prefix a ``PREFIX:PATH`` spec may use, sorted."""
    return sorted({*_registered, *_entry_points()})


def policy_loader(prefix: str) -> PolicyLoader:
    """The loader of ``PREFIX:PATH`` specs: the registered one, else the entry point's (loaded now);
    ``ValueError`` naming the prefix, and the entry point if it fails to load."""
    if prefix in _registered:
        return _registered[prefix]
    point = _entry_points().get(prefix)
    if point is None:
        raise ValueError(f"unknown policy prefix {prefix!r}: no loader registered; valid policies: {policy_forms()}")
    try:
        loader = point.load()
    except (ImportError, AttributeError) as exc:
        raise ValueError(
            f"policy prefix {prefix!r}: its loader, the entry point {point.value!r} of group "
            f"{LOADER_GROUP!r}, failed to load: {exc}"
        ) from exc
    if not callable(loader):
        raise ValueError(f"policy prefix {prefix!r}: the entry point {point.value!r} is not callable")
    return loader


def _registry() -> dict[str, Any]:
    from baselines import REGISTRY

    return REGISTRY


def policy_forms() -> str:
    """Human-readable list of the valid policy specs (for error messages and --help)."""
    names = ", ".join(sorted(_registry()))
    hooks = ", ".join(f"{p}:PATH" for p in loader_prefixes())
    presets = ", ".join(f"{name}@{preset}" for name in sorted(_registry()) for preset in sorted(gain_presets(name)))
    return (f"a controller name ({names}), one with gains changed (NAME[FIELD=VALUE,...]), "
            f"a named gain preset ({presets or 'none'}; NAME@PRESET[FIELD=VALUE,...] changes some of its gains) "
            f"or a trained policy ({hooks})")


# ----------------------------------------------------------------------------------------------
# NAME[FIELD=VALUE,...]: a scripted controller with some gains changed
# ----------------------------------------------------------------------------------------------


def _gained_names() -> list[str]:
    """The registered controllers that have gains (a ``default_gains()``), sorted."""
    return sorted(name for name, factory in _registry().items() if callable(getattr(factory, "default_gains", None)))


def _split_gains_spec(spec: str) -> tuple[str, str] | None:
    """``(NAME, "FIELD=VALUE,...")`` of a ``NAME[...]`` spec; None for the other forms (a ``[``
    after a ``PREFIX:`` belongs to a path).  ``ValueError`` for a bracket form that is malformed."""
    if not _bracket_form(spec):
        return None
    start = spec.find("[")
    if start == 0:
        raise ValueError(f"policy spec {spec!r} names no controller before '[': use NAME[FIELD=VALUE,...]")
    if not spec.endswith("]"):
        raise ValueError(f"policy spec {spec!r} is not NAME[FIELD=VALUE,...]: it must end with ']'")
    return spec[:start].strip(), spec[start + 1 : -1]


def _bracket_form(spec: str) -> bool:
    """Whether ``spec`` is meant as ``NAME[...]``: a ``[`` with no ``PREFIX:`` before it."""
    start = spec.find("[")
    return start >= 0 and ":" not in spec[:start]


def _gain_value(where: str, field: str, hint: Any, value: Any) -> Any:
    """``value`` converted to the gains field's type ``hint``; ``ValueError`` naming the field."""
    if hint is bool:
        if isinstance(value, bool):
            return value
        expected = "true or false"
    elif hint is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        if isinstance(value, float) and value.is_integer():
            return int(value)
        expected = "a whole number"
    elif hint is float:
        if isinstance(value, (int, float)) and not isinstance(value, bool) and not math.isnan(value):
            return float(value)
        expected = "a number other than nan" if isinstance(value, float) else "a number"
    else:  # pragma: no cover - every gains field is a bool, an int or a float
        raise ValueError(f"{where}: field {field!r} has type {hint!r}, which a policy spec cannot set")
    raise ValueError(f"{where}: {field} = {value!r} is invalid: expected {expected} ({hint.__name__})")


def _preset_form(spec: str) -> bool:
    """Whether ``spec`` is meant as ``NAME@PRESET`` (optionally followed by ``[...]``): an ``@``
    with no ``PREFIX:`` and no ``[`` before it."""
    at = spec.find("@")
    return at >= 0 and ":" not in spec[:at] and "[" not in spec[:at]


def gain_presets(name: str) -> dict[str, dict[str, Any]]:
    """The named gain settings of controller ``name`` (its factory's ``gain_presets``: preset ->
    the fields it changes), empty if it has none or is not registered."""
    return dict(getattr(_registry().get(name), "gain_presets", None) or {})


def preset_gains(name: str, preset: str) -> Any:
    """The gains of ``NAME@PRESET``: controller ``name``'s ``default_gains()`` with the preset's
    fields replaced; ``ValueError`` naming the preset and listing the known ones."""
    registry = _registry()
    gained = ", ".join(_gained_names())
    if name not in registry:
        raise ValueError(f"unknown controller {name!r} in '{name}@{preset}'; controllers with gains: {gained}")
    make_defaults = getattr(registry[name], "default_gains", None)
    if not callable(make_defaults):
        raise ValueError(f"controller {name!r} has no gains, so no preset '{name}@{preset}'; controllers with gains: {gained}")
    presets = gain_presets(name)
    if preset not in presets:
        known = ", ".join(f"{name}@{key}" for key in sorted(presets)) or "none"
        raise ValueError(f"unknown gain preset {preset!r} of {name}; known presets: {known}")
    return dataclasses.replace(make_defaults(), **presets[preset])


def policy_gains(spec: str) -> tuple[str, Any] | None:
    """For a ``NAME[FIELD=VALUE,...]``, ``NAME@PRESET`` or ``NAME@PRESET[FIELD=VALUE,...]`` spec,
    the controller name and the gains it runs with: the controller's ``default_gains()`` (or the
    preset's gains, :func:`preset_gains`) with the given fields replaced (``dataclasses.replace``,
    so the gains dataclass checks the result); None for every other form of spec.

    Raises a one-line ``ValueError`` naming the spec and, where it is at fault, the field, with
    what is allowed: an unknown controller or one without gains (the controllers with gains are
    listed), a field that is not one of its gains (its fields are listed), a field given twice, a
    value of the wrong type, or gains that their dataclass rejects.
    """
    if not isinstance(spec, str):
        return None
    split = _split_gains_spec(spec)
    if split is None and not _preset_form(spec):
        return None
    name, body = split if split is not None else (spec.strip(), None)
    where = f"policy spec {spec!r}"
    preset = None
    if _preset_form(name):
        name, _, preset = (part.strip() for part in name.partition("@"))
    registry = _registry()
    gained = ", ".join(_gained_names())
    if name not in registry:
        raise ValueError(f"{where}: unknown controller {name!r}; controllers with gains: {gained}")
    make_defaults = getattr(registry[name], "default_gains", None)
    if not callable(make_defaults):
        raise ValueError(f"{where}: controller {name!r} has no gains to change; controllers with gains: {gained}")
    try:
        defaults = make_defaults() if preset is None else preset_gains(name, preset)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from exc
    if body is None:
        return name, defaults
    gains_class = type(defaults)
    hints = typing.get_type_hints(gains_class)
    fields = [f.name for f in dataclasses.fields(gains_class)]
    try:
        assignments = parse_assignments(body)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from exc
    changes: dict[str, Any] = {}
    for field, value in assignments:
        if field not in fields:
            raise ValueError(f"{where}: {field!r} is not a gain of {name} ({gains_class.__name__}); allowed: {', '.join(fields)}")
        if field in changes:
            raise ValueError(f"{where}: {field} is given twice")
        changes[field] = _gain_value(where, field, hints[field], value)
    try:
        return name, dataclasses.replace(defaults, **changes)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from exc


def _gain_text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and math.isinf(value):
        return ".inf" if value > 0 else "-.inf"
    return repr(value)


def gains_spec(name: str, **fields: Any) -> str:
    """The spec ``NAME[FIELD=VALUE,...]`` of controller ``name`` with ``fields`` set, in the order
    given (``NAME`` alone without fields); values are written so that they read back exactly
    (``repr`` of a float).  Checked: ``ValueError`` as in :func:`policy_gains`."""
    if not fields:
        validate_policy_spec(name)
        return name
    spec = f"{name}[{','.join(f'{key}={_gain_text(value)}' for key, value in fields.items())}]"
    policy_gains(spec)
    return spec


def is_scripted(spec: str) -> bool:
    """Whether ``spec`` names a scripted controller of :data:`baselines.REGISTRY` (by name, or its
    ``NAME[...]`` / ``NAME@PRESET`` gains form, with any ``+SUFFIX``) rather than a saved model.
    The scripted controllers read no message field of the observation and send no message
    (``message_dim`` > 0: :func:`swarm_env.messages.silent_messages`)."""
    base, _ = split_suffixes(spec)
    return isinstance(base, str) and (base in _registry() or policy_gains(base) is not None)


def validate_policy_spec(spec: str) -> None:
    """Raise ``ValueError`` (or ``FileNotFoundError``) if ``spec`` cannot be resolved.

    Cheap: checks the name, the prefix's loader and the path's existence, loads no model.
    """
    if not isinstance(spec, str) or not spec:
        raise ValueError(f"policy spec {spec!r} is invalid; valid policies: {policy_forms()}")
    spec, _ = split_suffixes(spec)
    if spec in _registry() or policy_gains(spec) is not None:
        return
    prefix, sep, path = spec.partition(":")
    if not sep or not prefix:
        raise ValueError(f"unknown policy {spec!r}; valid policies: {policy_forms()}")
    if prefix not in loader_prefixes():
        raise ValueError(f"unknown policy prefix {prefix!r} in {spec!r}; valid policies: {policy_forms()}")
    if not path:
        raise ValueError(f"policy {spec!r} names no path: use {prefix}:PATH")
    if not os.path.exists(path):
        raise FileNotFoundError(f"policy {spec!r}: path {path!r} does not exist")
    policy_loader(prefix)


def policy_spec_error(spec: str) -> str | None:
    """Why ``spec`` cannot be resolved, ending with the valid forms (for a CLI's error), or None."""
    try:
        validate_policy_spec(spec)
    except (ValueError, FileNotFoundError) as exc:
        # a NAME[...] error already lists what its controller or field allows
        listed = "valid" in str(exc) or _bracket_form(spec) or _preset_form(spec)
        return str(exc) if listed else f"{exc}; valid policies: {policy_forms()}"
    return None


def policy_load_error(spec: str, config: SwarmConfig) -> str | None:
    """Why the policy ``spec`` cannot be built for ``config`` (a missing, empty, truncated or
    foreign model file, broken statistics, a run folder whose files disagree, a layout the model
    was not trained on), in one line; None if it can.  The CLIs call it before any episode runs."""
    problem = policy_spec_error(spec)
    if problem:
        return problem
    base, _ = split_suffixes(spec)
    if base in _registry() or policy_gains(base) is not None:  # scripted: nothing to load
        return None
    env = SwarmEnv(config)
    try:
        make_policy(spec, env)
    except (ValueError, OSError, ImportError) as exc:  # ImportError: a loader's optional extra is missing
        return f"policy {spec!r}: {str(exc).splitlines()[0]}"
    finally:
        env.close()
    return None


def make_policy(spec: str, env: SwarmEnv) -> Any:
    """The controller a policy spec names, built for ``env`` (see the module docstring)."""
    validate_policy_spec(spec)
    base, suffixes = split_suffixes(spec)
    return _apply_suffixes(_make_base_policy(base, env), suffixes, env)


def _make_base_policy(spec: str, env: SwarmEnv) -> Any:
    """The controller of a spec without suffixes."""
    registry = _registry()
    if spec in registry:
        return registry[spec](env.obs_layout, env.config)
    gained = policy_gains(spec)
    if gained is not None:
        name, gains = gained
        return registry[name](env.obs_layout, env.config, gains=gains)
    prefix, _, path = spec.partition(":")
    return policy_loader(prefix)(path, env)


def run_episode(
    config: SwarmConfig,
    spec: str,
    seed: int,
    *,
    record_frames: bool = False,
    max_steps: int | None = None,
) -> EpisodeResult:
    """One episode of the policy ``spec`` on ``config`` from ``seed``, recorded (labelled ``spec``;
    ``record_frames`` and ``max_steps`` as in :func:`swarm_env.episodes.record_episode`)."""
    env = SwarmEnv(config, render_mode="rgb_array" if record_frames else None)
    try:
        controller = make_policy(spec, env)
        return record_episode(config, controller, seed, label=spec, record_frames=record_frames, max_steps=max_steps, env=env)
    finally:
        env.close()


def run_episodes(
    config: SwarmConfig, spec: str, seeds: Sequence[int], *, max_steps: int | None = None
) -> list[EpisodeResult]:
    """:func:`run_episode` for each of ``seeds``, the same results bit for bit (tested), but for a
    policy whose rows are independent all episodes are stepped together in one
    :class:`~swarm_env.SwarmVectorEnv`, one controller call per step for all of them."""
    env = SwarmEnv(config)
    try:
        controller = make_policy(spec, env)
        return record_episodes(config, controller, seeds, label=spec, max_steps=max_steps, env=env)
    finally:
        env.close()
