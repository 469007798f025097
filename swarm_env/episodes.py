"""Episodes recorded as arrays: the recorder shared by evaluation and training.

:func:`record_episode` runs one episode of an already built *controller* (any object with
``reset(n_robots, seed)`` and ``act(obs) -> actions``, e.g. a :class:`baselines.base.Controller`
or a loaded PPO policy) in a :class:`~swarm_env.SwarmEnv` from ``seed`` (``env.reset(seed=seed)``
and ``controller.reset(n_robots, seed)``), steps until the episode ends (or ``max_steps``) and
returns an :class:`EpisodeResult`: the whole trajectory as numpy arrays plus the team metrics of
the engine's episode ledger (:class:`swarm_env.metrics.EpisodeLedger`), with the inter-node
stability, which needs the whole trajectory, computed from the recorded positions
(:func:`swarm_env.metrics.inter_node_stability`).  Same config, controller and seed give the same
result, bit for bit, in any process.  :func:`record_episodes` records several seeds: for a
controller whose robots act on their own rows alone (:func:`rows_independent`) it steps them
together in one :class:`~swarm_env.SwarmVectorEnv`, with one controller call per step for all of
them, and gives each seed's :func:`record_episode` result, bit for bit (tested).

A controller is duck-typed: ``reset(n_robots, seed=None)`` before an episode, ``act(obs)`` with
the (N, obs_size) observations returning (N, 2) actions, and optionally ``rows_independent``
(true when each robot's action depends on its own row alone: then one instance can act for the
robots of several episodes at once).  A batched copy whose episode ends early is reset by the
vector env and its later steps are not recorded, so the recorder never needs ``reset_rows``.
The team metrics of an episode are read in one place, :func:`_result`.

Not here: which controller a policy name or ``PREFIX:PATH`` spec names
(:mod:`experiments.policies`, whose ``run_episode`` / ``run_episodes`` take specs).  Like all of
``swarm_env``, this module imports nothing from ``baselines``, ``training`` or ``experiments``.

Recorded arrays (T = steps run, N = robots, ``n_nodes`` nodes; sample 0 is the state after
``reset``, sample k the state after step k):

=====================  ==================  ===================================================
field                  shape               meaning
=====================  ==================  ===================================================
``positions_m``        (T+1, N, 2)         true robot centres, m
``slots_m``            (T+1, N, 2)         each robot's target slot, m
``headings_rad``       (T+1, N)            true headings, rad, wrapped to (-pi, pi]
``ghost_m``            (T+1, n_nodes, 2)   ghost node / beacon positions, m
``commands``           (T, N, 2)           applied (speed, turn) commands as fractions of the
                                           limits, after activation scaling
``active_nodes``       (T, n_nodes)        which nodes were active during step k
``rewards``            (T, N)              per-robot rewards
``near_miss_t``        (T,)                team near-miss events in step k
``collisions_t``       (T,)                team robot-robot contacts begun in step k
``min_separation_t``   (T+1,)              smallest centre distance between two robots, m
``links_start``        (L, 2)              sensed robot pairs i < j after reset
``links_end``          (L, 2)              sensed robot pairs i < j at the end
=====================  ==================  ===================================================
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from swarm_env import SwarmConfig, metrics
from swarm_env.config import robot_type_names
from swarm_env.env import SwarmEnv
from swarm_env.messages import silent_messages
from swarm_env.observation import observed_robot_types
from swarm_env.robots import robot_params, robot_type_of
from swarm_env.vector import SwarmVectorEnv

__all__ = ["EpisodeResult", "record_episode", "record_episodes", "rows_independent"]


# ----------------------------------------------------------------------------------------------
# The episode
# ----------------------------------------------------------------------------------------------


@dataclass(eq=False)
class EpisodeResult:
    """One recorded episode (see the module docstring for the arrays)."""

    policy: str
    """The label of the controller that was run (for a policy spec, the spec as typed)."""
    scenario: str
    """``config.scenario``."""
    seed: int
    """Seed given to ``env.reset`` and ``controller.reset``."""
    dt_s: float
    """Control period, s."""
    node_of_robot: np.ndarray
    positions_m: np.ndarray
    slots_m: np.ndarray
    headings_rad: np.ndarray
    ghost_m: np.ndarray
    commands: np.ndarray
    active_nodes: np.ndarray
    rewards: np.ndarray
    near_miss_t: np.ndarray
    collisions_t: np.ndarray
    min_separation_t: np.ndarray
    links_start: np.ndarray
    links_end: np.ndarray
    summary: metrics.EpisodeSummary
    """Team metrics (the engine's episode ledger, plus the inter-node stability of the trajectory)."""
    max_speed_mps: float
    """Robot speed limit, m/s (commands times this are m/s)."""
    max_turn_rate_radps: float
    """Robot turn-rate limit, rad/s."""
    convergence_tol_m: float
    """Deviation tolerance used for the convergence time, m."""
    robot_diameter_m: float
    """Robot body diameter, m."""
    frames: list[np.ndarray] | None = field(default=None, repr=False)
    """RGB frames (after reset and after every step) when ``record_frames=True``."""
    robot_radius_m: np.ndarray | None = None
    """(N,) each robot's body radius, m, for robots of several types (None: all ``robot_diameter_m / 2``)."""
    type_names: tuple[str, ...] = ()
    """The robot types of a swarm of several types (the observation's; () with one type)."""
    robot_type: np.ndarray | None = None
    """(N,) each robot's type as an index into ``type_names`` (None with one type)."""

    @property
    def n_steps(self) -> int:
        """Steps run, T."""
        return int(self.commands.shape[0])

    @property
    def n_robots(self) -> int:
        return int(self.positions_m.shape[1])

    @property
    def n_nodes(self) -> int:
        return int(self.ghost_m.shape[1])

    @property
    def duration_s(self) -> float:
        """Episode length T * dt, s (the horizon at which a run is censored)."""
        return self.n_steps * self.dt_s

    @property
    def time_s(self) -> np.ndarray:
        """(T+1,) sample times, s."""
        return np.arange(self.n_steps + 1) * self.dt_s

    @property
    def deviation_t(self) -> np.ndarray:
        """(T+1,) fixed-assignment deviation at every sample, m."""
        return metrics.deviation_series(self.positions_m, self.slots_m)

    def equals(self, other: EpisodeResult) -> bool:
        """Bitwise equality of every recorded array and the summary (frames ignored)."""
        arrays = (
            "node_of_robot", "positions_m", "slots_m", "headings_rad", "ghost_m", "commands",
            "active_nodes", "rewards", "near_miss_t", "collisions_t", "min_separation_t",
            "links_start", "links_end",
        )
        same_arrays = all(np.array_equal(getattr(self, a), getattr(other, a), equal_nan=True) for a in arrays)
        same_summary = _summary_tuple(self.summary) == _summary_tuple(other.summary)
        return same_arrays and same_summary and (self.policy, self.seed) == (other.policy, other.seed)


def _summary_tuple(summary: metrics.EpisodeSummary) -> tuple:
    # nan != nan: compare the text of floats so two censored episodes compare equal
    return tuple(repr(v) for v in summary.__dict__.values())


def _sensed_links(env: SwarmEnv) -> np.ndarray:
    """Unique sensed robot pairs (i < j) of the latest readings, as in the renderer."""
    return _unique_links(env.readings.nbr_valid, env.sensed_neighbours)


def _sensed_links_of_copy(venv: SwarmVectorEnv, copy: int) -> np.ndarray:
    """:func:`_sensed_links` of one copy of a vector env (robot indices within the copy)."""
    n = venv.n_robots
    return _unique_links(venv.readings.nbr_valid[copy * n : (copy + 1) * n], venv.sensed_neighbours[copy])


def _unique_links(valid: np.ndarray, neighbours: np.ndarray) -> np.ndarray:
    rows, cols = np.nonzero(valid)
    other = neighbours[rows, cols]
    pairs = np.sort(np.stack([rows, other], axis=1), axis=1)
    if pairs.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    return np.unique(pairs, axis=0).astype(np.int64)


def rows_independent(controller: Any) -> bool:
    """Whether ``controller`` acts on each robot's row alone (no stream shared by the batch), so
    that one instance can run the robots of several episodes in one call."""
    return bool(getattr(controller, "rows_independent", False))


def record_episodes(
    config: SwarmConfig,
    controller: Any,
    seeds: Sequence[int],
    *,
    label: str,
    max_steps: int | None = None,
    env: SwarmEnv | None = None,
) -> list[EpisodeResult]:
    """Episodes of an already built ``controller`` from ``seeds``, each recorded as by
    :func:`record_episode` under the name ``label``: batched in one vector env when the
    controller's rows are independent, else one after the other (in ``env`` if given)."""
    _check_max_steps(max_steps)
    seeds = [int(seed) for seed in seeds]
    if len(seeds) > 1 and rows_independent(controller):
        return _run_batch(SwarmVectorEnv(config, len(seeds)), controller, label, seeds, max_steps)
    own_env = env is None
    env = SwarmEnv(config) if env is None else env
    try:
        return [_run(env, controller, label, seed, False, max_steps) for seed in seeds]
    finally:
        if own_env:
            env.close()


def record_episode(
    config: SwarmConfig,
    controller: Any,
    seed: int,
    *,
    label: str,
    record_frames: bool = False,
    max_steps: int | None = None,
    env: SwarmEnv | None = None,
) -> EpisodeResult:
    """Run one episode of ``controller`` on ``config`` from ``seed`` and record it as ``label``.

    ``max_steps`` stops earlier than the config's ``max_cycles`` (the summary's horizon is then
    the steps actually run).  ``record_frames`` renders every sample with
    ``render_mode="rgb_array"`` (slow; for animations).  ``env`` (built from ``config``, with that
    render mode for frames) is used instead of a new env when given, and left open.
    """
    _check_max_steps(max_steps)
    render_mode = "rgb_array" if record_frames else None
    if env is not None and record_frames and env.render_mode != render_mode:
        raise ValueError(f"record_frames needs an env with render_mode='rgb_array', got {env.render_mode!r}")
    own_env = env is None
    env = SwarmEnv(config, render_mode=render_mode) if env is None else env
    try:
        return _run(env, controller, label, seed, record_frames, max_steps)
    finally:
        if own_env:
            env.close()


def _check_max_steps(max_steps: int | None) -> None:
    if max_steps is not None and (isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1):
        raise ValueError(f"max_steps = {max_steps!r} is invalid: must be an integer >= 1 or None")


def _run(
    env: SwarmEnv,
    controller: Any,
    label: str,
    seed: int,
    record_frames: bool,
    max_steps: int | None,
) -> EpisodeResult:
    cfg = env.config
    n = cfg.n_robots
    horizon = cfg.episode.max_cycles if max_steps is None else min(max_steps, cfg.episode.max_cycles)
    obs, reset_infos = env.reset(seed=seed)
    controller.reset(n, seed)
    agents = env.possible_agents

    states = [_state(env)]
    # sample 0 (the state after reset), as the reset info reports it: the summary's value,
    # without the summary's assignment and shape fit (seconds at 10,000 robots)
    separation_0 = reset_infos[agents[0]]["team_min_separation_m"]
    commands, active, rewards, teams = [], [], [], []
    links_start = _sensed_links(env)
    frames = [env.render()] if record_frames else None

    for _ in range(horizon):
        batch = np.stack([obs[a] for a in agents])
        actions = silent_messages(np.asarray(controller.act(batch)), env.config.control.message_dim)
        active.append(env.active_nodes)
        obs, reward, terminations, truncations, infos = env.step(dict(zip(agents, actions)))
        commands.append(env.commands.normalised.copy())
        rewards.append([reward[a] for a in agents])
        teams.append(_team(infos[agents[0]]))
        states.append(_state(env))
        if frames is not None:
            frames.append(env.render())
        if not env.agents:  # truncated at max_cycles or terminated on success
            break
    positions, slots, headings, ghosts = (np.asarray(samples) for samples in zip(*states))
    near_miss, collisions, min_sep = zip(*teams)
    return _result(
        cfg,
        label,
        seed,
        env.node_of_robot,
        env.episode_summary(),
        positions=positions,
        slots=slots,
        headings=headings,
        ghosts=ghosts,
        commands=np.asarray(commands, dtype=float).reshape(-1, n, 2),
        active=np.asarray(active, dtype=bool).reshape(-1, cfg.n_nodes),
        rewards=np.asarray(rewards, dtype=float).reshape(-1, n),
        near_miss=np.asarray(near_miss, dtype=np.int64),
        collisions=np.asarray(collisions, dtype=np.int64),
        min_sep=np.asarray([separation_0, *min_sep], dtype=float),
        links=(links_start, _sensed_links(env)),
        frames=frames,
    )


def _state(env: SwarmEnv | SwarmVectorEnv) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The recorded state of a sample: positions, slots, headings, ghost nodes (with a leading
    copy axis for a vector env)."""
    return env.positions_m, env.slots_m, env.headings_rad, env.ghost_m


def _team(info: dict[str, Any]) -> tuple[Any, Any, Any]:
    """A step's team events from an env info: near-misses, collisions begun, min separation."""
    return info["team_near_miss_events"], info["team_collisions"], info["team_min_separation_m"]


def _run_batch(
    venv: SwarmVectorEnv, controller: Any, label: str, seeds: list[int], max_steps: int | None
) -> list[EpisodeResult]:
    """Episode m from ``seeds[m]`` in copy m of ``venv``, all stepped together.

    A copy whose episode ends before the others is restarted (the vector env steps all copies)
    and its later steps are not recorded; the controller's rows are independent, so this does
    not touch the other copies' actions.
    """
    cfg = venv.config
    m, n = venv.n_envs, cfg.n_robots
    horizon = cfg.episode.max_cycles if max_steps is None else min(max_steps, cfg.episode.max_cycles)
    obs, reset_info = venv.reset(seed=seeds)
    controller.reset(m * n)
    node_of_robot = venv.node_of_robot
    states = [_state(venv)]
    separation_0 = np.array(reset_info["team_min_separation_m"], dtype=float)  # sample 0 (as in _run)
    commands, active, rewards, teams = [], [], [], []
    links_start = [_sensed_links_of_copy(venv, k) for k in range(m)]
    links_end: list[np.ndarray | None] = [None] * m
    summaries: list[metrics.EpisodeSummary | None] = [None] * m
    steps = np.full(m, horizon)
    running = np.ones(m, dtype=bool)
    for t in range(horizon):
        actions = silent_messages(np.asarray(controller.act(obs.reshape(m * n, -1))), cfg.control.message_dim)
        active.append(venv.active_nodes)
        obs, reward, terminated, truncated, info = venv.step(actions.reshape(m, n, *actions.shape[1:]))  # (M N,) indices in discrete mode
        commands.append(venv.commands.normalised.reshape(m, n, 2).copy())
        rewards.append(reward)
        teams.append(_team(info))
        states.append(_state(venv))
        ended = np.flatnonzero(running & (terminated | truncated))
        for k, summary in zip(ended.tolist(), venv.episode_summaries(ended)):
            steps[k] = t + 1
            links_end[k] = _sensed_links_of_copy(venv, k)
            summaries[k] = summary
        running[ended] = False
        if not running.any() or t + 1 == horizon:
            break
        if venv.ended.any():
            obs, _ = venv.reset(copies=np.flatnonzero(venv.ended))
    still_running = np.flatnonzero(running)
    for k, summary in zip(still_running.tolist(), venv.episode_summaries(still_running)):
        links_end[k] = _sensed_links_of_copy(venv, k)
        summaries[k] = summary
    positions, slots, headings, ghosts = zip(*states)
    near_miss, collisions, min_sep = zip(*teams)
    min_sep = (separation_0, *min_sep)

    def of_copy(samples: list[np.ndarray], k: int, length: int, dtype: Any = None) -> np.ndarray:
        return np.array([sample[k] for sample in samples[:length]], dtype=dtype)

    results = []
    for k, seed in enumerate(seeds):
        t_k = int(steps[k])
        results.append(_result(
            cfg,
            label,
            seed,
            node_of_robot[k],
            summaries[k],
            positions=of_copy(positions, k, t_k + 1),
            slots=of_copy(slots, k, t_k + 1),
            headings=of_copy(headings, k, t_k + 1),
            ghosts=of_copy(ghosts, k, t_k + 1),
            commands=of_copy(commands, k, t_k, float).reshape(-1, n, 2),
            active=of_copy(active, k, t_k, bool).reshape(-1, cfg.n_nodes),
            rewards=of_copy(rewards, k, t_k, float).reshape(-1, n),
            near_miss=of_copy(near_miss, k, t_k, np.int64),
            collisions=of_copy(collisions, k, t_k, np.int64),
            min_sep=of_copy(min_sep, k, t_k + 1, float),
            links=(links_start[k], links_end[k]),
            frames=None,
        ))
    return results


def _result(
    cfg: SwarmConfig,
    label: str,
    seed: int,
    node_of_robot: np.ndarray,
    summary: metrics.EpisodeSummary,
    *,
    positions: np.ndarray,
    slots: np.ndarray,
    headings: np.ndarray,
    ghosts: np.ndarray,
    commands: np.ndarray,
    active: np.ndarray,
    rewards: np.ndarray,
    near_miss: np.ndarray,
    collisions: np.ndarray,
    min_sep: np.ndarray,
    links: tuple[np.ndarray, np.ndarray],
    frames: list[np.ndarray] | None,
) -> EpisodeResult:
    """The recorded arrays of one episode, with its team metrics: the ledger's ``summary`` and the
    inter-node stability of the recorded trajectory."""
    stability = metrics.inter_node_stability(positions, node_of_robot, cfg.n_nodes)
    summary = dataclasses.replace(summary, inter_node_stability_m=stability)
    return EpisodeResult(
        policy=label,
        scenario=cfg.scenario,
        seed=int(seed),
        dt_s=float(cfg.physics.dt_s),
        node_of_robot=node_of_robot,
        positions_m=positions,
        slots_m=slots,
        headings_rad=headings,
        ghost_m=ghosts,
        commands=commands,
        active_nodes=active,
        rewards=rewards,
        near_miss_t=near_miss,
        collisions_t=collisions,
        min_separation_t=min_sep,
        links_start=links[0],
        links_end=links[1],
        summary=summary,
        max_speed_mps=float(cfg.robot.max_speed_mps),
        max_turn_rate_radps=float(cfg.robot.max_turn_rate_radps),
        convergence_tol_m=float(cfg.metrics.convergence_tol_m),
        robot_diameter_m=float(cfg.robot.diameter_m),
        frames=frames,
        **_types_of(cfg),
    )


def _types_of(cfg: SwarmConfig) -> dict[str, Any]:
    """:class:`EpisodeResult`'s per-robot radii and types for a swarm of several types; none with one."""
    names = observed_robot_types(cfg)
    if not names:
        return {}
    lookup = np.full(len(robot_type_names(cfg)), -1, dtype=np.int64)  # config type -> observed index
    lookup[[robot_type_names(cfg).index(name) for name in names]] = np.arange(len(names))
    index = lookup[robot_type_of(cfg)]
    return {"robot_radius_m": np.array(robot_params(cfg).radius_m), "type_names": names, "robot_type": index}
