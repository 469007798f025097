"""The study as declared in its YAML file (:data:`DEFAULT_STUDY`): methods, tracks, budget,
seeds, test scenarios, goals; read and checked by :func:`load_study`, the study file's one loader
(the file is parsed once, by :func:`experiments.frontier.read_study_file`, for both its own
sections and the ``frontier`` section)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarm_env.config import SwarmConfig
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import SCORED_METRICS, EpisodeMetric

from training.memory import check_memory_backend, parse_policy_memory
from training.stopping import parse_stop_rule

from ..configs import build_config
from ..frontier import DEFAULT_STUDY, FrontierStudy, frontier_section, read_study_file
from ..seeds import seeds_block

__all__ = ["ABLATION_FACTORS", "DEFAULT_STUDY", "DEFAULT_STUDY_V2", "ENDPOINTS", "METHOD_KEYS", "METRICS", "SCORED", "BACKENDS", "Method", "NamedConfig", "Study", "Track", "ablation_study",
           "load_study"]

DEFAULT_STUDY_V2 = Path(DEFAULT_STUDY).parent / "study_v2.yml"
"""Study v2 (issue 33 item 6), declared before any of its results; study v1 (:data:`DEFAULT_STUDY`) stays as it is."""

SCORED: tuple[EpisodeMetric, ...] = tuple(REGISTRY[name] for name in SCORED_METRICS)
"""The study's figures, from the registry (:data:`swarm_env.metrics.SCORED_METRICS`; smaller is
better for each).  A run's ``evaluations.yml`` rows name each by :attr:`EpisodeMetric.name`;
the study's episode numbers, YAML (``test.metrics``, ``test.goal``) and ``study.json`` by
:attr:`EpisodeMetric.key`."""

METRICS: tuple[str, ...] = tuple(metric.key for metric in SCORED)
"""The study's metric names (registry keys): final deviation (m), near-miss events, collisions,
team distance travelled (m)."""

BACKENDS = ("sb3", "benchmarl", "rllib")
"""The ``swarm-train`` backends a method may name."""

GROUP_BY = ("all", "type")
"""A method's agent groups (``swarm-train --group-by``): one shared policy, or one per robot type (benchmarl)."""


@dataclass(frozen=True)
class Method:
    """One learning method: the ``swarm-train`` backend, algorithm, residual switch and agent groups;
    study v2's methods (:data:`DEFAULT_STUDY_V2`) also name a warm start, a memory, tuned values and
    extra arguments (every one off by default, so a study v1 method's command is as it was)."""

    name: str
    backend: str
    algo: str
    residual: bool = False
    group_by: str = "all"
    """``all``: one policy shared by every robot; ``type``: one policy per robot type (``--group-by type``)."""
    bc_steps: int = 0
    """Behaviour-cloning gradient steps on the reference controller before PPO (``--bc-steps``; sb3; 0: none)."""
    policy_memory: str = "none"
    """``--policy-memory`` (training/memory.py: none, lstm, gru, framestack:K)."""
    tuned_from: str | None = None
    """A ``swarm-tune`` search folder whose ``best.yml`` the runs train with (``--tuned-from``; None: the defaults)."""
    hp: tuple[tuple[str, Any], ...] = ()
    """Hyperparameter overrides of this method (``--hp KEY=VALUE``, after the tuned values)."""
    overrides: tuple[tuple[str, Any], ...] = ()
    """Env config overrides of this method, after the track's (``--set FIELD=VALUE``; the ablation's reward)."""
    robot_steps: int | None = None
    """This method's budget in robot-steps (None: the study's ``training.robot_steps``; the ablation's budgets)."""

    @property
    def from_scratch(self) -> bool:
        """Whether the method starts from a random policy (not a residual on, nor a clone of, the controller)."""
        return not self.residual and self.bc_steps == 0


@dataclass(frozen=True)
class NamedConfig:
    """A named env config: a scenario with config overrides (a test scenario, a track's training config)."""

    name: str
    scenario: str
    overrides: tuple[tuple[str, Any], ...] = ()

    def config(self) -> SwarmConfig:
        return build_config(self.scenario, self.overrides)


@dataclass(frozen=True)
class Track:
    """A training config and the names of the test scenarios its models play."""

    name: str
    train: NamedConfig
    test: tuple[str, ...]


