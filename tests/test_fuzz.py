"""Fuzzing configs and actions (hypothesis, bounded in time).

Every example either gets a clear error (a ``ValueError`` that names the field, or the agent)
or runs validly: observations inside their space, ``state()`` inside ``state_space``, nothing
non-finite; and a refused step leaves the env as it was.
"""

from __future__ import annotations

import dataclasses
import math
import re

import gymnasium
import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import swarm_env
from swarm_env.config import _SECTIONS, _field_owners

FIELDS = sorted(_field_owners())
_DEFAULTS = {f.name: f.default for cls in _SECTIONS.values() for f in dataclasses.fields(cls)
             if f.default is not dataclasses.MISSING}
_JUNK = [None, "x", "", [], [1, 2], {"a": 1}, True, False, -1, 0, 0.5, 1, 3, 1e300, -1e300, math.nan, math.inf,
         -math.inf, np.int64(2), np.float32(0.7), np.bool_(True), np.array([1.0, 2.0])]


@st.composite
def field_values(draw, name: str):
    """A value for config field ``name``: near its default, or junk of any kind."""
    default = _DEFAULTS.get(name)
    kind = draw(st.integers(0, 3))
    if kind == 0 and isinstance(default, bool):
        return draw(st.sampled_from([True, False, np.bool_(False)]))
    if kind == 0 and isinstance(default, int):
        return draw(st.integers(0, max(1, 4 * default)))
    if kind == 0 and isinstance(default, float):
        return default * draw(st.floats(0.0, 4.0))
    if kind == 1 and isinstance(default, (int, float)) and not isinstance(default, bool):
        return draw(st.one_of(st.floats(-1e3, 1e3), st.sampled_from([math.nan, math.inf, -math.inf])))
    return draw(st.sampled_from(_JUNK))


@st.composite
def overrides(draw):
    names = draw(st.lists(st.sampled_from(FIELDS), min_size=1, max_size=3, unique=True))
    return {name: draw(field_values(name)) for name in names}


def _random_action(space, rng: np.random.Generator):
    """A uniform action of ``space``: an index of a Discrete one, else a point of the Box (any
    width: 2 motion values plus ``message_dim`` message values)."""
    if isinstance(space, gymnasium.spaces.Discrete):
        return int(rng.integers(space.n))
    return rng.uniform(space.low, space.high)


def _run_briefly(env, rng, steps: int = 12) -> None:
    obs, _ = env.reset(seed=int(rng.integers(1000)))
    space = env.observation_space(env.possible_agents[0])
    action_space = env.action_space(env.possible_agents[0])
    for _ in range(steps):
        assert all(space.contains(o) for o in obs.values()), "observation outside its space"
        state = env.state()
        assert np.all(np.isfinite(state)) and env.state_space.contains(state), "state outside state_space"
        if not env.agents:
            break
        obs, rewards, *_ = env.step({a: _random_action(action_space, rng) for a in env.agents})
        assert all(math.isfinite(r) for r in rewards.values()), "non-finite reward"


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(overrides(), st.sampled_from(["four_nodes_10", "one_node_4", "dense_20"]))
@example({"message_dim": 1}, "four_nodes_10")  # found by CI on 2026-12-25: actions wider than 2
@example({"action_type": "discrete"}, "one_node_4")
def test_any_config_gets_a_clear_error_or_runs_validly(changes, scenario):
    try:
        env = swarm_env.parallel_env(scenario, **changes)
        env.reset(seed=0)  # some limits show only when the robots are placed (the spawn region's room)
    except ValueError as exc:
        message = str(exc)
        # the message names the field changed, or the one it collides with (a spawn region too
        # small for bigger robots; the substeps a faster robot needs)
        assert any(name in message for name in FIELDS), f"{changes}: unclear error {message!r}"
        return
    _run_briefly(env, np.random.default_rng(0))


