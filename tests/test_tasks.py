"""The task API (swarm_env/tasks.py, docs/tasks.md): the docs' example runs, its reward term, its
observation fields and its termination rule in closed form, the default task unchanged, the
registry's errors, entry points and import paths."""

from __future__ import annotations

import re
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import swarm_env
from swarm_env import ObsField, Task
from swarm_env import tasks as tasks_module
from swarm_env.infos import reward_term_names

DOC = Path(__file__).resolve().parents[1] / "docs" / "tasks.md"
SCENARIO = "one_node_4"


def doc_blocks() -> list[str]:
    """The python code blocks of docs/tasks.md, in order."""
    return re.findall(r"```python\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)


@pytest.fixture(autouse=True)
def registry():
    """Each test starts from the registry with the docs' example task registered, and leaves
    the registry as it found it."""
    saved = dict(tasks_module._REGISTRY)
    namespace: dict = {}
    exec(compile(doc_blocks()[0], str(DOC), "exec"), namespace)
    yield namespace
    tasks_module._REGISTRY.clear()
    tasks_module._REGISTRY.update(saved)


def test_the_docs_examples_run(registry):
    namespace = registry  # the first block ran there
    for block in doc_blocks()[1:]:
        exec(compile(block, str(DOC), "exec"), namespace)
    assert namespace["obs"].shape == (4, 4, swarm_env.obs_layout(swarm_env.make_config(SCENARIO)).size + 2)


def _wrap(angle):
    return np.angle(np.exp(1j * angle))


def _run_pair(m=3, steps=12, seed=5, **overrides):
    """The default env and the docs' task env, stepped with the same random actions: the
    observations, rewards, infos and true headings of both, step by step."""
    default = swarm_env.vector_env(SCENARIO, n_envs=m, **overrides)
    task = swarm_env.vector_env(SCENARIO, n_envs=m, task="hold_heading", **overrides)
    rng = np.random.default_rng(0)
    out = [(default.reset(seed=seed), task.reset(seed=seed), task.headings_rad)]
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (m, 4, 2))
        out.append((default.step(actions), task.step(actions), task.headings_rad))
    return default, task, out


def test_the_reward_term_is_its_closed_form_and_adds_to_the_engines_reward(registry):
    cls = registry["HoldHeading"]
    _, task, out = _run_pair()
    dt = task.config.physics.dt_s
    for (d_step, t_step, heading) in out[1:]:
        expected = -cls.weight_per_s * (1.0 - np.cos(heading - cls.target_rad)) * dt
        np.testing.assert_allclose(t_step.info["reward_heading"], expected, rtol=0, atol=1e-15)
        assert np.array_equal(t_step.rewards, d_step.rewards + t_step.info["reward_heading"])  # term order: last
        for key, value in d_step.info.items():  # the engine's infos untouched
            assert np.array_equal(t_step.info[key], value), key
    assert out[0][1].info["reward_heading"].tolist() == np.zeros((3, 4)).tolist()  # reset: 0, as every term


def test_the_task_mixes_into_the_team_reward_like_the_engines_terms():
    _, task, out = _run_pair(steps=3, team_mix=0.5)
    d_step, t_step, _ = out[-1]
    names = [*reward_term_names(task.config.reward), "heading"]  # the engine's terms, then the task's
    own = sum(t_step.info[f"reward_{name}"] for name in names)
    np.testing.assert_allclose(t_step.rewards, 0.5 * own + 0.5 * own.mean(axis=1, keepdims=True), atol=1e-12)


def test_the_observation_fields_are_named_bounded_and_computed_from_the_sensed_heading(registry):
    cls = registry["HoldHeading"]
    config = swarm_env.make_config(SCENARIO, task="hold_heading")
    layout = swarm_env.obs_layout(config)
    engine = swarm_env.obs_layout(swarm_env.make_config(SCENARIO))
    k = config.sensors.n_neighbours
    assert engine.size == engine.engine_size == 12 + 5 * k
    assert layout.engine_size == engine.size and layout.size == engine.size + 2
    assert layout.names == (*engine.names, "target_bearing_sin", "target_bearing_cos")
    assert layout.task_names == ("target_bearing_sin", "target_bearing_cos")
    assert layout.slices["target_bearing_sin"] == slice(engine.size, engine.size + 1)
    assert layout.slices["target_bearing_cos"] == slice(engine.size + 1, engine.size + 2)
    assert all(layout.slices[name] == engine.slices[name] for name in engine.names)  # the engine's offsets kept
    low, high = layout.bounds
    assert low[-2:].tolist() == [-1.0, -1.0] and high[-2:].tolist() == [1.0, 1.0]
    assert np.array_equal(low[:-2], engine.bounds[0]) and np.array_equal(high[:-2], engine.bounds[1])
    env = swarm_env.parallel_env(SCENARIO, task="hold_heading")
    assert env.observation_space("robot_0").shape == (layout.size,) and env.obs_layout == layout
    _, task, out = _run_pair()
    for (d_step, t_step, _) in out:
        d_obs, t_obs = d_step[0], t_step[0]
        assert np.array_equal(t_obs[..., :engine.size], d_obs)  # the engine's part unchanged, bit for bit
        sin_h, cos_h = layout.get(t_obs, "heading_sin"), layout.get(t_obs, "heading_cos")
        st, ct = np.sin(cls.target_rad), np.cos(cls.target_rad)
        assert np.array_equal(layout.get(t_obs, "target_bearing_sin"), np.float32(np.clip(st * cos_h - ct * sin_h, -1, 1)))
        assert np.array_equal(layout.get(t_obs, "target_bearing_cos"), np.float32(np.clip(ct * cos_h + st * sin_h, -1, 1)))
        assert task.observation_space.contains(t_obs)


