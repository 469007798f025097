"""Messages over the radio (issue 34 item 4): delivery by the channel's own verdict, the layout,
the action interface, and a default engine and random streams left untouched."""

from __future__ import annotations

import numpy as np
import pytest

import swarm_env
import swarm_env.radio
import swarm_env.sensors
from helpers import line_config

D = 4
ALOHA = {"radio_mac": "aloha"}


def _random_actions(rng: np.random.Generator, m: int, n: int, d: int) -> np.ndarray:
    """Motion values in [-1, 1] and messages a little past it (the engine clips them)."""
    return np.concatenate([rng.uniform(-1, 1, (m, n, 2)), rng.uniform(-1.3, 1.3, (m, n, d))], axis=2)


def _sent(actions: np.ndarray) -> np.ndarray:
    """The messages as the engine keeps them: clipped to [-1, 1], float32."""
    return np.clip(actions[..., 2:], -1, 1).astype(np.float32)


# -- layout and spaces ------------------------------------------------------------------------


@pytest.mark.parametrize("mac", ["ideal", "aloha"])
def test_the_layout_appends_the_message_block_after_the_neighbour_fields(mac):
    base = swarm_env.obs_layout(swarm_env.make_config("four_nodes_10", radio_mac=mac))
    with_messages = swarm_env.obs_layout(swarm_env.make_config("four_nodes_10", radio_mac=mac, message_dim=D))
    k = base.n_neighbours
    assert with_messages.size == base.size + k * (D + 1)
    assert with_messages.names == (*base.names, "nbr_message", "nbr_message_age_s")
    assert with_messages.slices["nbr_message"] == slice(base.size, base.size + k * D)
    assert with_messages.slices["nbr_message_age_s"] == slice(base.size + k * D, base.size + k * (D + 1))
    assert base.message_names == () and with_messages.message_names == ("nbr_message", "nbr_message_age_s")
    low, high = with_messages.bounds
    np.testing.assert_array_equal(low[: base.size], base.bounds[0])
    np.testing.assert_array_equal(high[: base.size], base.bounds[1])
    assert (low[with_messages.slices["nbr_message"]] == -1).all() and (high[with_messages.slices["nbr_message"]] == 1).all()
    assert (low[with_messages.slices["nbr_message_age_s"]] == 0).all()
    assert (high[with_messages.slices["nbr_message_age_s"]] == 1.0).all()  # radio_expire_s
    obs = np.arange(3 * with_messages.size, dtype=np.float32).reshape(3, -1)
    message = with_messages.get(obs, "nbr_message")
    assert message.shape == (3, k, D)
    np.testing.assert_array_equal(message[:, 1], obs[:, base.size + D : base.size + 2 * D])  # slot-major


class _HeardMessages(swarm_env.Task):
    """A task field that reads the engine's message block: the messages' mean age."""

    observation_fields = (swarm_env.ObsField("mean_message_age_s", 0.0, 1.0, "mean age of the messages held, s"),)

    def observe(self, view):
        return {"mean_message_age_s": view.layout.get(view.obs, "nbr_message_age_s").mean(axis=-1)}


def test_a_task_field_comes_after_the_message_block_and_sees_it(monkeypatch):
    from swarm_env import tasks as tasks_module

    monkeypatch.setitem(tasks_module._REGISTRY, "heard_messages", _HeardMessages)
    config = swarm_env.make_config("four_nodes_10", task="heard_messages", message_dim=2)
    layout = swarm_env.obs_layout(config)
    assert layout.names[-3:] == ("nbr_message", "nbr_message_age_s", "mean_message_age_s")
    venv = swarm_env.vector_env(n_envs=1, config=config)
    obs, _ = venv.reset(seed=1)
    assert obs.shape[-1] == layout.size and (layout.get(obs, "mean_message_age_s") == 1.0).all()  # none yet
    obs, *_ = venv.step(_random_actions(np.random.default_rng(0), 1, config.n_robots, 2))
    np.testing.assert_allclose(layout.get(obs, "mean_message_age_s"), layout.get(obs, "nbr_message_age_s").mean(axis=-1))
    assert (layout.get(obs, "mean_message_age_s") < 1.0).all()  # the ideal channel delivered


def test_the_action_space_grows_by_message_dim_on_every_face():
    config = swarm_env.make_config("four_nodes_10", message_dim=D)
    env = swarm_env.parallel_env(config=config)
    assert env.action_space("robot_0").shape == (2 + D,)
    assert env.observation_space("robot_0").shape == (swarm_env.obs_layout(config).size,)
    venv = swarm_env.vector_env(n_envs=3, config=config)
    assert venv.single_action_space.shape == (10, 2 + D) and venv.action_space.shape == (3, 10, 2 + D)
    assert swarm_env.parallel_env("four_nodes_10").action_space("robot_0").shape == (2,)


