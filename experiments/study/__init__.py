"""``swarm-eval study``: learned control against the paper's controller, as a declared study.

    swarm-eval study train  [--study experiments/grids/study.yml] --runs DIR [--only METHOD]
                            [--track TRACK] [--python PYTHON] [--dry-run]
    swarm-eval study run    --spec experiments/grids/study_v2.yml --runs DIR [--commit] [--max-hours H]
                            [--only METHOD] [--track TRACK] [--ablation] [--dry-run]
    swarm-eval study report [--study ...] --runs DIR --cache DIR [--frontier FRONTIER.json] \\
                            --json study.json --markdown study.md --figures DIR [--workers 2]
    swarm-eval study ship   --report study.json --to runs/shipped [--overwrite]
    swarm-eval study --study experiments/grids/communication.yml report --runs DIR ...   (its declared tests)

The study lives in a YAML file committed before any of its results (:data:`DEFAULT_STUDY`).
Its pieces: :mod:`.spec` (the file, read and checked by :func:`load_study`), :mod:`.train` (the
runs, one ``swarm-train`` process each), :mod:`.runner` (the runs across sessions: each finished
run's records into the study folder atomically, committed one by one), :mod:`.report` (the choice on the selection seeds, then
the test set once; with ``test.by_type`` the metrics by robot type, from :mod:`.numbers`),
:mod:`.communication_report` (a study file with a ``comparisons`` section: the communication
study's declared tests, tier by tier), :mod:`.render` (markdown and figures from the report's JSON), :mod:`.ship`
(the chosen run folder, copied) and :mod:`.cli`.  How the study runs, step by step:
docs/training.md, "The study's pipeline".
"""

from __future__ import annotations

from .cli import main, register
from .communication_report import communication_figures, format_communication_markdown, make_communication_report
from .render import figures, format_markdown
from .report import (
    SB3_MODEL,
    choose,
    complete_runs,
    episodes_job,
    goals_met,
    kept_row,
    learning_curves,
    make_report,
    policy_spec,
    ratio,
    read_evaluations,
    run_hashes,
    timing,
    worse,
)
from .ship import SHIP_LEFT_OUT, ship_run
from .runner import RUN_RECORD, PlannedRun, planned_runs, publish_run, run_study, waiting_on
from .spec import (
    DEFAULT_STUDY,
    DEFAULT_STUDY_V2,
    METRICS,
    SCORED,
    Method,
    NamedConfig,
    Study,
    Track,
    ablation_study,
    load_study,
)
from .train import claimed, run_folder, run_state, train_command, train_runs

__all__ = [
    "DEFAULT_STUDY",
    "DEFAULT_STUDY_V2",
    "RUN_RECORD",
    "PlannedRun",
    "ablation_study",
    "planned_runs",
    "publish_run",
    "run_study",
    "waiting_on",
    "METRICS",
    "SB3_MODEL",
    "SCORED",
    "SHIP_LEFT_OUT",
    "Method",
    "NamedConfig",
    "Study",
    "Track",
    "choose",
    "claimed",
    "communication_figures",
    "format_communication_markdown",
    "make_communication_report",
    "complete_runs",
    "episodes_job",
    "figures",
    "format_markdown",
    "goals_met",
    "kept_row",
    "learning_curves",
    "load_study",
    "main",
    "make_report",
    "policy_spec",
    "ratio",
    "read_evaluations",
    "register",
    "run_folder",
    "run_hashes",
    "run_state",
    "ship_run",
    "timing",
    "train_command",
    "train_runs",
    "worse",
]
