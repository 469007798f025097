"""Loading a ``swarm-train --backend benchmarl`` run as a controller (``swarm-eval --policy
benchmarl:RUN_FOLDER``, the ``benchmarl`` entry point of ``swarm_env.policy_loaders``).

:func:`load_policy`: a run folder means its ``best_policy.pt`` (the checkpoint the selection
kept) if it has one, else its ``policy.pt`` (the final policy); either file may be named.  The
policy acts deterministically (TorchRL's ``ExplorationType.DETERMINISTIC``: the distribution's
mode, as BenchMARL's own evaluation does) and the observation layout is checked.  With shared
policy parameters (the default) the robots' rows are independent, so any robot count with the
same layout runs (rows are grouped N at a time, padded, one group per call of the network, so
that its shapes never depend on how many episodes are batched); without sharing, the env must
have the trained robot count.  A recurrent policy (``--policy-memory gru|lstm``) carries
each robot's state from step to step, zeroed at every episode start (:meth:`BenchmarlController.reset`).
Per-type policies (``policy.yml``'s ``group_by: type``, ``swarm-train --group-by type``) act on
the slots they trained on: each episode's rows are split by the trained agent groups
(:func:`policy_groups`), each group's to its own network, an env with other types in its slots
refused.  Imports torch and BenchMARL only when a policy is loaded.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

import swarm_env
from swarm_env import SwarmConfig, SwarmEnv
from swarm_env.config import ActionType

from .extras import require_extra
from .run_folder import PolicyLayoutError, RunFolder, check_layout

__all__ = ["BEST_POLICY_MODULE", "POLICY_MODULE", "BenchmarlController", "discrete_outputs", "load_policy",
           "policy_groups", "policy_module_file", "recurrent_states"]

POLICY_MODULE = "policy.pt"
"""The final policy module of a run folder."""
BEST_POLICY_MODULE = "best_policy.pt"
"""The best checkpoint's policy module (:mod:`training.benchmarl_callbacks` writes it)."""


