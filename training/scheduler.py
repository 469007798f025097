"""Learned activation schedules: a scheduler picks the active nodes of every copy at run time.

The env lets research code replace its activation timer at every step
(``SwarmVectorEnv.step(actions, active_nodes=...)``).  This module drives that hook with a
*scheduler*: every ``decision_period_s`` it reads, per node, what the channel and the swarm
show (:func:`node_features`: the robots' sensed slot error, whether and how recently they heard
their beacon and their neighbours, the team's packet delivery ratio, how long the node has waited)
and activates the ``n_active`` nodes it scores highest.  The robots run a controller of their own
(the paper's potential-field controller in :func:`run_scheduled_episodes` by default).

:class:`LinearThompsonBandit` learns the scores: a contextual bandit with one linear model shared
by the nodes (score = features . weights), Thompson sampling while it trains, the posterior mean
when it is evaluated.  Its reward for a decision is what the decision bought over its period:
the decrease of the team's formation deviation (ground truth, known to the trainer only; the
scheduler itself never reads it) minus ``near_miss_penalty_m`` per team near-miss event.  It is
myopic on purpose (a bandit, not a return over the episode): cheap, and its weights can be read.

Everything is batched over copies: one decision for all copies is a few numpy array operations,
no loop over copies or robots.  A training run is deterministic given its seed (one
``SeedSequence`` for the bandit's draws; the episodes' seeds are the caller's).
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from baselines.potential_field import PotentialFieldController
from swarm_env.activation import node_slot_error_m
from swarm_env.config import SwarmConfig
from swarm_env.metrics import EpisodeSummary
from swarm_env.observation import ObsLayout
from swarm_env.vector import SwarmVectorEnv

FEATURES = (
    "bias",             # 1
    "node_error_m",     # mean sensed slot error of the node's robots (its settling), m
    "error_share",      # node_error_m over the copy's sum of node errors (which node is worst), fraction
    "current",          # 1 if the node is active now (keeping it costs no switch)
    "current_x_error",  # current * node_error_m, m
    "waited_s",         # time since the node was last active, s / 10
    "beacon_seen",      # fraction of the node's robots that sense their beacon
    "beacon_age_s",     # mean age of the node's robots' last beacon packet, s (0 on the ideal channel)
    "nbr_age_s",        # mean age of the packets in the node's neighbour tables, s (0 on the ideal channel)
    "delivery_ratio",   # the team's packet delivery ratio of the last step (same for every node)
    "nearest_nbr_m",    # mean sensed range to the nearest neighbour of the node's robots, m
)
"""The features of a node, in order (:func:`node_features`); one line each: meaning, unit."""
WAITED_SCALE_S = 10.0
"""``waited_s`` is the waiting time divided by this, s: keeps the feature near 1."""


# -- what the scheduler sees ---------------------------------------------------------------


def node_means(values: np.ndarray, weights: np.ndarray, node_of_robot: np.ndarray, n_nodes: int) -> np.ndarray:
    """(M, n_nodes) weighted mean of (M, N) ``values`` over each node's robots (``weights`` (M, N)
    >= 0; a node with zero weight gets 0).  One ``bincount``, no loop over copies."""
    m = values.shape[0]
    index = (np.arange(m)[:, None] * n_nodes + node_of_robot).reshape(-1)
    total = np.bincount(index, (values * weights).reshape(-1), minlength=m * n_nodes)
    count = np.bincount(index, weights.reshape(-1).astype(np.float64), minlength=m * n_nodes)
    return (total / np.maximum(count, 1e-12) * (count > 0)).reshape(m, n_nodes)


def node_features(layout: ObsLayout, obs: np.ndarray, node_of_robot: np.ndarray, n_nodes: int, current: np.ndarray,
                  waited_s: np.ndarray, delivery_ratio: np.ndarray) -> np.ndarray:
    """(M, n_nodes, len(FEATURES)) the features of every node of every copy (see :data:`FEATURES`).

    ``obs`` (M, N, obs_size) the robots' observations; ``node_of_robot`` (M, N) node indices;
    ``current`` (M, n_nodes) bool the nodes active now; ``waited_s`` (M, n_nodes) time since each
    node was last active, s; ``delivery_ratio`` (M,) the team's packet delivery ratio of the last step."""
    m, n = node_of_robot.shape
    flat = obs.reshape(m * n, -1).astype(np.float64)
    valid = layout.get(flat, "beacon_valid").reshape(m, n) > 0
    slot = np.stack([layout.get(flat, "slot_body_x_m"), layout.get(flat, "slot_body_y_m")], axis=1).reshape(m, n, 2)
    error = node_slot_error_m(slot, valid, node_of_robot, n_nodes)
    everyone = np.ones((m, n))
    seen = node_means(valid.astype(np.float64), everyone, node_of_robot, n_nodes)
    nbr_valid = layout.get(flat, "nbr_valid").reshape(m, n, -1) > 0
    if "beacon_age_s" in layout.slices:  # the shared channel's packet ages
        beacon_age = node_means(layout.get(flat, "beacon_age_s").reshape(m, n), everyone, node_of_robot, n_nodes)
        ages = layout.get(flat, "nbr_age_s").reshape(m, n, -1)
        robot_age = (ages * nbr_valid).sum(axis=2) / np.maximum(nbr_valid.sum(axis=2), 1)
        nbr_age = node_means(robot_age, nbr_valid.any(axis=2).astype(np.float64), node_of_robot, n_nodes)
    else:
        beacon_age = nbr_age = np.zeros((m, n_nodes))
    nearest = layout.get(flat, "nbr_range_m").reshape(m, n, -1)[:, :, 0]  # shortest first
    nearest = np.where(nbr_valid[:, :, 0], nearest, layout.range_bound_m)
    nearest_mean = node_means(nearest, everyone, node_of_robot, n_nodes)
    share = error / np.maximum(error.sum(axis=1, keepdims=True), 1e-9)
    now = current.astype(np.float64)
    columns = (np.ones((m, n_nodes)), error, share, now, now * error, waited_s / WAITED_SCALE_S, seen, beacon_age,
               nbr_age, np.broadcast_to(np.asarray(delivery_ratio, dtype=np.float64)[:, None], (m, n_nodes)), nearest_mean)
    return np.stack(columns, axis=2)


