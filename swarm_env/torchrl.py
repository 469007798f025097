"""The swarm as a batched TorchRL environment: M copies of :class:`~swarm_env.SwarmVectorEnv`
behind one ``torchrl.envs.EnvBase``, with no per-agent dicts.

(The module is ``swarm_env.torchrl``, not ``torchrl_env``: a submodule of that name would
replace the function ``swarm_env.torchrl_env`` on the package once imported.)

Build it with ``swarm_env.torchrl_env(n_envs=M, scenario=..., **overrides)`` (needs the optional
extra: ``pip install -c constraints.txt -e ".[torchrl]"``)::

    from torchrl.envs.utils import check_env_specs
    env = swarm_env.torchrl_env(n_envs=16, scenario="four_nodes_10")
    check_env_specs(env)
    rollout = env.rollout(600, break_when_any_done=False)    # batch [16, 600]

This docstring is the contract of the TorchRL face; the numbers are the engine's
(:mod:`swarm_env.vector`): copy m is ``SwarmEnv(config)`` reset with its copy seed, bit for bit.

Specs (batch size ``[M]``, one agent group ``"robots"`` of N robots, after TorchRL's VMAS
wrapper)
--------------------------------------------------------------------------------------------------
| key                                  | shape          | dtype   | meaning                                   |
|--------------------------------------|----------------|---------|-------------------------------------------|
| ``("robots", "observation")``        | (M, N, obs)    | float32 | each robot's observation (``obs_layout``, a task's fields included) |
| ``("robots", "action")``             | (M, N, 2)      | float32 | forward speed, turn rate in [-1, 1]        |
| ... with ``message_dim = D``         | (M, N, 2 + D)  | float32 | then the D message values in [-1, 1] (docs/messages.md); discrete: ``Categorical(K S)`` |
| ... with ``action_type="discrete"``  | (M, N)         | int64   | ``Categorical(K)``: index into ``action_table`` |
| ... and ``categorical_actions=False`` | (M, N, K)     | int64   | ``OneHot(K)``: the index one-hot encoded   |
| ``("robots", "reward")``             | (M, N, 1)      | float32 | each robot's reward                        |
| ``("robots", "info", KEY)``          | (M, N)         | float32 | the per-robot keys of ``swarm_env.infos.info_schema``: ``reward_<term>`` (a task's terms included), ``slot_distance_m``, ``near_miss_events``, ``contacts``, ``packets_sent``, ``packets_received``, ``energy_j``, ``battery_frac`` |
| ``("info", KEY)``                    | (M,)           | float32 | its per-copy keys: the ``team_*`` metrics of each copy |
| ``"state"``                          | (M, state)     | float32 | true positions, heading cos/sin, ghost positions (centralised critics) |
| ``"done"``, ``"terminated"``, ``"truncated"`` | (M, 1) | bool    | the copy's episode ended (success / time limit) |

Discrete actions follow TorchRL's VMAS wrapper: ``categorical_actions=True`` (its default, and
BenchMARL's) gives a ``Categorical`` spec of integer indices, ``False`` a ``OneHot`` spec.

Agent groups (``group_by``)
---------------------------
``group_by="all"`` (the default) is the table above: one group ``"robots"``.  ``group_by="type"``
makes one group per robot type the swarm has (a config with ``robot.types``; group names are
the type names in declaration order, ``"default"`` for the base robot), each holding its robots
in slot order (:func:`agent_groups`): every group key of the table is then per group, e.g.
``("big", "observation")`` of shape (M, n_big, obs) and ``("big", "action")`` (M, n_big, 2),
so BenchMARL trains one policy per type (per-type policies; TorchRL's VMAS group convention).
Every robot keeps the same observation layout (its type flags included), ``state`` and the
done flags stay per copy.

All robots of a copy end together, so the done flags are per copy (TorchRL's VMAS wrapper does
the same; BenchMARL expands them to the group).  Reset infos carry the same keys as step infos
(reward terms and event counts 0).

Resets and seeding
------------------
TorchRL's own partial resets (``"_reset"`` masks, as in ``rollout(..., break_when_any_done=False)``
and the collectors' ``step_and_maybe_reset``) restart only the ended copies, each continuing its
own seed sequence (``SwarmVectorEnv.reset(copies=...)``): the env autoresets through TorchRL's
standard mechanism.  ``set_seed(s)`` seeds the next reset: copy m gets
``swarm_env.vector.copy_seeds(s, M)[m]``.

Device: the engine is numpy, so tensors are built on the CPU (zero-copy where the dtype allows)
and moved to ``device`` if another one is asked for.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from .config import SwarmConfig
from .extras import require_extra
from .vector import SwarmVectorEnv

__all__ = ["GROUP", "GROUP_BY", "SwarmTorchRLEnv", "agent_groups", "require_torchrl"]

GROUP = "robots"
"""The agent group's name: every robot is one agent of this group."""