def test_the_termination_rule_ends_exactly_the_copies_it_flags(registry):
    cls = registry["HoldHeading"]
    rule = cls(swarm_env.make_config(SCENARIO, task="hold_heading"))
    headings = np.array([[1.5, 1.6, 1.65, 1.5], [1.5, 1.6, 1.68, 1.5], [-4.75, 1.57, 1.57, 1.57]])
    step = tasks_module.TaskStep(*[None] * len(tasks_module.TaskStep._fields))._replace(headings_rad=headings)
    # |1.65 - pi/2| = 0.079 < 0.1, |1.68 - pi/2| = 0.109; -4.75 wraps to 1.533
    assert rule.terminated(step).tolist() == [True, False, True]

    class EndsCopyOneAtStepThree(Task):
        def terminated(self, step):
            return (np.arange(step.time_s.size) == 1) & np.isclose(step.time_s, 3 * step.dt_s)

    swarm_env.register_task("ends_copy_one", EndsCopyOneAtStepThree)
    venv = swarm_env.vector_env(SCENARIO, n_envs=3, task="ends_copy_one", success_bonus=7.0)
    venv.reset(seed=1)
    for t in range(1, 4):
        _, _, terminated, truncated, info = venv.step(np.zeros((3, 4, 2)))
        assert terminated.tolist() == [False, t == 3, False] and not truncated.any()
        assert not info["reward_success"].any()  # the success bonus is the engine's success only
    assert venv.ended.tolist() == [False, True, False]


def test_the_task_rule_is_ored_with_the_engines_success():
    class Never(Task):
        def terminated(self, step):
            return np.zeros_like(step.terminated)

    swarm_env.register_task("never", Never)
    overrides = dict(max_cycles=40, terminate_on_success=True, convergence_tol_m=1.0, success_bonus=2.0)
    plain = swarm_env.vector_env(SCENARIO, n_envs=2, **overrides)
    tasked = swarm_env.vector_env(SCENARIO, n_envs=2, task="never", **overrides)
    plain.reset(seed=1), tasked.reset(seed=1)
    for _ in range(40):
        a, b = plain.step(np.zeros((2, 4, 2))), tasked.step(np.zeros((2, 4, 2)))
        assert np.array_equal(a.terminated, b.terminated) and np.array_equal(a.rewards, b.rewards)
        if a.terminated.any() or a.truncated.any():
            break
    assert a.terminated.any() and a.info["reward_success"].max() == 2.0


def test_a_partial_reset_observes_the_reset_copies_only_with_their_time_zero():
    seen = []

    class Clock(Task):
        observation_fields = (ObsField("clock_s", 0.0, 100.0, "time since reset, s"),)

        def observe(self, view):
            seen.append(view.time_s.copy())
            return {"clock_s": view.time_s[:, None]}  # (C, 1) broadcasts over the robots

    swarm_env.register_task("clock", Clock)
    venv = swarm_env.vector_env(SCENARIO, n_envs=3, task="clock")
    venv.reset(seed=0)
    for _ in range(4):
        obs, *_ = venv.step(np.zeros((3, 4, 2)))
    assert np.allclose(venv.obs_layout.get(obs, "clock_s"), 0.4)
    obs, _ = venv.reset(copies=[1])
    assert seen[-1].tolist() == [0.0]  # the hook saw copy 1 alone
    assert np.allclose(venv.obs_layout.get(obs, "clock_s"), [[0.4] * 4, [0.0] * 4, [0.4] * 4])


