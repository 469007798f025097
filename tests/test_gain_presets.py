"""Named gain presets: ``NAME@PRESET`` specs (``potential-field@tuned``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from baselines.potential_field import GAIN_PRESETS, PotentialFieldController, PotentialFieldGains
from experiments.evaluate import parse_policy
from experiments.policies import make_policy, policy_gains, policy_spec_error, preset_gains, validate_policy_spec
from experiments.tracking.episodes import resolve_formation_controller, scripted_name
from swarm_env import SwarmEnv, make_config
from swarm_env.safety import SafeController


def _changed_fields(gains: PotentialFieldGains) -> set[str]:
    defaults = PotentialFieldGains()
    return {f.name for f in dataclasses.fields(gains) if getattr(gains, f.name) != getattr(defaults, f.name)}


def test_tuned_preset_differs_from_the_defaults_exactly_in_its_declared_fields() -> None:
    declared = GAIN_PRESETS["tuned"]
    assert declared, "the tuned preset changes some gains"
    name, gains = policy_gains("potential-field@tuned")
    assert name == "potential-field"
    assert _changed_fields(gains) == set(declared)
    for field, value in declared.items():
        assert getattr(gains, field) == value
    assert gains == preset_gains("potential-field", "tuned")


def test_every_declared_field_is_a_gain() -> None:
    fields = {f.name for f in dataclasses.fields(PotentialFieldGains)}
    for preset, values in GAIN_PRESETS.items():
        assert set(values) <= fields, preset


def test_fields_on_top_of_a_preset_change_only_those_fields() -> None:
    _, tuned = policy_gains("potential-field@tuned")
    _, changed = policy_gains("potential-field@tuned[clearance_m=0.2,k_theta=0.9]")
    assert changed == dataclasses.replace(tuned, clearance_m=0.2, k_theta=0.9)


def test_the_plain_name_keeps_the_paper_gains() -> None:
    env = SwarmEnv(make_config("four_nodes_10"))
    try:
        assert make_policy("potential-field", env).gains == PotentialFieldGains()
    finally:
        env.close()


def test_unknown_preset_is_an_error_listing_the_known_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown gain preset 'tunde' of potential-field; known presets: potential-field@tuned"):
        validate_policy_spec("potential-field@tunde")
    message = policy_spec_error("potential-field@tunde+cbf")
    assert message is not None and "potential-field@tuned" in message
    # a controller without presets, and one without gains
    with pytest.raises(ValueError, match="known presets: none"):
        validate_policy_spec("potential-field-cautious@tuned")
    with pytest.raises(ValueError, match="has no gains"):
        validate_policy_spec("zero@tuned")


def test_a_preset_with_suffix_builds_the_filtered_tuned_controller() -> None:
    env = SwarmEnv(make_config("four_nodes_10"))
    try:
        controller = make_policy("potential-field@tuned+cbf", env)
        assert isinstance(controller, SafeController)
        inner = controller.inner
        assert isinstance(inner, PotentialFieldController)
        assert inner.gains == preset_gains("potential-field", "tuned")
        obs, _ = env.reset(seed=1000)
        actions = controller.act(np.stack([obs[a] for a in env.possible_agents]))
        assert actions.shape == (env.config.n_robots, 2) and np.all(np.abs(actions) <= 1.0)
    finally:
        env.close()


def test_swarm_eval_reads_a_preset_apart_from_config_overrides() -> None:
    assert parse_policy("potential-field@tuned").policy == "potential-field@tuned"
    assert parse_policy("potential-field@tuned").overrides == ()
    entry = parse_policy("potential-field@tuned[clearance_m=0.1]+cbf")
    assert entry.policy == "potential-field@tuned[clearance_m=0.1]+cbf" and entry.overrides == ()
    entry = parse_policy("potential-field@tuned@activation=simultaneous")
    assert entry.policy == "potential-field@tuned" and entry.overrides == (("activation", "simultaneous"),)
    entry = parse_policy("potential-field@noise=false")
    assert entry.policy == "potential-field" and entry.overrides == (("noise", False),)


def test_a_path_with_an_at_sign_is_not_a_preset() -> None:
    assert policy_gains("ppo:runs/a@b/model.zip") is None


def test_the_tracking_experiment_runs_a_preset() -> None:
    assert scripted_name("potential-field@tuned[clearance_m=0.1]") == "potential-field"
    assert resolve_formation_controller("potential-field@tuned") == "potential-field@tuned"
    assert resolve_formation_controller("pursuit") == "pursuit"
