"""Whole-loop training throughput of the backends, one after another in one session.

Usage::

    python tools/train_throughput.py --timesteps 256000 --repeats 2 [--backends sb3 sb3-residual rllib mappo ippo]
                                     [--json out/train_throughput.json]

Each entry runs ``swarm-train`` on ``four_nodes_10`` with its backend's defaults (SB3: 4 copies;
RLlib: 2 env runners x 4 copies, a local Ray instance that ``swarm-train`` starts and stops;
BenchMARL: 32 copies) into a temporary run folder, then reads the run's ``timing.yml``. The
entries alternate within each repeat (sb3, rllib, ..., then again), so a change of machine load
during the session reaches every backend alike; compare rows of one session, not across sessions.
Needs the ``train``, ``rllib`` and ``benchmarl`` extras (the README's ``.[all,marl]`` venv).

An entry ``NAME+EXTRA`` adds swarm-train arguments: ``"mappo+--n-envs 128 --physics shared"``.

``--breakdown`` (sb3 and benchmarl entries) runs each entry in a fresh interpreter with timers
around the loop's parts and splits the loop (``learn`` less the evaluations) into: env (inside
the env copies, ``timing.yml``'s ``env_time_s``), inference (the policy's forward calls during
collection), glue (the rest: VecMonitor/VecNormalize, buffers, conversions, the collector's
TensorDict steps, GAE, callbacks, logging) and update (the gradient steps); it also gives the
update's own rate, env-steps per second of gradient steps: the bound that the declared learner
hyperparameters set on the whole loop at that moment.  ``--bound sb3 mappo ippo [--threads 1 2]``
times the update alone (one collected batch, best of ``--repeats``) at the declared
hyperparameters::

    python tools/train_throughput.py --breakdown --repeats 2 --backends sb3 mappo "mappo+--n-envs 128 --physics shared"
    python tools/train_throughput.py --bound sb3 mappo ippo --threads 1 2 --repeats 8
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import shlex
from pathlib import Path
from typing import Any

import yaml

from swarm_env.files import atomic_write_text

ENTRIES = {
    "sb3": ["--backend", "sb3", "--algo", "ppo"],
    "sb3-residual": ["--backend", "sb3", "--algo", "ppo", "--residual"],
    "rllib": ["--backend", "rllib"],
    "mappo": ["--backend", "benchmarl", "--algo", "mappo"],
    "ippo": ["--backend", "benchmarl", "--algo", "ippo"],
}
"""Name -> swarm-train arguments beyond scenario, budget, seed and output."""


def entry_arguments(spec: str) -> list[str]:
    """swarm-train arguments of an entry ``NAME`` or ``NAME+EXTRA`` (``EXTRA``: more swarm-train
    arguments, shell-quoted: ``"mappo+--n-envs 64 --torch-threads 2"``); ValueError for an
    unknown name."""
    name, _, more = spec.partition("+")
    if name not in ENTRIES:
        raise ValueError(f"entry {spec!r}: unknown name {name!r}; names: {', '.join(ENTRIES)}")
    return [*ENTRIES[name], *shlex.split(more)]

COLUMNS = ("wall_time_s", "env_steps", "env_steps_per_s", "env_fraction", "env_steps_per_s_inside_env", "eval_time_s")


def base_arguments(timesteps: int, seed: int) -> list[str]:
    return ["--scenario", "four_nodes_10", "--timesteps", str(timesteps), "--seed", str(seed), "--no-progress"]


def run_entry(name: str, timesteps: int, seed: int, scratch: Path) -> dict:
    """Train one entry into a folder under ``scratch``; its ``timing.yml`` fields and the load."""
    out = scratch / f"entry_{len(list(scratch.iterdir()))}"
    command = [str(Path(sys.executable).parent / "swarm-train"), *base_arguments(timesteps, seed), "--out", str(out),
               *entry_arguments(name)]
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    timing = yaml.safe_load((out / "timing.yml").read_text())
    shutil.rmtree(out)
    return {"entry": name, "seed": seed, "outer_wall_s": round(time.perf_counter() - started, 1),
            "load_1min_before": round(load_before, 2), "load_1min_after": round(os.getloadavg()[0], 2),
            **{key: timing.get(key) for key in COLUMNS}}


# ------------------------------------------------------------------------------------------------
# --breakdown: where one loop's time goes (in-process, with timers around the loop's pieces)
# ------------------------------------------------------------------------------------------------

PARTS = ("env", "inference", "glue", "update")
"""Breakdown columns: env stepping (inside the env copies), policy inference during collection,
glue (everything else in the loop: conversions, TensorDict building, VecNormalize/VecMonitor,
buffers, GAE, callbacks, logging), gradient steps (the update: n_epochs x minibatches)."""


class _Stopwatch:
    """Wall and CPU seconds (this thread's: torch runs one intra-op thread here) accumulated per
    name by the wrapped callables (not re-entrant per name).  A callable wrapped with
    ``unless=NAME`` is not counted while ``NAME`` runs (the env steps of the evaluations)."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}
        self.cpu_seconds: dict[str, float] = {}
        self.calls: dict[str, int] = {}
        self.running: set[str] = set()

    def wrap(self, name: str, function: Any, unless: str | None = None) -> Any:
        def timed(*args: Any, **kwargs: Any) -> Any:
            if unless in self.running or name in self.running:
                return function(*args, **kwargs)
            self.running.add(name)
            start, cpu = time.perf_counter(), time.thread_time()
            try:
                return function(*args, **kwargs)
            finally:
                self.running.discard(name)
                self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - start
                self.cpu_seconds[name] = self.cpu_seconds.get(name, 0.0) + time.thread_time() - cpu
                self.calls[name] = self.calls.get(name, 0) + 1

        return timed


def _patch_common(watch: _Stopwatch) -> None:
    """CPU timers of both backends: the learner's ``learn`` (``learn``), the checkpoint
    selection's evaluations (``eval``), BenchMARL's own evaluations (``eval``)."""
    import training.train as train
    from training.selection import Selection

    Selection.evaluate = watch.wrap("eval", Selection.evaluate)
    make_backend = train.make_backend

    def make_timed(name: str) -> Any:
        backend = make_backend(name)
        prepare = backend.prepare

        def prepare_timed(spec: Any, folder: Any) -> Any:
            learner = prepare(spec, folder)
            learner.learn = watch.wrap("learn", learner.learn)
            return learner

        backend.prepare = prepare_timed
        return backend

    train.make_backend = make_timed


def _patch_sb3(watch: _Stopwatch) -> None:
    """Class-level timers on SB3's collection, policy forward (only collection calls it), GAE and
    update, and the CPU time inside the env copies: the run itself is unchanged."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.buffers import RolloutBuffer
    from stable_baselines3.common.policies import ActorCriticPolicy

    from training.sb3_adapter import SwarmVecEnv

    PPO.train = watch.wrap("update", PPO.train)
    ActorCriticPolicy.forward = watch.wrap("inference", ActorCriticPolicy.forward, unless="eval")
    RolloutBuffer.compute_returns_and_advantage = watch.wrap("gae", RolloutBuffer.compute_returns_and_advantage)
    SwarmVecEnv.step_wait = watch.wrap("env", SwarmVecEnv.step_wait, unless="eval")
    SwarmVecEnv.reset = watch.wrap("env", SwarmVecEnv.reset, unless="eval")


def _patch_benchmarl(watch: _Stopwatch) -> None:
    """Timers on the experiment's collector policy, GAE (``process_batch``), optimiser steps,
    BenchMARL's evaluations and the training env's steps (CPU time)."""
    import training.benchmarl_backend as backend
    from swarm_env.torchrl import SwarmTorchRLEnv

    SwarmTorchRLEnv._step = watch.wrap("env", SwarmTorchRLEnv._step, unless="eval")
    SwarmTorchRLEnv._reset = watch.wrap("env", SwarmTorchRLEnv._reset, unless="eval")
    build = backend.build_experiment

    def build_timed(*args: Any, **kwargs: Any) -> Any:
        experiment = build(*args, **kwargs)
        collector = experiment.collector
        collector._wrapped_policy_maybe_compiled = watch.wrap("inference", collector._wrapped_policy)
        experiment.algorithm.process_batch = watch.wrap("gae", experiment.algorithm.process_batch)
        experiment._optimizer_loop = watch.wrap("update", experiment._optimizer_loop)
        experiment._evaluation_loop = watch.wrap("eval", experiment._evaluation_loop)
        return experiment

    backend.build_experiment = build_timed


def profile_entry(arguments: list[str], out: Path) -> dict:
    """Run ``swarm-train arguments --out out`` in this process with timers; the breakdown."""
    from training.train import main as swarm_train

    watch = _Stopwatch()
    backend = arguments[arguments.index("--backend") + 1]
    _patch_common(watch)
    (_patch_sb3 if backend == "sb3" else _patch_benchmarl)(watch)
    swarm_train([*arguments, "--out", str(out)])
    timing = yaml.safe_load((out / "timing.yml").read_text())
    return {**breakdown(timing, watch.seconds), **cpu_breakdown(timing["env_steps"], watch.cpu_seconds)}


CPU_PARTS = ("env", "inference", "glue", "update")


def cpu_breakdown(env_steps: int, cpu: dict[str, float]) -> dict:
    """The loop's CPU seconds (``learn`` less the evaluations) per :data:`CPU_PARTS` and the loop's
    rate per CPU second: what one core would do with nothing else on it (CPU time hardly moves
    with the load, wall time does; caches shared with other jobs still slow it a little)."""
    loop = cpu.get("learn", 0.0) - cpu.get("eval", 0.0)
    env, inference, update = cpu.get("env", 0.0), cpu.get("inference", 0.0), cpu.get("update", 0.0)
    parts = {"env": env, "inference": inference, "glue": loop - env - inference - update, "update": update}
    return {"loop_cpu_s": round(loop, 3), **{f"{name}_cpu_s": round(value, 3) for name, value in parts.items()},
            **{f"{name}_cpu_fraction": round(value / max(loop, 1e-9), 4) for name, value in parts.items()},
            "gae_cpu_s": round(cpu.get("gae", 0.0), 3),
            "env_steps_per_cpu_s_loop": round(env_steps / max(loop, 1e-9), 1),
            "env_steps_per_cpu_s_update": round(env_steps / max(update, 1e-9), 1),
            "env_steps_per_cpu_s_env": round(env_steps / max(env, 1e-9), 1)}


def breakdown(timing: dict, seconds: dict[str, float]) -> dict:
    """Seconds and shares of the loop (``learn_wall_s - eval_time_s``) per :data:`PARTS`, and the
    update's own rate: env-steps per second of gradient steps (the bound the declared learner
    hyperparameters set on the whole loop here)."""
    loop = timing["learn_wall_s"] - timing["eval_time_s"]
    env = timing["env_time_s"] + timing.get("reference_time_s", 0.0)
    inference, update = seconds.get("inference", 0.0), seconds.get("update", 0.0)
    parts = {"env": env, "inference": inference, "glue": loop - env - inference - update, "update": update}
    steps = timing["env_steps"]
    return {
        "loop_s": round(loop, 3), "env_steps": steps, "n_copies": timing["n_copies"],
        "torch_threads": timing["torch_threads"], "update_threads": timing.get("update_threads", timing["torch_threads"]),
        "env_steps_per_s_loop": round(steps / loop, 1),
        "env_steps_per_s_whole": timing["env_steps_per_s"],
        **{f"{name}_s": round(value, 3) for name, value in parts.items()},
        **{f"{name}_fraction": round(value / loop, 4) for name, value in parts.items()},
        "gae_s": round(seconds.get("gae", 0.0), 3),
        "update_bound_env_steps_per_s": round(steps / max(update, 1e-9), 1),
        "eval_time_s": timing["eval_time_s"],
    }


def profile_in_subprocess(name: str, timesteps: int, seed: int, scratch: Path) -> dict:
    """:func:`profile_entry` of one entry in a fresh interpreter (the timers patch classes)."""
    out = scratch / f"entry_{len(list(scratch.iterdir()))}"
    result = scratch / f"{out.name}.json"
    command = [sys.executable, str(Path(__file__).resolve()), "--profile-child", str(result), "--",
               *base_arguments(timesteps, seed), *entry_arguments(name)]
    load_before = os.getloadavg()[0]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, cwd=str(out.parent))
    row = json.loads(result.read_text())
    return {"entry": name, "seed": seed, "load_1min_before": round(load_before, 2),
            "load_1min_after": round(os.getloadavg()[0], 2), **row}


def breakdown_markdown(rows: list[dict]) -> str:
    lines = ["| entry | seed | load before/after | copies | threads (collection/update) | env-steps/s, loop (whole) | env | inference | glue "
             "(of which GAE) | update | update alone, env-steps/s | CPU: env-steps per CPU-s of the loop | CPU shares env/inference/glue/update | "
             "CPU: update alone, env-steps per CPU-s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        cpu = (f"{r['env_steps_per_cpu_s_loop']:.0f} | " + "/".join(f"{100 * r[f'{part}_cpu_fraction']:.0f}"
                                                                     for part in CPU_PARTS)
               + f" % | {r['env_steps_per_cpu_s_update']:.0f}") if "loop_cpu_s" in r else "- | - | -"
        lines.append(
            f"| {r['entry']} | {r['seed']} | {r['load_1min_before']:.1f}/{r['load_1min_after']:.1f} | {r['n_copies']} | "
            f"{r['torch_threads']}/{r.get('update_threads', r['torch_threads'])} | {r['env_steps_per_s_loop']:.0f} ({r['env_steps_per_s_whole']:.0f}) | "
            f"{100 * r['env_fraction']:.0f} % | {100 * r['inference_fraction']:.0f} % | "
            f"{100 * r['glue_fraction']:.0f} % ({100 * r['gae_s'] / r['loop_s']:.0f} %) | "
            f"{100 * r['update_fraction']:.0f} % | {r['update_bound_env_steps_per_s']:.0f} | {cpu} |")
    return "\n".join(lines)


def markdown(rows: list[dict]) -> str:
    lines = ["| entry | seed | load before/after | wall (s) | env-steps | env-steps/s, whole loop | env share | inside the env, env-steps/s | evaluations (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['entry']} | {r['seed']} | {r['load_1min_before']:.1f}/{r['load_1min_after']:.1f} | "
                     f"{r['wall_time_s']:.0f} | {r['env_steps']:,} | {r['env_steps_per_s']:.0f} | "
                     f"{100 * r['env_fraction']:.0f} % | {r['env_steps_per_s_inside_env']:.0f} | {r['eval_time_s']:.0f} |")
    return "\n".join(lines)


# ------------------------------------------------------------------------------------------------
# --bound: the update alone, best of several, at the declared learner hyperparameters
# ------------------------------------------------------------------------------------------------


BOUND_ALGOS = ("sb3", "mappo", "ippo")
BOUND_VARIANTS = ("fast-tanh", "unslimmed")
"""``--bound`` entries ``ALGO`` or ``ALGO+VARIANT``: ``fast-tanh`` (the networks as ``--fast-tanh``
builds them), ``unslimmed`` (benchmarl: the whole collected batch in the minibatch buffer, as
before the loss-keys selection of :func:`training.benchmarl_backend.slim_on_policy_batch`)."""


def parse_bound_entry(entry: str) -> tuple[str, set[str]]:
    """``ALGO[+VARIANT...]`` -> (algo, variants); ValueError naming an unknown part."""
    algo, *variants = entry.split("+")
    if algo not in BOUND_ALGOS:
        raise ValueError(f"--bound {entry!r}: unknown algorithm {algo!r}; allowed: {', '.join(BOUND_ALGOS)}")
    unknown = [name for name in variants if name not in BOUND_VARIANTS or (name == "unslimmed" and algo == "sb3")]
    if unknown:
        raise ValueError(f"--bound {entry!r}: unknown variant {unknown[0]!r}; allowed: {', '.join(BOUND_VARIANTS)} "
                         "(unslimmed: mappo and ippo)")
    return algo, set(variants)


def _timed(function: Any, repeats: int) -> tuple[float, float]:
    """Best wall and best CPU seconds (this process) of ``repeats`` calls of ``function``."""
    walls, cpus = [], []
    for _ in range(repeats):
        cpu, start = time.process_time(), time.perf_counter()
        function()
        walls.append(time.perf_counter() - start)
        cpus.append(time.process_time() - cpu)
    return min(walls), min(cpus)


def sb3_update_seconds(copies: int, threads: int, repeats: int, fast_tanh: bool = False) -> tuple[float, float, int]:
    """Best wall and CPU time of PPO's ``train()`` (n_epochs over one rollout of ``ppo.yml``'s
    four_nodes_10 hyperparameters, ``copies`` env copies) and the env-steps that rollout holds."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.utils import configure_logger
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    import swarm_env
    from training.hyperparameters import HYPERPARAMS_FILE, activations, load_hyperparams
    from training.sb3_adapter import SwarmVecEnv

    torch.set_num_threads(threads)
    hp = load_hyperparams(HYPERPARAMS_FILE, "four_nodes_10")
    env = VecNormalize(VecMonitor(SwarmVecEnv(swarm_env.make_config("four_nodes_10"), copies, seed=0)),
                       gamma=float(hp["ppo"]["gamma"]), **hp["normalize"])
    policy = dict(hp["policy"], activation_fn=activations()[hp["policy"]["activation_fn"]])
    if fast_tanh:
        from training.fast_ops import FastTanh

        policy["activation_fn"] = FastTanh
    model = PPO("MlpPolicy", env, seed=0, device="cpu", policy_kwargs=policy, **hp["ppo"])
    model._setup_learn(10**9, None)
    model.set_logger(configure_logger(0, None, "", True))
    model.collect_rollouts(model.env, model._init_callback(None), model.rollout_buffer, model.n_steps)
    wall, cpu = _timed(model.train, repeats)
    env.close()
    return wall, cpu, model.n_steps * copies