def test_bad_configs_and_actions_are_refused_by_name():
    with pytest.raises(ValueError, match="message_dim"):
        swarm_env.make_config("four_nodes_10", message_dim=-1)
    with pytest.raises(ValueError, match="message_dim"):
        swarm_env.make_config("four_nodes_10", message_dim=1.5)
    with pytest.raises(ValueError, match="message_levels"):
        swarm_env.make_config("four_nodes_10", message_dim=2, message_levels=1)
    with pytest.raises(ValueError, match="n_workers.*message_dim"):
        swarm_env.vector_env(n_envs=2, n_workers=2, scenario="four_nodes_10", message_dim=2)
    from swarm_env.processes import ProcessVectorEnv

    with pytest.raises(ValueError, match="ProcessVectorEnv.*message_dim = 2"):
        ProcessVectorEnv(swarm_env.make_config("four_nodes_10", message_dim=2), n_envs=2, n_workers=2)
    env = swarm_env.parallel_env("four_nodes_10", message_dim=D)
    env.reset(seed=0)
    before = env.positions_m.copy()
    actions = {a: np.zeros(2 + D) for a in env.agents}
    actions["robot_3"] = np.zeros(2)  # the motion alone: the messages are missing
    with pytest.raises(ValueError, match=r"\(6,\).*message_dim = 4.*robot_3"):
        env.step(actions)
    with pytest.raises(ValueError, match=r"robot_5 must have shape \(6,\).*message_dim = 4"):
        env.check_action("robot_5", np.zeros(2))
    np.testing.assert_array_equal(env.positions_m, before)  # nothing moved
    venv = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", message_dim=D)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(n_envs, n_robots, 6\).*message_dim = 4"):
        venv.step(np.zeros((2, 10, 2)))


def test_pettingzoo_api_tests_pass_with_messages():
    from pettingzoo.test import api_test, parallel_api_test

    parallel_api_test(swarm_env.parallel_env("four_nodes_10", message_dim=2, max_cycles=30), num_cycles=30)
    api_test(swarm_env.env("four_nodes_10", message_dim=2, max_cycles=20), num_cycles=20)


# -- delivery ---------------------------------------------------------------------------------


def test_reset_gives_no_message_zeros_and_the_age_bound():
    venv = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", message_dim=D, **ALOHA)
    obs, _ = venv.reset(seed=3)
    layout = venv.obs_layout
    assert (layout.get(obs, "nbr_message") == 0).all()
    assert (layout.get(obs, "nbr_message_age_s") == 1.0).all()
    rng = np.random.default_rng(0)
    for _ in range(4):
        obs, *_ = venv.step(_random_actions(rng, 2, 10, D))
    assert (layout.get(obs, "nbr_message") != 0).any()
    obs, _ = venv.reset(copies=[1])  # a partial reset forgets copy 1's messages only
    assert (layout.get(obs[1], "nbr_message") == 0).all() and (layout.get(obs[1], "nbr_message_age_s") == 1.0).all()
    assert (layout.get(obs[0], "nbr_message") != 0).any()
    obs, *_ = venv.step(_random_actions(rng, 2, 10, D))
    assert (layout.get(obs[1], "nbr_message") != 0).any()  # the copy talks again after its reset


def test_on_the_ideal_channel_every_listed_link_delivers_this_steps_message_at_age_0():
    venv = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", message_dim=D)
    venv.reset(seed=5)
    layout, rng = venv.obs_layout, np.random.default_rng(1)
    for _ in range(5):
        actions = _random_actions(rng, 2, 10, D)
        obs, *_ = venv.step(actions)
        sender = venv.sensed_neighbours  # (M, N, K) within the copy, -1 = none
        valid = layout.get(obs, "nbr_valid") > 0
        np.testing.assert_array_equal(valid, sender >= 0)
        expected = _sent(actions)[np.arange(2)[:, None, None], np.maximum(sender, 0)]
        expected[~valid] = 0
        np.testing.assert_array_equal(layout.get(obs, "nbr_message"), expected)
        np.testing.assert_array_equal(layout.get(obs, "nbr_message_age_s"), np.where(valid, 0.0, 1.0))


def _two_robots(**overrides):
    """Two robots 0.3 m apart, every step a packet from each (tx probability 1), beacons on a
    channel of their own, a link budget that never fails: the packets are lost exactly when
    both robots take the same slot (half duplex)."""
    return line_config(
        1, 2, radio_mac="aloha", radio_slots_per_step=2, radio_active_tx_hz=1000.0, radio_inactive_tx_hz=1000.0,
        radio_beacons_share_channel=False, radio_sensitivity_dbm=-200.0, message_dim=3, **overrides,
    )


