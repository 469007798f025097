"""The observation's robot-type flags (issue 35): written in one pass over adjacent columns, they
must equal the per-type definition (``type_NAME`` = own type is NAME, ``nbr_type_NAME`` = the
listed neighbour's type is NAME, 0 in an empty slot) for every type and slot."""

import numpy as np
import pytest

import swarm_env
from swarm_env.observation import ObsLayout


def test_type_flags_match_their_definition_in_a_stepped_three_type_swarm():
    venv = swarm_env.SwarmVectorEnv(swarm_env.make_config("hetero_10"), n_envs=2)
    layout = venv.obs_layout
    obs, _ = venv.reset(seed=[3, 4])
    for _ in range(5):
        obs = venv.step(np.random.default_rng(0).uniform(-1, 1, (2, venv.n_robots, 2))).observations
    rows = obs.reshape(-1, layout.size)
    own = venv._row_observed_type
    listed = layout.get(rows, "nbr_valid") > 0.5
    neighbour_type = np.where(listed, own[venv._snap.proximity.neighbour_idx], -1)
    for k, name in enumerate(layout.robot_types):
        np.testing.assert_array_equal(layout.get(rows, f"type_{name}"), (own == k).astype(np.float32), name)
        np.testing.assert_array_equal(layout.get(rows, f"nbr_type_{name}"), (neighbour_type == k).astype(np.float32), name)


def test_type_columns_cover_the_type_fields_in_type_order():
    layout = ObsLayout(n_neighbours=4, range_bound_m=3.0, vector_bound_m=6.0, robot_types=("a", "b", "c"))
    own, nbr = layout.type_columns
    assert [layout.slices[f"type_{t}"].start for t in "abc"] == list(range(own.start, own.stop))
    assert [layout.slices[f"nbr_type_{t}"].start for t in "abc"] == list(range(nbr.start, nbr.stop, 4))
    with pytest.raises(ValueError, match="robot_types"):
        ObsLayout(n_neighbours=4, range_bound_m=3.0, vector_bound_m=6.0).type_columns
