"""Fingerprints of what the code computes, for refactors that must not change a single bit.

Usage::

    python tools/fingerprint.py --out /tmp/before.json            # on the old code
    python tools/fingerprint.py --out /tmp/after.json --compare /tmp/before.json

Each entry hashes (sha256) the numbers one public path produces: env trajectories through the
PettingZoo API (observations, rewards, infos, ``state()``), the vector env with partial resets
(also on the shared physics paths, ``physics="shared"`` and ``"shared_force"``, and at 256 copies),
the SB3 adapter's data stream (residual, gate, mixed configs, auto-resets), the JSON of the
evaluation CLIs (provenance and timings removed) and a short ``swarm-train`` run's weights and
evaluation log.  Only public entry points are used (console scripts, ``swarm_env.*``,
``baselines.make_controller``), so the same file runs before and after a move of modules.
``--skip`` drops parts (``env,vector,adapter,cli,train``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


class Hasher:
    def __init__(self) -> None:
        self._h = hashlib.sha256()

    def add(self, value) -> None:
        if isinstance(value, dict):
            for key in sorted(value, key=str):
                self._h.update(str(key).encode())
                self.add(value[key])
        elif isinstance(value, (list, tuple)):
            self._h.update(f"[{len(value)}".encode())
            for item in value:
                self.add(item)
        elif isinstance(value, np.ndarray):
            self._h.update(str(value.dtype).encode() + str(value.shape).encode())
            self._h.update(np.ascontiguousarray(value).tobytes())
        elif isinstance(value, (bool, np.bool_)):
            self._h.update(b"T" if value else b"F")
        elif isinstance(value, (int, np.integer)):
            self._h.update(f"i{int(value)}".encode())
        elif isinstance(value, (float, np.floating)):
            self._h.update(np.float64(value).tobytes())
        elif value is None:
            self._h.update(b"None")
        else:
            self._h.update(repr(value).encode())

    def hexdigest(self) -> str:
        return self._h.hexdigest()[:24]


ENV_CASES = {
    "pf_four_nodes_10": ("four_nodes_10", {}, "potential-field", 120),
    "pf_simultaneous": ("four_nodes_10", {"activation": "simultaneous"}, "potential-field", 80),
    "random_square_10": ("square_10", {}, "random", 60),
    "bb_dense_20": ("dense_20", {}, "behavior-based", 60),
    "lf_one_node_4": ("one_node_4", {}, "leader-follower", 60),
    "cautious_four_nodes": ("four_nodes_10", {}, "potential-field-cautious", 60),
    "dynamic_moving": (
        "moving_four_nodes_10",
        {"dynamics": "dynamic", "param_uncertainty": 0.2, "disturbance_frac": 0.3},
        "potential-field",
        60,
    ),
    "dynamic_substep_rls": (
        "four_nodes_10",
        {"dynamics": "dynamic", "rls_rate": "substep", "low_level": "nominal+adaptive", "param_uncertainty": 0.1},
        "random",
        40,
    ),
    "obstacles": (
        "four_nodes_10",
        {
            "obstacles": (
                {"kind": "circle", "center_xy_m": (1.6, 1.0), "radius_m": 0.15},
                {"kind": "box", "center_xy_m": (0.8, 0.5), "size_xy_m": (0.3, 0.1), "angle_rad": 0.4},
            ),
            "heading_bias_rms_rad": 0.26,
        },
        "potential-field",
        60,
    ),
    "noise_off": ("four_nodes_10", {"noise": False}, "potential-field", 60),
    "kdtree_60": ("four_nodes_10", {"n_robots": 60}, "random", 25),
    "success_end": (
        "one_node_4",
        {"terminate_on_success": True, "success_bonus": 2.0, "convergence_tol_m": 0.5, "team_mix": 0.5},
        "potential-field",
        300,
    ),
    "aloha_four_nodes": ("four_nodes_10", {"radio_mac": "aloha", "radio_slots_per_step": 5}, "potential-field", 80),
    "tdma_hold_adaptive": (
        "four_nodes_10",
        {"radio_mac": "tdma", "inactive_mode": "hold", "activation": "adaptive", "radio_inactive_tx_hz": 2.5},
        "potential-field",
        80,
    ),
    "aloha_turn_only_depletion_kdtree": (
        "four_nodes_10",
        {"radio_mac": "aloha", "n_robots": 60, "inactive_mode": "turn_only", "battery_depletion": True,
         "battery_capacity_j": 1.5, "noise": False},
        "random",
        30,
    ),
    # Above 128 robots per copy the proximity stage builds a k-d tree per copy (below it, dense
    # distances): these rows keep the tree path and the radio's interference pairs from it checked.
    "kdtree_150": ("four_nodes_10", {"n_robots": 150}, "random", 6),
    "kdtree_150_aloha": ("four_nodes_10", {"n_robots": 150, "radio_mac": "aloha", "radio_slots_per_step": 10},
                         "random", 6),
    # Above 4,096 robots: sparse link tables (slots, counter-based shadowing) and the quick-built tree.
    "sparse_5000_aloha": ("four_nodes_10", {"n_robots": 5000, "radio_mac": "aloha", "radio_slots_per_step": 10},
                          "random", 3),
}


DROPPED_INFO_KEYS: frozenset[str] = frozenset()
"""Info keys left out of the hashes (``--drop-info-keys``): to check that a change which only
adds info keys keeps everything else bit for bit."""


def _kept(info: dict) -> dict:
    return {k: v for k, v in info.items() if k not in DROPPED_INFO_KEYS}


def env_part() -> dict[str, str]:
    import swarm_env
    from baselines import make_controller

    out = {}
    for name, (scenario, overrides, policy, steps) in ENV_CASES.items():
        overrides = dict(overrides)
        n_robots = overrides.pop("n_robots", None)
        env = swarm_env.parallel_env(scenario, n_robots=n_robots, **overrides)
        ctrl = make_controller(policy, env.obs_layout, env.config)
        h, hr = Hasher(), Hasher()
        for seed in (3, 11):
            obs, infos = env.reset(seed=seed)
            ctrl.reset(len(env.agents), seed=seed)
            h.add([obs[a] for a in env.possible_agents])
            hr.add({a: _kept(infos[a]) for a in infos})
            h.add(env.state())
            for _ in range(steps):
                agents = list(env.agents)
                actions = ctrl.act(np.stack([obs[a] for a in agents]))
                obs, rew, term, trunc, infos = env.step(dict(zip(agents, actions)))
                h.add([obs[a] for a in agents])
                h.add([rew[a] for a in agents])
                h.add([(term[a], trunc[a]) for a in agents])
                h.add([_kept(infos[a]) for a in agents])
                h.add(env.state())
                if not env.agents:
                    break
        env.close()
        out[f"env/{name}"] = h.hexdigest()
        out[f"env_reset_infos/{name}"] = hr.hexdigest()
    return out


def vector_part() -> dict[str, str]:
    import swarm_env

    out = {}
    for name, scenario, overrides in (
        ("four_nodes_10", "four_nodes_10", {"max_cycles": 30}),
        ("dynamic", "four_nodes_10", {"max_cycles": 20, "dynamics": "dynamic", "disturbance_frac": 0.3}),
        ("success", "one_node_4", {"max_cycles": 60, "terminate_on_success": True, "convergence_tol_m": 0.6}),
        # copies of more than 128 robots: one k-d tree per copy, rows numbered copy by copy
        ("kdtree_150_aloha", "four_nodes_10", {"max_cycles": 8, "n_robots": 150, "radio_mac": "aloha",
                                               "radio_slots_per_step": 10}),
        # more copies than one sensing block holds (12 of 100 robots): the radio's pairs split by block
        ("blocks_100_aloha", "four_nodes_10", {"n_envs": 14, "steps": 12, "max_cycles": 8, "n_robots": 100,
                                               "radio_mac": "aloha", "radio_slots_per_step": 10}),
        # the shared pymunk spaces (physics="shared": joints; "shared_force": one bounded force), with
        # copies reset mid-episode (a third of them every 6 steps) beside the ends at max_cycles
        ("shared", "four_nodes_10", {"physics": "shared", "n_envs": 16, "steps": 40, "max_cycles": 15,
                                     "partial_every": 6}),
        ("shared_force", "four_nodes_10", {"physics": "shared_force", "n_envs": 16, "steps": 40, "max_cycles": 15,
                                           "partial_every": 6}),
        # more copies than any other row (256 of 10 robots) on the exact path, a few steps
        ("exact_256", "four_nodes_10", {"n_envs": 256, "steps": 8, "max_cycles": 5, "partial_every": 3}),
    ):
        overrides = dict(overrides)
        n_envs, steps = overrides.pop("n_envs", 5), overrides.pop("steps", 75)
        partial_every = overrides.pop("partial_every", 0)  # 0: copies restart only when their episode ends
        venv = swarm_env.vector_env(scenario, n_envs=n_envs, **overrides)
        rng = np.random.default_rng(7)
        h = Hasher()
        obs = venv.reset(seed=5)
        obs = obs[0] if isinstance(obs, tuple) else obs
        h.add(obs)
        for t in range(steps):
            actions = rng.uniform(-1, 1, size=(n_envs, venv.n_robots, 2))
            obs, rew, term, trunc, info = venv.step(actions)
            h.add([obs, rew, term, trunc, {k: np.asarray(v) for k, v in _kept(info).items() if not k.startswith("_")}])
            h.add(venv.state())
            ended = term | trunc
            if partial_every and t % partial_every == partial_every - 1:
                ended[t % 3 :: 3] = True  # a third of the copies restart mid-episode
            ended = np.flatnonzero(ended)
            if ended.size:
                again = venv.reset(copies=ended)
                again = again[0] if isinstance(again, tuple) else again
                h.add(again)
        out[f"vector/{name}"] = h.hexdigest()
    return out


def adapter_part() -> dict[str, str]:
    import swarm_env

    try:
        from training.sb3_adapter import SwarmVecEnv
    except ImportError:  # pragma: no cover
        from training.sb3 import SwarmVecEnv  # type: ignore
    try:
        from training.policies import ParkedGate
    except ImportError:  # pragma: no cover
        from training.residual import ParkedGate  # type: ignore

    out = {}
    cases = {
        "plain": (["four_nodes_10"], {}, {}),
        "residual_gate": (["four_nodes_10"], {"reference": "potential-field", "residual_scale": 0.3,
                                              "residual_gate": ParkedGate(0.2)}, {}),
        "mix_residual": (["four_nodes_10", "square_10", "dense_20"], {"reference": "potential-field",
                                                                       "residual_scale": 0.3}, {}),
        "behavior_ref": (["four_nodes_10"], {"reference": "behavior-based", "residual_scale": 0.5}, {}),
    }
    for name, (scenarios, kwargs, _) in cases.items():
        configs = [swarm_env.make_config(s, max_cycles=25) for s in scenarios]
        for workers in (0,):
            venv = SwarmVecEnv(configs if len(configs) > 1 else configs[0], n_copies=3, seed=9, workers=workers, **kwargs)
            rng = np.random.default_rng(1)
            h, core, team = Hasher(), Hasher(), Hasher()
            first = venv.reset()
            h.add(first)
            core.add(first)
            for _ in range(60):
                actions = rng.uniform(-1, 1, size=(venv.num_envs, 2)).astype(np.float32)
                obs, rew, dones, infos = venv.step(actions)
                h.add([obs, rew, dones])
                core.add([obs, rew, dones])
                for info in infos:
                    clean = {k: v for k, v in info.items() if k != "episode"}
                    if "episode" in info:
                        clean["episode"] = {k: v for k, v in info["episode"].items() if k != "t"}
                    h.add(clean)
                    # what PPO reads: the terminal observation and the truncation flag
                    core.add({k: info[k] for k in ("terminal_observation", "TimeLimit.truncated") if k in info})
                    if "team" in info:  # the team metrics that need no floating-point re-summation
                        team.add({k: info["team"][k] for k in ("deviation_m", "near_miss_events", "collisions",
                                                               "min_separation_m")})
            venv.close()
            out[f"adapter/{name}/w{workers}"] = h.hexdigest()
            out[f"adapter_core/{name}/w{workers}"] = core.hexdigest()
            out[f"adapter_team/{name}/w{workers}"] = team.hexdigest()
    return out


def _run(cmd: list[str], cwd: Path) -> None:
    env = {**os.environ, "PYTHONHASHSEED": "0"}
    result = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{result.stdout}\n{result.stderr}")


def _strip(data, drop=("provenance", "wall_s", "cpu_s", "cpu_s_by_group", "command", "sources_changed_during_run",
                       "workers")):
    if isinstance(data, dict):
        return {k: _strip(v, drop) for k, v in data.items() if k not in drop}
    if isinstance(data, list):
        return [_strip(v, drop) for v in data]
    return data


def cli_part(tmp: Path) -> dict[str, str]:
    # The CLI hashes use committed models that never change (runs/shipped_v3, runs/shipped_v2), not
    # runs/shipped, which a study may replace. Before commit "runs: the study's chosen run shipped"
    # shipped_v3 was runs/shipped, so across that commit cli/swarm-eval.* differ by the policy's label.
    out = {}
    bin_dir = Path(sys.executable).parent
    eval_json, eval_csv = tmp / "eval.json", tmp / "eval.csv"
    _run([str(bin_dir / "swarm-eval"), "--policy", "potential-field", "--policy", "potential-field@activation=simultaneous",
          "--policy", "behavior-based", "--policy", "ppo:runs/shipped_v3/best_model.zip", "--scenario", "four_nodes_10",
          "--episodes", "3", "--seed", "0", "--workers", "2", "--json", str(eval_json), "--csv", str(eval_csv),
          "--no-progress"], ROOT)
    h = Hasher()
    h.add(_strip(json.loads(eval_json.read_text())))
    out["cli/swarm-eval.json"] = h.hexdigest()
    out["cli/swarm-eval.csv"] = hashlib.sha256(eval_csv.read_bytes()).hexdigest()[:24]

    dense = tmp / "dense.json"
    _run([str(bin_dir / "swarm-eval"), "--policy", "ppo:runs/shipped_v2/best_model.zip", "--policy", "leader-follower",
          "--scenario", "dense_20", "--episodes", "2", "--seed", "4", "--set", "max_cycles=150", "--json", str(dense),
          "--no-progress"], ROOT)
    h = Hasher()
    h.add(_strip(json.loads(dense.read_text())))
    out["cli/swarm-eval-dense.json"] = h.hexdigest()

    paper_json = tmp / "paper.json"
    _run([str(bin_dir / "swarm-eval"), "paper", "--reduced", "--episodes", "2", "--seed", "0", "--json", str(paper_json),
          "--workers", "2", "--no-progress"], ROOT)
    h = Hasher()
    h.add(_strip(json.loads(paper_json.read_text())))
    out["cli/paper-reduced.json"] = h.hexdigest()

    tracking_json = tmp / "tracking.json"
    _run([str(bin_dir / "swarm-tracking"), "--json", str(tracking_json), "--episodes", "2", "--formation-episodes", "1",
          "--uncertainties", "0,0.2", "--disturbances", "0.3", "--duration-s", "6", "--settle-s", "2",
          "--formation-duration-s", "6", "--formation-settle-s", "2", "--workers", "2", "--no-progress"], ROOT)
    h = Hasher()
    h.add(_strip(json.loads(tracking_json.read_text())))
    out["cli/tracking.json"] = h.hexdigest()
    return out


def train_part(tmp: Path) -> dict[str, str]:
    import torch
    import yaml

    out = {}
    bin_dir = Path(sys.executable).parent
    for name, extra in (
        ("residual_gate", ["--residual", "--hp", "residual.gate_parked=true", "--hp", "residual.gate_clearance_m=0.2"]),
        ("plain_mix", ["--mix", "square_10", "--n-envs", "2"]),
    ):
        run = tmp / f"run_{name}"
        _run([str(bin_dir / "swarm-train"), "--scenario", "four_nodes_10", "--timesteps", "12000", "--seed", "0",
              "--out", str(run), "--no-progress", "--no-tb", "--set", "max_cycles=100",
              "--hp", "eval.freq_timesteps=6000", "--hp", "eval.episodes=2", "--hp", "ppo.n_steps=64",
              "--hp", "ppo.n_epochs=2", *extra], ROOT)
        import zipfile

        h = Hasher()
        with zipfile.ZipFile(run / "model.zip") as archive, archive.open("policy.pth") as handle:
            state = torch.load(handle, map_location="cpu", weights_only=True)
        h.add({k: v.numpy() for k, v in state.items()})
        out[f"train/{name}/weights"] = h.hexdigest()
        h = Hasher()
        h.add(yaml.safe_load((run / "evaluations.yml").read_text()))
        out[f"train/{name}/evaluations"] = h.hexdigest()
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--compare", type=Path)
    parser.add_argument("--skip", default="")
    parser.add_argument("--drop-info-keys", default="", help="comma-separated info keys to leave out of the hashes")
    args = parser.parse_args()
    global DROPPED_INFO_KEYS
    DROPPED_INFO_KEYS = frozenset(k for k in args.drop_info_keys.split(",") if k)
    skip = {s for s in args.skip.split(",") if s}
    result: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        parts = {"env": env_part, "vector": vector_part, "adapter": adapter_part,
                 "cli": lambda: cli_part(tmp), "train": lambda: train_part(tmp)}
        for name, part in parts.items():
            if name not in skip:
                result.update(part())
                print(f"{name}: done", file=sys.stderr, flush=True)
    args.out.write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    if args.compare:
        old = json.loads(args.compare.read_text())
        differ = sorted(k for k in result if k in old and old[k] != result[k])
        missing = sorted(set(old) - set(result))
        new = sorted(set(result) - set(old))  # rows the baseline has no hash for: nothing to compare
        for key in differ:
            print(f"DIFFERS {key}: {old[key]} -> {result[key]}")
        if missing:
            print(f"not computed: {', '.join(missing)}")
        if new:
            print(f"new (not in {args.compare}): {', '.join(new)}")
        compared = len(result) - len(new)
        print(f"{compared - len(differ)} of {compared} identical" + (f", {len(new)} new" if new else ""))
        return 1 if differ else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