_ACTIONS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(lambda v: np.array([v, 0.0])),
    st.sampled_from([np.zeros(3), np.zeros((2, 1)), np.array(["a", "b"]), None, "fast", [0.1], 5.0,
                     np.array([1e300, -1e300]), np.array([2.0, -7.0]), np.array([0.5, 0.5], np.float16)]),
)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 9), _ACTIONS), min_size=1, max_size=4), st.booleans(), st.booleans())
def test_any_action_gets_a_clear_error_or_a_valid_step(bad, drop_one, extra_key):
    env = swarm_env.parallel_env(max_cycles=30)
    env.reset(seed=3)
    actions = {a: np.zeros(2) for a in env.agents}
    for robot, value in bad:
        actions[f"robot_{robot}"] = value
    if drop_one:
        actions.pop("robot_0")
    if extra_key:
        actions["robot_99"] = np.zeros(2)
    before = (env.positions_m.copy(), env.state().copy(), env.time_s)
    try:
        obs, *_ = env.step(actions)
    except ValueError as exc:
        assert "robot_" in str(exc) or "action" in str(exc), f"unclear error {exc!r}"
        after = (env.positions_m, env.state(), env.time_s)
        assert all(np.array_equal(x, y) for x, y in zip(before[:2], after[:2])) and before[2] == after[2]
        _run_briefly(env, np.random.default_rng(1), steps=3)  # still usable
        return
    space = env.observation_space("robot_0")
    assert all(space.contains(o) for o in obs.values()) and env.state_space.contains(env.state())


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=0, max_size=60), st.integers(1, 4))
def test_vector_env_actions_of_any_shape_and_value(values, copies):
    venv = swarm_env.vector_env(n_envs=copies, max_cycles=30)
    venv.reset(seed=0)
    n = venv.n_robots
    array = np.resize(np.asarray(values or [0.0], dtype=float), (copies, n, 2)) if len(values) % 2 == 0 else np.asarray(values)
    before = venv.state().copy()
    try:
        obs, rewards, *_ = venv.step(array)
    except ValueError as exc:
        assert "actions" in str(exc)
        assert np.array_equal(before, venv.state())
        return
    assert np.all(np.isfinite(obs)) and np.all(np.isfinite(rewards))
    low, high = venv.observation_space.low, venv.observation_space.high
    assert np.all((obs >= low) & (obs <= high))


@pytest.mark.parametrize("name", FIELDS)
def test_every_field_refuses_a_string_or_names_what_is_wrong(name):
    """A deterministic sweep beside the random one: each field given text it cannot take."""
    try:
        swarm_env.make_config(**{name: "not-a-value"})
    except ValueError as exc:
        assert name in str(exc), str(exc)
    else:  # only the informational scenario name takes any text
        assert name == "scenario"


_ARENA_W, _ARENA_H = 3.2, 2.0  # one_node_4's arena


def _obstacle_gap_to_arena_m(kind, x, y, a, b, angle):
    """Signed gap between an obstacle and the arena rectangle, m: > 0 apart, < 0 overlapping.

    In closed form: for a circle the distance from its centre to the rectangle less its radius;
    for a box the largest separation along the four edge normals of the two rectangles
    (separating axis theorem), which is the gap when positive and a negative overlap otherwise.
    """
    if kind == "circle":
        dx = max(0.0 - x, 0.0, x - _ARENA_W)
        dy = max(0.0 - y, 0.0, y - _ARENA_H)
        inside_depth = min(x, _ARENA_W - x, y, _ARENA_H - y)
        return math.hypot(dx, dy) - a if (dx or dy) else -inside_depth - a
    c, s_ = math.cos(angle), math.sin(angle)
    box = np.array([(x + c * du - s_ * dv, y + s_ * du + c * dv)
                    for du, dv in ((-a / 2, -b / 2), (a / 2, -b / 2), (a / 2, b / 2), (-a / 2, b / 2))])
    arena = np.array([(0.0, 0.0), (_ARENA_W, 0.0), (_ARENA_W, _ARENA_H), (0.0, _ARENA_H)])
    gaps = []
    for axis in ((1.0, 0.0), (0.0, 1.0), (c, s_), (-s_, c)):
        p, q = box @ np.array(axis), arena @ np.array(axis)
        gaps.append(max(q.min() - p.max(), p.min() - q.max()))
    return max(gaps)