@dataclass(frozen=True)
class Study:
    """The study as declared in its YAML file (see the file for each field's meaning)."""

    reference: str
    tracks: tuple[Track, ...]
    robot_steps: int
    train_seeds: tuple[int, ...]
    eval_every_robot_steps: int
    methods: tuple[Method, ...]
    selection_seeds: range
    test_scenarios: dict[str, NamedConfig]
    goal: dict[str, float]
    eligible_deviation_ratio: float
    bootstrap_reps: int
    frontier: FrontierStudy
    """The ``frontier`` section (:func:`experiments.frontier.frontier_section`: the same file, its checks)."""
    hyperparams: Path | None = None
    """``training.hyperparams``: the hyperparameter table every run trains with (``--hyperparams``;
    relative to the study file), e.g. one holding the stopping rule; None: the backend's packaged one."""
    by_type: bool = False
    """``test.by_type``: the test metrics are also reported per robot type (settled fraction, the
    team's and each type's deviation, contacts by type pair, energy by type:
    :func:`experiments.study.report.by_type_block`)."""
    machine_hours: float | None = None
    """``machine_hours``: the study's declared estimate of its total training time, h (None: not declared)."""
    stop_rule: dict[str, Any] | None = None
    """``training.stop_rule`` (study v2): ``window_fraction``, ``min_improvement`` and ``min_timesteps``
    by ``from_scratch`` / ``warm_start`` (robot-steps); None: every run trains to its budget."""
    endpoints: tuple[str, ...] = ()
    """``test.endpoints`` (study v2): the declared endpoints, names from :data:`ENDPOINTS`."""
    zero_shot: str | None = None
    """``test.zero_shot`` (study v2): the test scenario no track trains on, of the ``no_worse_zero_shot`` endpoint."""
    ablation: dict[str, Any] | None = None
    """The ``ablation`` section (study v2): the factorial run when the goal is not met (:func:`ablation_study`)."""
    path: str = ""
    """The study file this was read from."""

    @property
    def test_seeds(self) -> range:
        """The test seeds (``test.seeds``, read with the frontier section)."""
        return self.frontier.seeds

    def budget(self, method: Method) -> int:
        """The robot-steps ``method`` trains at most (its own ``robot_steps`` or the study's)."""
        return self.robot_steps if method.robot_steps is None else method.robot_steps

    def method_stop_rule(self, method: Method) -> dict[str, Any] | None:
        """The ``eval.stop_rule`` of ``method``'s runs (None: off): the study's window and
        threshold, with the minimum robot-steps of a from-scratch or a warm-started method."""
        if self.stop_rule is None:
            return None
        minimum = self.stop_rule["min_timesteps"]["from_scratch" if method.from_scratch else "warm_start"]
        return {"min_timesteps": int(minimum), "window_fraction": float(self.stop_rule["window_fraction"]),
                "min_improvement": float(self.stop_rule["min_improvement"])}

    def method(self, name: str) -> Method:
        for method in self.methods:
            if method.name == name:
                return method
        raise ValueError(f"unknown method {name!r}; the study has {', '.join(m.name for m in self.methods)}")

    def track(self, name: str) -> Track:
        for track in self.tracks:
            if track.name == name:
                return track
        raise ValueError(f"unknown track {name!r}; the study has {', '.join(t.name for t in self.tracks)}")


def _named(name: str, block: dict[str, Any]) -> NamedConfig:
    """A ``{scenario: NAME, set: {FIELD: VALUE}}`` block."""
    return NamedConfig(name, str(block["scenario"]), tuple((block.get("set") or {}).items()))


METHOD_KEYS = ("backend", "algo", "residual", "group_by", "bc_steps", "policy_memory", "tuned_from", "hp", "set", "robot_steps")
"""The keys a ``methods`` entry may have (study v1 files use the first three)."""

ENDPOINTS = ("goal_ratios", "no_worse_zero_shot", "beyond_frontier_both_planes")
"""The endpoints a study file may declare (``test.endpoints``): the IQM ratios within ``test.goal``
on the first test scenario; no metric worse beyond doubt (:func:`.report.worse`) on the zero-shot
scenario ``test.zero_shot``; the best method's IQM point beyond the controller's frontier on both
planes (:data:`experiments.frontier.PLANES`)."""

ABLATION_FACTORS = ("robot_steps", "reward_preset", "policy_memory")
"""The factors an ``ablation`` section may vary: budget (robot-steps), reward preset, policy memory."""


def _mapping(block: Any, where: str) -> dict[str, Any]:
    if block is None:
        return {}
    if not isinstance(block, dict):
        raise ValueError(f"{where} must be a mapping, got {block!r}")
    return block


