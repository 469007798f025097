"""The channel strategies (swarm_env.channel): what the engine asks the ideal and the shared channel."""

from __future__ import annotations

import dataclasses
import inspect

import numpy as np

import swarm_env
from swarm_env import vector
from swarm_env.channel import IdealChannel, SharedChannel, make_channel
from swarm_env.config import RadioConfig, RadioMac


def test_the_config_picks_the_channel_and_the_engine_never_branches_on_it():
    assert type(make_channel(RadioConfig())) is IdealChannel
    for mac in (RadioMac.ALOHA, RadioMac.TDMA):
        assert type(make_channel(dataclasses.replace(RadioConfig(), radio_mac=mac))) is SharedChannel
    assert "radio_mac" not in inspect.getsource(vector.SwarmVectorEnv)


def test_the_observation_age_bound_and_interference_range_are_the_channels():
    ideal = swarm_env.make_config("four_nodes_10")
    shared = swarm_env.make_config("four_nodes_10", radio_mac="tdma", radio_expire_s=0.7)
    assert swarm_env.obs_layout(ideal).age_bound_s is None
    assert swarm_env.obs_layout(shared).age_bound_s == 0.7
    assert make_channel(ideal.radio).interference_range_m is None
    assert make_channel(shared.radio).interference_range_m == shared.radio.radio_interference_range_m


def test_the_ideal_channel_does_not_hear_a_silent_robot_and_counts_no_packet_it_sent():
    channel = make_channel(RadioConfig(), 1)
    candidates = np.array([[1, 2, -1], [0, 2, -1], [1, 0, -1]])
    silent = np.array([False, False, True])
    assert channel.heard_candidates(candidates, silent).tolist() == [[1, -1, -1], [0, -1, -1], [1, 0, -1]]
    assert channel.heard_candidates(candidates, np.zeros(3, dtype=bool)) is candidates
    assert channel.heard_candidates(candidates, None) is candidates
    venv = swarm_env.vector_env(n_envs=1, scenario="one_node_4")
    venv.reset(seed=0)
    readings = venv.readings
    sent = channel.sent_readings(dataclasses.replace(readings, packets_sent=np.ones(4, dtype=np.int64)),
                                 np.array([True, False, True, False]))
    assert sent.packets_sent.tolist() == [0, 1, 0, 1] and sent.packets_sent.dtype == np.int64
    received, offered, ratio = channel.team_delivery(readings, 1, 4)
    assert received.tolist() == [0] and offered.tolist() == [0] and ratio.tolist() == [1.0]
    assert channel.team_age_s(readings, 1).tolist() == [0.0]
    assert channel.radio_inputs(0, 1) is None


def test_the_shared_channel_counts_the_team_delivery_and_age_per_copy():
    venv = swarm_env.vector_env(n_envs=2, scenario="one_node_4", radio_mac="aloha")
    venv.reset(seed=0)
    channel = make_channel(venv.config.radio, 2)
    readings = dataclasses.replace(
        venv.readings,
        packets_received=np.array([1, 2, 0, 1, 0, 0, 0, 0]), packets_offered=np.array([2, 2, 2, 2, 0, 0, 0, 0]),
    )
    received, offered, ratio = channel.team_delivery(readings, 2, 4)
    assert received.tolist() == [4, 0] and offered.tolist() == [8, 0] and ratio.tolist() == [0.5, 1.0]
    age = np.zeros_like(readings.nbr_age_s)
    age[0, 0], age[5, 1] = 0.3, 0.6
    valid = np.zeros_like(readings.nbr_valid)
    valid[0, 0] = valid[5, 1] = valid[6, 0] = True
    readings = dataclasses.replace(readings, nbr_age_s=age, nbr_valid=valid, beacon_age_s=np.zeros(8),
                                   beacon_valid=np.zeros(8, dtype=bool))
    assert np.allclose(channel.team_age_s(readings, 2), [0.3, 0.3])  # 0.6 over two links in copy 1


def test_the_shared_channel_draws_a_radio_generator_per_copy_at_its_reset_and_the_ideal_none():
    ideal = make_channel(RadioConfig(), 2)
    ideal.reset_copy(1, np.random.SeedSequence(5))
    assert ideal.rngs == [None, None]
    shared = make_channel(dataclasses.replace(RadioConfig(), radio_mac=RadioMac.ALOHA), 2)
    seq = np.random.SeedSequence(5)
    shared.reset_copy(1, seq)
    expected = np.random.Generator(np.random.PCG64(np.random.SeedSequence(5).spawn(1)[0])).random(3)
    assert shared.rngs[0] is None and np.array_equal(shared.rngs[1].random(3), expected)
