"""The picture of docs/robot_types.md: a heterogeneous formation, rendered by the env.

    PYTHONPATH=$PWD python tools/robot_types_figure.py --out docs/img/robot_types_formation.png

``four_nodes_10`` with three robot types in its slots (the types of ``hetero_10``: large and slow
on one slot of each triangle, small and fast on the others, a long-range sensing leader as the
centre node), :data:`CONFIG_OVERRIDES`; the paper's potential-field controller at its default
gains runs :data:`STEPS` steps from seed :data:`SEED` (the tuning range: an illustration, not a
result) and the env's own render (``render_mode="rgb_array"``: bodies to scale, a type mark
on each body, the legend) of the last step is written as a PNG.  Needs the ``render`` extra.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import swarm_env
from baselines import act_on_dicts, make_controller

SEED = 1000
STEPS = 600
"""One whole episode (60 s at dt = 0.1 s)."""

TYPES = [
    {"name": "large", "diameter_m": 0.16, "mass_kg": 0.5, "max_speed_mps": 0.12, "max_turn_rate_radps": 2.0,
     "max_drive_force_n": 3.0, "max_drive_torque_nm": 0.08, "battery_capacity_j": 26000.0},
    {"name": "small", "diameter_m": 0.09, "mass_kg": 0.15, "max_speed_mps": 0.26, "max_turn_rate_radps": 5.0,
     "max_drive_force_n": 1.2, "max_drive_torque_nm": 0.03, "battery_capacity_j": 8000.0},
    {"name": "leader", "ir_max_range_m": 1.5, "ir_noise_frac": 0.015, "comm_range_m": 3.0},
]
"""hetero_10's three robot types."""
NODE_TYPES = [[["large", 1], ["small", 2]], [["small", 1], ["large", 1], ["small", 1]], [["small", 2], ["large", 1]],
              [["leader", 1]]]
"""Each node's robots by type, in slot order."""


def config() -> swarm_env.SwarmConfig:
    """``four_nodes_10`` with the types in its slots."""
    base = swarm_env.make_config("four_nodes_10")
    nodes = base.to_dict()["formation"]["nodes"]
    for node, robot_types in zip(nodes, NODE_TYPES):
        node["robot_types"] = robot_types
    return base.with_overrides(types=TYPES, formation={"nodes": nodes})


def render(steps: int = STEPS, seed: int = SEED):
    """The (H, W, 3) uint8 frame of the env after ``steps`` steps of the potential-field controller."""
    env = swarm_env.parallel_env(config=config(), render_mode="rgb_array")
    controller = make_controller("potential-field", env.obs_layout, env.config)
    obs, _ = env.reset(seed=seed)
    controller.reset(len(env.agents), seed=seed)
    for _ in range(steps):
        obs, *_ = env.step(act_on_dicts(controller, obs, env.possible_agents))
    frame = env.render()
    env.close()
    return frame


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="PNG to write")
    parser.add_argument("--steps", type=int, default=STEPS, help=f"steps before the picture (default {STEPS})")
    args = parser.parse_args(argv)
    import imageio.v3 as iio

    iio.imwrite(args.out, render(args.steps))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