class BenchmarlController:
    """A BenchMARL policy module behind the Controller interface (deterministic actions).

    ``n_robots`` is the trained robot count (the group the module acts on); ``block_rows``, the
    robot count of one episode (default ``n_robots``): each episode's rows are grouped on their
    own, so a batch of episodes puts every robot in the same position of a call of the same shape
    as its episode alone.  A policy trained on discrete actions (``table``: the (K, 2) action
    table it chose from, ``limits`` the (2,) speed and turn limits) gives the (N,) indices when
    ``indices_out`` (a discrete env), else the rows as (N, 2) normalised actions.

    ``groups`` (per-type policies, ``swarm-train --group-by type``): group name -> the robot
    indices of its agents within an episode (:func:`swarm_env.torchrl.agent_groups`); each
    episode's N rows are then split by group, each group's rows go to its own policy, and the
    actions come back in slot order.  None: the one group ``"robots"`` of every robot.
    """

    def __init__(self, policy: Any, n_robots: int, obs_size: int, shared: bool, name: str,
                 block_rows: int | None = None, table: np.ndarray | None = None,
                 limits: np.ndarray | None = None, indices_out: bool = False,
                 groups: dict[str, np.ndarray] | None = None) -> None:
        self.policy = policy
        self.groups = None if groups is None else {name: np.asarray(robots, dtype=np.int64) for name, robots in groups.items()}
        if self.groups is not None:
            covered = np.sort(np.concatenate(list(self.groups.values())))
            if not np.array_equal(covered, np.arange(int(n_robots))):
                raise ValueError(f"{name}: groups must hold each of the {int(n_robots)} robots once, got "
                                 f"{ {k: v.tolist() for k, v in self.groups.items()} }")
        self.table = table
        self.limits = limits
        self.indices_out = bool(indices_out)
        self.n_robots = int(n_robots)
        self.block_rows = self.n_robots if block_rows is None else int(block_rows)
        self.obs_size = int(obs_size)
        self.shared = bool(shared)
        self.name = name
        self.recurrent = recurrent_states(policy)
        """The recurrent layers' state keys and (layers, units) shapes (empty: a feed-forward policy)."""
        self.state_width = sum(layers * units for _, (layers, units) in self.recurrent)
        self.hidden: np.ndarray | None = None
        """(rows, state_width) float32: each row's recurrent state (zero at an episode start)."""
        if self.recurrent and self.groups is not None:
            raise ValueError(f"{name}: a recurrent policy with agent groups is not supported (--group-by type trains "
                             "feed-forward policies)")

    @property
    def rows_independent(self) -> bool:
        """Shared parameters act row by row, and :meth:`act` runs one group of ``n_robots`` rows
        per call (fixed shapes), so the grouping of rows changes no action on any CPU."""
        return self.shared

    def reset(self, n_robots: int, seed: int | None = None) -> None:
        self.hidden = np.zeros((n_robots, self.state_width), dtype=np.float32) if self.recurrent else None
        if self.groups is not None and n_robots % self.n_robots:
            raise PolicyLayoutError(
                f"{self.name}: the policy has one network per robot type ({', '.join(self.groups)}) over the "
                f"{self.n_robots} slots it was trained on; it cannot act for {n_robots} robots"
            )
        if not self.shared and n_robots % self.n_robots:
            raise PolicyLayoutError(
                f"{self.name}: the policy has one network per robot of {self.n_robots} robots (share_policy_params: "
                f"false); it cannot act for {n_robots} robots"
            )

    def act(self, obs: np.ndarray) -> np.ndarray:
        import torch
        from tensordict import TensorDict
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        from swarm_env.torchrl import GROUP

        from .policies import act_in_blocks

        n, width = self.n_robots, self.state_width
        groups = self.groups

        def grouped_actions(rows: np.ndarray) -> np.ndarray:
            """One episode's N rows, each group's to its own policy, the actions back in slot order."""
            td = TensorDict({name: TensorDict({"observation": torch.from_numpy(np.ascontiguousarray(rows[robots])
                                                                                .reshape(1, len(robots), -1))},
                                              batch_size=(1, len(robots)))
                             for name, robots in groups.items()}, batch_size=(1,))
            out = self.policy(td)
            parts = {name: out.get((name, "action")).reshape(len(robots), -1).numpy() for name, robots in groups.items()}
            first = next(iter(parts.values()))
            action = np.empty((n, first.shape[1]), dtype=first.dtype)
            for name, robots in groups.items():  # a few groups: one scatter each
                action[robots] = parts[name]
            return action

        def actions(rows: np.ndarray) -> np.ndarray:
            if groups is not None:
                return grouped_actions(rows)
            observation = rows[:, :rows.shape[1] - width]
            group = {"observation": torch.from_numpy(np.ascontiguousarray(observation).reshape(1, n, -1))}
            start = observation.shape[1]
            for key, (layers, units) in self.recurrent:  # the state rides along the rows (act_in_blocks)
                group[key[-1]] = torch.from_numpy(np.ascontiguousarray(rows[:, start:start + layers * units])
                                                  .reshape(1, n, layers, units))
                start += layers * units
            td = TensorDict({GROUP: TensorDict(group, batch_size=(1, n))}, batch_size=(1,))
            if self.recurrent:  # the controller zeroes the state at reset: no step is an init step
                td.set("is_init", torch.zeros((1, 1), dtype=torch.bool))
            out = self.policy(td)
            action = out.get((GROUP, "action")).reshape(n, -1).numpy()
            if not self.recurrent:
                return action
            states = [out.get(("next", *key)).reshape(n, -1).numpy() for key, _ in self.recurrent]
            return np.concatenate([action.astype(np.float32), *states], axis=1)

        def episode_actions(rows: np.ndarray) -> np.ndarray:
            return act_in_blocks(actions, rows, n)

        # One group of the trained robot count per call, each episode's rows grouped on their own
        # (padded with zero rows): torch's kernels round by shape, so a call on several groups at
        # once would not give each group's actions bit for bit as alone on every CPU.
        obs = np.ascontiguousarray(obs, dtype=np.float32)
        if self.recurrent:
            if self.hidden is None or len(self.hidden) != len(obs):
                self.reset(len(obs))
            obs = np.concatenate([obs, self.hidden], axis=1)
        with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
            action = act_in_blocks(episode_actions, obs, self.block_rows)
        if self.recurrent:
            self.hidden = np.ascontiguousarray(action[:, action.shape[1] - width:], dtype=np.float32)
            action = action[:, :action.shape[1] - width]
        if self.table is not None:  # Categorical indices, (rows, 1)
            indices = action.reshape(-1).astype(np.int64)
            return indices if self.indices_out else self.table[indices] / self.limits
        return np.clip(action.astype(np.float32), -1.0, 1.0)


def recurrent_states(policy: Any) -> list[tuple[tuple[str, str], tuple[int, int]]]:
    """The state keys (group, name) and (layers, units) of ``policy``'s BenchMARL GRU and LSTM
    layers (``--policy-memory gru|lstm``; an LSTM has a hidden and a cell state), in module order."""
    modules = list(policy.modules()) if hasattr(policy, "modules") else []
    names = {type(m).__name__ for m in modules}
    if not names & {"Gru", "Lstm"}:
        return []
    from benchmarl.models.gru import Gru
    from benchmarl.models.lstm import Lstm

    states = []
    for module in modules:
        if isinstance(module, Gru):
            states.append((tuple(module.hidden_state_name), (int(module.n_layers), int(module.hidden_size))))
        elif isinstance(module, Lstm):
            for key in (module.hidden_state_name_h, module.hidden_state_name_c):
                states.append((tuple(key), (int(module.n_layers), int(module.hidden_size))))
    return states


