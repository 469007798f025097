"""The communication study's declaration (experiments/grids/communication.yml, issue 34 item 5):
it loads with the study's own loader, its tracks are the declared factorial in the declared
order (first tier first), each model is tested on the config it trained on, and its stated
channel loads are what the load rule computes."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from experiments.mechanisms_v2 import config_channel_load
from experiments.study.runner import planned_runs
from experiments.study.spec import load_study

STUDY = Path(__file__).resolve().parents[1] / "experiments" / "grids" / "communication.yml"
LOADS = {"ideal_alt": None, "aloha3_alt": 2.79, "aloha20_alt": 0.42, "ideal_sim": None, "aloha3_sim": 4.67, "aloha20_sim": 0.70}


def test_the_study_loads_and_trains_the_first_tier_first():
    study = load_study(STUDY)
    names = [track.name for track in study.tracks]
    assert names == [f"{cell}_msg{m}" for cell in LOADS for m in (0, 4)]
    runs = planned_runs(study)
    assert len(runs) == 60
    assert {run.track.name for run in runs[:20]} == {"ideal_alt_msg0", "ideal_alt_msg4", "aloha3_alt_msg0", "aloha3_alt_msg4"}
    assert study.selection_seeds == range(2000, 2020) and study.test_seeds == range(10300, 10400)
    assert [m.name for m in study.methods] == ["mappo"] and study.methods[0].tuned_from == "runs/tune_mappo"


@pytest.mark.parametrize("cell", list(LOADS))
def test_each_track_is_its_cell_and_plays_the_config_it_trained_on(cell):
    study = load_study(STUDY)
    for dim in (0, 4):
        track = study.track(f"{cell}_msg{dim}")
        train = track.train.config()
        (test_name,) = track.test
        test = study.test_scenarios[test_name].config()
        assert train.scenario == test.scenario == "hidden_beacons_10"
        assert train.control.message_dim == test.control.message_dim == dim
        assert str(train.reward.reward_preset.value) == "v2"
        # the test config is the training config up to the reward (which only training reads)
        assert train.with_overrides(reward_preset=test.reward.reward_preset.value) == test
        load = config_channel_load(train)
        assert (load is None) if LOADS[cell] is None else load == pytest.approx(LOADS[cell], abs=0.005)
        schedule = cell.split("_")[1]
        assert train.activation.activation.value == {"alt": "alternating", "sim": "simultaneous"}[schedule]


def test_the_declared_comparisons_name_tracks_of_the_study():
    data = yaml.safe_load(STUDY.read_text())
    tracks = set(data["tracks"])
    comparisons = data["comparisons"]
    tests = comparisons["first_tier"] + comparisons["second_tier"]
    assert all(t["compared"] in tracks and t["baseline"] in tracks for t in tests)
    first = {t["compared"] for t in comparisons["first_tier"]} | {t["baseline"] for t in comparisons["first_tier"]}
    assert first <= {"ideal_alt_msg0", "ideal_alt_msg4", "aloha3_alt_msg0", "aloha3_alt_msg4"}
    assert comparisons["multiplicity"] == {"method": "benjamini-hochberg", "q": 0.05}