@settings(max_examples=150, deadline=None)
@example("circle", 3.375, -1.09375, 1.109375, 0.1, 0.0)  # overlaps a corner by 1.7 mm: a grid missed it
@example("box", -0.6, 1.0, 1.2, 0.5, 0.0)  # touches the wall x = 0: either answer is right
@example("box", -0.61, 1.0, 1.2, 0.5, 0.0)  # 1 cm outside
@example("box", -0.59, 1.0, 1.2, 0.5, 0.7)  # turned, its corner reaches in
@given(st.sampled_from(["circle", "box"]), st.floats(-1.5, 4.7), st.floats(-1.5, 3.5), st.floats(0.1, 1.2),
       st.floats(0.1, 1.2), st.floats(-4.0, 4.0))  # thinner obstacles need more substeps
def test_an_obstacle_with_a_point_inside_the_arena_is_accepted_and_one_without_is_refused(kind, x, y, a, b, angle):
    obstacle = {"kind": kind, "center_xy_m": (x, y), "radius_m": a, "size_xy_m": (a, b), "angle_rad": angle}
    try:
        swarm_env.make_config("one_node_4", obstacles=(obstacle,))
        accepted = True
    except ValueError as exc:
        assert "ArenaConfig.obstacles[0]" in str(exc) and "entirely outside the arena" in str(exc)
        accepted = False
    # The exact geometry decides; within a nanometre of touching, either answer is right.
    gap = _obstacle_gap_to_arena_m(kind, x, y, a, b, angle)
    if gap < -1e-9:
        assert accepted, f"{obstacle} overlaps the arena by {-gap:.3g} m but was refused"
    if gap > 1e-9:
        assert not accepted, f"{obstacle} lies {gap:.3g} m outside the arena but was accepted"


@settings(max_examples=120, deadline=None)
@given(st.sampled_from(["ring", "line", "triangle", "square"]), st.integers(1, 8), st.floats(0.05, 4.0),
       st.floats(-4.0, 4.0), st.floats(0.0, _ARENA_W), st.floats(0.0, _ARENA_H))
def test_a_node_is_accepted_exactly_when_its_slots_lie_in_the_arena(shape, n_robots, spacing, rotation, x, y):
    from swarm_env.formations import build_formation, slot_offsets

    node = swarm_env.config.NodeSpec(beacon_xy_m=(x, y), n_robots=n_robots, shape=shape, spacing_m=spacing,
                                     rotation_rad=rotation)
    slots = np.asarray(node.beacon_xy_m) + slot_offsets(node)
    fits = bool(np.all((slots >= -1e-9) & (slots <= np.array([_ARENA_W, _ARENA_H]) + 1e-9)))
    try:
        config = swarm_env.make_config("one_node_4", nodes=(node,))
    except ValueError as exc:
        assert not fits and re.search(r"FormationConfig\.nodes\[0\]\.spacing_m .* slot \d+ of node 0 lies at", str(exc))
        return
    assert fits
    formation = build_formation(config.formation.nodes, config.formation.assignment, np.zeros((n_robots, 2)))
    assert np.all(formation.slots(formation.beacons(0.0)) <= np.array([_ARENA_W, _ARENA_H]) + 1e-9)


# -- run folders, resume records, cache entries ---------------------------------------------------
# A damaged or edited record is refused with one error naming the file (a RunFolderError, a
# ValueError), or, for a cache entry, computed again with one line naming it: never trusted.

import json  # noqa: E402
import os  # noqa: E402
import shutil  # noqa: E402

import yaml  # noqa: E402

from experiments.jobs import CachedJob, Job, cache_entry_problem, cached_numbers, read_cache_entry, write_cache_entry  # noqa: E402
from training import run_folder  # noqa: E402


@st.composite
def damaged_bytes(draw, original: bytes):
    """``original`` truncated, with a byte replaced, a span deleted, or a span duplicated."""
    kind = draw(st.integers(0, 3))
    k = draw(st.integers(0, len(original) - 1))
    if kind == 0:
        return original[:k]
    if kind == 1:
        return original[:k] + bytes([draw(st.integers(0, 255))]) + original[k + 1:]
    stop = draw(st.integers(k, min(len(original), k + 12)))
    return original[:k] + original[stop:] if kind == 2 else original[:stop] + original[k:]