def _method(name: str, block: Any, path: str | Path) -> Method:
    """One ``methods`` entry; ValueError naming ``methods.NAME.KEY`` and what is allowed."""
    where = f"{path}: methods.{name}"
    block = _mapping(block, where)
    unknown = sorted(set(block) - set(METHOD_KEYS))
    if unknown:
        raise ValueError(f"{where} has unknown key(s) {unknown}; allowed: {', '.join(METHOD_KEYS)}")
    bc_steps = block.get("bc_steps", 0)
    if isinstance(bc_steps, bool) or not isinstance(bc_steps, int) or bc_steps < 0:
        raise ValueError(f"{where}.bc_steps = {bc_steps!r}: must be an integer >= 0 (gradient steps)")
    robot_steps = block.get("robot_steps")
    if robot_steps is not None and (isinstance(robot_steps, bool) or not isinstance(robot_steps, int) or robot_steps <= 0):
        raise ValueError(f"{where}.robot_steps = {robot_steps!r}: must be an integer > 0 (robot-steps) or absent")
    tuned_from = block.get("tuned_from")
    if tuned_from is not None and not isinstance(tuned_from, str):
        raise ValueError(f"{where}.tuned_from = {tuned_from!r}: must be a swarm-tune folder (a path) or absent")
    return Method(name, str(block["backend"]), str(block["algo"]), bool(block.get("residual", False)),
                  group_by=str(block.get("group_by", "all")), bc_steps=int(bc_steps), policy_memory=str(block.get("policy_memory", "none")), tuned_from=tuned_from,
                  hp=tuple(_mapping(block.get("hp"), f"{where}.hp").items()),
                  overrides=tuple(_mapping(block.get("set"), f"{where}.set").items()), robot_steps=robot_steps)


def _stop_rule(block: Any, path: str | Path) -> dict[str, Any] | None:
    """``training.stop_rule``: ``window_fraction``, ``min_improvement`` and ``min_timesteps:
    {from_scratch: INT, warm_start: INT}``; each checked by :func:`training.stopping.parse_stop_rule`."""
    if block is None:
        return None
    where = f"{path}: training.stop_rule"
    block = _mapping(block, where)
    minimum = _mapping(block.get("min_timesteps"), f"{where}.min_timesteps")
    if set(minimum) != {"from_scratch", "warm_start"}:
        raise ValueError(f"{where}.min_timesteps must be {{from_scratch: INT, warm_start: INT}} (robot-steps), got {minimum!r}")
    rest = {k: v for k, v in block.items() if k != "min_timesteps"}
    for kind, value in minimum.items():
        try:
            parse_stop_rule({**rest, "min_timesteps": value})
        except ValueError as exc:
            raise ValueError(f"{where} ({kind}): {exc}") from None
    return {"min_timesteps": dict(minimum), "window_fraction": float(rest.get("window_fraction", 0.2)),
            "min_improvement": float(rest.get("min_improvement", 0.05))}


def load_study(path: str | Path = DEFAULT_STUDY) -> Study:
    """Read and check a study file; a ValueError names the file and the field that is wrong (or
    says that the file cannot be read or parsed)."""
    data = read_study_file(path)
    frontier = frontier_section(data, str(path))  # also checks that data is a mapping
    try:
        training, selection, test = data["training"], data["selection"], data["test"]
        methods = tuple(_method(str(name), m, path) for name, m in data["methods"].items())
        hyperparams = training.get("hyperparams")
        scenarios = {name: _named(name, block) for name, block in test["scenarios"].items()}
        tracks = tuple(Track(name, _named(name, t["train"]), tuple(str(x) for x in t["test"]))
                       for name, t in data["tracks"].items())
        study = Study(
            reference=str(data["reference"]),
            tracks=tracks,
            robot_steps=int(training["robot_steps"]),
            train_seeds=tuple(int(s) for s in training["seeds"]),
            eval_every_robot_steps=int(training["eval_every_robot_steps"]),
            methods=methods,
            selection_seeds=seeds_block(selection["seeds"], f"{path}: selection.seeds"),
            test_scenarios=scenarios,
            goal={str(k): float(v) for k, v in test["goal"].items()},
            eligible_deviation_ratio=float(data["choice"]["eligible_deviation_ratio"]),
            bootstrap_reps=int(test["bootstrap_reps"]),
            frontier=frontier,
            hyperparams=None if hyperparams is None else (Path(path).parent / str(hyperparams)).resolve(),
            by_type=bool(test.get("by_type", False)),
            machine_hours=None if data.get("machine_hours") is None else float(data["machine_hours"]),
            stop_rule=_stop_rule(training.get("stop_rule"), path),
            endpoints=tuple(str(e) for e in test.get("endpoints") or ()),
            zero_shot=None if test.get("zero_shot") is None else str(test["zero_shot"]),
            ablation=data.get("ablation"),
            path=str(path),
        )
    except (KeyError, TypeError, AttributeError) as exc:
        raise ValueError(f"{path}: missing or malformed field {exc}") from None
    _check(study, data, path)
    return study


