"""Sensed / true neighbour range at close distances: what limits the CBF filter (docs/safety.md).

Runs ``potential-field`` on 4 copies of ``four_nodes_10`` (seed 1000, 300 steps) and, for every
valid neighbour link closer than 0.25 m (true centre distance), compares the fused range of the
observation with the true one, by distance band::

    PYTHONPATH=$PWD python tools/safety_range_error.py
"""

from __future__ import annotations

import numpy as np

import swarm_env
from baselines import make_controller


def main(copies: int = 4, steps: int = 300, seed: int = 1000) -> None:
    cfg = swarm_env.make_config("four_nodes_10")
    venv = swarm_env.SwarmVectorEnv(cfg, n_envs=copies)
    ctrl = make_controller("potential-field", venv.obs_layout, cfg)
    obs, _ = venv.reset(seed=seed)
    rows_total = copies * cfg.n_robots
    ctrl.reset(rows_total)
    true_d, sensed, ir_used = [], [], []
    for _ in range(steps):
        actions = ctrl.act(obs.reshape(rows_total, -1))
        obs = venv.step(actions.reshape(copies, cfg.n_robots, 2))[0]
        readings = venv.readings
        idx = venv.sensed_neighbours.reshape(rows_total, -1)  # rows of the batch, -1 = none
        pos = venv.positions_m.reshape(rows_total, 2)
        rows = np.repeat(np.arange(rows_total)[:, None], idx.shape[1], axis=1)
        dist = np.linalg.norm(pos[rows] - pos[np.where(idx >= 0, idx, 0)], axis=-1)
        close = readings.nbr_valid & (dist < 0.25)
        true_d.append(dist[close])
        sensed.append(readings.nbr_range_m[close])
        ir_used.append(readings.nbr_ir_valid[close])
    true_d, sensed, ir_used = np.concatenate(true_d), np.concatenate(sensed), np.concatenate(ir_used)
    print("| true centre distance (m) | links | IR in the fusion | median | 10 % | 90 % |")
    print("|---|---|---|---|---|---|")
    for lo, hi in ((0.10, 0.13), (0.13, 0.16), (0.16, 0.20), (0.20, 0.25)):
        band = (true_d >= lo) & (true_d < hi)
        ratio = sensed[band] / true_d[band]
        print(f"| {lo:.2f}-{hi:.2f} | {band.sum()} | {ir_used[band].mean():.2f} | {np.median(ratio):.2f} | "
              f"{np.percentile(ratio, 10):.2f} | {np.percentile(ratio, 90):.2f} |")


if __name__ == "__main__":
    main()