_NUMBERS = {"seed": [5, 6], "deviation_m": [0.125, 0.5], "near_misses": [0.0, 3.0], "converged": [1.0, 0.0]}


@st.composite
def edited_entries(draw):
    """A cache entry edited as JSON: a number, a key, a type, or the stored hash changed."""
    entry = {"sha256": "", "numbers": {k: list(v) for k, v in _NUMBERS.items()}}
    kind = draw(st.integers(0, 4))
    key = draw(st.sampled_from(sorted(_NUMBERS)))
    if kind == 0:
        entry["numbers"][key][draw(st.integers(0, 1))] = draw(st.sampled_from([0.25, -1.0, 1e9, None, "x", True]))
    elif kind == 1:
        del entry["numbers"][key]
    elif kind == 2:
        entry["numbers"][key] = draw(st.sampled_from([[], [1.0], 3.0, "x", None, [[1.0], [2.0]]]))
    elif kind == 3:
        entry["extra"] = 1
    from experiments.jobs import numbers_sha256

    entry["sha256"] = numbers_sha256(entry["numbers"]) if kind in (2, 3) and draw(st.booleans()) else "0" * 64
    return entry


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.data())
def test_a_damaged_cache_entry_is_never_trusted(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("cache") / "entry.json"
    write_cache_entry(path, _NUMBERS)
    original = path.read_bytes()
    if data.draw(st.booleans()):
        path.write_bytes(data.draw(damaged_bytes(original)))
    else:
        path.write_text(json.dumps(data.draw(edited_entries())))
    numbers, problem = cache_entry_problem(path, [5, 6])
    if problem is None:  # only a change that leaves the numbers as stored is accepted (e.g. whitespace)
        assert numbers == _NUMBERS
    else:
        assert numbers is None and problem.strip()


def test_a_damaged_cache_entry_is_computed_again_with_one_line_naming_it(tmp_path, capsys):
    job = Job(swarm_env.make_config("one_node_4", max_cycles=5), "potential-field", 7, None, 2)
    path = tmp_path / "entry.json"
    fresh = cached_numbers(CachedJob(job, str(path)))
    assert read_cache_entry(str(path), job.seeds) == fresh  # a sound entry is read back
    for damaged in (path.read_text()[:30], json.dumps(fresh), "[]"):  # half a file; no hash; not an entry
        path.write_text(damaged)
        capsys.readouterr()
        assert cached_numbers(CachedJob(job, str(path))) == fresh
        message = capsys.readouterr().err.strip().splitlines()
        assert len(message) == 1 and str(path) in message[0] and "computed again" in message[0]
        assert cache_entry_problem(path, job.seeds) == (fresh, None)  # rewritten whole
    write_cache_entry(path, {**fresh, "seed": [1, 2]})  # sound, but another job's seeds
    assert cache_entry_problem(path, job.seeds)[1].startswith("holds seeds [1, 2]")


class _Saved:
    """Stands in for a model or statistics object: ``save`` writes fixed bytes."""

    def __init__(self, data: bytes) -> None:
        self.data = data

    def save(self, target) -> None:
        if hasattr(target, "write"):
            target.write(self.data)
        else:
            Path(target).write_bytes(self.data)


def _dead_pid() -> int:
    pid = 2**22 - 1
    while True:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return pid
        except PermissionError:
            pass
        pid -= 1


from pathlib import Path  # noqa: E402

_PRISTINE: dict[str, Path] = {}


def _checkpointed_run(tmp_path_factory) -> Path:
    """A run folder as a SIGKILL leaves it after a periodic checkpoint at 64 robot-steps (made once,
    copied per example): state training, status.yml naming checkpoints/000000000064 by hash."""
    if "run" not in _PRISTINE:
        folder = tmp_path_factory.mktemp("pristine") / "run"
        run = run_folder.RunFolder(folder)
        run_folder.write_start_records(run, swarm_env.make_config("one_node_4"), {"scenario": "one_node_4", "seed": 0,
                                       "timesteps": 128, "out": str(folder)}, "swarm-train ...", {"ppo": {"n_steps": 32}})
        run.save_checkpoint(_Saved(b"weights" * 20), _Saved(b"statistics"), 64, extra={"resume_state.pkl": b"state" * 9})
        run.status["pid"] = _dead_pid()
        run.write_status()
        _PRISTINE["run"] = folder
    copy = tmp_path_factory.mktemp("run") / "run"
    shutil.copytree(_PRISTINE["run"], copy)
    return copy


def _resume_or_error(folder: Path):
    try:
        return run_folder.RunFolder(folder, resume=True).status, None
    except ValueError as exc:
        return None, str(exc)


_RESUME_FIELDS = ("state", "timesteps", "checkpoint")
"""What a resume continues from (the files it reads are checked by hash when read).  ``pid`` and
``host`` only say whether the run may still be going: without them (a folder of a release before
they were recorded) a resume goes ahead, junk in them is refused."""
_JUNK_FIELDS = [None, "x", -1, 3, 64, 64.0, True, [], {}, {"path": "checkpoints/000000000064"},
                {"path": "/etc", "sha256": "0" * 64, "timesteps": 64}, "interrupted", "complete"]


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.data())
def test_a_damaged_or_edited_status_record_is_refused_naming_it(tmp_path_factory, data):
    folder = _checkpointed_run(tmp_path_factory)
    status_path = folder / "status.yml"
    pristine = yaml.safe_load(status_path.read_text())
    if data.draw(st.booleans()):
        status_path.write_bytes(data.draw(damaged_bytes(status_path.read_bytes())))
    else:
        edited = dict(pristine)
        field = data.draw(st.sampled_from([*_RESUME_FIELDS, "pid", "host", "files", "records", "resumes"]))
        if data.draw(st.booleans()):
            edited.pop(field)
        else:
            edited[field] = data.draw(st.sampled_from(_JUNK_FIELDS))
        status_path.write_text(yaml.safe_dump(edited))
    status, error = _resume_or_error(folder)
    if error is not None:
        assert str(folder) in error, error
        return
    # Accepted: the resume continues from exactly the record on disk, which is one a run writes
    # (another valid state, such as a Ctrl-C's "interrupted" beside the periodic checkpoint, is
    # a record a run can leave) and names the real checkpoint, never another one.
    given = yaml.safe_load(status_path.read_text())
    assert {k: status.get(k) for k in _RESUME_FIELDS} == {k: given.get(k) for k in _RESUME_FIELDS}
    assert given.get("state") in ("training", "interrupted", "complete")
    assert given.get("checkpoint") == pristine["checkpoint"] and given.get("timesteps") == pristine["timesteps"]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.sampled_from(["args.yml", "config.yml", "hyperparams.yml"]), st.data())