GROUP_BY = ("all", "type")
"""How agents are grouped: ``all`` (one group :data:`GROUP`), ``type`` (one group per robot type)."""

RESERVED_GROUP_NAMES = ("state", "info", "done", "terminated", "truncated", "next", "collector", "_reset")
"""Keys beside the groups in the env's tensordicts (and BenchMARL's): no group may take one."""


def agent_groups(config: SwarmConfig, group_by: str = "all") -> dict[str, np.ndarray]:
    """Group name -> the (n_g,) int64 robot indices of its agents, in slot order.

    ``all``: ``{"robots": [0 .. N-1]}``.  ``type``: one group per robot type the swarm holds,
    named after it, in the config's declaration order (``"default"``, the base robot, first).
    ValueError for another ``group_by`` or a type named like a key beside the groups."""
    from .config import robot_type_names
    from .robots import robot_type_of

    if group_by not in GROUP_BY:
        raise ValueError(f"group_by = {group_by!r} is invalid; must be one of {', '.join(GROUP_BY)}")
    if group_by == "all":
        return {GROUP: np.arange(config.n_robots, dtype=np.int64)}
    names, type_of = robot_type_names(config), robot_type_of(config)
    groups = {names[k]: np.flatnonzero(type_of == k).astype(np.int64) for k in np.unique(type_of).tolist()}
    clash = sorted(set(groups) & set(RESERVED_GROUP_NAMES))
    if clash:
        raise ValueError(f"group_by = 'type': robot type {clash[0]!r} cannot name an agent group (reserved keys: "
                         f"{', '.join(RESERVED_GROUP_NAMES)}); rename the type")
    return groups

def require_torchrl() -> None:
    """:class:`swarm_env.extras.MissingExtraError` (an ``ImportError`` naming the extra
    ``[torchrl]`` and its pip command) unless tensordict, torch and torchrl import."""
    require_extra("the TorchRL face", "torchrl", "tensordict", "torch", "torchrl")


require_torchrl()

import torch  # noqa: E402
from tensordict import TensorDict, TensorDictBase  # noqa: E402
from torchrl.data import Bounded, Categorical, Composite, OneHot, Unbounded  # noqa: E402
from torchrl.envs import EnvBase  # noqa: E402