def benchmarl_update_seconds(algo: str, copies: int, threads: int, repeats: int, fast_tanh: bool = False,
                             unslimmed: bool = False) -> tuple[float, float, int]:
    """Best wall and CPU time of one batch's gradient steps (``on_policy_n_minibatch_iters`` x the
    minibatches of ``benchmarl.yml``'s batch) and the env-steps (frames) of that batch."""
    import torch

    import swarm_env
    from training import benchmarl_backend as backend

    torch.set_num_threads(threads)
    hp = backend.load_hyperparams(backend.HYPERPARAMS_FILE, "four_nodes_10", algo)
    hp["n_copies"] = copies
    frames = int(hp["experiment"]["on_policy_collected_frames_per_batch"])
    with tempfile.TemporaryDirectory(prefix="train_bound_") as folder:
        experiment = backend.build_experiment(swarm_env.make_config("four_nodes_10"), algo, hp, 0, frames, Path(folder),
                                              tensorboard=False, fast_tanh=fast_tanh)
        if unslimmed:  # the algorithm's own process_batch: the whole batch goes to the buffer
            del experiment.algorithm.process_batch
        group = next(iter(experiment.train_group_map))
        batch = next(iter(experiment.collector)).detach()
        batch = experiment.algorithm.process_batch(group, batch.exclude(*experiment._get_excluded_keys(group)))
        experiment.replay_buffers[group].extend(batch.reshape(-1))
        config = experiment.config
        steps = config.n_optimizer_steps(True) * -(-config.train_batch_size(True) // config.train_minibatch_size(True))
        def one_batch() -> None:
            for _ in range(steps):
                experiment._optimizer_loop(group)

        one_batch()  # warm-up: the first steps allocate
        wall, cpu = _timed(one_batch, repeats)
        experiment.collector.shutdown()
    return wall, cpu, frames


UPDATE_PARTS = {
    "sampling": ("replay_buffers.py", "sample"),
    "loss_forward": ("objectives/ppo.py", "forward"),
    "backward": ("", "run_backward"),
    "adam": ("optim/adam.py", "adam"),
    "grad_clip": ("experiment.py", "_grad_clip"),
}
"""``--update-profile`` parts: (file suffix, function name) of the outermost call of each part
inside BenchMARL's ``_optimizer_loop``: minibatch sampling, the loss's forward (actor, critic,
PPO terms and their TensorDict bookkeeping), the two backward passes, Adam, gradient clipping."""


def update_profile(algo: str, fast_tanh: bool = False) -> dict:
    """CPU-time split (cProfile with a thread-time clock, so its own overhead is in the figures)
    of one batch's gradient steps of ``algo`` at ``benchmarl.yml``'s four_nodes_10 sizes, 32 copies."""
    import cProfile
    import pstats

    import torch

    import swarm_env
    from training import benchmarl_backend as backend

    torch.set_num_threads(1)
    hp = backend.load_hyperparams(backend.HYPERPARAMS_FILE, "four_nodes_10", algo)
    frames = int(hp["experiment"]["on_policy_collected_frames_per_batch"])
    with tempfile.TemporaryDirectory(prefix="train_profile_") as folder:
        experiment = backend.build_experiment(swarm_env.make_config("four_nodes_10"), algo, hp, 0, frames, Path(folder),
                                              tensorboard=False, fast_tanh=fast_tanh)
        group = next(iter(experiment.train_group_map))
        batch = next(iter(experiment.collector)).detach()
        cpu = time.thread_time()
        batch = experiment.algorithm.process_batch(group, batch.exclude(*experiment._get_excluded_keys(group)))
        gae = time.thread_time() - cpu
        experiment.replay_buffers[group].extend(batch.reshape(-1))
        config = experiment.config
        steps = config.n_optimizer_steps(True) * -(-config.train_batch_size(True) // config.train_minibatch_size(True))
        for _ in range(4):
            experiment._optimizer_loop(group)
        profiler = cProfile.Profile(timer=time.thread_time)
        profiler.enable()
        for _ in range(steps):
            experiment._optimizer_loop(group)
        profiler.disable()
        experiment.collector.shutdown()
    stats = pstats.Stats(profiler).stats
    total = sum(entry[2] for entry in stats.values())  # own times add up to the whole

    def outermost(suffix: str, name: str) -> float:
        return max([entry[3] for (path, _, function), entry in stats.items()
                    if function.endswith(name) or (name == "run_backward" and name in function)
                    if path.endswith(suffix) or not suffix] or [0.0])

    parts = {name: outermost(*where) for name, where in UPDATE_PARTS.items()}
    parts["rest"] = total - sum(parts.values())
    return {"algo": algo, "fast_tanh": fast_tanh, "gradient_steps": steps, "update_cpu_s": round(total, 3),
            "gae_cpu_s": round(gae, 3), **{f"{name}_fraction": round(value / total, 3) for name, value in parts.items()}}


def bound_rows(entries: list[str], threads: list[int], repeats: int, rounds: int = 1) -> list[dict]:
    """The update-alone rate (env-steps per second of gradient steps, by wall and by CPU time)
    of each entry (:func:`parse_bound_entry`) and thread count, best of ``repeats``; the entries
    and thread counts alternate within each of ``rounds`` rounds, so a change of load reaches
    them alike."""
    rows = []
    for round_index in range(rounds):
        for entry in entries:
            algo, variants = parse_bound_entry(entry)
            for count in threads:
                load = os.getloadavg()[0]
                if algo == "sb3":
                    wall, cpu, steps = sb3_update_seconds(4, count, repeats, fast_tanh="fast-tanh" in variants)
                else:
                    wall, cpu, steps = benchmarl_update_seconds(algo, 32, count, repeats, "fast-tanh" in variants,
                                                                "unslimmed" in variants)
                rows.append({"entry": entry, "algo": algo, "round": round_index, "torch_threads": count,
                             "update_s": round(wall, 3), "update_cpu_s": round(cpu, 3), "env_steps": steps,
                             "update_bound_env_steps_per_s": round(steps / wall, 1),
                             "update_bound_env_steps_per_cpu_s": round(steps / cpu, 1), "load_1min_before": round(load, 2)})
                print(f"| {entry} | {round_index} | {count} | {load:.1f} | {steps:,} | {wall:.2f} | {cpu:.2f} | "
                      f"{steps / wall:,.0f} | {steps / cpu:,.0f} |", flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--profile-child"]:  # one entry of --breakdown, in its own interpreter
        result, arguments = Path(argv[1]), argv[3:]
        row = profile_entry(arguments, result.with_suffix(""))
        result.write_text(json.dumps(row))
        return 0
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=256_000, help="robot-steps per run (default 256000)")
    parser.add_argument("--repeats", type=int, default=2, help="rounds over the entries (default 2)")
    parser.add_argument("--backends", nargs="+", default=list(ENTRIES), metavar="ENTRY",
                        help=f"entries to time: NAME or NAME+EXTRA (EXTRA: more swarm-train arguments, quoted), "
                        f"NAME of {', '.join(ENTRIES)} (default all)")
    parser.add_argument("--breakdown", action="store_true",
                        help="time the loop's parts (env, inference, glue, update) in-process instead of timing.yml alone")
    parser.add_argument("--bound", nargs="+", metavar="ALGO[+VARIANT]",
                        help="instead: time the update alone (best of --repeats) for these of sb3, mappo, ippo at the "
                        "declared hyperparameters, the bound they set on the whole loop; +fast-tanh: the --fast-tanh "
                        "networks; +unslimmed (mappo, ippo): the whole batch in the minibatch buffer")
    parser.add_argument("--rounds", type=int, default=1, help="--bound: rounds over the entries (default 1)")
    parser.add_argument("--update-profile", nargs="+", metavar="ALGO[+fast-tanh]",
                        help="instead: where one batch's gradient steps of mappo / ippo go (cProfile, CPU time)")
    parser.add_argument("--threads", nargs="+", type=int, default=[1], help="torch threads for --bound (default 1)")
    parser.add_argument("--json", type=Path, help="also write the rows here")
    parser.add_argument("--append-to", type=Path, metavar="JSON",
                        help="also add this session (when, command, load, rows) to the file's 'sessions' list, keeping "
                        "what the file holds (docs/results/train_throughput.json)")
    args = parser.parse_args(argv)
    session_start = {"when": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                     "command": shlex.join(["python", "tools/train_throughput.py", *argv]),
                     "load_1min_at_start": round(os.getloadavg()[0], 2), "cpu_count": os.cpu_count()}
    if args.update_profile:
        rows = []
        for entry in args.update_profile:
            try:
                algo, variants = parse_bound_entry(entry)
            except ValueError as exc:
                parser.error(str(exc))
            if algo == "sb3":
                parser.error("--update-profile: mappo or ippo (BenchMARL's gradient steps)")
            rows.append(update_profile(algo, "fast-tanh" in variants))
            print(json.dumps(rows[-1]), flush=True)
        if args.append_to is not None:
            append_session(args.append_to, {**session_start, "kind": "update_profile", "rows": rows})
        return 0
    if args.bound:
        for entry in args.bound:
            try:
                parse_bound_entry(entry)
            except ValueError as exc:
                parser.error(str(exc))
        print("| entry | round | torch threads | load before | env-steps per batch | update wall (s, best) | update CPU (s, "
              "best) | update alone, env-steps/s (wall) | (CPU) |\n|---|---|---|---|---|---|---|---|---|", flush=True)
        rows = bound_rows(args.bound, args.threads, max(1, args.repeats), max(1, args.rounds))
        if args.json is not None:
            atomic_write_text(args.json, json.dumps({"bound": rows}, indent=2) + "\n")
        if args.append_to is not None:
            append_session(args.append_to, {**session_start, "kind": "bound", "rows": rows})
        return 0
    if args.timesteps <= 0 or args.repeats <= 0:
        parser.error("--timesteps and --repeats must be positive")
    for spec in args.backends:
        try:
            entry_arguments(spec)
        except ValueError as exc:
            parser.error(f"--backends: {exc}")
        if args.breakdown and spec.partition("+")[0] == "rllib":
            parser.error("--breakdown times the sb3 and benchmarl loops (rllib's runners sample in other processes)")
    run = profile_in_subprocess if args.breakdown else run_entry
    table = breakdown_markdown if args.breakdown else markdown
    rows = []
    with tempfile.TemporaryDirectory(prefix="train_throughput_") as scratch:
        for repeat in range(args.repeats):
            for name in args.backends:
                rows.append(run(name, args.timesteps, repeat, Path(scratch)))
                print(table(rows[-1:]).splitlines()[-1], flush=True)
    print(table(rows))
    if args.json is not None:
        atomic_write_text(args.json, json.dumps({"timesteps": args.timesteps, "breakdown": args.breakdown,
                                                 "rows": rows}, indent=2) + "\n")
    if args.append_to is not None:
        append_session(args.append_to, {**session_start, "kind": "breakdown" if args.breakdown else "loop",
                                        "timesteps": args.timesteps, "rows": rows,
                                        "load_1min_at_end": round(os.getloadavg()[0], 2)})
    return 0


def append_session(path: Path, session: dict) -> None:
    """Add ``session`` to the ``sessions`` list of the JSON file ``path`` (created if missing),
    keeping every other key and earlier session; written atomically."""
    record = json.loads(path.read_text()) if path.is_file() else {}
    record.setdefault("sessions", []).append(session)
    atomic_write_text(path, json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())
