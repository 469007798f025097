"""The picture of docs/concepts.md: nodes, beacons, slots, the schedule and the channel, from the env.

    PYTHONPATH=$PWD python tools/concepts_figure.py --out docs/img/concepts.png

Runs ``four_nodes_10`` (default noise, seed 0) under the paper's potential-field controller and
draws, from the env's own views (``positions_m``, ``slots_m``, ``ghost_m``, ``node_of_robot``,
``active_nodes``, ``sensed_neighbours``): the arena at one step, and the activation timer's
schedule over the steps before it.  Needs the ``render`` extra (matplotlib).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

import swarm_env
from baselines import act_on_dicts, make_controller
from swarm_env.render import node_colour

SCENARIO = "four_nodes_10"
SEED = 0
STEPS = 75
"""Steps run before the snapshot (7.5 s at dt = 0.1 s: two and a half switching intervals of 3 s)."""
FOCUS_ROBOT = 0
"""The robot whose radio range and sensed neighbours are drawn."""


def _rgb(node: int) -> tuple[float, float, float]:
    return tuple(c / 255.0 for c in node_colour(node))


def record(steps: int = STEPS, seed: int = SEED):
    """The env after ``steps`` steps of the potential-field controller, and (steps, n_nodes) active flags."""
    env = swarm_env.parallel_env(SCENARIO)
    controller = make_controller("potential-field", env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    controller.reset(len(env.agents), seed=seed)
    active = []
    for _ in range(steps):
        active.append(env.active_nodes.copy())
        obs, *_ = env.step(act_on_dicts(controller, obs, env.agents))
    return env, np.array(active)


def draw(env, active: np.ndarray) -> Figure:
    """Two panels: the arena at the snapshot, and the schedule (which node may move, per step)."""
    config = env.config
    dt = config.physics.dt_s
    figure = Figure(figsize=(11, 4.6), layout="constrained")
    arena, schedule = figure.subplots(1, 2, width_ratios=[1.6, 1])

    nodes = env.node_of_robot
    positions, slots, ghosts = env.positions_m, env.slots_m, env.ghost_m
    now_active = env.active_nodes
    focus = positions[FOCUS_ROBOT]
    arena.add_patch(Circle(focus, config.sensors.comm_range_m, fill=False, ls=":", lw=1, color="0.4"))
    for j in env.sensed_neighbours[FOCUS_ROBOT]:
        if j >= 0:
            arena.plot(*np.stack([focus, positions[j]]).T, color="0.6", lw=0.8, zorder=1)
    for i, (p, s) in enumerate(zip(positions, slots)):
        colour = _rgb(nodes[i])
        arena.plot(*np.stack([p, s]).T, color=colour, lw=0.8, ls="--", zorder=2)
        arena.add_patch(Circle(s, config.robot.radius_m, fill=False, ec=colour, lw=1, zorder=2))
        arena.add_patch(Circle(p, config.robot.radius_m, color=colour, alpha=1.0 if now_active[nodes[i]] else 0.35,
                               zorder=3))
    for n, g in enumerate(ghosts):
        arena.plot(*g, marker="*", ms=14, color=_rgb(n), mec="k", zorder=4)
        arena.annotate(f"beacon {n}" + (" (active)" if now_active[n] else ""), g, xytext=(6, 6),
                       textcoords="offset points", fontsize=8)
    arena.annotate(f"robot {FOCUS_ROBOT}: radio range {config.sensors.comm_range_m:g} m,\n"
                   "grey lines to its sensed neighbours", focus, xytext=(2.15, 1.75), textcoords="data",
                   fontsize=8, arrowprops={"arrowstyle": "->", "color": "0.3"})
    arena.set_xlim(0, config.arena.width_m)
    arena.set_ylim(0, config.arena.height_m)
    arena.set_aspect("equal")
    arena.set_xlabel("x (m)")
    arena.set_ylabel("y (m)")
    arena.set_title(f"{SCENARIO} at t = {env.time_s:.1f} s: robots (filled; faded = inactive node),\n"
                    "slots (rings, dashed: robot to slot), beacons (stars)", fontsize=9)

    n_nodes = active.shape[1]
    times = np.arange(active.shape[0]) * dt
    for n in range(n_nodes):
        on = active[:, n]
        schedule.fill_between(times, n - 0.4, n + 0.4, where=on, color=_rgb(n), step="post")
    schedule.set_yticks(range(n_nodes), [f"node {n}" for n in range(n_nodes)])
    schedule.set_xlabel("time (s)")
    schedule.set_title(f"schedule: {config.activation.activation.value}, one node active for {config.activation.switch_interval_s:g} s at a time", fontsize=9)
    schedule.axvline(active.shape[0] * dt, color="k", lw=1, ls=":")
    schedule.annotate("the snapshot", (active.shape[0] * dt, n_nodes - 1), xytext=(25, 0), textcoords="offset points",
                      fontsize=8, arrowprops={"arrowstyle": "->"})
    schedule.set_ylim(-0.5, n_nodes - 0.5)
    schedule.set_xlim(0, max(active.shape[0] * dt, n_nodes * config.activation.switch_interval_s))
    return figure


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("docs/img/concepts.png"))
    args = parser.parse_args(argv)
    env, active = record()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    draw(env, active).savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