class SwarmTorchRLEnv(EnvBase):
    """M copies of the swarm as one batched TorchRL env (see the module docstring)."""

    batch_locked = True

    def __init__(self, config: SwarmConfig | None = None, n_envs: int = 1, *, device: Any = "cpu",
                 infos: bool = True, physics: str = "exact", sensing: str = "exact", categorical_actions: bool = True,
                 group_by: str = "all") -> None:
        if group_by not in GROUP_BY:  # before building anything
            raise ValueError(f"group_by = {group_by!r} is invalid; must be one of {', '.join(GROUP_BY)}")
        self.engine = SwarmVectorEnv(config, n_envs, physics=physics, sensing=sensing)  # checks config, n_envs, physics, sensing
        groups = agent_groups(self.engine.config, group_by)
        m, n = self.engine.n_envs, self.engine.n_robots
        self.group_by = group_by
        """How the agents are grouped (:data:`GROUP_BY`)."""
        self.groups = groups
        """Group name -> its robots' indices (slot order); one group ``"robots"`` of all by default."""
        self._whole = list(groups) == [GROUP]  # one group of every robot: the arrays pass as they are
        super().__init__(device=device, batch_size=torch.Size([m]))
        self.config = self.engine.config
        self.n_robots = n
        self.obs_layout = self.engine.obs_layout
        self.infos = bool(infos)
        """Whether step and reset carry the info keys (logging; off saves a few tensor copies)."""
        self.categorical_actions = bool(categorical_actions)
        """Discrete mode: actions are ``Categorical`` indices (True) or ``OneHot`` vectors (False)."""
        self._pending_seed: int | None = None
        self._cpu = torch.device("cpu")
        self.env_time_s = 0.0
        """Wall time spent in the engine's ``reset`` and ``step`` (and building the outputs), s."""
        self.episode_teams: list[dict[str, float | int | bool]] | None = None
        """None (the default): nothing kept.  A list (set by a consumer, BenchMARL's training
        logger): every episode that ends in a step appends its team figures
        (:meth:`swarm_env.SwarmVectorEnv.episode_teams`: the team totals, ``length`` and with
        several robot types the metrics by type); the consumer empties it."""
        self._make_specs()

    # -- specs --------------------------------------------------------------------------------

    def _make_specs(self) -> None:
        m = self.engine.n_envs
        dev = self.device
        obs_space = self.engine.single_observation_space
        low = np.broadcast_to(obs_space.low, (m, *obs_space.shape))
        high = np.broadcast_to(obs_space.high, (m, *obs_space.shape))
        # The engine's info schema decides the keys and their group; every key is float32 here.
        self._robot_keys = [key.name for key in self.engine.info_schema if key.per_robot]
        self._team_keys = [key.name for key in self.engine.info_schema if not key.per_robot]
        observation = Composite(shape=(m,), device=dev)
        actions = Composite(shape=(m,), device=dev)
        rewards = Composite(shape=(m,), device=dev)
        for name, robots in self.groups.items():
            n = len(robots)
            group_obs = Composite(
                observation=Bounded(low=torch.as_tensor(low[:, robots].copy()), high=torch.as_tensor(high[:, robots].copy()),
                                    shape=(m, n, obs_space.shape[-1]), dtype=torch.float32, device=dev),
                shape=(m, n), device=dev,
            )
            if self.infos:
                group_obs["info"] = Composite(
                    {k: Unbounded(shape=(m, n), dtype=torch.float32, device=dev) for k in self._robot_keys},
                    shape=(m, n), device=dev,
                )
            observation[name] = group_obs
            if not self.engine.discrete:
                action = Bounded(low=-1.0, high=1.0, shape=(m, n, self.engine.action_width), dtype=torch.float32,
                                 device=dev)
            elif self.categorical_actions:
                action = Categorical(n=self.engine.n_actions, shape=(m, n), dtype=torch.int64, device=dev)
            else:
                k = self.engine.n_actions
                action = OneHot(n=k, shape=(m, n, k), dtype=torch.int64, device=dev)
            actions[name] = Composite(action=action, shape=(m, n), device=dev)
            rewards[name] = Composite(reward=Unbounded(shape=(m, n, 1), dtype=torch.float32, device=dev), shape=(m, n),
                                      device=dev)
        observation["state"] = Unbounded(shape=(m, self.engine.state_size), dtype=torch.float32, device=dev)
        if self.infos:
            observation["info"] = Composite(
                {k: Unbounded(shape=(m,), dtype=torch.float32, device=dev) for k in self._team_keys},
                shape=(m,), device=dev,
            )
        self.observation_spec = observation
        self.action_spec = actions
        self.reward_spec = rewards
        flag = dict(n=2, shape=(m, 1), dtype=torch.bool, device=dev)
        self.done_spec = Composite(done=Categorical(**flag), terminated=Categorical(**flag),
                                   truncated=Categorical(**flag), shape=(m,), device=dev)

    # -- EnvBase ------------------------------------------------------------------------------

    def _set_seed(self, seed: int | None) -> None:
        if seed is not None and (isinstance(seed, bool) or int(seed) < 0):
            raise ValueError(f"seed = {seed!r} is invalid: must be a non-negative integer or None")
        self._pending_seed = None if seed is None else int(seed)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs: Any) -> TensorDictBase:
        start = time.perf_counter()
        seed, self._pending_seed = self._pending_seed, None
        mask = None if tensordict is None else tensordict.get("_reset", None)
        if mask is not None and not bool(mask.all()):
            copies = torch.nonzero(mask.reshape(-1)).reshape(-1).numpy()
            obs, info = self.engine.reset(seed=seed, copies=copies)
        else:
            obs, info = self.engine.reset(seed=seed)
        m = self.engine.n_envs
        flags = torch.zeros((m, 1), dtype=torch.bool)
        out = self._output(obs, None, flags, flags.clone(), info)
        self.env_time_s += time.perf_counter() - start
        return out

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        start = time.perf_counter()
        obs, rewards, terminated, truncated, info = self.engine.step(self._engine_actions(tensordict))
        m = self.engine.n_envs
        if self.episode_teams is not None:
            ended = np.flatnonzero(terminated | truncated).tolist()  # read before TorchRL's reset of them
            self.episode_teams.extend(self.engine.episode_teams(ended))
        out = self._output(obs, rewards, torch.from_numpy(terminated).reshape(m, 1),
                           torch.from_numpy(truncated).reshape(m, 1), info)
        self.env_time_s += time.perf_counter() - start
        return out

    def _engine_actions(self, tensordict: TensorDictBase) -> np.ndarray:
        """The engine's (M, N, width) or (M, N) actions from each group's ``(group, "action")``."""
        parts = {}
        for name in self.groups:
            action = tensordict.get((name, "action"))
            if action.device != self._cpu:
                action = action.cpu()
            if self.engine.discrete and not self.categorical_actions:
                action = action.argmax(-1)  # one-hot -> index
            parts[name] = action.detach().numpy()
        if self._whole:
            return parts[GROUP]
        first = next(iter(parts.values()))
        merged = np.empty((self.engine.n_envs, self.n_robots, *first.shape[2:]), dtype=first.dtype)
        for name, robots in self.groups.items():  # a few groups: one scatter each
            merged[:, robots] = parts[name]
        return merged

    def _output(self, obs: np.ndarray, rewards: np.ndarray | None, terminated: torch.Tensor, truncated: torch.Tensor,
                info: dict[str, np.ndarray]) -> TensorDictBase:
        m, n = self.engine.n_envs, self.n_robots
        whole = self._whole

        def per_group(values: np.ndarray, robots: np.ndarray) -> torch.Tensor:
            return torch.from_numpy(values if whole else values[:, robots])  # fancy indexing copies

        rewards32 = None if rewards is None else rewards.astype(np.float32).reshape(m, n, 1)
        robot_info = {k: info[k].astype(np.float32) for k in self._robot_keys} if self.infos else {}
        source: dict[str, Any] = {}
        for name, robots in self.groups.items():
            group: dict[str, Any] = {"observation": per_group(obs, robots)}
            if rewards32 is not None:
                group["reward"] = per_group(rewards32, robots)
            if self.infos:
                group["info"] = TensorDict({k: per_group(v, robots) for k, v in robot_info.items()},
                                           batch_size=(m, len(robots)))
            source[name] = TensorDict(group, batch_size=(m, len(robots)))
        source.update({
            "state": torch.from_numpy(self.engine.state()),
            "done": terminated | truncated,
            "terminated": terminated,
            "truncated": truncated,
        })
        if self.infos:
            source["info"] = TensorDict(
                {k: torch.from_numpy(info[k].astype(np.float32)) for k in self._team_keys}, batch_size=(m,),
            )
        out = TensorDict(source, batch_size=(m,))
        return out if self.device == self._cpu else out.to(self.device)

    def close(self, *, raise_if_closed: bool = True) -> None:
        self.engine.close()
        try:
            super().close(raise_if_closed=raise_if_closed)
        except TypeError:  # torchrl < 0.10 has no raise_if_closed
            super().close()

    # -- views ----------------------------------------------------------------------------------

    @property
    def group_map(self) -> dict[str, list[str]]:
        """Each agent group and its agents' names (``robot_<slot index>``), as BenchMARL reads it."""
        return {name: [f"robot_{i}" for i in robots.tolist()] for name, robots in self.groups.items()}