def _check(study: Study, data: dict[str, Any], path: str | Path) -> None:
    """The checks across fields of a read study (ValueError naming the field)."""
    for method in study.methods:
        if method.backend not in BACKENDS:
            raise ValueError(f"{path}: methods.{method.name}.backend {method.backend!r}; allowed: {', '.join(BACKENDS)}")
        if method.residual and method.backend != "sb3":
            raise ValueError(f"{path}: methods.{method.name}.residual is only supported by the sb3 backend")
        if method.group_by not in GROUP_BY:
            raise ValueError(f"{path}: methods.{method.name}.group_by {method.group_by!r}; allowed: {', '.join(GROUP_BY)}")
        if method.group_by != "all" and method.backend != "benchmarl":
            raise ValueError(f"{path}: methods.{method.name}.group_by {method.group_by!r} needs backend benchmarl "
                             "(sb3 and rllib train one shared policy)")
        if method.bc_steps and (method.residual or method.backend == "rllib" or (
                method.backend == "benchmarl" and (method.algo not in ("mappo", "ippo") or method.policy_memory != "none"))):
            raise ValueError(f"{path}: methods.{method.name}.bc_steps: behaviour cloning is supported by the sb3 backend "
                             "without residual (a residual starts as the controller already) and by benchmarl's "
                             "feed-forward mappo and ippo")
        try:
            check_memory_backend(parse_policy_memory(method.policy_memory), method.backend)
        except ValueError as exc:
            raise ValueError(f"{path}: methods.{method.name}.policy_memory: {exc}") from None
    if study.hyperparams is not None:
        _check_hyperparams(study, path)
    test = data["test"]
    declared = {  # switches the file states and this package implements: a file may not claim another
        "test.metrics": (test.get("metrics"), list(METRICS)),
        "test.aggregate": (test.get("aggregate"), "iqm"),
        "choice.best_method": (data["choice"].get("best_method"), "most_goals_on_selection"),
        "choice.shipped": (data["choice"].get("shipped"), "smallest_checkpoint_key"),
    }
    for field, (value, implemented) in declared.items():
        if value != implemented:
            raise ValueError(f"{path}: {field} = {value!r}; this version implements {implemented!r} only")
    unknown = sorted(set(study.goal) - set(METRICS))
    if unknown:
        raise ValueError(f"{path}: test.goal has unknown metrics {unknown}; allowed: {', '.join(METRICS)}")
    if len(set(study.train_seeds)) != len(study.train_seeds) or not study.train_seeds:
        raise ValueError(f"{path}: training.seeds must be distinct and not empty, got {list(study.train_seeds)}")
    if not study.tracks:
        raise ValueError(f"{path}: tracks must name at least one track")
    for track in study.tracks:
        unknown = [name for name in track.test if name not in study.test_scenarios]
        if unknown or not track.test:
            raise ValueError(f"{path}: tracks.{track.name}.test names {unknown or 'nothing'}; test.scenarios has "
                             f"{', '.join(study.test_scenarios)}")
        track.train.config()  # raises ValueError naming a bad override
    for scenario in study.test_scenarios.values():
        scenario.config()
    if study.machine_hours is not None and not study.machine_hours > 0:
        raise ValueError(f"{path}: machine_hours = {study.machine_hours!r}; must be a number of hours > 0")
    for track in study.tracks:  # per-type policies act on the slots they trained on
        for method in study.methods:
            if method.group_by == "all":
                continue
            from swarm_env.torchrl import agent_groups

            trained = {k: v.tolist() for k, v in agent_groups(track.train.config(), method.group_by).items()}
            for name in track.test:
                tested = {k: v.tolist() for k, v in agent_groups(study.test_scenarios[name].config(), method.group_by).items()}
                if tested != trained:
                    raise ValueError(f"{path}: tracks.{track.name}.test: {name} has other robot types in its slots "
                                     f"({tested}) than the training config ({trained}); method {method.name} trains "
                                     "one policy per type and cannot play it")

    unknown = [e for e in study.endpoints if e not in ENDPOINTS]
    if unknown:
        raise ValueError(f"{path}: test.endpoints has unknown endpoint(s) {unknown}; allowed: {', '.join(ENDPOINTS)}")
    if "no_worse_zero_shot" in study.endpoints and not all(study.zero_shot in t.test for t in study.tracks):
        raise ValueError(f"{path}: test.zero_shot = {study.zero_shot!r} must name a test scenario of every track "
                         f"({', '.join(study.tracks[0].test)}) when test.endpoints has no_worse_zero_shot")
    if study.ablation is not None:
        ablation_study(study)  # raises ValueError naming a bad ablation field