def test_a_message_arrives_exactly_when_the_two_robots_take_different_slots(monkeypatch):
    slots = []
    transmit = swarm_env.radio.transmit

    def spy(*args, **kwargs):
        tx = transmit(*args, **kwargs)
        assert tx.robot_tx.all()  # both always send
        slots.append(tx.robot_slot.copy())
        return tx

    monkeypatch.setattr(swarm_env.radio, "transmit", spy)
    venv = swarm_env.vector_env(n_envs=1, config=_two_robots())
    venv.reset(seed=11)
    layout, rng = venv.obs_layout, np.random.default_rng(2)
    last_sent = [None, None]  # robot j's message and step as the other holds it
    collisions = deliveries = 0
    for step in range(1, 40):
        actions = _random_actions(rng, 1, 2, 3)
        obs, *_ = venv.step(actions)
        slot = slots[-1]
        delivered = slot[0] != slot[1]
        collisions += not delivered
        deliveries += delivered
        message = layout.get(obs[0], "nbr_message")[:, 0]  # (receiver, D): the one neighbour slot
        age = layout.get(obs[0], "nbr_message_age_s")[:, 0]
        valid = layout.get(obs[0], "nbr_valid")[:, 0] > 0
        for receiver in (0, 1):
            sender = 1 - receiver
            if delivered:
                last_sent[sender] = (_sent(actions)[0, sender], step)
            assert valid[receiver] == (last_sent[sender] is not None and step - last_sent[sender][1] <= 10)
            if not valid[receiver]:
                assert (message[receiver] == 0).all() and age[receiver] == np.float32(1.0)
                continue
            value, sent_step = last_sent[sender]
            np.testing.assert_array_equal(message[receiver], value)
            assert age[receiver] == np.float32((step - sent_step) * 0.1)  # grows by dt while nothing arrives
    assert collisions >= 5 and deliveries >= 5  # both cases occurred