def top_nodes(scores: np.ndarray, n_active: int) -> np.ndarray:
    """(M, n_nodes) bool: the ``n_active`` highest-scoring nodes of each copy (ties: lowest index)."""
    m, n_nodes = scores.shape
    if not 1 <= n_active <= n_nodes:
        raise ValueError(f"n_active = {n_active} must be in 1..{n_nodes} (the number of nodes)")
    order = np.argsort(-scores, axis=1, kind="stable")[:, :n_active]
    mask = np.zeros((m, n_nodes), dtype=bool)
    np.put_along_axis(mask, order, True, axis=1)
    return mask


def nodes_mask(node_indices: Any, n_copies: int, n_nodes: int) -> np.ndarray:
    """(n_copies, n_nodes) bool active-node mask from (n_copies, k) node indices (each copy's
    chosen nodes); ValueError naming the field and the allowed indices for anything else."""
    try:
        indices = np.asarray(node_indices)
    except (TypeError, ValueError):
        raise ValueError(f"node_indices must be integers in 0..{n_nodes - 1}, got {node_indices!r:.80}") from None
    if indices.ndim == 1:
        indices = indices[:, None]
    if indices.ndim != 2 or indices.shape[0] != n_copies or indices.shape[1] < 1:
        raise ValueError(f"node_indices must have shape ({n_copies}, k >= 1): one row of chosen nodes per copy, "
                         f"got shape {np.shape(node_indices)}")
    if indices.dtype.kind not in "iu":
        raise ValueError(f"node_indices must be integers in 0..{n_nodes - 1}, got dtype {indices.dtype}")
    bad = (indices < 0) | (indices >= n_nodes)
    if bad.any():
        copy, column = map(int, np.argwhere(bad)[0])
        raise ValueError(f"node_indices: node {int(indices[copy, column])} of copy {copy} is not a node; "
                         f"allowed: 0..{n_nodes - 1}")
    mask = np.zeros((n_copies, n_nodes), dtype=bool)
    np.put_along_axis(mask, indices.astype(np.intp), True, axis=1)
    return mask


# -- the bandit -----------------------------------------------------------------------------


