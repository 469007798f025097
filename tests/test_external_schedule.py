"""``step(actions, active_nodes=mask)``: the observation the step returns reports, in each
robot's ``node_active``, the mask applied in that step (docs/schedules.md), under every
activation mode and channel, after a partial reset too (copies out of lockstep), and the
inactive robots' commands of that same step are the scaled ones."""

import numpy as np
import pytest

import swarm_env


@pytest.mark.parametrize("activation", ["alternating", "simultaneous", "adaptive"])
@pytest.mark.parametrize("mac", ["ideal", "tdma"])
def test_node_active_reports_the_mask_applied_in_the_step(activation, mac):
    config = swarm_env.make_config("four_nodes_10").with_overrides(activation=activation, radio_mac=mac)
    venv = swarm_env.SwarmVectorEnv(config, n_envs=2)
    venv.reset(seed=[1, 2])
    rng = np.random.default_rng(5)
    scale = config.activation.inactive_command_scale
    for t in range(6):
        if t == 3:
            venv.reset(copies=[0])  # copy 0 restarts: the copies' clocks differ from here on
        mask = rng.random((2, config.n_nodes)) < 0.5
        out = venv.step(rng.uniform(-1, 1, (2, venv.n_robots, 2)), active_nodes=mask)
        applied = np.take_along_axis(mask, venv.node_of_robot, axis=1)
        np.testing.assert_array_equal(venv.obs_layout.get(out.observations, "node_active") > 0.5, applied)
        np.testing.assert_array_equal(venv.active_nodes, mask)
        commands = np.abs(venv.commands.normalised.reshape(2, venv.n_robots, 2))
        assert (commands[~applied] <= scale + 1e-12).all()


@pytest.mark.parametrize("activation", ["alternating", "simultaneous"])  # timers: the same in both envs
def test_a_step_without_a_mask_after_a_masked_one_follows_the_schedule(activation):
    """``active_nodes=None`` lets the schedule decide that very step's commands, even though
    the observation it acts on still reports the previous step's mask (the inverse of the
    schedule here, so applying the old mask again would scale the wrong robots)."""
    config = swarm_env.make_config("four_nodes_10").with_overrides(activation=activation)
    masked, plain = (swarm_env.SwarmVectorEnv(config, n_envs=2) for _ in range(2))
    for venv in (masked, plain):
        venv.reset(seed=[3, 4])
    rng = np.random.default_rng(7)
    scale = config.activation.inactive_command_scale
    for t in range(5):
        actions = rng.uniform(-1, 1, (2, masked.n_robots, 2))
        scheduled = plain.active_nodes
        masked.step(actions, active_nodes=~scheduled if t % 2 == 0 else None)
        plain.step(actions)
        if t % 2 == 1:  # the unmasked step after a masked one: the schedule's active nodes act
            applied = np.take_along_axis(scheduled, masked.node_of_robot, axis=1)
            commands = np.abs(masked.commands.normalised.reshape(2, masked.n_robots, 2))
            assert (commands[~applied] <= scale + 1e-12).all()
            np.testing.assert_array_equal(commands[applied], np.abs(plain.commands.normalised.reshape(2, -1, 2))[applied])