def policy_module_file(path: str | Path) -> Path:
    """The policy module ``path`` names: a run folder means its selected checkpoint,
    ``best_policy.pt`` (the best evaluation), or ``policy.pt`` (the final policy) if the run
    has no best one; a file must be one of the two.  FileNotFoundError if absent."""
    path = Path(path)
    if path.is_dir():
        best = path / BEST_POLICY_MODULE
        return best if best.is_file() else path / POLICY_MODULE
    if path.name not in (POLICY_MODULE, BEST_POLICY_MODULE) and path.is_file():
        raise FileNotFoundError(f"{str(path)!r} is not a BenchMARL policy module: give a run folder, or its "
                                f"{BEST_POLICY_MODULE} or {POLICY_MODULE}")
    return path


def load_policy(path: str | Path, env: SwarmEnv) -> BenchmarlController:
    """The BenchMARL policy of run folder ``path`` as a controller for ``env``: its
    ``best_policy.pt`` (the checkpoint selected on the selection seeds) if it has one, else its
    ``policy.pt`` (the final policy); ``path`` may also name either file.  Declared as the
    ``benchmarl`` entry point of ``swarm_env.policy_loaders``."""
    require_extra("the BenchMARL policy loader", "benchmarl", "torch")
    import torch

    module_path = policy_module_file(path)
    if not module_path.is_file():
        raise FileNotFoundError(f"no BenchMARL policy at {str(module_path)!r} (a swarm-train --backend benchmarl run folder)")
    records = RunFolder.read(module_path.parent)
    records.require_backend("benchmarl", default="benchmarl")
    record = records.policy or {}
    records.check_model(module_path)  # saved by the run its status.yml records, unchanged since
    check_layout(records.expected_layout(), env.obs_layout, module_path)
    torch.set_num_threads(1)
    require_extra("the BenchMARL policy loader", "benchmarl", "benchmarl")  # the pickled module's classes
    groups = policy_groups(record, records.config(), env.config, module_path)
    policy = torch.load(module_path, weights_only=False, map_location="cpu")
    policy.eval()
    return BenchmarlController(policy, int(record.get("trained_n_robots", env.num_agents_total)), env.obs_layout.size,
                               bool(record.get("share_policy_params", True)), name=f"benchmarl:{module_path}",
                               block_rows=env.config.n_robots, groups=groups,
                               **discrete_outputs(records.config(), env.config, module_path))


def policy_groups(record: dict[str, Any], trained: SwarmConfig | None, config: SwarmConfig,
                  where: Any = "policy") -> dict[str, np.ndarray] | None:
    """The agent groups of a policy whose ``policy.yml`` is ``record`` (trained on ``trained``),
    acting in an env of ``config``: None for one group of every robot (``group_by`` absent or
    ``all``); else the trained groups, which ``config`` must have too (the same types in the same
    slots: each slot's robot goes to its type's network).  PolicyLayoutError otherwise."""
    group_by = record.get("group_by", "all")
    if group_by == "all":
        return None
    from swarm_env.torchrl import agent_groups

    if trained is None:
        raise PolicyLayoutError(f"{where}: policy.yml has group_by = {group_by!r} but the run has no config.yml")
    groups = agent_groups(trained, group_by)
    here = agent_groups(config, group_by)
    if {k: v.tolist() for k, v in groups.items()} != {k: v.tolist() for k, v in here.items()}:
        raise PolicyLayoutError(
            f"{where}: trained with one policy per robot type, groups "
            f"{ {k: v.tolist() for k, v in groups.items()} } (robot indices); this env's are "
            f"{ {k: v.tolist() for k, v in here.items()} }: evaluate in a config with the same types in the same slots"
        )
    return groups


def discrete_outputs(trained: SwarmConfig | None, config: SwarmConfig, where: Any = "policy") -> dict[str, Any]:
    """:class:`BenchmarlController`'s ``table``, ``limits`` and ``indices_out`` for a policy
    trained on ``trained`` acting in an env of ``config``: nothing for continuous training;
    else the trained action table, and indices when ``config`` is discrete too (then its table
    must be the trained one: an index means a row).  PolicyLayoutError otherwise."""
    if trained is None or trained.control.action_type is not ActionType.DISCRETE:
        return {}
    table = swarm_env.action_table(trained)
    indices_out = config.control.action_type is ActionType.DISCRETE
    alphabet = (trained.control.message_dim, trained.control.message_levels) if trained.control.message_dim else None
    if alphabet is not None and (not indices_out or (config.control.message_dim, config.control.message_levels) != alphabet):
        raise PolicyLayoutError(f"{where}: trained on discrete actions with a message alphabet (message_dim, "
                                f"message_levels) = {alphabet}; evaluate it in an env of the same action_type and alphabet")
    if indices_out and not np.array_equal(swarm_env.action_table(config), table):
        raise PolicyLayoutError(f"{where}: trained on an action table of {len(table)} rows that differs from this "
                                "env's action_table; evaluate with the trained table (or a continuous env)")
    limits = np.array([config.robot.max_speed_mps, config.robot.max_turn_rate_radps])
    return {"table": table, "limits": limits, "indices_out": indices_out}