def _check_hyperparams(study: Study, path: str | Path) -> None:
    """``training.hyperparams`` loads for every method and track (its backend's checks), and
    its stopping rule (``eval.stop_rule``), if any, parses."""
    from training.stopping import parse_stop_rule

    if not study.hyperparams.is_file():
        raise ValueError(f"{path}: training.hyperparams {str(study.hyperparams)!r} is not a file")
    for method in study.methods:
        if method.backend != "benchmarl":
            raise ValueError(f"{path}: training.hyperparams is a benchmarl table; methods.{method.name} has backend "
                             f"{method.backend!r}")
        from training.benchmarl_backend import load_hyperparams

        for track in study.tracks:
            try:
                hp = load_hyperparams(study.hyperparams, track.train.scenario, method.algo)
                parse_stop_rule(hp["eval"].get("stop_rule"))
            except ValueError as exc:
                raise ValueError(f"{path}: training.hyperparams, method {method.name}, track {track.name}: {exc}") from exc


def ablation_study(study: Study) -> Study:
    """The study's declared ablation (its ``ablation`` section) as a study of its own: one method
    per cell of the factorial (``robot_steps`` x ``reward_preset`` x ``policy_memory``) of the base
    method ``ablation.method``, in the track ``ablation`` (the first track's training config), on
    the seeds ``ablation.seeds``, each run to its cell's budget (no stop rule: the budget is a
    factor).  ValueError naming the field when the section is missing or wrong."""
    where = f"{study.path}: ablation"
    block = _mapping(study.ablation, where)
    if not block:
        raise ValueError(f"{where}: the study declares no ablation")
    try:
        base = study.method(str(block["method"]))
        factors = _mapping(block["factors"], f"{where}.factors")
        seeds = tuple(int(s) for s in block["seeds"])
    except (KeyError, TypeError) as exc:
        raise ValueError(f"{where}: missing or malformed field {exc}") from None
    if set(factors) != set(ABLATION_FACTORS) or not all(isinstance(v, list) and v for v in factors.values()):
        raise ValueError(f"{where}.factors must give a non-empty list for each of {', '.join(ABLATION_FACTORS)}, got {factors!r}")
    if not seeds or len(set(seeds)) != len(seeds):
        raise ValueError(f"{where}.seeds must be distinct and not empty, got {list(seeds)}")
    methods = []
    for steps in factors["robot_steps"]:
        for reward in factors["reward_preset"]:
            for memory in factors["policy_memory"]:
                name = f"{base.name}_{int(steps)}_{reward}_{str(memory).replace(':', '')}"
                methods.append(dataclasses.replace(base, name=name, robot_steps=int(steps), policy_memory=str(memory),
                                                   overrides=(*base.overrides, ("reward_preset", str(reward)))))
    track = Track("ablation", study.tracks[0].train, study.tracks[0].test)
    every = block.get("eval_every_robot_steps", study.eval_every_robot_steps)
    if isinstance(every, bool) or not isinstance(every, int) or every <= 0:
        raise ValueError(f"{where}.eval_every_robot_steps = {every!r}: must be an integer > 0 (robot-steps) or absent")
    cells = dataclasses.replace(study, tracks=(track,), train_seeds=seeds, methods=tuple(methods), stop_rule=None,
                                ablation=None, eval_every_robot_steps=every)
    for method in cells.methods:
        try:
            check_memory_backend(parse_policy_memory(method.policy_memory), method.backend)
            build_config(track.train.scenario, (*track.train.overrides, *method.overrides))
        except ValueError as exc:
            raise ValueError(f"{where}: cell {method.name}: {exc}") from None
    return cells
