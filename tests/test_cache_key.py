"""The cache key of a job (issue 32 item 5): it covers the config fields that can change a cell,
and a config field added later, at its default, leaves every key unchanged."""

from __future__ import annotations

import dataclasses

import pytest

from experiments.configs import build_config
from experiments.jobs import Job, cache_name, config_key_fields
from experiments.mechanisms_v2 import load_grid_v2
from swarm_env import SwarmConfig
from swarm_env.config import NodeSpec, RadioConfig


def _grown(section_value, name: str, default, value=None):
    """``section_value`` as an instance of a subclass with one more field ``name`` (``default``),
    set to ``value`` (its default when None): a release that added a field."""
    cls = type(section_value)
    grown = dataclasses.make_dataclass(cls.__name__, [(name, type(default), dataclasses.field(default=default))],
                                       bases=(cls,), frozen=True)
    values = {f.name: getattr(section_value, f.name) for f in dataclasses.fields(cls) if f.init}
    return grown(**values, **({} if value is None else {name: value}))


@pytest.fixture()
def v2_jobs():
    grid = load_grid_v2()
    return [Job(grid.config(cell), grid.policy, grid.seeds.start, None, len(grid.seeds)) for cell in grid.cells()]


def test_a_new_section_field_at_its_default_leaves_every_key_unchanged(v2_jobs):
    for job in v2_jobs:
        grown = dataclasses.replace(job.config, radio=_grown(job.config.radio, "radio_new_knob_hz", 1.5))
        assert grown.radio.radio_new_knob_hz == 1.5
        assert grown.to_dict() != job.config.to_dict()  # the full dict sees the new field ...
        assert cache_name(dataclasses.replace(job, config=grown)) == cache_name(job)  # ... the key does not


def test_a_new_field_set_away_from_its_default_changes_the_key(v2_jobs):
    job = v2_jobs[0]
    grown = dataclasses.replace(job.config, radio=_grown(job.config.radio, "radio_new_knob_hz", 1.5, 2.5))
    assert cache_name(dataclasses.replace(job, config=grown)) != cache_name(job)


def test_a_new_node_spec_field_at_its_default_leaves_the_key_unchanged():
    config = build_config("four_nodes_10", [("radio_mac", "aloha")])
    nodes = tuple(_grown(node, "node_new_flag", 0) for node in config.formation.nodes)
    grown = dataclasses.replace(config, formation=dataclasses.replace(config.formation, nodes=nodes))
    job = Job(config, "potential-field", 10200, None, 20)
    assert cache_name(dataclasses.replace(job, config=grown)) == cache_name(job)
    assert isinstance(config.formation.nodes[0], NodeSpec)


def test_the_key_hashes_exactly_the_fields_that_differ_from_their_defaults():
    config = build_config("four_nodes_10", [("radio_mac", "aloha"), ("radio_slots_per_step", 3), ("max_cycles", 3000)])
    fields = config_key_fields(config)
    assert fields["radio"] == {"radio_mac": "aloha", "radio_slots_per_step": 3}
    assert fields["episode"] == {"max_cycles": 3000}
    assert config_key_fields(SwarmConfig()) == {}
    # the fields kept rebuild the config: nothing that can change a cell is left out
    rebuilt = SwarmConfig.from_dict(fields)
    assert rebuilt == config


def test_every_numeric_field_changes_the_key():
    base = build_config("four_nodes_10", [("radio_mac", "aloha")])
    job = Job(base, "potential-field", 10200, None, 20)
    names = {cache_name(job)}
    for f in dataclasses.fields(RadioConfig):
        value = getattr(base.radio, f.name)
        if isinstance(value, float) and not isinstance(value, bool):
            changed = dataclasses.replace(base, radio=dataclasses.replace(base.radio, **{f.name: value * 0.5 + 0.25}))
            names.add(cache_name(dataclasses.replace(job, config=changed)))
    n_float = sum(isinstance(getattr(base.radio, f.name), float) for f in dataclasses.fields(RadioConfig))
    assert n_float >= 3 and len(names) == 1 + n_float
    # policy, seeds and episodes are in the key too; the render section is not (it cannot change a cell)
    assert cache_name(dataclasses.replace(job, seed=10201)) != cache_name(job)
    assert cache_name(dataclasses.replace(job, episodes=19)) != cache_name(job)
    assert cache_name(dataclasses.replace(job, policy="random")) != cache_name(job)
    rendered = dataclasses.replace(base, render=dataclasses.replace(base.render, width_px=320))
    assert cache_name(dataclasses.replace(job, config=rendered)) == cache_name(job)