def test_observation_values_are_clipped_to_the_declared_bounds():
    class Loud(Task):
        observation_fields = (ObsField("loud", -1.0, 2.0, "a value beyond its bounds"),)

        def observe(self, view):
            return {"loud": np.array([-5.0, 0.5, 1.5, 9.0])}  # (N,) broadcasts to (C, N)

    swarm_env.register_task("loud", Loud)
    venv = swarm_env.vector_env(SCENARIO, n_envs=2, task="loud")
    obs, _ = venv.reset(seed=0)
    assert venv.obs_layout.get(obs, "loud").tolist() == [[-1.0, 0.5, 1.5, 2.0]] * 2


def test_the_default_task_runs_no_hook_and_round_trips():
    config = swarm_env.make_config(SCENARIO)
    assert config.task.task == "formation" and swarm_env.vector_env(SCENARIO, n_envs=1)._task is None
    assert swarm_env.make_config(SCENARIO, task="formation") == config
    tasked = swarm_env.make_config(SCENARIO, task="hold_heading")
    assert swarm_env.SwarmConfig.from_dict(tasked.to_dict()) == tasked and tasked.to_dict()["task"] == {"task": "hold_heading"}
    assert swarm_env.SwarmConfig.from_yaml(tasked.to_yaml()) == tasked
    a, b = swarm_env.vector_env(SCENARIO, n_envs=2), swarm_env.vector_env(SCENARIO, n_envs=2, task="formation")
    assert a.info_keys == b.info_keys and a.obs_layout == b.obs_layout
    oa, _ = a.reset(seed=3)
    ob, _ = b.reset(seed=3)
    assert np.array_equal(oa, ob)


def test_a_bad_task_name_names_the_field_and_the_known_tasks():
    with pytest.raises(ValueError, match=r"TaskConfig.task = 'hold_headng' is invalid \(did you mean 'hold_heading'\?\)"
                                         r".*known tasks: formation, hold_heading"):
        swarm_env.parallel_env(SCENARIO, task="hold_headng")
    with pytest.raises(ValueError, match="TaskConfig.task = 3 is invalid"):
        swarm_env.make_config(SCENARIO, task=3)
    with pytest.raises(ValueError, match="known tasks"):
        swarm_env.SwarmConfig.from_dict({"task": {"task": "nowhere"}})
    with pytest.raises(ValueError, match="cannot import the task class"):
        swarm_env.make_config(SCENARIO, task="no_such_module_here:Task")


@pytest.mark.parametrize("name, cls, message", [
    ("formation", Task, "the engine's own task"),
    ("two words", Task, "must be an identifier"),
    ("plain", object, "not a subclass"),
    ("fields", type("T", (Task,), {"observation_fields": ("x",)}), "tuple of swarm_env.tasks.ObsField"),
    ("prefix", type("T", (Task,), {"observation_fields": (ObsField("nbr_x", 0, 1, ""),)}), "prefix 'nbr_'"),
    ("bounds", type("T", (Task,), {"observation_fields": (ObsField("x", 1, 1, ""),)}), "low < high"),
    ("twice", type("T", (Task,), {"reward_terms": ("a", "a")}), r"names \['a'\] are declared twice"),
    ("term", type("T", (Task,), {"reward_terms": ("a-b",)}), "not an identifier"),
])
def test_register_task_refuses_bad_tasks(name, cls, message):
    with pytest.raises(ValueError, match=message):
        swarm_env.register_task(name, cls)


def test_a_taken_name_needs_replace(registry):
    with pytest.raises(ValueError, match="already registered"):
        swarm_env.register_task("hold_heading", type("Other", (Task,), {}))
    swarm_env.register_task("hold_heading", registry["HoldHeading"])  # the same class again: fine
    swarm_env.register_task("hold_heading", type("Other", (Task,), {}), replace=True)


def test_names_of_engine_fields_and_terms_are_refused_when_the_env_is_built():
    swarm_env.register_task("shadow_field", type("T", (Task,), {"observation_fields": (ObsField("heading_sin", -1, 1, ""),)}))
    with pytest.raises(ValueError, match="'heading_sin' has the name of an engine field"):
        swarm_env.vector_env(SCENARIO, n_envs=1, task="shadow_field")
    swarm_env.register_task("shadow_term", type("T", (Task,), {"reward_terms": ("collision",)}))
    with pytest.raises(ValueError, match=r"task reward terms \['collision'\] have the names of engine terms"):
        swarm_env.vector_env(SCENARIO, n_envs=1, task="shadow_term")


