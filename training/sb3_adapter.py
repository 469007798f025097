"""Stable-Baselines3 ``VecEnv`` over copies of the swarm ParallelEnv, one slot per robot.

This docstring is the adapter's contract.

Layout
------
``SwarmVecEnv(config, n_copies=M)`` runs M independent copies of the swarm in one
:class:`swarm_env.SwarmVectorEnv` per process, built by a fresh construction from the
(plain-data) ``SwarmConfig`` (never a pickled or deep-copied env).  Copy ``k`` is exactly
:class:`swarm_env.SwarmEnv` reset with its seed (bit for bit; tested in the env's tests), at a
fraction of the cost of M separate envs.  Every robot of every copy is one SB3 "environment"
slot, so ``num_envs = M * N`` and one shared policy acts for all robots (parameter sharing).
With one config, slot ``k * N + i`` is robot ``i`` of copy ``k``; observations are
``(M * N, obs_size)`` float32, actions ``(M * N, 2)`` (with ``action_type="discrete"`` each slot's
action space is ``Discrete(K)`` and the actions are ``(M * N,)`` integer indices into the action table).  ``get_attr`` reads the vector env's attribute for each copy
(the commands and arrays with a leading copy axis are split by copy).

Mixed configs
-------------
``SwarmVecEnv([config_a, config_b, ...], n_copies=M)`` trains one policy on several scenarios or
robot counts at once: the copies are dealt out over the configs in order, as evenly as
``np.array_split`` deals them (``copy_config[k]`` is copy ``k``'s config, ``copy_n_robots[k]``
its robot count), and the slots of copy ``k`` follow those of copies ``0 .. k-1``, so
``num_envs = sum(copy_n_robots)``.  Each config's copies step in their own vector env, exactly
as in a one-config adapter with the same copy seeds (tested).  The configs must give the same
observation layout (the same ``n_neighbours``); the observation space is the first config's.

Seeding
-------
``seed(s)`` (called by ``PPO(..., seed=s)``) or the constructor's ``seed`` gives copy ``k`` the
first-reset seed ``copy_seeds(s, M)[k]``: the first 64-bit word of the ``k``-th child of
``np.random.SeedSequence(s).spawn(M)``.  Children of one ``SeedSequence`` are independent
streams, so copies never share noise, and neighbouring run seeds (``s`` and ``s + 1``) do not
share copy seeds either (unlike ``seed + k``).  Later episodes of a copy call ``reset()``
without a seed, which continues that copy's own sequence (see ``swarm_env.env``).  The seeds do
not depend on how copies are split over worker processes, and pymunk is bitwise reproducible
across processes, so ``workers=0`` and ``workers=2`` give identical data.  ``seed=None`` with no
``seed()`` call seeds from OS entropy (not reproducible).

Episode end
-----------
Copies end together for all their robots (the env truncates after ``max_cycles``, or
terminates on success).  At the end of a copy's episode all its N slots get ``done = True``,
``infos[slot]["terminal_observation"]`` (the last observation of the finished episode),
``infos[slot]["TimeLimit.truncated"] = truncated and not terminated`` (so PPO bootstraps the
value at the time limit); the copy is reset at once and the returned observation is the first
of the next episode.  The first slot of the copy also gets ``infos[slot]["team"]``: the
episode's team metrics from the engine's episode ledger (:class:`swarm_env.metrics.EpisodeLedger`;
:func:`swarm_env.metrics.episode_team`, the dict every backend logs under ``team/``; :data:`TEAM_METRICS`: ``deviation_m`` = mean over the last second of the fixed-assignment
deviation, ``near_miss_events``, ``collisions``, ``distance_travelled_m``, ``min_separation_m``,
and ``length`` in steps).  Wrap the adapter in SB3's ``VecMonitor`` for the per-slot ``episode``
returns and lengths (``rollout/ep_rew_mean``), as ``swarm-train`` does.  Other steps have empty
info dicts unless ``full_infos=True`` (then each slot carries its robot's env info).

Reference controller and residual mode
--------------------------------------
``reference="potential-field"`` runs that controller from :data:`baselines.REGISTRY` on every
copy, its per-robot state reset with the copy at every episode start.  A controller whose rows
are independent (``rows_independent``, true for the potential-field and leader-follower
controllers) is one instance over the robots of all the copies of a group, called once per step
on all their rows: the same actions, bit for bit, as one instance per copy, at about a quarter
of the cost for 4 copies.  Others (behavior-based, whose noise stream is shared by its batch)
get one instance per copy.  With ``residual_scale=c`` the env receives
``clip(controller(obs) + c * clip(policy_action, -1, 1), -1, 1)``, where ``obs`` is the
observation the policy saw (:func:`training.residual.residual_actions`).  With
``residual_gate=ParkedGate()`` the robots that the controller has parked at their slots get its
action alone: a parked robot stays put instead of being kept moving by small corrections (needs
a controller with ``parked_now``, as every scripted baseline has).  ``ParkedGate(clearance_m=d)``
lets a parked robot with a sensed neighbour nearer than ``d`` keep its correction.
:meth:`SwarmVecEnv.expert_step` steps every copy with the controller's own actions and returns
them (behaviour-cloning data).

Physics
-------
``physics="exact"`` (default) steps each copy in its own pymunk space: the documented runs, bit
for bit.  ``physics="shared"`` asks :class:`swarm_env.SwarmVectorEnv` for its shared path, in
which a process's copies share pymunk spaces (faster at many copies; deterministic for a fixed
seed, copy count and number of workers; not bit-identical to ``exact``).  ``sensing="fast"``
likewise asks for its fast sensing path (one noise stream per vector env, so per worker: the
numbers depend on the worker count too; float32 angles); ``sensing="exact"`` (default) is each
copy's own noise, bit for bit.

Workers
-------
``workers=K > 0`` runs the copies in K subprocesses (copies dealt out contiguously, one group per
process), each of which builds its own envs from the config dict; ``workers=0`` steps them in
this process.  With 2 cores one process usually wins: the envs are cheap next to PPO's update.

Timing
------
``call_time_s`` accumulates the wall time spent in ``reset`` and ``step_async`` + ``step_wait``
(including waiting for workers), ``env_steps`` the number of copy steps.  :meth:`timing` splits
the call time into the reference controller's share (``reference_time_s``: its calls in residual
mode, which belong to the policy, not to the simulation; with workers, the slowest worker's) and
the rest, ``env_time_s``: the env copies and the adapter's bookkeeping.
"""