def test_a_damaged_or_edited_start_record_is_refused_naming_it(tmp_path_factory, name, data):
    folder = _checkpointed_run(tmp_path_factory)
    original = (folder / name).read_bytes()
    damaged = data.draw(damaged_bytes(original))
    (folder / name).write_bytes(damaged)
    try:
        record = run_folder.read_yaml(folder / name)
    except ValueError as exc:
        assert str(folder / name) in str(exc), str(exc)
        return
    assert damaged == original and record == yaml.safe_load(original)


@pytest.mark.parametrize("member", ["model.zip", "vecnormalize.pkl", "resume_state.pkl"])
@pytest.mark.parametrize("damage", ["truncate", "flip", "delete", "extra file"])
def test_a_damaged_checkpoint_is_refused_naming_it(tmp_path_factory, member, damage):
    folder = _checkpointed_run(tmp_path_factory)
    checkpoint = folder / "checkpoints" / "000000000064"
    target = checkpoint / member
    if damage == "truncate":
        target.write_bytes(target.read_bytes()[:-3])
    elif damage == "flip":
        data = bytearray(target.read_bytes())
        data[len(data) // 2] ^= 0x01
        target.write_bytes(bytes(data))
    elif damage == "delete":
        target.unlink()
    else:
        (checkpoint / "notes.txt").write_text("x")
    status, error = _resume_or_error(folder)
    assert status is None and "checkpoints/000000000064" in error and "differs from what the run recorded" in error