class LinearThompsonBandit:
    """Bayesian linear regression of a decision's reward on the chosen node's features, shared
    by the nodes; Thompson sampling (one weight draw per copy and decision) to explore.

    Posterior: precision ``A = prior_precision I + sum x x^T``, mean ``A^-1 b`` with
    ``b = sum r x``, covariance ``noise_scale^2 A^-1``."""

    def __init__(self, n_features: int, prior_precision: float = 1.0, noise_scale: float = 0.01) -> None:
        if n_features < 1:
            raise ValueError(f"n_features = {n_features} must be >= 1")
        if not (prior_precision > 0 and noise_scale > 0):
            raise ValueError(f"prior_precision = {prior_precision} and noise_scale = {noise_scale} must be > 0")
        self.noise_scale = float(noise_scale)
        self.precision = np.eye(n_features) * float(prior_precision)
        """(d, d) A, the posterior precision (times noise_scale^2)."""
        self.moment = np.zeros(n_features)
        """(d,) b, the sum of reward x features."""
        self.n_updates = 0
        """Decisions learned from, count."""

    @property
    def mean(self) -> np.ndarray:
        """(d,) the posterior mean of the weights."""
        return np.linalg.solve(self.precision, self.moment)

    def draw(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """(n, d) weight draws from the posterior."""
        factor = np.linalg.cholesky(np.linalg.inv(self.precision))
        return self.mean + self.noise_scale * rng.standard_normal((n, self.mean.size)) @ factor.T

    def update(self, features: np.ndarray, rewards: np.ndarray) -> None:
        """Learn from (k, d) chosen-node features and their (k,) rewards."""
        features = np.asarray(features, dtype=np.float64).reshape(-1, self.moment.size)
        rewards = np.asarray(rewards, dtype=np.float64).reshape(-1)
        if not (np.isfinite(features).all() and np.isfinite(rewards).all()):
            raise ValueError("LinearThompsonBandit.update: features and rewards must be finite")
        self.precision = self.precision + features.T @ features
        self.moment = self.moment + features.T @ rewards
        self.n_updates += int(rewards.size)

    def state(self) -> dict[str, Any]:
        """A JSON-able copy of the posterior (checkpoints)."""
        return {"noise_scale": self.noise_scale, "precision": self.precision.tolist(), "moment": self.moment.tolist(),
                "n_updates": self.n_updates}

    @classmethod
    def from_state(cls, state: dict[str, Any]) -> LinearThompsonBandit:
        precision = np.asarray(state["precision"], dtype=np.float64)
        bandit = cls(precision.shape[0], 1.0, float(state["noise_scale"]))
        bandit.precision = precision
        bandit.moment = np.asarray(state["moment"], dtype=np.float64)
        bandit.n_updates = int(state["n_updates"])
        return bandit


@dataclass(frozen=True)
class SchedulerSettings:
    """How the learned scheduler decides."""

    decision_period_s: float = 1.0
    """Time between two decisions, s (a multiple of the env's step)."""
    n_active: int = 1
    """Nodes active at a time (1: the channel load of the alternating timer)."""
    near_miss_penalty_m: float = 0.002
    """Reward lost per team near-miss event during a decision's period, m of deviation."""
    prior_precision: float = 1.0
    """The bandit's prior precision of the weights (ridge), 1 / weight^2."""
    noise_scale: float = 0.01
    """The bandit's reward noise scale, m: the spread of its Thompson draws."""

    def __post_init__(self) -> None:
        if not self.decision_period_s > 0:
            raise ValueError(f"decision_period_s = {self.decision_period_s} must be > 0 s")
        if self.n_active < 1:
            raise ValueError(f"n_active = {self.n_active} must be >= 1")
        if self.near_miss_penalty_m < 0:
            raise ValueError(f"near_miss_penalty_m = {self.near_miss_penalty_m} must be >= 0 m")


class BanditScheduler:
    """Chooses each copy's active nodes from :func:`node_features` by a :class:`LinearThompsonBandit`.

    ``explore``: draw weights (training) or use the posterior mean (evaluation, deterministic)."""

    def __init__(self, settings: SchedulerSettings, bandit: LinearThompsonBandit | None = None) -> None:
        self.settings = settings
        self.bandit = bandit or LinearThompsonBandit(len(FEATURES), settings.prior_precision, settings.noise_scale)

    def scores(self, features: np.ndarray, explore: bool, rng: np.random.Generator | None) -> np.ndarray:
        """(M, n_nodes) the score of each node: features . weights (a draw per copy, or the mean)."""
        if explore:
            if rng is None:
                raise ValueError("explore=True needs an rng (numpy Generator)")
            weights = self.bandit.draw(features.shape[0], rng)
        else:
            weights = np.broadcast_to(self.bandit.mean, (features.shape[0], features.shape[2]))
        return np.einsum("mjd,md->mj", features, weights)

    def choose(self, features: np.ndarray, explore: bool = False, rng: np.random.Generator | None = None) -> np.ndarray:
        """(M, n_nodes) bool: the nodes to activate."""
        return top_nodes(self.scores(features, explore, rng), min(self.settings.n_active, features.shape[1]))

    def save(self, path: str | Path) -> None:
        """Write settings and posterior as JSON, atomically (a checkpoint)."""
        payload = {"settings": self.settings.__dict__, "bandit": self.bandit.state(), "features": list(FEATURES)}
        write_json_atomic(path, payload)

    @classmethod
    def load(cls, path: str | Path) -> BanditScheduler:
        payload = json.loads(Path(path).read_text())
        if tuple(payload.get("features", ())) != FEATURES:
            raise ValueError(f"{path}: the scheduler was saved with features {payload.get('features')}, this code has {list(FEATURES)}")
        return cls(SchedulerSettings(**payload["settings"]), LinearThompsonBandit.from_state(payload["bandit"]))


def write_json_atomic(path: str | Path, payload: Any) -> None:
    """Write ``payload`` as JSON to ``path`` via a temporary file and a rename (never half written)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text(json.dumps(payload, indent=1))
    os.replace(temporary, path)


# -- episodes under a scheduler -------------------------------------------------------------


ChooseFn = Callable[[np.ndarray], np.ndarray]
"""(M, n_nodes, d) node features -> (M, n_nodes) bool active nodes."""


@dataclass
class ScheduledRun:
    """What :func:`run_scheduled_episodes` returns."""

    summaries: list[EpisodeSummary]
    """Each copy's episode metrics (the engine's ledger)."""
    active_nodes: np.ndarray
    """(T, M, n_nodes) bool the active nodes given to each step."""
    decisions: int
    """Decisions taken per copy, count."""
    mean_reward: float
    """Mean reward of a decision (deviation decrease minus the near-miss penalty), m."""


def decision_steps(decision_period_s: float, dt_s: float) -> int:
    """Steps per decision: ``decision_period_s / dt_s``, which must be a whole number >= 1."""
    steps = round(decision_period_s / dt_s)
    if steps < 1 or abs(steps * dt_s - decision_period_s) > 1e-9:
        raise ValueError(f"decision_period_s = {decision_period_s} must be a whole multiple (>= 1) of the step dt_s = {dt_s}")
    return int(steps)


def run_scheduled_episodes(config: SwarmConfig, seeds: Sequence[int], choose: ChooseFn, *, decision_period_s: float,
                           learn: Callable[[np.ndarray, np.ndarray], None] | None = None,
                           near_miss_penalty_m: float = 0.0, controller: Any = None) -> ScheduledRun:
    """One episode per seed, all stepped together in one vector env, the robots on ``controller``
    (default: the paper's potential-field controller) and the active nodes chosen by ``choose``
    every ``decision_period_s`` from :func:`node_features`.

    ``learn(features, rewards)``, if given, is called after every decision's period with the
    (M, d) features of the first chosen node of each copy and the (M,) rewards (m): the decrease
    of the team deviation over the period minus ``near_miss_penalty_m`` per team near-miss.

    The robots learn of a decision as the activation signal tells them under a timer: the
    ``node_active`` field of the observation they act on is the decision of this step (the env
    would report the last step's until after this one).
    """
    venv = SwarmVectorEnv(config, n_envs=len(seeds))
    try:
        return _run(venv, [int(s) for s in seeds], choose, decision_steps(decision_period_s, config.physics.dt_s),
                    learn, near_miss_penalty_m, controller)
    finally:
        venv.close()


def _run(venv: SwarmVectorEnv, seeds: list[int], choose: ChooseFn, period: int, learn: Any, penalty: float,
         controller: Any) -> ScheduledRun:
    config, layout = venv.config, venv.obs_layout
    m, n, n_nodes = venv.n_envs, venv.n_robots, config.n_nodes
    dt = config.physics.dt_s
    controller = controller or PotentialFieldController(layout, config)
    obs, info = venv.reset(seed=seeds)
    controller.reset(m * n)
    node_of_robot = venv.node_of_robot  # (M, N)
    active_column = layout.slices["node_active"].start
    current = venv.active_nodes
    waited_s = np.zeros((m, n_nodes))
    delivery = np.ones(m)
    deviation = np.asarray(info["team_deviation_m"], dtype=np.float64)
    history, rewards = [], []
    chosen_features = None
    start_deviation = deviation
    near_misses = np.zeros(m)
    for t in range(config.episode.max_cycles):
        if t % period == 0:
            if chosen_features is not None:
                reward = start_deviation - deviation - penalty * near_misses
                rewards.append(reward)
                if learn is not None:
                    learn(chosen_features, reward)
            features = node_features(layout, obs, node_of_robot, n_nodes, current, waited_s, delivery)
            current = np.asarray(choose(features), dtype=bool)
            if current.shape != (m, n_nodes):
                raise ValueError(f"the scheduler returned active nodes of shape {current.shape}; expected (n_envs, n_nodes) = {(m, n_nodes)}")
            chosen_features = features[np.arange(m), np.argmax(current, axis=1)]
            start_deviation, near_misses = deviation, np.zeros(m)
        acting = obs.copy()
        acting[..., active_column] = np.take_along_axis(current, node_of_robot, axis=1)  # the activation signal
        actions = np.asarray(controller.act(acting.reshape(m * n, -1)))
        obs, _, _, _, info = venv.step(actions.reshape(m, n, -1), active_nodes=current)
        history.append(current)
        waited_s = np.where(current, 0.0, waited_s + dt)
        delivery = np.asarray(info["team_packet_delivery_ratio"], dtype=np.float64)
        deviation = np.asarray(info["team_deviation_m"], dtype=np.float64)
        near_misses = near_misses + np.asarray(info["team_near_miss_events"], dtype=np.float64)
    if chosen_features is not None:
        reward = start_deviation - deviation - penalty * near_misses
        rewards.append(reward)
        if learn is not None:
            learn(chosen_features, reward)
    summaries = venv.episode_summaries()
    return ScheduledRun(summaries, np.array(history), len(rewards), float(np.mean(rewards)) if rewards else 0.0)


# -- training -------------------------------------------------------------------------------


def train_bandit(config: SwarmConfig, settings: SchedulerSettings, seeds: Sequence[int], *, batch: int, seed: int,
                 checkpoint: str | Path | None = None, progress: bool = False) -> tuple[BanditScheduler, list[float]]:
    """Train a :class:`BanditScheduler` on episodes from ``seeds``, ``batch`` copies at a time.

    ``seed`` seeds the Thompson draws (one ``SeedSequence``; the same seed gives the same
    scheduler, bit for bit).  With ``checkpoint`` the scheduler, the batches done and the draws'
    generator state are written after every batch (atomically) and a rerun resumes from them.
    Returns the scheduler and each batch's mean decision reward, m."""
    seeds = [int(s) for s in seeds]
    if batch < 1 or len(seeds) < batch:
        raise ValueError(f"batch = {batch} must be in 1..len(seeds) = {len(seeds)}")
    scheduler = BanditScheduler(settings)
    rng = np.random.default_rng(np.random.SeedSequence(seed))
    done, curve = 0, []
    if checkpoint is not None and Path(checkpoint).exists():
        saved = json.loads(Path(checkpoint).read_text())
        if saved["seed"] != seed or saved["seeds"] != seeds or saved["batch"] != batch or saved["settings"] != settings.__dict__:
            raise ValueError(f"{checkpoint}: a checkpoint of another training run (seed, seeds, batch or settings differ)")
        scheduler = BanditScheduler(settings, LinearThompsonBandit.from_state(saved["bandit"]))
        rng.bit_generator.state = saved["rng"]
        done, curve = saved["batches_done"], saved["curve"]
    batches = [seeds[i:i + batch] for i in range(0, len(seeds) - batch + 1, batch)]
    bar = _progress(len(batches), done, progress)
    for index in range(done, len(batches)):
        run = run_scheduled_episodes(config, batches[index], lambda f: scheduler.choose(f, explore=True, rng=rng),
                                     decision_period_s=settings.decision_period_s, learn=scheduler.bandit.update,
                                     near_miss_penalty_m=settings.near_miss_penalty_m)
        curve.append(run.mean_reward)
        if checkpoint is not None:
            write_json_atomic(checkpoint, {"seed": seed, "seeds": seeds, "batch": batch, "settings": settings.__dict__,
                                           "bandit": scheduler.bandit.state(), "rng": rng.bit_generator.state,
                                           "batches_done": index + 1, "curve": curve})
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    return scheduler, curve


def _progress(total: int, done: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=done, desc="scheduler batches", unit="batch")