from __future__ import annotations

import multiprocessing as mp
import time
from collections.abc import Iterable, Sequence
from typing import Any

import gymnasium
import numpy as np
from stable_baselines3.common.vec_env import VecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnvIndices, VecEnvStepReturn

from swarm_env import SwarmConfig, SwarmEnv, SwarmVectorEnv
from swarm_env.actuation import Commands
from swarm_env.episodes import rows_independent
from swarm_env.files import interrupts_deferred
from swarm_env.metrics import TEAM_METRICS
from swarm_env.vector import copy_seeds

from .hyperparameters import check_physics_available, check_sensing_available
from .residual import ParkedGate, check_gate_reference, residual_actions
from .workers import RemoteGroup

__all__ = ["TEAM_METRICS", "SwarmVecEnv", "iter_team_infos", "vector_engine"]

# TEAM_METRICS (re-exported): the registry metrics of ``infos[slot]["team"]``, the ``team/``
# TensorBoard scalars of every swarm-train backend; the dict is swarm_env.metrics.episode_team's
# (SwarmVectorEnv.episode_teams), which adds ``length`` and, with several robot types, the metrics by type.


def vector_engine(config: SwarmConfig, n_copies: int, physics: str = "exact", sensing: str = "exact") -> SwarmVectorEnv:
    """The copies' engine: ``physics="exact"`` and ``sensing="exact"`` is the plain
    ``SwarmVectorEnv(config, n_copies)`` (the documented runs, bit for bit); another physics
    (:data:`training.hyperparameters.PHYSICS_CHOICES`) or sensing path
    (:data:`training.hyperparameters.SENSING_CHOICES`) is passed on as ``physics=`` / ``sensing=``;
    ValueError if this engine lacks it."""
    check_physics_available(physics)
    check_sensing_available(sensing)
    extra = {**({} if physics == "exact" else {"physics": physics}), **({} if sensing == "exact" else {"sensing": sensing})}
    return SwarmVectorEnv(config, n_copies, **extra)


def _controller_seed(copy_seed: int | None, episode: int) -> int | None:
    """Seed for the reference controller in episode ``episode`` of a copy (None if unseeded)."""
    if copy_seed is None:
        return None
    return int(np.random.SeedSequence(copy_seed, spawn_key=(episode,)).generate_state(1)[0])


