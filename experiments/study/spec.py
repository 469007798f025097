"""The study as declared in its YAML file (:data:`DEFAULT_STUDY`): methods, tracks, budget,
seeds, test scenarios, goals; read and checked by :func:`load_study`, the study file's one loader
(the file is parsed once, by :func:`experiments.frontier.read_study_file`, for both its own
sections and the ``frontier`` section)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from swarm_env.config import SwarmConfig
from swarm_env.metrics import EPISODE_METRICS as REGISTRY
from swarm_env.metrics import SCORED_METRICS, EpisodeMetric

from ..configs import build_config
from ..frontier import DEFAULT_STUDY, FrontierStudy, frontier_section, read_study_file
from ..seeds import seeds_block

__all__ = ["DEFAULT_STUDY", "METRICS", "SCORED", "BACKENDS", "Method", "NamedConfig", "Study", "Track", "load_study"]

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
    """One learning method: the ``swarm-train`` backend, algorithm, residual switch and agent groups."""

    name: str
    backend: str
    algo: str
    residual: bool = False
    group_by: str = "all"
    """``all``: one policy shared by every robot; ``type``: one policy per robot type (``--group-by type``)."""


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
    """``test.by_type``: the test metrics are also reported per robot type (declared; the report
    does not compute them yet: :func:`experiments.study.report.make_report` gives the team's)."""
    machine_hours: float | None = None
    """``machine_hours``: the study's declared estimate of its total training time, h (None: not declared)."""

    @property
    def test_seeds(self) -> range:
        """The test seeds (``test.seeds``, read with the frontier section)."""
        return self.frontier.seeds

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


def load_study(path: str | Path = DEFAULT_STUDY) -> Study:
    """Read and check a study file; a ValueError names the file and the field that is wrong (or
    says that the file cannot be read or parsed)."""
    data = read_study_file(path)
    frontier = frontier_section(data, str(path))  # also checks that data is a mapping
    try:
        training, selection, test = data["training"], data["selection"], data["test"]
        methods = tuple(
            Method(name, str(m["backend"]), str(m["algo"]), bool(m.get("residual", False)), str(m.get("group_by", "all")))
            for name, m in data["methods"].items()
        )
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