def test_messages_follow_the_radios_decoded_packets_on_a_busy_channel(monkeypatch):
    """A reference model fed the radio stage's own (receiver, sender) verdicts, one packet at a
    time in Python, against the engine's vectorised messages: ALOHA and TDMA, partial expiry."""
    verdicts = []
    hear = swarm_env.sensors.hear

    def spy(inputs, **kwargs):
        result = hear(inputs, **kwargs)
        verdicts.append((kwargs["neighbour_idx"].copy(), result.heard[:, :-1].copy()))
        return result

    monkeypatch.setattr(swarm_env.sensors, "hear", spy)
    for mac in ("aloha", "tdma"):
        config = swarm_env.make_config("four_nodes_10", radio_mac=mac, radio_slots_per_step=6, message_dim=2,
                                       radio_expire_s=0.5)
        m, n = 2, config.n_robots
        venv = swarm_env.vector_env(n_envs=m, config=config)
        venv.reset(seed=21)
        layout, rng = venv.obs_layout, np.random.default_rng(3)
        held = {}  # (receiver row, sender row) -> (message, step)
        checked = 0
        for step in range(1, 30):
            actions = _random_actions(rng, m, n, 2)
            obs, *_ = venv.step(actions)
            candidates, heard = verdicts[-1]
            sent = _sent(actions).reshape(m * n, 2)
            for receiver, column in zip(*np.nonzero(heard)):
                sender = candidates[receiver, column]
                held[(receiver, sender)] = (sent[sender], step)
            table = venv.sensed_neighbours.reshape(m * n, -1)
            message = layout.get(obs, "nbr_message").reshape(m * n, -1, 2)
            age = layout.get(obs, "nbr_message_age_s").reshape(m * n, -1)
            for receiver, slot in np.ndindex(table.shape):
                local = table[receiver, slot]
                if local < 0:
                    assert (message[receiver, slot] == 0).all() and age[receiver, slot] == np.float32(0.5)
                    continue
                entry = held.get((receiver, receiver // n * n + local))
                if entry is None:  # in the table on a packet of the reset, before any message
                    assert (message[receiver, slot] == 0).all() and age[receiver, slot] == np.float32(0.5)
                    continue
                value, sent_step = entry
                np.testing.assert_array_equal(message[receiver, slot], value)
                assert age[receiver, slot] == np.float32((step - sent_step) * 0.1)
                checked += 1
        assert checked > 300


# -- nothing else moves -----------------------------------------------------------------------


@pytest.mark.parametrize("overrides", [{}, {"radio_mac": "aloha"}, {"radio_mac": "tdma", "radio_slots_per_step": 4},
                                       {"radio_mac": "aloha", "noise": False}])
def test_messages_leave_every_other_number_bit_for_bit(overrides):
    """Same channel and sensor draws with and without messages: the observation's other fields,
    the rewards and the infos are identical when the motion actions are."""
    plain = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", **overrides)
    talking = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", message_dim=D, **overrides)
    size = plain.obs_layout.size
    obs_a, info_a = plain.reset(seed=7)
    obs_b, info_b = talking.reset(seed=7)
    rng = np.random.default_rng(4)
    for _ in range(25):
        np.testing.assert_array_equal(obs_a, obs_b[..., :size])
        for key in info_a:
            np.testing.assert_array_equal(info_a[key], info_b[key])
        actions = _random_actions(rng, 2, 10, D)
        obs_a, reward_a, term_a, trunc_a, info_a = plain.step(actions[..., :2])
        obs_b, reward_b, term_b, trunc_b, info_b = talking.step(actions)
        np.testing.assert_array_equal(reward_a, reward_b)
        np.testing.assert_array_equal(term_a | trunc_a, term_b | trunc_b)
    assert (talking.obs_layout.get(obs_b, "nbr_message") != 0).any()


def test_the_default_engine_has_no_message_fields_and_two_action_values():
    config = swarm_env.make_config("four_nodes_10")
    assert config.control.message_dim == 0
    layout = swarm_env.obs_layout(config)
    assert "nbr_message" not in layout.names and layout.size == 12 + 5 * 6
    venv = swarm_env.vector_env(n_envs=1, config=config)
    assert venv.single_action_space.shape == (10, 2) and venv._messages is None


# -- discrete actions with a message alphabet -------------------------------------------------


def test_the_codebook_is_every_level_combination_most_significant_first():
    from swarm_env.messages import message_codebook

    np.testing.assert_array_equal(message_codebook(2, 2), [[-1, -1], [-1, 1], [1, -1], [1, 1]])
    book = message_codebook(3, 3)
    assert book.shape == (27, 3) and len({tuple(r) for r in book.tolist()}) == 27
    np.testing.assert_array_equal(book[5], [-1, 0, 1])  # 5 = 0 * 9 + 1 * 3 + 2


def test_a_discrete_index_is_a_table_row_and_a_message_symbol():
    """index = row S + symbol: the motion is the row's, the message the symbol's codeword, and
    the episode's motion equals the plain discrete env fed the rows."""
    config = swarm_env.make_config("four_nodes_10", action_type="discrete", message_dim=2, message_levels=3)
    talking = swarm_env.vector_env(n_envs=2, config=config)
    plain = swarm_env.vector_env(n_envs=2, scenario="four_nodes_10", action_type="discrete")
    assert talking.robot_action_space.n == 15 * 9 and talking.n_actions == 135
    size = plain.obs_layout.size
    obs_a, _ = plain.reset(seed=2)
    obs_b, _ = talking.reset(seed=2)
    rng = np.random.default_rng(5)
    book = talking.message_codebook
    for _ in range(6):
        rows, symbols = rng.integers(0, 15, (2, 10)), rng.integers(0, 9, (2, 10))
        obs_a, reward_a, *_ = plain.step(rows)
        obs_b, reward_b, *_ = talking.step(rows * 9 + symbols)
        np.testing.assert_array_equal(obs_a, obs_b[..., :size])
        np.testing.assert_array_equal(reward_a, reward_b)
        sender = talking.sensed_neighbours
        expected = book[symbols[np.arange(2)[:, None, None], np.maximum(sender, 0)]]
        expected[sender < 0] = 0
        np.testing.assert_array_equal(talking.obs_layout.get(obs_b, "nbr_message"), expected)
    env = swarm_env.parallel_env(config=config)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"robot_2 must be an integer index.*0\.\.134, got 135"):
        env.step({a: (135 if a == "robot_2" else 0) for a in env.agents})
    with pytest.raises(ValueError, match="message_levels \\*\\* message_dim"):
        swarm_env.make_config("four_nodes_10", action_type="discrete", message_dim=9, message_levels=2)


def test_the_plus_discrete_controller_sends_symbol_0_in_a_talking_discrete_env():
    from baselines import make_controller
    from experiments.policies import DiscreteController

    config = swarm_env.make_config("four_nodes_10", action_type="discrete", message_dim=2)
    venv = swarm_env.vector_env(n_envs=1, config=config)
    obs, _ = venv.reset(seed=0)
    inner = make_controller("potential-field", venv.obs_layout, config)
    wrapped = DiscreteController(inner, config)
    wrapped.reset(10)
    indices = wrapped.act(obs[0])
    assert (indices % 4 == 0).all() and (indices < venv.n_actions).all()
