"""Rollout throughput of the TorchRL faces of the swarm, side by side in one process.

Usage::

    python tools/bench_torchrl.py --n-envs 16 --steps 600 --repeats 3 [--json out/bench_torchrl.json]

Times ``env.rollout(steps, break_when_any_done=False)`` under random actions (TorchRL's own
``rand_action``) for (a) :func:`swarm_env.torchrl_env` with ``n_envs`` copies in one batch and
(b) TorchRL's ``SerialEnv`` of ``n_envs`` ``PettingZooWrapper`` s over ``swarm_env.parallel_env``
(the generic path), alternating a and b ``repeats`` times.  Env-steps count steps of one copy
(all N robots); the ratio is taken per repeat, so the machine's drift cancels.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import torch

from swarm_env.files import atomic_write_text


def _rate(env, steps: int) -> float:
    env.set_seed(0)
    env.rollout(5, break_when_any_done=False)  # warm-up (first reset, lazy init)
    start = time.perf_counter()
    env.rollout(steps, break_when_any_done=False)
    return env.batch_size.numel() * steps / (time.perf_counter() - start)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n-envs", type=int, default=16)
    parser.add_argument("--steps", type=int, default=600, help="rollout length (steps of every copy)")
    parser.add_argument("--scenario", default="four_nodes_10")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--serial-steps", type=int, default=None, help="rollout length for SerialEnv (default: --steps)")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    torch.set_num_threads(1)
    import warnings

    from torchrl.envs import SerialEnv
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    import swarm_env

    native = swarm_env.torchrl_env(args.scenario, n_envs=args.n_envs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # PettingZooWrapper warns about the PettingZoo version
        serial = SerialEnv(args.n_envs, lambda: PettingZooWrapper(swarm_env.parallel_env(args.scenario),
                                                                  use_mask=False, return_state=True))
        serial_steps = args.serial_steps or args.steps
        rows = []
        for k in range(args.repeats):
            a = _rate(native, args.steps)
            b = _rate(serial, serial_steps)
            rows.append({"native_env_steps_per_s": round(a, 1), "serial_env_steps_per_s": round(b, 1),
                         "ratio": round(a / b, 2)})
            print(f"repeat {k}: torchrl_env x{args.n_envs} {a:,.0f} env-steps/s, SerialEnv({args.n_envs} x "
                  f"PettingZooWrapper) {b:,.0f}: {a / b:.1f}x", flush=True)
    serial.close()
    native.close()
    result = {"scenario": args.scenario, "n_envs": args.n_envs, "steps": args.steps, "serial_steps": serial_steps,
              "repeats": rows, "load_average": os.getloadavg()}
    if args.json:
        atomic_write_text(args.json, json.dumps(result, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