def test_a_hook_that_returns_the_wrong_keys_or_shapes_is_named():
    class Wrong(Task):
        reward_terms = ("a",)
        observation_fields = (ObsField("f", 0, 1, ""),)

        def observe(self, view):
            return {"f": np.zeros((view.time_s.size, 3))}

        def rewards(self, step):
            return {"b": 0.0}

    swarm_env.register_task("wrong", Wrong)
    with pytest.raises(ValueError, match=r"Task.observe: 'f' has shape \(1, 3\), which does not broadcast to \(1, 4\)"):
        swarm_env.vector_env(SCENARIO, n_envs=1, task="wrong").reset(seed=0)
    Wrong.observe = lambda self, view: {"f": 0.5}
    venv = swarm_env.vector_env(SCENARIO, n_envs=1, task="wrong")
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"Task.rewards must return a dict with exactly the keys \['a'\], got \['b'\]"):
        venv.step(np.zeros((1, 4, 2)))


def test_the_hooks_get_read_only_views():
    class Writer(Task):
        def terminated(self, step):
            step.positions_m[...] = 0.0

    swarm_env.register_task("writer", Writer)
    venv = swarm_env.vector_env(SCENARIO, n_envs=1, task="writer")
    venv.reset(seed=0)
    with pytest.raises(ValueError, match="read-only"):
        venv.step(np.zeros((1, 4, 2)))


def _write_task_package(root: Path, entry_points: str | None) -> None:
    (root / "my_swarm_tasks.py").write_text(textwrap.dedent("""
        import numpy as np
        from swarm_env import ObsField, Task

        class Bonus(Task):
            reward_terms = ("bonus",)

            def rewards(self, step):
                return {"bonus": np.ones_like(step.slot_distance_m)}
    """))
    if entry_points is not None:
        info = root / "my_swarm_tasks-0.1.dist-info"
        info.mkdir()
        (info / "METADATA").write_text("Metadata-Version: 2.1\nName: my-swarm-tasks\nVersion: 0.1\n")
        (info / "entry_points.txt").write_text(entry_points)


def test_an_entry_point_task_is_found_by_name(tmp_path, monkeypatch):
    _write_task_package(tmp_path, "[swarm_env.tasks]\nbonus_task = my_swarm_tasks:Bonus\nbroken = my_swarm_tasks:Nope\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delitem(sys.modules, "my_swarm_tasks", raising=False)
    assert {"bonus_task", "broken"} <= set(swarm_env.known_task_names())
    venv = swarm_env.vector_env(SCENARIO, n_envs=2, task="bonus_task")
    venv.reset(seed=0)
    step = venv.step(np.zeros((2, 4, 2)))
    assert step.info["reward_bonus"].tolist() == [[1.0] * 4] * 2
    with pytest.raises(ValueError, match="the entry point 'my_swarm_tasks:Nope' of 'swarm_env.tasks' does not load"):
        swarm_env.make_config(SCENARIO, task="broken")


def test_an_import_path_names_a_task(tmp_path, monkeypatch):
    _write_task_package(tmp_path, None)
    monkeypatch.syspath_prepend(str(tmp_path))
    config = swarm_env.make_config(SCENARIO, task="my_swarm_tasks:Bonus")
    assert "reward_bonus" in swarm_env.SwarmVectorEnv(config).info_keys


def test_the_pettingzoo_api_test_passes_with_a_task():
    from pettingzoo.test import parallel_api_test

    parallel_api_test(swarm_env.parallel_env(SCENARIO, task="hold_heading", max_cycles=30), num_cycles=40)


def test_the_torchrl_specs_grow_by_the_task(registry):
    pytest.importorskip("torchrl")
    from torchrl.envs.utils import check_env_specs

    env = swarm_env.torchrl_env(SCENARIO, n_envs=2, task="hold_heading", max_cycles=10)
    size = swarm_env.obs_layout(env.config).size
    assert env.observation_spec["robots", "observation"].shape == (2, 4, size)
    assert "reward_heading" in env.observation_spec["robots", "info"].keys()
    check_env_specs(env)
    rollout = env.rollout(5)
    assert rollout["next", "robots", "observation"].shape == (2, 5, 4, size)


def test_worker_processes_run_an_import_path_task_as_one_process_does(tmp_path, monkeypatch):
    _write_task_package(tmp_path, None)
    monkeypatch.syspath_prepend(str(tmp_path))  # the workers get the parent's sys.path
    one = swarm_env.vector_env(SCENARIO, n_envs=4, task="my_swarm_tasks:Bonus")
    workers = swarm_env.vector_env(SCENARIO, n_envs=4, n_workers=2, task="my_swarm_tasks:Bonus")
    try:
        assert np.array_equal(one.reset(seed=2)[0], workers.reset(seed=2)[0])
        for _ in range(3):
            a, b = one.step(np.zeros((4, 4, 2))), workers.step(np.zeros((4, 4, 2)))
            assert np.array_equal(a.rewards, b.rewards) and a.info.keys() == b.info.keys()
            assert all(np.array_equal(a.info[key], b.info[key]) for key in a.info)
        assert b.info["reward_bonus"].tolist() == [[1.0] * 4] * 4
    finally:
        workers.close()