class _CopyGroup:
    """Copies stepped as one :class:`~swarm_env.SwarmVectorEnv`, in this process or in a worker,
    with their episode bookkeeping and optional reference controller."""

    def __init__(
        self,
        config: dict[str, Any],
        n_copies: int,
        reference: str | None,
        residual_scale: float | None,
        gate: ParkedGate | None,
        full_infos: bool,
        physics: str = "exact",
        sensing: str = "exact",
    ) -> None:
        cfg = SwarmConfig.from_dict(config)
        self.venv = vector_engine(cfg, n_copies, physics, sensing)
        self.n_copies, self.n = n_copies, cfg.n_robots
        self.residual_scale = residual_scale
        self.gate = gate
        self.full_infos = full_infos
        self.seeds: list[int | None] = [None] * n_copies
        self.episodes = [0] * n_copies
        """Episodes started per copy since its last seed (the reference controller's seed index)."""
        self.shared_controller: Any = None
        self.controllers: list[Any] = []
        self.reference_time_s = 0.0
        """Wall time spent in the reference controller's calls, s."""
        if reference is not None:
            self._attach_reference(reference, cfg)

    def _attach_reference(self, reference: str, config: SwarmConfig) -> None:
        from baselines import make_controller

        layout = self.venv.obs_layout
        first = make_controller(reference, layout, config)
        if self.gate is not None:
            check_gate_reference(first, reference)
        if rows_independent(first):
            first.reset(self.n_copies * self.n)
            self.shared_controller = first
        else:
            self.controllers = [first] + [make_controller(reference, layout, config) for _ in range(self.n_copies - 1)]

    def reset(self, seeds: Sequence[int | None]) -> np.ndarray:
        return self._start(list(range(self.n_copies)), list(seeds)).reshape(-1, self.obs.shape[-1])

    def _start(self, copies: list[int], seeds: list[int | None]) -> np.ndarray:
        """Start new episodes of ``copies`` (a seed of None continues the copy's sequence)."""
        self.obs = self.venv.reset(seed=seeds, copies=copies).observations.astype(np.float32)
        for copy, seed in zip(copies, seeds):
            if seed is not None:
                self.seeds[copy], self.episodes[copy] = seed, 0
            if self.shared_controller is not None:
                self.shared_controller.reset_rows(slice(copy * self.n, (copy + 1) * self.n))
            elif self.controllers:
                self.controllers[copy].reset(self.n, seed=_controller_seed(self.seeds[copy], self.episodes[copy]))
            self.episodes[copy] += 1
        return self.obs

    def reference_actions(self) -> np.ndarray:
        """(copies, N, 2) float64 actions of the reference controller on the current observations."""
        start = time.perf_counter()
        if self.shared_controller is not None:
            actions = self.shared_controller.act(self.obs.reshape(-1, self.obs.shape[-1]))
        else:
            actions = np.stack([controller.act(obs) for controller, obs in zip(self.controllers, self.obs)])
        self.reference_time_s += time.perf_counter() - start
        return np.asarray(actions, dtype=np.float64).reshape(self.n_copies, self.n, 2)

    def reference_time(self) -> float:
        """:attr:`reference_time_s` (a method, so that worker processes can be asked for it)."""
        return self.reference_time_s

    def _gated_rows(self) -> np.ndarray:
        """(copies * N,) bool: the robots the gate leaves uncorrected, from what the reference's
        latest call parked and the observations it acted on."""
        if self.shared_controller is not None:
            parked = self.shared_controller.parked_now
        else:
            parked = np.concatenate([controller.parked_now for controller in self.controllers])
        return self.gate.rows(parked, self.obs.reshape(-1, self.obs.shape[-1]), self.venv.obs_layout)

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        if self.venv.discrete:  # indices, checked by the engine
            return self._advance(np.asarray(actions).reshape(self.n_copies, self.n))
        actions = np.asarray(actions, dtype=np.float64).reshape(self.n_copies, self.n, -1)  # 2 + message_dim values
        if self.residual_scale is not None:
            reference = self.reference_actions().reshape(-1, 2)
            parked = None if self.gate is None else self._gated_rows()
            actions = residual_actions(reference, actions.reshape(-1, 2), self.residual_scale, parked)
        return self._advance(actions.reshape(self.n_copies, self.n, -1))

    def expert_step(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]], np.ndarray]:
        """Step every copy with the reference controller's actions; also return those actions."""
        expert = np.clip(self.reference_actions(), -1.0, 1.0)
        return (*self._advance(expert), expert.reshape(-1, 2).astype(np.float32))

    def _advance(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]]]:
        obs, rewards, terminated, truncated, info = self.venv.step(
            actions if self.venv.discrete else np.clip(actions, -1.0, 1.0))
        obs = obs.astype(np.float32)
        infos = self._robot_infos(info) if self.full_infos else [{} for _ in range(self.n_copies * self.n)]
        done = terminated | truncated
        ended = np.flatnonzero(done).tolist()
        for copy, team in zip(ended, self.venv.episode_teams(ended)):
            slots = infos[copy * self.n : (copy + 1) * self.n]
            for i, slot in enumerate(slots):
                slot["terminal_observation"] = obs[copy, i]
                slot["TimeLimit.truncated"] = bool(truncated[copy] and not terminated[copy])
            slots[0]["team"] = team  # the one definition of every backend's team/ scalars
        if ended:
            obs = self._start(ended, [None] * len(ended))
        else:
            self.obs = obs
        return (
            obs.reshape(-1, obs.shape[-1]),
            rewards.reshape(-1).astype(np.float32),
            np.repeat(done, self.n),
            infos,
        )

    def _robot_infos(self, info: dict[str, np.ndarray]) -> list[dict[str, Any]]:
        """Each slot's env info, as ``SwarmEnv`` would give it to that robot."""
        team = {name: value.tolist() for name, value in info.items() if name.startswith("team_")}
        columns = {name: value.reshape(-1).tolist() for name, value in info.items() if not name.startswith("team_")}
        names = list(columns)
        return [
            {**dict(zip(names, row)), **{name: values[slot // self.n] for name, values in team.items()}}
            for slot, row in enumerate(zip(*columns.values()))
        ]

    def get_attr(self, name: str) -> list[Any]:
        return _split_by_copy(getattr(self.venv, name), self.n_copies, self.n)

    def set_attr(self, name: str, value: Any) -> None:
        setattr(self.venv, name, value)

    def env_method(self, name: str, args: tuple, kwargs: dict) -> list[Any]:
        return _split_by_copy(getattr(self.venv, name)(*args, **kwargs), self.n_copies, self.n)

    def close(self) -> None:
        pass


class _GroupChain:
    """The copy groups of one process, one per config of a mixed run, stepped one after the
    other and answering as one group (slots and copies in order)."""

    def __init__(
        self,
        parts: Sequence[tuple[dict[str, Any], int]],
        reference: str | None,
        residual_scale: float | None,
        gate: ParkedGate | None,
        full_infos: bool,
        physics: str = "exact",
        sensing: str = "exact",
    ) -> None:
        self.groups = [
            _CopyGroup(config, size, reference, residual_scale, gate, full_infos, physics, sensing)
            for config, size in parts
        ]
        self.sizes = [group.n_copies for group in self.groups]
        self.rows = np.cumsum([0] + [group.n_copies * group.n for group in self.groups])

    def _each(self, method: str, per_group: Sequence[Any] | None = None) -> list[Any]:
        if per_group is None:
            return [getattr(group, method)() for group in self.groups]
        return [getattr(group, method)(data) for group, data in zip(self.groups, per_group)]

    def reset(self, seeds: Sequence[int | None]) -> np.ndarray:
        bounds = np.cumsum([0, *self.sizes])
        parts = self._each("reset", [list(seeds)[a:b] for a, b in zip(bounds[:-1], bounds[1:])])
        return parts[0] if len(parts) == 1 else np.concatenate(parts)

    def step(self, actions: np.ndarray) -> tuple:
        actions = np.asarray(actions)
        results = self._each("step", [actions[a:b] for a, b in zip(self.rows[:-1], self.rows[1:])])
        # SwarmVecEnv merges once more (into new arrays), so one group's results pass as they are.
        return results[0] if len(results) == 1 else _merge(results)

    def expert_step(self) -> tuple:
        results = self._each("expert_step")
        if len(results) == 1:
            return results[0]
        return (*_merge([r[:4] for r in results]), np.concatenate([r[4] for r in results]))

    def reference_time(self) -> float:
        return sum(self._each("reference_time"))

    def get_attr(self, name: str) -> list[Any]:
        return [value for group in self.groups for value in group.get_attr(name)]

    def set_attr(self, name: str, value: Any) -> None:
        for group in self.groups:
            group.set_attr(name, value)

    def env_method(self, name: str, args: tuple, kwargs: dict) -> list[Any]:
        return [value for group in self.groups for value in group.env_method(name, args, kwargs)]

    def close(self) -> None:
        for group in self.groups:
            group.close()


def _merge(results: Sequence[tuple]) -> VecEnvStepReturn:
    """One (obs, rewards, dones, infos) from the groups' results, slots in order (new arrays, so
    a caller that changes them in place cannot touch the observations the reference acts on)."""
    obs = np.concatenate([r[0] for r in results])
    rewards = np.concatenate([r[1] for r in results])
    dones = np.concatenate([r[2] for r in results])
    infos = [info for r in results for info in r[3]]
    return obs, rewards, dones, infos


def _split_by_copy(value: Any, n_copies: int, n_robots: int) -> list[Any]:
    """A vector-env attribute as one value per copy: commands and (M, ...) arrays are split."""
    if isinstance(value, Commands):
        return [value.rows(slice(k * n_robots, (k + 1) * n_robots)) for k in range(n_copies)]
    if isinstance(value, np.ndarray) and value.ndim >= 1 and value.shape[0] == n_copies:
        return list(value)
    return [value] * n_copies


class SwarmVecEnv(VecEnv):
    """SB3 vector env: M copies of the swarm env, one slot per robot (see module docstring)."""

    def __init__(
        self,
        config: SwarmConfig | Sequence[SwarmConfig],
        n_copies: int = 4,
        seed: int | None = None,
        *,
        reference: str | None = None,
        residual_scale: float | None = None,
        residual_gate: ParkedGate | None = None,
        workers: int = 0,
        full_infos: bool = False,
        start_method: str = "forkserver",
        physics: str = "exact",
        sensing: str = "exact",
    ) -> None:
        configs = [config] if isinstance(config, SwarmConfig) else list(config)
        if not configs or not all(isinstance(c, SwarmConfig) for c in configs):
            raise ValueError(f"config must be a SwarmConfig or a non-empty sequence of them, got {config!r:.200}")
        if isinstance(n_copies, bool) or not isinstance(n_copies, int) or n_copies < len(configs):
            raise ValueError(
                f"n_copies = {n_copies!r} is invalid: must be an integer >= 1 and >= the number of configs ({len(configs)})"
            )
        if isinstance(workers, bool) or not isinstance(workers, int) or not 0 <= workers <= n_copies:
            raise ValueError(f"workers = {workers!r} is invalid: must be an integer in [0, n_copies = {n_copies}]")
        if residual_scale is not None:
            if reference is None:
                raise ValueError("residual_scale needs a reference controller (reference='potential-field')")
            if not residual_scale > 0:
                raise ValueError(f"residual_scale = {residual_scale!r} is invalid: must be > 0")
        check_physics_available(physics)
        check_sensing_available(sensing)
        if residual_gate is not None:
            if not isinstance(residual_gate, ParkedGate):
                raise ValueError(f"residual_gate = {residual_gate!r:.100} is invalid: must be a ParkedGate or None")
            if residual_scale is None:
                raise ValueError("residual_gate needs residual mode (reference and residual_scale)")
        self.configs = tuple(configs)
        """The env configs; copies are dealt out over them in order, as evenly as possible."""
        self.config = configs[0]
        self.n_copies = n_copies
        self.reference = reference
        self.residual_scale = residual_scale
        self.residual_gate = residual_gate
        self.physics = physics
        """The copies' engine: ``exact`` (one pymunk space per copy) or ``shared`` (one for all)."""
        self.sensing = sensing
        """The copies' sensing path: ``exact`` (each copy's own noise) or ``fast`` (one stream per group)."""
        probes = [SwarmEnv(c) for c in configs]
        self.obs_layout = probes[0].obs_layout
        agent = probes[0].possible_agents[0]
        observation_space = probes[0].observation_space(agent)
        action_space = probes[0].action_space(agent)
        for probe, cfg in zip(probes, configs):
            if probe.action_space(agent) != action_space:
                raise ValueError(f"config of scenario {cfg.scenario!r} gives the action space {probe.action_space(agent)}, "
                                 f"but {configs[0].scenario!r} gives {action_space}: one policy needs one action space")
        if isinstance(action_space, gymnasium.spaces.Discrete) and reference is not None:
            raise ValueError(f"reference = {reference!r} (residual and expert modes) needs continuous actions; "
                             "this config has action_type='discrete'")
        if action_space.shape != (2,) and reference is not None:
            raise ValueError(f"reference = {reference!r} (residual and expert modes) acts on the 2 motion values; "
                             f"this config's actions have {action_space.shape[0]} (message_dim > 0)")
        robots = [probe.num_agents_total for probe in probes]
        for probe, cfg in zip(probes[1:], configs[1:]):
            if (probe.obs_layout.size, probe.obs_layout.names) != (self.obs_layout.size, self.obs_layout.names):
                raise ValueError(
                    f"config of scenario {cfg.scenario!r} gives observations {probe.obs_layout.names} of size "
                    f"{probe.obs_layout.size}, but {configs[0].scenario!r} gives {self.obs_layout.names} of size "
                    f"{self.obs_layout.size}: one policy needs one layout (same n_neighbours)"
                )
        for probe in probes:
            probe.close()

        copy_config = np.repeat(np.arange(len(configs)), [len(p) for p in np.array_split(np.arange(n_copies), len(configs))])
        self.copy_config = tuple(int(c) for c in copy_config)
        """Index into :attr:`configs` of each copy."""
        self.copy_n_robots = tuple(int(robots[c]) for c in copy_config)
        """Robots of each copy (slots ``sum(copy_n_robots[:k]) ...`` belong to copy ``k``)."""
        self._slot_copy = np.repeat(np.arange(n_copies), self.copy_n_robots)
        data = [c.to_dict() for c in configs]
        worker_copies = np.array_split(np.arange(n_copies), max(workers, 1))
        # Each process steps its contiguous copies, cut where the config changes.
        parts = [
            [(data[c], int(np.sum(copy_config[copies] == c))) for c in dict.fromkeys(copy_config[copies].tolist())]
            for copies in worker_copies
        ]
        self._group_copies = [len(copies) for copies in worker_copies]
        self._group_rows = [int(sum(self.copy_n_robots[k] for k in copies)) for copies in worker_copies]
        self._groups: list[Any]
        if workers == 0:
            self._groups = [_GroupChain(parts[0], reference, residual_scale, residual_gate, full_infos, physics, sensing)]
            self._remote = False
        else:
            context = mp.get_context(start_method)
            with interrupts_deferred():  # a Ctrl-C while a worker starts waits until it has started
                self._groups = [
                    RemoteGroup(_GroupChain, (part, reference, residual_scale, residual_gate, full_infos, physics, sensing),
                                context)
                    for part in parts
                ]
            for group in self._groups:
                group.wait_ready()
            self._remote = True
        self._pending_actions: np.ndarray | None = None
        self.call_time_s = 0.0
        """Wall time inside ``reset``/``step_async``/``step_wait``, s (see :meth:`timing`)."""
        self.env_steps = 0
        self.closed = False
        self._copy_seeds: list[int | None] = copy_seeds(seed, n_copies)
        self._pending_seeds: list[int | None] | None = self._copy_seeds if seed is not None else None
        super().__init__(int(self._slot_copy.size), observation_space, action_space)

    # -- seeding -----------------------------------------------------------------------------

    def seed(self, seed: int | None = None) -> list[int | None]:
        """Seed the copies at the next ``reset``; returns each slot's copy seed."""
        seeds = copy_seeds(seed, self.n_copies)
        self._copy_seeds = seeds
        self._pending_seeds = seeds if seed is not None else None
        return [seeds[copy] for copy in self._slot_copy.tolist()]

    @property
    def copy_seed_list(self) -> list[int | None]:
        """The first-reset seed of each copy (after the latest ``seed``)."""
        return list(self._copy_seeds)

    # -- VecEnv API ----------------------------------------------------------------------------

    def reset(self) -> np.ndarray:
        start = time.perf_counter()
        seeds = self._pending_seeds or [None] * self.n_copies
        self._pending_seeds = None
        parts = []
        offset = 0
        if self._remote:
            for group, size in zip(self._groups, self._group_copies):
                group.send("reset", seeds[offset : offset + size])
                offset += size
            parts = [group.receive() for group in self._groups]
        else:
            parts = [self._groups[0].reset(seeds)]
        self.reset_infos = [{} for _ in range(self.num_envs)]
        self._reset_seeds()
        self._reset_options()
        self.call_time_s += time.perf_counter() - start
        return np.concatenate(parts)

    def step_async(self, actions: np.ndarray) -> None:
        start = time.perf_counter()
        actions = np.asarray(actions)
        shape = (self.num_envs,) if isinstance(self.action_space, gymnasium.spaces.Discrete) else (self.num_envs, *self.action_space.shape)
        if actions.shape != shape:
            raise ValueError(f"actions must have shape {shape}, got {actions.shape}")
        if self._remote:
            offset = 0
            for group, rows in zip(self._groups, self._group_rows):
                group.send("step", actions[offset : offset + rows])
                offset += rows
        else:
            self._pending_actions = actions
        self.call_time_s += time.perf_counter() - start

    def step_wait(self) -> VecEnvStepReturn:
        start = time.perf_counter()
        if self._remote:
            results = [group.receive() for group in self._groups]
        else:
            assert self._pending_actions is not None, "step_async must be called before step_wait"
            results = [self._groups[0].step(self._pending_actions)]
            self._pending_actions = None
        out = _merge(results)
        self.env_steps += self.n_copies
        self.call_time_s += time.perf_counter() - start
        return out

    def expert_step(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[dict[str, Any]], np.ndarray]:
        """Step every copy with the reference controller's actions: (obs, rew, dones, infos, actions)."""
        if self.reference is None:
            raise ValueError("expert_step needs a reference controller (reference='potential-field')")
        start = time.perf_counter()
        if self._remote:
            for group in self._groups:
                group.send("expert_step")
            results = [group.receive() for group in self._groups]
        else:
            results = [self._groups[0].expert_step()]
        obs, rewards, dones, infos = _merge([r[:4] for r in results])
        actions = np.concatenate([r[4] for r in results])
        self.env_steps += self.n_copies
        self.call_time_s += time.perf_counter() - start
        return obs, rewards, dones, infos, actions

    def close(self) -> None:
        if self.closed:
            return
        for group in self._groups:
            group.close()
        self.closed = True

    def timing(self) -> dict[str, float]:
        """Wall times so far, s: ``call_time_s`` inside the VecEnv calls, of which
        ``reference_time_s`` in the reference controller and ``env_time_s`` in the rest (the
        env copies and the bookkeeping); and ``env_steps``, the copy steps so far."""
        if self._remote:
            reference = max((group.call("reference_time") for group in self._groups), default=0.0)
        else:
            reference = self._groups[0].reference_time()
        return {
            "call_time_s": self.call_time_s,
            "reference_time_s": reference,
            "env_time_s": self.call_time_s - reference,
            "env_steps": self.env_steps,
        }

    # -- attribute access: indices are slots, mapped to their copies ---------------------------

    def _copies_of(self, indices: VecEnvIndices) -> list[int]:
        return [int(self._slot_copy[i]) for i in self._get_indices(indices)]

    def _per_copy(self, command: str, data: Any = None) -> list[Any]:
        if self._remote:
            out: list[Any] = []
            for group in self._groups:
                out.extend(group.call(command, data) or [])
            return out
        group = self._groups[0]
        if command == "get_attr":
            return group.get_attr(data)
        if command == "env_method":
            return group.env_method(*data)
        group.set_attr(*data)
        return []

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name == "render_mode":
            return [None] * len(list(self._get_indices(indices)))
        values = self._per_copy("get_attr", attr_name)
        return [values[c] for c in self._copies_of(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        if indices is not None and set(self._copies_of(indices)) != set(range(self.n_copies)):
            raise ValueError("set_attr acts on whole copies: pass indices=None")
        self._per_copy("set_attr", (attr_name, value))

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list[Any]:
        values = self._per_copy("env_method", (method_name, method_args, method_kwargs))
        return [values[c] for c in self._copies_of(indices)]

    def env_is_wrapped(self, wrapper_class: type[gymnasium.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        return [False] * len(list(self._get_indices(indices)))

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None] * self.num_envs

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # pragma: no cover - interpreter shutdown
            pass


def iter_team_infos(infos: Iterable[dict[str, Any]]) -> Iterable[dict[str, Any]]:
    """The ``team`` episode summaries contained in one step's infos."""
    for info in infos:
        team = info.get("team")
        if team is not None:
            yield team

