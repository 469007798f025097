"""M independent copies of the swarm, stepped together on arrays: the engine of every env.

:class:`SwarmVectorEnv` runs the stages of :mod:`swarm_env.env` (world -> sensors ->
observation -> actuation -> physics -> metrics -> reward) once per step for all M copies, on
arrays whose rows are the M N robots copy by copy (row ``m * N + i`` is robot i of copy m).
A task (``config.task``, :mod:`swarm_env.tasks`) hooks into the observation, episode-end and
reward stages; the default task runs no hook.
By default pymunk is stepped copy by copy (one space per copy, ``physics="exact"``);
``physics="shared"`` puts the copies side by side in few spaces (below).  For small swarms a step costs mostly
numpy's per-call overhead, so M copies cost far less than M envs; :class:`~swarm_env.SwarmEnv`
is this engine with M = 1 behind the PettingZoo API.  Use it where many copies run in one
process (training, evaluation sweeps)::

    venv = swarm_env.vector_env(n_envs=8, scenario="four_nodes_10")
    obs, info = venv.reset(seed=0)                          # (M, N, obs_size) float32
    obs, rewards, terminated, truncated, info = venv.step(actions)   # actions (M, N, 2 + message_dim)
    venv.reset(options={"reset_mask": terminated | truncated})       # start those copies again

Contract
--------
Copy m is the env ``SwarmEnv(config)`` reset with seed ``seeds[m]``: the same observations,
rewards and metrics, bit for bit (tested), whatever the other copies do.  ``reset(seed=s)``
seeds copy m with :func:`copy_seeds` ``(s, M)[m]``; ``reset(seed=[s0, s1, ...])`` gives the
seeds directly; ``reset()`` continues each copy's seed sequence, as ``SwarmEnv.reset()`` does.
``step`` returns observations (M, N, obs_size) float32, rewards (M, N), ``terminated`` and
``truncated`` (M,) bool, and ``info``: a dict of arrays holding what ``SwarmEnv`` puts in
``infos[agent]``, the keys of :mod:`swarm_env.infos` (``info_schema``): the reward terms
``reward_<term>``, ``slot_distance_m``, ``near_miss_events`` and ``contacts`` as (M, N) and the
``team_*`` metrics as (M,).  ``reset`` returns
``(observations, info)`` with the same info keys and dtypes (reward terms and event counts 0,
the distances and team metrics of the state after the reset; rows of copies not reset keep
their last values).  A copy whose episode ended must be reset (``reset(copies=...)`` or
``options={"reset_mask": ...}``, which leave the other copies untouched) before the next step,
unless the env autoresets (below).

Physics paths
-------------
``SwarmVectorEnv(config, M, physics=...)`` (also ``vector_env(..., physics=...)`` and
``torchrl_env(..., physics=...)``; any other value is a ValueError naming ``physics``):

- ``"exact"`` (default): one pymunk space per copy.  The contract above holds bit for bit.
- ``"shared"``: the M copies side by side in one pymunk space per 128 copies
  (:class:`~swarm_env.world.SharedWorld`, ``world.COPIES_PER_SPACE``), each copy's arena and
  robots moved to its own region of a grid with a gap between regions so that nothing of one
  copy touches another; one ``space.step`` and one batch read and write per space and substep,
  positions reported in each copy's own frame.  Deterministic: the same
  seeds and the same M give the same numbers bit for bit, in any process.  Not bit-identical
  to ``"exact"``: a body's coordinates carry its region's offset (rounded to that offset's
  precision), and the solver visits the contacts and joints of all copies in one sequence whose
  order within a copy depends on the broadphase and on earlier resets, so results differ in the
  last bits, which contacts amplify over an episode.  Per episode the numbers may therefore move;
  over many seeds their distributions agree (tested: the potential-field controller's final
  deviation, settled fraction and collisions over 32 tuning seeds).  A copy's result may also
  depend (in the last bits) on M and on the other copies' resets.  Use it where throughput
  matters more than reproducing one copy's episode exactly (training, large sweeps); keep
  ``"exact"`` for documented numbers and per-seed comparisons.  In the dynamic model the
  copies reset together share one batched low-level controller (bit for bit each copy's own),
  so ``drives[m].tracker`` is not the one in use there; ``drives[m].plant`` is.
- ``"shared_force"``: ``"shared"`` with the kinematic model driven by one bounded force and
  torque per robot and substep instead of control bodies and joints (``SharedWorld(...,
  drive="force")``; the dynamic model is ``"shared"``'s).  Deterministic as ``"shared"``, and
  the same as ``"exact"`` to rounding while no robot touches anything; in contact it is a
  different motor model (contacts slip more and last shorter: about 30 % more robot-robot
  contacts begun under the paper's controller, deviation and settled fraction unchanged within
  their intervals; docs/benchmarks.md, "Physics paths").  About half ``"shared"``'s physics
  cost.  Use it where throughput matters more than matching the exact path's contact counts.

Sensing paths
-------------
``SwarmVectorEnv(config, M, sensing=...)`` (also ``vector_env(..., sensing=...)`` and
``torchrl_env(..., sensing=...)``; any other value is a ValueError naming ``sensing``), with
any physics path:

- ``"exact"`` (default): copy m draws its sensor noise from its own generator, exactly what one
  env draws, and the angles go through numpy's float64 trigonometry.  The contract above holds
  bit for bit (with ``physics="exact"``).
- ``"fast"``: the per-step noise of all copies comes from one generator per vector env, in one
  draw per sensing block (``sensors.SENSE_BLOCK_ROWS`` robots; the blocks draw in order), float32
  uniforms and Box-Muller normals from them (``sensors.draw_shared_sensor_noise``; tails cut at
  5.77 sigma); the bearings' and the heading's wraps are arithmetic
  (``sensors.wrap_angle_fast``, equal to rounding) and the observation's sines and cosines
  float32 (numpy's SIMD loops).  The generator is seeded at every reset of all M copies from the
  copies' sensor seed sequences (``SeedSequence`` of their ``generate_state(4)`` words, so the
  copies' own draws at reset do not move); a partial reset does not reseed it: the reset copies'
  first readings and every later step continue the one stream.  Deterministic: the same seeds,
  the same M and the same calls (steps, partial resets) give the same numbers bit for bit, in
  any process (tested); with ``n_workers`` each worker's group has a stream of its own, so the
  numbers depend on the worker count too.  Not copy m of ``parallel_env`` with its seed: a
  copy's noise depends on M, on its place in the batch and on the other copies' resets (two
  copies with one seed read different noise).  Without noise (``noise=False``) it is the exact
  path to float32 rounding.  Over many seeds the statistics agree with the exact path's (tested:
  the potential-field controller's deviation, settled fraction and collisions over 32 tuning
  seeds).  Use it where throughput matters (training); keep ``"exact"`` for documented numbers
  and per-seed comparisons.  Per-copy draws left on it: the static IR rays' noise
  (``ir_static_rays`` > 0) and the shared radio channel's own draws stay per copy.

Gymnasium's vector conventions
------------------------------
:class:`SwarmVectorEnv` is a ``gymnasium.vector.VectorEnv`` whose sub-environments are the M
copies: ``num_envs`` = M; ``single_observation_space`` is one copy's ``Box`` of shape
(N, obs_size), ``single_action_space`` ``Box(-1, 1, (N, 2))`` (``MultiDiscrete([K] * N)`` with
``action_type="discrete"``: (M, N) integer indices into ``action_table``), ``observation_space`` and
``action_space`` their batched forms (M, N, ...); one robot's spaces are
``robot_observation_space`` and ``robot_action_space``.  It departs from Gymnasium where the
swarm is multi-agent: rewards are per robot, (M, N), not (M,), and info holds per-robot
columns.  So Gymnasium's vector wrappers that transform observations or actions apply
(``ClipAction``, ``RescaleAction``, ``TransformObservation``, ``DtypeObservation``, ...); those
that sum rewards per sub-environment (``RecordEpisodeStatistics``) or require the
``"next_step"`` autoreset (``NormalizeObservation``) do not.  ``close()`` ends the env.

``autoreset_mode`` (``metadata["autoreset_mode"]``): ``"disabled"`` (default: ``step`` raises
until ended copies are reset) or ``"same_step"``: a copy that ends is reset within the same
``step``, which returns the new episode's first observation; ``info["final_obs"]`` (M, N,
obs_size) holds the ended copies' last observations and ``info["final_info"]`` the step's
info, both masked by ``info["_final_obs"]`` / ``info["_final_info"]`` (M,) bool, and
``info`` itself carries the reset values in the rows of the reset copies.  ``"next_step"``
(Gymnasium's default) is refused: the copies step in lockstep, so one copy cannot skip a step
to return its reset observation.

Deprecated (the 0.1 API)
------------------------
``reset()`` used to return the observations alone and ``observation_space`` /
``action_space`` were one robot's.  ``reset`` now returns a :class:`ResetResult`, which
unpacks as ``(observations, info)``; using it as the old array (``.shape``, ``.reshape``,
``np.asarray``, ...) still works and warns (``DeprecationWarning``); only indexing follows the
tuple (``result[0]`` is every copy's observations).  Write ``obs, info = venv.reset(...)``.
For one robot's spaces use ``robot_observation_space`` / ``robot_action_space``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

import warnings

import gymnasium
import numpy as np
from gymnasium.vector import VectorEnv

from . import energy, metrics, proximity
from .activation import copy_schedule, node_slot_error_m
from .actuation import (
    Commands,
    DynamicDrive,
    action_table,
    commands_from_actions,
    discrete_actions,
    hold_backing_off,
    make_motion,
)
from .channel import make_channel
from .config import ActionType, InactiveMode, SafetyFilter, SwarmConfig, robot_type_names
from .formations import Formation, build_formation, spawn_positions
from .infos import info_schema
from .messages import MessageHistory, history_steps, message_codebook, split_actions, split_indices
from .observation import build_observations, obs_layout
from .proximity import Proximity
from .robots import robot_params, robot_type_of, slot_type_of
from .rewards import reward_terms, total_reward
from .safety import SafetyResult, cbf_filter, safety_info
from .scenarios import scenario_config
from .tasks import TaskObservation, TaskStep, checked_flags, checked_values, make_task
from .static_ir import draw_static_ir_noise, ray_ranges_m, static_ir_readings, static_ir_seed_sequence, static_scene
from .sensors import (
    Readings,
    SensorState,
    init_sensor_state,
    occlusion_geometry,
    sense_table,
    stack_sensor_states,
)
from .world import SharedWorld, World, WorldBatch

__all__ = ["AUTORESET_MODES", "PHYSICS_PATHS", "ResetResult", "SENSING_PATHS", "SwarmVectorEnv", "VectorStep", "checked_actions", "checked_indices",
           "checked_active_nodes", "copy_indices", "copy_seeds", "mask_indices", "require_running", "reset_request"]

try:  # Gymnasium >= 1.1
    from gymnasium.vector import AutoresetMode as _AutoresetMode
except ImportError:  # pragma: no cover - Gymnasium 1.0 names the modes by strings only
    _AutoresetMode = None

AUTORESET_MODES = ("disabled", "same_step")
"""The ``autoreset_mode`` values :class:`SwarmVectorEnv` supports (Gymnasium's names)."""

PHYSICS_PATHS = ("exact", "shared", "shared_force")
"""The ``physics`` values of :class:`SwarmVectorEnv`: one pymunk space per copy, or shared spaces."""

SENSING_PATHS = ("exact", "fast")
"""The ``sensing`` values of :class:`SwarmVectorEnv`: each copy's own noise stream and numpy's
float64 trigonometry (bit for bit one env's), or one stream for all copies and cheaper angle
arithmetic (see the module docstring)."""


def copy_seeds(seed: int | None, n_copies: int) -> list[int | None]:
    """Seed of each copy: word 0 of child k of ``SeedSequence(seed).spawn(n)`` (None: entropy).

    Children of one ``SeedSequence`` are independent streams, so copies never share noise, and
    neighbouring seeds (``s`` and ``s + 1``) do not share copy seeds either (unlike ``s + k``).
    """
    if seed is None:
        return [None] * n_copies
    children = np.random.SeedSequence(int(seed)).spawn(n_copies)
    return [int(c.generate_state(1, np.uint64)[0]) for c in children]


class _Snapshot(NamedTuple):
    """What the robots of some copies are and sense at one instant (rows copy by copy)."""

    positions_m: np.ndarray
    headings_rad: np.ndarray
    beacons_m: np.ndarray  # (copies, n_nodes, 2)
    slots_m: np.ndarray
    active: np.ndarray  # (rows,) bool: the robot's node is active
    active_nodes: np.ndarray  # (copies, n_nodes) bool
    proximity: Proximity
    readings: Readings
    obs: np.ndarray  # (rows, obs_size) float32


class _Measured(NamedTuple):
    """The metrics of one step, per robot (rows copy by copy) and per copy."""

    slot_distance_m: np.ndarray  # (rows,)
    path_increment_m: np.ndarray  # (rows,) path length this step
    near_miss_events: np.ndarray  # (rows,) int
    contacts: np.ndarray  # (rows,) int: robot-robot contacts begun
    team_near_miss_events: np.ndarray  # (M,) int: pair events
    team_collisions: np.ndarray  # (M,) int: pair contacts begun
    deviation_m: np.ndarray  # (M,) fixed-assignment deviation
    min_separation_m: np.ndarray  # (M,) smallest centre distance between two robots
    energy_j: np.ndarray  # (rows,) energy used in the step, J
    team_delivery_ratio: np.ndarray  # (M,) packets heard / packets sent on listed links
    team_age_s: np.ndarray  # (M,) mean packet age over the links in the tables, s


class VectorStep(NamedTuple):
    """What :meth:`SwarmVectorEnv.step` returns; unpacks as Gymnasium's five-tuple."""

    observations: np.ndarray
    """(M, N, obs_size) float32 observations after the step."""
    rewards: np.ndarray
    """(M, N) per-robot rewards."""
    terminated: np.ndarray
    """(M,) bool: the copy's episode ended on success (or by the task's termination rule)."""
    truncated: np.ndarray
    """(M,) bool: the copy's episode hit the time limit."""
    info: dict[str, np.ndarray]
    """Per-robot (M, N) and per-copy (M,) arrays, keys as in ``SwarmEnv``'s infos."""


class ResetResult(NamedTuple):
    """What :meth:`SwarmVectorEnv.reset` returns: unpacks as Gymnasium's ``(obs, info)``.

    Deprecated: the old API returned the observations alone.  Array use of the result
    (attributes such as ``.shape`` or ``.reshape``, ``np.asarray``) is forwarded to
    :attr:`observations` with a ``DeprecationWarning``; indexing is the tuple's.
    """

    observations: np.ndarray
    """(M, N, obs_size) float32 observations of every copy."""
    info: dict[str, np.ndarray]
    """The step info's keys, with the reset copies' values (see the module docstring)."""

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") or not hasattr(np.ndarray, name):
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        _warn_reset_as_array(f".{name}")
        return getattr(self.observations, name)

    def __array__(self, dtype: Any = None, copy: Any = None) -> np.ndarray:
        _warn_reset_as_array("np.asarray(...)")
        return np.asarray(self.observations, dtype=dtype)


def _warn_reset_as_array(use: str) -> None:
    warnings.warn(
        f"SwarmVectorEnv.reset() returns (observations, info) as Gymnasium's vector envs do; {use} on "
        "the result reads the observations for now, but this will stop working: write "
        "`obs, info = venv.reset(...)`",
        DeprecationWarning,
        stacklevel=3,
    )


class SwarmVectorEnv(VectorEnv):
    """M independent copies of the swarm env, stepped as one batch (see the module docstring)."""

    def __init__(
        self, config: SwarmConfig | None = None, n_envs: int = 1, *, autoreset_mode: Any = "disabled",
        physics: str = "exact", sensing: str = "exact",
    ) -> None:
        if config is None:
            config = scenario_config()
        if not isinstance(config, SwarmConfig):
            raise ValueError(f"config must be a SwarmConfig, got {type(config).__name__}")
        if isinstance(n_envs, bool) or not isinstance(n_envs, (int, np.integer)) or n_envs < 1:
            raise ValueError(f"n_envs = {n_envs!r} is invalid: must be an integer >= 1")
        if not isinstance(physics, str) or physics not in PHYSICS_PATHS:
            raise ValueError(f"physics = {physics!r} is invalid; allowed: {', '.join(map(repr, PHYSICS_PATHS))}")
        if not isinstance(sensing, str) or sensing not in SENSING_PATHS:
            raise ValueError(f"sensing = {sensing!r} is invalid; allowed: {', '.join(map(repr, SENSING_PATHS))}")
        self.config = config
        self.n_envs = int(n_envs)
        self.physics = physics
        """``"exact"`` (one pymunk space per copy), ``"shared"`` (copies side by side) or ``"shared_force"``
        (side by side, driven by bounded forces); see the module docstring."""
        self.sensing = sensing
        """``"exact"`` (copy m draws its sensor noise from its own generator, as one env does) or
        ``"fast"`` (one draw for all copies, arithmetic angle wraps, float32 sines and cosines in
        the observation); see the module docstring."""
        self._fast_sensing = sensing == "fast"
        self._noise_rng: np.random.Generator | None = None
        """``sensing="fast"``: the one generator of every copy's per-step sensor noise (seeded at
        each reset of all copies from their sensor seed sequences; a partial reset continues it)."""
        self._noise_entropy: list[np.ndarray | None] = [None] * int(n_envs)
        """``sensing="fast"``: each copy's words for the shared noise generator's seed, from its last reset."""
        self.n_robots = config.n_robots
        self._channel = make_channel(config.radio, int(n_envs))
        """The radio channel strategy (:mod:`swarm_env.channel`): ideal or shared."""
        self.obs_layout = obs_layout(config)
        self.autoreset_mode = _autoreset_mode(autoreset_mode)
        """``"disabled"`` or ``"same_step"`` (see the module docstring)."""
        self.metadata = {"autoreset_mode": _AutoresetMode[self.autoreset_mode.upper()] if _AutoresetMode else self.autoreset_mode}
        self.num_envs = self.n_envs
        """M, the number of copies (Gymnasium's name)."""
        low, high = self.obs_layout.bounds
        self.robot_observation_space = gymnasium.spaces.Box(low=low, high=high, dtype=np.float32)
        """One robot's observation space (``SwarmEnv.observation_space(agent)``)."""
        n = self.n_robots
        self.discrete = config.control.action_type is ActionType.DISCRETE
        """Each robot's action is an index into ``action_table`` (``action_type="discrete"``)."""
        self.message_dim = config.control.message_dim
        """D, the message values each robot sends in its packets (``message_dim``; docs/messages.md)."""
        self.action_table = action_table(config) if self.discrete else None
        """Discrete mode: the (K, 2) commands (forward speed m/s, turn rate rad/s) the indices name; else None."""
        self.message_codebook = (message_codebook(self.message_dim, config.control.message_levels)
                                 if self.discrete and self.message_dim else None)
        """Discrete mode with messages: the (S, D) alphabet (:func:`swarm_env.messages.message_codebook`); else None."""
        if self.discrete:
            k = self.n_actions
            self.robot_action_space = gymnasium.spaces.Discrete(k)
            self.single_action_space = gymnasium.spaces.MultiDiscrete(np.full(n, k, dtype=np.int64))
        else:
            width = self.action_width
            self.robot_action_space = gymnasium.spaces.Box(-1.0, 1.0, shape=(width,), dtype=np.float32)
            self.single_action_space = gymnasium.spaces.Box(-1.0, 1.0, shape=(n, width), dtype=np.float32)
        """One robot's action space; one copy's actions: (N, 2 + D) floats (D = ``message_dim``), or (N,)
        indices in discrete mode."""
        self.single_observation_space = gymnasium.spaces.Box(
            low=np.tile(low, (n, 1)), high=np.tile(high, (n, 1)), dtype=np.float32
        )
        """One copy's observations: (N, obs_size)."""
        self.observation_space = gymnasium.vector.utils.batch_space(self.single_observation_space, self.n_envs)
        """Every copy's observations: (M, N, obs_size)."""
        self.action_space = gymnasium.vector.utils.batch_space(self.single_action_space, self.n_envs)
        """Every copy's actions: (M, N, 2), or (M, N) indices in discrete mode."""

        self._geometry = occlusion_geometry(config.arena)
        self._static_scene = static_scene(config.arena) if config.sensors.ir_static_rays else None
        """The walls and obstacles the static IR rays read (None: no rays, ``ir_static_rays = 0``)."""
        self._keep_out = self._obstacle_circles()
        m = self.n_envs
        self._schedule = copy_schedule(config.activation, config.n_nodes, m)
        self._robot_params = robot_params(config)
        """Each robot's (N,) physical and sensing parameters (:func:`swarm_env.robot_params`)."""
        self._row_params = self._robot_params.tile(m)
        """The same tiled over the copies, once: row m N + i is robot i of copy m."""
        self._row_limits = np.stack([self._row_params.max_speed_mps, self._row_params.max_turn_rate_radps], axis=1)
        """(M N, 2) each row's (max speed m/s, max turn rate rad/s): discrete mode's table over them is the action."""
        self._spawn_pitch_diameter_m = 2.0 * float(self._robot_params.radius_m.max())
        """Start cells fit the largest body (of several types), m (exactly ``diameter_m`` with one)."""
        observed = np.full(len(robot_type_names(config)), -1, dtype=np.intp)  # config type -> observed index
        for k, name in enumerate(self.obs_layout.robot_types):
            observed[robot_type_names(config).index(name)] = k
        self._row_observed_type = np.tile(observed[robot_type_of(config)], m)
        """Each row's type as an index into ``obs_layout.robot_types`` (-1 with a single type)."""
        self._observed_of_type = observed
        """Declared type index (:func:`robot_type_names`) -> index into ``obs_layout.robot_types``."""
        self._robot_type = robot_type_of(config)
        """(N,) each robot's declared type index (the typed assignment's)."""
        self._slot_type = slot_type_of(config)
        """(N,) the declared type index each slot asks for (ANY_TYPE: any), or None (no typed slots)."""
        self._by_type = len(self.obs_layout.robot_types) > 1
        """Several types: the worlds log contact pairs and the ledger keeps the metrics by type."""
        self._external_active: np.ndarray | None = None
        """(M, n_nodes) active nodes given to the last step(), or None (the schedule decides)."""
        self._mask_sensed = np.zeros(m, dtype=bool)
        """(M,) copies whose last observation reports active nodes given to step(), not the schedule's."""
        self._energy_used_j = np.zeros(m * self.n_robots)
        """Energy each robot has used since its copy's reset, J."""
        self._seed_sequences: list[np.random.SeedSequence | None] = [None] * m
        self._worlds: list[World | None] = [None] * m
        self._world_reads = WorldBatch(drives=False)
        """Reads every copy's world in one stacked array (``physics="exact"``)."""
        self._shared_world = None if physics == "exact" else SharedWorld(
            config.robot, config.arena, config.physics, config.control.dynamics, m, self.n_robots,
            params=self._row_params, drive="force" if physics == "shared_force" else "joints",
        )
        self._pending_starts: dict[int, tuple[np.ndarray, np.ndarray, Any, Any]] = {}
        """Shared physics: each reset copy's robots, (positions, headings, masses, moments), until
        one ``reset_copies`` call places them all."""
        self._formations: list[Formation | None] = [None] * m
        self._sensor_rngs: list[np.random.Generator | None] = [None] * m
        self._static_ir_rngs: list[np.random.Generator | None] = [None] * m
        """Each copy's generator of the static IR rays' noise (a stream of its own; unused without rays)."""
        self._static_contacts = np.zeros(m * self.n_robots, dtype=np.int64)
        """(M N,) contacts with walls or obstacles begun in the last step, per robot."""
        self._motion = make_motion(config.control, config.robot, self.n_robots, config.physics, m, self._row_params)
        self._near_miss = metrics.NearMissTracker(
            m * self.n_robots, config.metrics.near_miss_m, config.metrics.near_miss_rearm_m
        )
        self._ledger = metrics.EpisodeLedger(
            m, self.n_robots, config.n_nodes, config.physics.dt_s, config.metrics.convergence_tol_m,
            **({"robot_type": observed[self._robot_type], "type_names": self.obs_layout.robot_types} if self._by_type else {}),
        )
        if self._by_type and self._shared_world is not None:
            self._shared_world.log_contact_pairs()
        self._snap: _Snapshot | None = None
        self._ended = np.ones(m, dtype=bool)
        self._step_count = np.zeros(m, dtype=np.int64)
        self._copy_of_row = np.repeat(np.arange(m, dtype=np.intp), self.n_robots)
        self._node_of_row = np.zeros(m * self.n_robots, dtype=np.intp)
        """Node of each robot's slot, rows copy by copy (set at each copy's reset)."""
        self._offsets_m = np.zeros((m * self.n_robots, 2))
        """Slot offset of each robot from its node's ghost, m."""
        self._rows = [slice(k * self.n_robots, (k + 1) * self.n_robots) for k in range(m)]
        self._task = make_task(config)
        """The task's hooks (:mod:`swarm_env.tasks`); None for the default task: no hook runs."""
        self.info_schema = info_schema(config.reward, safety_filter=config.safety.safety_filter is SafetyFilter.CBF,
                                       task_terms=() if self._task is None else self._task.reward_terms)
        """Every info key: name, dtype, per robot or per copy, what a reset writes (:mod:`swarm_env.infos`)."""
        self._info_layout = tuple((key.name, key.per_robot) for key in self.info_schema)
        """The schema's (name, per robot) pairs, read by every step's :meth:`_info`."""
        self._info_arrays: dict[str, np.ndarray] | None = None
        """The latest info (step or reset), which reset infos start from."""
        self._messages = None if not self.message_dim else MessageHistory(
            m, self.n_robots, self.message_dim,
            1 if self._channel.age_bound_s is None else history_steps(config.radio.radio_expire_s, config.physics.dt_s),
            self.obs_layout.message_age_bound_s,
        )
        """The messages sent in each copy's last steps (``message_dim`` > 0), or None."""

    @property
    def n_actions(self) -> int:
        """Discrete mode: the entries of one robot's ``Discrete``, K table rows x S message symbols
        (index ``row S + symbol``; S = 1 without messages)."""
        return len(self.action_table) * (1 if self.message_codebook is None else len(self.message_codebook))

    @property
    def action_width(self) -> int:
        """Values of one robot's continuous action: 2 motion values, then ``message_dim`` message values."""
        return 2 + self.message_dim

    # -- API -------------------------------------------------------------------------------

    def reset(
        self,
        seed: int | Sequence[int | None] | None = None,
        options: dict[str, Any] | None = None,
        *,
        copies: Sequence[int] | np.ndarray | None = None,
    ) -> ResetResult:
        """Start new episodes for ``copies`` (default: all); returns every copy's observations
        and the reset info, ``(obs, info)``.

        ``seed``: an int seeds the copies reset by :func:`copy_seeds` ``(seed, M)``, one entry
        per reset copy seeds each directly, None continues each copy's seed sequence.
        ``options={"reset_mask": mask}`` (Gymnasium's form, (M,) bool) resets the copies where
        ``mask`` is true, as ``copies=np.flatnonzero(mask)`` does; other option keys are ignored.
        """
        self._require_open()
        m = self.n_envs
        targets, seeds = reset_request(seed, options, copies, m, started=self._snap is not None)
        fresh = [self._reset_copy(copy, copy_seed) for copy, copy_seed in zip(targets, seeds)]
        if self._fast_sensing and len(targets) == m:  # a partial reset continues the stream
            self._noise_rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(
                np.concatenate(self._noise_entropy).tolist())))
        if self._shared_world is not None:
            starts = [self._pending_starts.pop(copy) for copy in targets]
            self._shared_world.reset_copies(
                targets, np.stack([s[0] for s in starts]), np.stack([s[1] for s in starts]),
                [s[2] for s in starts], [s[3] for s in starts],
            )
            self._motion.start_shared(targets)
        self._schedule.reset(targets)
        self._external_active = None  # a new episode starts on the schedule
        if len(targets) == m:
            fresh_of_copy = dict(zip(targets, fresh))
            self._sensor_state = stack_sensor_states([fresh_of_copy[k] for k in range(m)])
            self._commands = self._zero_commands(m)
            self._snap = self._sense(0, m)
            self._slot_distance = metrics.slot_distances(self._snap.positions_m, self._snap.slots_m)
        elif targets:  # reset(copies=[]) changes nothing
            rows = copy_rows(targets, self.n_robots)
            self._commands = self._commands.with_rows(rows, self._zero_commands(len(targets)))
            parts = []
            for copy, state in zip(targets, fresh):
                self._sensor_state.assign_copy(copy, state)
                parts.append(self._sense(copy, copy + 1))
            self._snap = _with_copies(self._snap, parts, targets, self.n_robots)
            slot_distance = self._slot_distance.copy()  # never in place: the last step's infos hold the old array
            slot_distance[rows] = metrics.slot_distances(self._snap.positions_m[rows], self._snap.slots_m[rows])
            self._slot_distance = slot_distance
        self._near_miss.rearm(np.isin(self._copy_of_row, targets))
        deviation, min_separation = self._start_ledger(targets)
        self._ended[targets] = False
        return ResetResult(self.observations, self._reset_info(targets, deviation, min_separation))

    def step(self, actions: np.ndarray, active_nodes: np.ndarray | None = None) -> VectorStep:
        """Advance every copy by one control period ``dt_s``; ``actions`` is (M, N, 2 + D) (D =
        ``message_dim``), or (M, N) integer indices into ``action_table`` (x the message
        alphabet's S symbols) in discrete mode.

        ``active_nodes`` (M, n_nodes) bool, if given, replaces the schedule: those nodes are
        active for this step's commands, and the observation after the step reports them (and
        the radio's TDMA slots and transmit rates follow them) until the next step decides
        again; None lets the schedule decide.

        The stages run in the order of the data flow: actuation (actions -> commands, after the
        inactive mode), physics (``substeps`` substeps of the motion model), observation
        (world -> proximity -> radio -> sensors -> observation), metrics, episode end and reward.
        """
        action_array = self._validate_actions(actions)
        external = None if active_nodes is None else self._validate_active_nodes(active_nodes)
        return self._step_checked(action_array, external)

    def _step_checked(self, action_array: np.ndarray, external: np.ndarray | None) -> VectorStep:
        """:meth:`step` on arguments already checked: (M N, 2 + D) finite float64 actions (in
        discrete mode (M N,) indices) and (M, n_nodes) bool active nodes or None, the env
        reset and no copy ended (``SwarmEnv`` checks its per-agent dicts itself and comes in
        here, so one step checks its actions once)."""
        messages = None
        if self.message_codebook is not None:  # index = table row x S + message symbol
            action_array, messages = split_indices(action_array, self.message_codebook)
        if self.discrete:  # the actuation stage's lookup; from here on the continuous path
            action_array = discrete_actions(action_array, self.action_table, self._row_limits)
        elif self._messages is not None:  # the messages ride in this step's packets (sent in _sense)
            action_array, messages = split_actions(action_array)
        self._external_active = external
        safety = None
        if self.config.safety.safety_filter is SafetyFilter.CBF:  # opt-in: the actions made safe on what the robots sensed
            safety = cbf_filter(self.obs_layout, self.observations.reshape(action_array.shape[0], -1), action_array,
                                self.config.safety, self.config.robot, self.config.sensors)
            action_array = safety.actions.astype(np.float64)
        commands = self._actuate(action_array, external)
        self._simulate(commands)
        self._step_count += 1
        if messages is not None:
            self._messages.send(messages, self._step_count)
        schedule = self._schedule  # an adaptive turn is decided on what the robots reported last
        if schedule.updates:  # (a timer's update does nothing: no time array for it)
            schedule.update(self._step_count * self.config.physics.dt_s,
                            self._sensed_node_error() if schedule.reads_node_error else None)
        before, self._snap = self._snap, self._sense(0, self.n_envs)
        measured = self._measure(before, self._snap)
        terminated, truncated = self._episode_end(measured.deviation_m)
        success, task_step = terminated, None
        if self._task is not None:  # the task's rule ends copies too; its reward terms see every end
            task_step = self._task_step(measured, success)
            terminated = success | checked_flags(self._task.terminated(task_step), self.n_envs)
            task_step = task_step._replace(terminated=terminated)
        terms, reward = self._reward(measured, success, terminated | truncated, task_step)
        self._slot_distance = measured.slot_distance_m
        self._ended |= terminated | truncated
        info = self._info_arrays = self._info(terms, measured, safety)
        obs = self.observations
        if self.autoreset_mode == "same_step" and self._ended.any():
            obs, info = self._autoreset(obs, info)
        return VectorStep(obs, reward.reshape(self.n_envs, self.n_robots), terminated, truncated, info)

    def close(self, **kwargs: Any) -> None:
        """End the env (Gymnasium's ``close``): later ``reset`` and ``step`` calls raise."""
        super().close(**kwargs)

    def _autoreset(self, obs: np.ndarray, info: dict[str, np.ndarray]) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset the copies that ended in this step (``autoreset_mode="same_step"``): their next
        episode's first observation and reset info replace theirs, the final ones move to
        ``final_obs`` / ``final_info`` (masked by ``_final_obs`` / ``_final_info``)."""
        ended = self._ended.copy()
        final_obs = np.where(ended[:, None, None], obs, np.zeros_like(obs))
        new_obs, reset_info = self.reset(copies=np.flatnonzero(ended))
        reset_info = dict(reset_info)
        reset_info.update(final_obs=final_obs, _final_obs=ended, final_info=info, _final_info=ended.copy())
        return new_obs, reset_info

    # -- the stages of a step ----------------------------------------------------------------

    def _actuate(self, action_array: np.ndarray, external: np.ndarray | None = None) -> Commands:
        """Commands from validated (M N, 2) actions; the clock has not moved since the last
        observation, so its activation flags still hold (unless ``external`` (M, n_nodes)
        active nodes replace them)."""
        cfg = self.config
        snap = self._snap
        if external is None and self._mask_sensed.any():
            # The last observation reports the mask the previous step was given; without a new
            # one the schedule decides this step's commands (at the clock of that observation).
            external = self._schedule.active(self._step_count * cfg.physics.dt_s, 0, self.n_envs)
        active = snap.active if external is None else external[self._copy_of_row, self._node_of_row]
        backing_off = None
        if cfg.activation.inactive_mode is InactiveMode.HOLD:
            readings = snap.readings
            backing_off = hold_backing_off(
                readings.nbr_range_m, readings.nbr_bearing_rad, readings.nbr_valid, cfg.activation.hold_clearance_m
            )
        stopped = energy.depleted(cfg.energy, self._energy_used_j, self._row_params.battery_capacity_j)
        self._commands = commands_from_actions(action_array, self._row_params, active, cfg.activation, backing_off, stopped)
        return self._commands

    def _simulate(self, commands: Commands) -> None:
        """The physics substeps of one control period, driven by the motion model."""
        if self._shared_world is not None:
            for substep in range(self.config.physics.substeps):
                self._motion.substep_shared(self._shared_world, commands, self._rows, self._step_count, substep)
            return
        for substep in range(self.config.physics.substeps):
            self._motion.substep(self._worlds, commands, self._rows, self._step_count, substep)

    def _measure(self, before: _Snapshot, snap: _Snapshot) -> _Measured:
        """The step's metrics from the snapshot ``before`` the step and the new one ``snap``,
        recorded in the episode ledger."""
        m, n = self.n_envs, self.n_robots
        slot_distance = metrics.slot_distances(snap.positions_m, snap.slots_m)
        step_m = snap.positions_m - before.positions_m
        # np.linalg.norm's arithmetic (x x + y y), by columns: a sum over axis 1 loops per row
        path_increment = np.sqrt(step_m[:, 0] * step_m[:, 0] + step_m[:, 1] * step_m[:, 1])
        prox = snap.proximity
        near_miss = self._near_miss.update(prox.close_pairs, prox.close_dist_m, canonical=True)
        worlds = self._worlds
        if self._shared_world is not None:
            contacts, static_contacts = self._shared_world.pop_contacts()
        else:
            popped = [world.pop_contacts() for world in worlds]
            contacts = np.concatenate([p[0] for p in popped]) if m > 1 else popped[0][0]
            static_contacts = np.concatenate([p[1] for p in popped]) if m > 1 else popped[0][1]
        self._static_contacts = static_contacts
        # np.add.reduce is what ndarray.sum runs, without its Python-level wrapper
        team_near_miss = np.add.reduce(near_miss.reshape(m, n), axis=1) // 2  # a pair event counts for both robots
        team_collisions = np.add.reduce(contacts.reshape(m, n), axis=1) // 2
        readings = snap.readings
        step_energy = energy.step_energy_j(
            self.config.energy, path_increment_m=path_increment, commanded=self._commands.normalised,
            packets_sent=readings.packets_sent, packets_received=readings.packets_received,
            dt_s=self.config.physics.dt_s,
        )
        self._energy_used_j = self._energy_used_j + step_energy
        received, offered, delivery = self._channel.team_delivery(readings, m, n)
        age = self._channel.team_age_s(readings, m)
        by_type = {"contact_pairs": self._contact_pairs(), "robot_energy_j": step_energy} if self._by_type else {}
        deviation, min_separation = self._ledger.record(
            snap.positions_m, snap.slots_m, slot_distance, path_increment, team_near_miss, team_collisions,
            prox.nearest_dist_m, energy_j=np.add.reduce(step_energy.reshape(m, n), axis=1), packets_received=received,
            packets_offered=offered, age_of_information_s=age, **by_type,
        )
        return _Measured(slot_distance, path_increment, near_miss, contacts, team_near_miss, team_collisions,
                         deviation, min_separation, step_energy, delivery, age)

    def _contact_pairs(self) -> np.ndarray:
        """(P, 2) the rows (copy by copy) of the robot-robot contacts begun in the step (several types)."""
        if self._shared_world is not None:
            return self._shared_world.pop_contact_pairs()
        if self.n_envs == 1:
            return self._worlds[0].pop_contact_pairs()
        n = self.n_robots
        pairs = [world.pop_contact_pairs() for world in self._worlds]
        return np.concatenate([p + copy * n for copy, p in enumerate(pairs) if len(p)] or [pairs[0]])

    def _episode_end(self, deviation_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(M,) terminated (success, when enabled) and truncated (time limit) flags."""
        cfg = self.config
        if cfg.episode.terminate_on_success:
            terminated = deviation_m < cfg.metrics.convergence_tol_m
        else:
            terminated = np.zeros(self.n_envs, dtype=bool)
        return terminated, self._step_count >= cfg.episode.max_cycles

    def _reward(self, measured: _Measured, success: np.ndarray, episode_end: np.ndarray,
                task_step: TaskStep | None = None) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """The reward terms by name and the (M N,) total: the engine's (``success``: (M,) the
        copies that terminated on success; ``episode_end``: (M,) the copies whose episode ends
        now, by any rule or the time limit), then the task's (``task_step``; None: no task)."""
        cfg = self.config
        terms = reward_terms(
            cfg.reward,
            slot_distance_before_m=self._slot_distance,
            slot_distance_m=measured.slot_distance_m,
            path_increment_m=measured.path_increment_m,
            near_miss_events=measured.near_miss_events,
            contacts=measured.contacts,
            energy_j=measured.energy_j,
            success=success.take(self._copy_of_row),
            dt_s=cfg.physics.dt_s,
            episode_end=episode_end.take(self._copy_of_row),
            slot_tolerance_m=cfg.metrics.convergence_tol_m,
        )
        if task_step is not None:
            names = self._task.reward_terms
            values = checked_values(self._task.rewards(task_step), names, (self.n_envs, self.n_robots), "rewards")
            terms.update((name, value.reshape(-1)) for name, value in zip(names, values))
        return terms, total_reward(cfg.reward, terms, self.n_robots)

    def _task_step(self, measured: _Measured, success: np.ndarray) -> TaskStep:
        """What the task's termination and reward hooks see after a step (read-only views)."""
        m, n, snap = self.n_envs, self.n_robots, self._snap
        return TaskStep(
            obs=_frozen(snap.obs, (m, n, -1)), layout=self.obs_layout, positions_m=_frozen(snap.positions_m, (m, n, 2)),
            headings_rad=_frozen(_wrapped(snap.headings_rad), (m, n)), slots_m=_frozen(snap.slots_m, (m, n, 2)),
            time_s=self.time_s, slot_distance_before_m=_frozen(self._slot_distance, (m, n)),
            slot_distance_m=_frozen(measured.slot_distance_m, (m, n)),
            path_increment_m=_frozen(measured.path_increment_m, (m, n)),
            near_miss_events=_frozen(measured.near_miss_events, (m, n)), contacts=_frozen(measured.contacts, (m, n)),
            energy_j=_frozen(measured.energy_j, (m, n)), team_deviation_m=_frozen(measured.deviation_m, (m,)),
            team_min_separation_m=_frozen(measured.min_separation_m, (m,)), terminated=_frozen(success, (m,)),
            dt_s=self.config.physics.dt_s,
        )

    def _observe_task(self, obs: np.ndarray, first: int, stop: int, positions: np.ndarray, headings: np.ndarray,
                      slots: np.ndarray) -> None:
        """Write the task's observation fields of copies ``first .. stop - 1`` into ``obs``
        (their rows), clipped to the fields' bounds."""
        c, n, layout = stop - first, self.n_robots, self.obs_layout
        view = TaskObservation(
            obs=_frozen(obs[:, :layout.engine_size], (c, n, -1)), layout=layout, positions_m=_frozen(positions, (c, n, 2)),
            headings_rad=_frozen(_wrapped(headings), (c, n)), slots_m=_frozen(slots, (c, n, 2)),
            time_s=self._step_count[first:stop] * self.config.physics.dt_s,
        )
        fields = self._task.observation_fields
        values = checked_values(self._task.observe(view), layout.task_names, (c, n), "observe")
        for task_field, value in zip(fields, values):
            obs[:, layout.slices[task_field.name].start] = np.clip(value.reshape(-1), task_field.low, task_field.high)

    def _info(self, terms: dict[str, np.ndarray], measured: _Measured, safety: SafetyResult | None = None
              ) -> dict[str, np.ndarray]:
        """The step's info arrays in schema order: per robot (M, N), per copy (M,); the safety
        filter's keys when it ran (``safety``)."""
        shape = (self.n_envs, self.n_robots)
        values = {_REWARD_INFO_NAME[name]: value for name, value in terms.items()}
        values.update(
            slot_distance_m=measured.slot_distance_m, near_miss_events=measured.near_miss_events,
            contacts=measured.contacts, team_deviation_m=measured.deviation_m,
            team_min_separation_m=measured.min_separation_m, team_near_miss_events=measured.team_near_miss_events,
            team_collisions=measured.team_collisions,
        )
        values.update(self._packet_energy_info(measured.team_delivery_ratio, measured.team_age_s))
        if safety is not None:
            values.update(safety_info(safety, shape))
        if len(values) != len(self.info_schema):  # a key computed here but not declared in swarm_env.infos
            raise RuntimeError(f"info keys {sorted(set(values) - set(self.info_keys))} are not in the info schema")
        return {name: values[name].reshape(shape) if per_robot else values[name] for name, per_robot in self._info_layout}

    def _packet_energy_info(self, delivery: np.ndarray, age_s: np.ndarray) -> dict[str, np.ndarray]:
        """The radio and energy keys of an info, per robot (rows copy by copy) and per copy
        (M,), from the current sensing (packets) and the energy used since each copy's reset."""
        readings = self._snap.readings
        return {
            "packets_sent": readings.packets_sent,
            "packets_received": readings.packets_received,
            "energy_j": self._energy_used_j,
            "battery_frac": energy.battery_fraction(self._energy_used_j, self._row_params.battery_capacity_j),
            "team_packet_delivery_ratio": delivery,
            "team_age_of_information_s": age_s,
            "team_energy_j": np.add.reduce(self._energy_used_j.reshape(self.n_envs, self.n_robots), axis=1),
        }

    def _start_ledger(self, copies: list[int]) -> tuple[np.ndarray, np.ndarray]:
        """Sample 0 of the reset copies' episodes, into the ledger; returns their deviation and
        minimum separation."""
        n = self.n_robots
        snap = self._snap
        rows = slice(None) if len(copies) == self.n_envs else copy_rows(copies, n)
        slot_type = None
        if self._by_type and self._slot_type is not None:  # the slots' types as the ledger's robot types index them
            asked = [self._formations[copy].slot_type_of_robot for copy in copies]
            slot_type = [np.where(kinds < 0, kinds, self._observed_of_type[kinds]) for kinds in asked]
        return self._ledger.start(
            copies, snap.positions_m[rows], snap.slots_m[rows], self._slot_distance[rows],
            snap.proximity.nearest_dist_m[rows], slot_type=slot_type,
        )

    def _reset_info(self, copies: list[int], deviation_m: np.ndarray, min_separation_m: np.ndarray) -> dict[str, np.ndarray]:
        """The reset info: the step info's keys and dtypes (the schema's); the reset copies'
        rows hold 0 for the schema's ``"zero"`` keys and the measured values of sample 0 for
        its ``"measured"`` keys (slot distances, packet counts, energy 0, team metrics); the
        other rows their latest values.  ``deviation_m`` and ``min_separation_m`` are the reset
        copies', in ``copies`` order."""
        m, n = self.n_envs, self.n_robots
        readings = self._snap.readings
        channel = self._channel
        measured = self._packet_energy_info(channel.team_delivery(readings, m, n)[2], channel.team_age_s(readings, m))
        measured["slot_distance_m"] = self._slot_distance
        started = {"team_deviation_m": deviation_m, "team_min_separation_m": min_separation_m}
        if self._info_arrays is None:
            info = {key.name: np.zeros((m, n) if key.per_robot else m, dtype=key.dtype) for key in self.info_schema}
        else:
            info = {name: value.copy() for name, value in self._info_arrays.items()}
        for key in self.info_schema:
            if key.on_reset == "zero":
                info[key.name][copies] = 0
            elif key.name in started:
                info[key.name][copies] = started[key.name]
            else:
                value = measured[key.name]
                info[key.name][copies] = value.reshape(m, n)[copies] if key.per_robot else value[copies]
        self._info_arrays = info
        return info

    def episode_summaries(self, copies: Sequence[int] | None = None) -> list[metrics.EpisodeSummary]:
        """The team metrics of each copy's episode so far, from the episode ledger (default:
        every copy); read them after the step that ended an episode, before its reset."""
        self._require_snapshot()
        targets = range(self.n_envs) if copies is None else copy_indices(copies, self.n_envs)
        return [self._ledger.summary(copy) for copy in targets]

    def episode_teams(self, copies: Sequence[int] | None = None) -> list[dict[str, float | int | bool]]:
        """The team figures of each copy's episode so far (:func:`swarm_env.metrics.episode_team`:
        its summary and its length in steps; default: every copy), what the training backends log
        under ``team/``; read them after the step that ended an episode, before its reset."""
        targets = list(range(self.n_envs)) if copies is None else copy_indices(copies, self.n_envs)
        return [metrics.episode_team(summary, int(self._step_count[copy]))
                for copy, summary in zip(targets, self.episode_summaries(targets))]

    def state(self) -> np.ndarray:
        """(M, state_size) float32: true positions, heading cos/sin and ghost positions per copy."""
        snap = self._require_snapshot()
        m = self.n_envs
        heading = snap.headings_rad.reshape(m, -1)
        return np.concatenate(
            [
                snap.positions_m.reshape(m, -1),
                np.stack([np.cos(heading), np.sin(heading)], axis=2).reshape(m, -1),
                snap.beacons_m.reshape(m, -1),
            ],
            axis=1,
        ).astype(np.float32)

    # -- read-only views -------------------------------------------------------------------

    @property
    def info_keys(self) -> tuple[str, ...]:
        """The keys of every step's and reset's ``info``, in order (``info_schema``'s)."""
        return tuple(key.name for key in self.info_schema)

    @property
    def state_size(self) -> int:
        """Width of :meth:`state`: positions (2 N), heading cos/sin (2 N), ghost positions (2 nodes)."""
        return 4 * self.n_robots + 2 * self.config.n_nodes

    @property
    def observations(self) -> np.ndarray:
        """(M, N, obs_size) float32 latest observations."""
        return self._require_snapshot().obs.reshape(self.n_envs, self.n_robots, -1)

    @property
    def ended(self) -> np.ndarray:
        """(M,) bool: copies whose episode has ended (reset them before the next step)."""
        return self._ended.copy()

    @property
    def time_s(self) -> np.ndarray:
        """(M,) simulated time since each copy's reset, s."""
        return self._step_count * self.config.physics.dt_s

    @property
    def step_count(self) -> np.ndarray:
        """(M,) env steps since each copy's reset."""
        return self._step_count.copy()

    @property
    def positions_m(self) -> np.ndarray:
        """(M, N, 2) true robot positions, m."""
        return self._by_copy(self._require_snapshot().positions_m)

    @property
    def headings_rad(self) -> np.ndarray:
        """(M, N) true headings wrapped to (-pi, pi], rad."""
        return np.angle(np.exp(1j * self._require_snapshot().headings_rad)).reshape(self.n_envs, self.n_robots)

    @property
    def slots_m(self) -> np.ndarray:
        """(M, N, 2) each robot's current target slot, m."""
        return self._by_copy(self._require_snapshot().slots_m)

    @property
    def slot_distance_m(self) -> np.ndarray:
        """(M, N) each robot's distance to its slot, m."""
        self._require_snapshot()
        return self._by_copy(self._slot_distance)

    @property
    def ghost_m(self) -> np.ndarray:
        """(M, n_nodes, 2) current ghost node / beacon positions, m."""
        return np.array(self._require_snapshot().beacons_m)

    @property
    def node_of_robot(self) -> np.ndarray:
        """(M, N) node index of each robot."""
        self._require_snapshot()
        return self._by_copy(self._node_of_row)

    @property
    def active_nodes(self) -> np.ndarray:
        """(M, n_nodes) bool: the nodes active at each copy's current time (what the robots observe)."""
        return np.array(self._require_snapshot().active_nodes, dtype=bool)

    @property
    def readings(self) -> Readings:
        """The latest sensor readings, rows copy by copy (diagnostics; policies use observations)."""
        return self._require_snapshot().readings

    @property
    def sensed_neighbours(self) -> np.ndarray:
        """(M, N, K) robots listed in each observation, as indices within the copy (-1 = empty)."""
        index = self._require_snapshot().proximity.neighbour_idx
        local = np.where(index >= 0, index - self._copy_of_row[:, None] * self.n_robots, -1)
        return local.reshape(self.n_envs, self.n_robots, -1)

    @property
    def drives(self) -> tuple[DynamicDrive | None, ...]:
        """Each copy's dynamic-model drive (see ``SwarmEnv.drive``); None in the kinematic model."""
        return self._motion.drives

    @property
    def static_contacts(self) -> np.ndarray:
        """(M, N) contacts of each robot with walls or obstacles begun in the last step (0 after a
        reset; not in the infos, which count robot-robot contacts)."""
        return self._by_copy(self._static_contacts)

    @property
    def commands(self) -> Commands:
        """The commands applied in the last step, rows copy by copy."""
        return self._commands

    # -- internals -------------------------------------------------------------------------

    def _by_copy(self, rows: np.ndarray) -> np.ndarray:
        """Values with one row per robot (rows copy by copy) as a fresh (M, N, ...) array."""
        return rows.reshape(self.n_envs, self.n_robots, *rows.shape[1:]).copy()

    def _reset_copy(self, copy: int, seed: int | None) -> SensorState:
        """Rebuild copy ``copy``'s world, formation, drive and generators, as one env's reset
        does; returns its fresh sensor state."""
        if seed is not None:
            self._seed_sequences[copy] = np.random.SeedSequence(int(seed))
        elif self._seed_sequences[copy] is None:
            self._seed_sequences[copy] = np.random.SeedSequence()
        layout_seq, sensor_seq, control_seq = self._seed_sequences[copy].spawn(3)
        layout_rng = np.random.Generator(np.random.PCG64(layout_seq))
        self._sensor_rngs[copy] = sensor_rng = np.random.Generator(np.random.PCG64(sensor_seq))
        self._channel.reset_copy(copy, sensor_seq)
        if self._fast_sensing:  # a pure function of the copy's sequence: its generator's draws do not move
            self._noise_entropy[copy] = sensor_seq.generate_state(4)
        if self._static_scene is not None:
            self._static_ir_rngs[copy] = np.random.Generator(np.random.PCG64(static_ir_seed_sequence(sensor_seq)))
        control_rng = np.random.Generator(np.random.PCG64(control_seq))

        cfg = self.config
        n = self.n_robots
        region = cfg.formation.spawn_region_m or (0.0, 0.0, cfg.arena.width_m, cfg.arena.height_m)
        positions = spawn_positions(
            n, region, self._spawn_pitch_diameter_m, cfg.formation.spawn_clearance_m, layout_rng, self._keep_out
        )
        headings = layout_rng.uniform(-np.pi, np.pi, size=n)
        self._formations[copy] = build_formation(cfg.formation.nodes, cfg.formation.assignment, positions,
                                                 self._robot_type, self._slot_type)
        masses, moments = self._motion.reset_copy(copy, control_rng)
        world = self._worlds[copy]
        if self._shared_world is not None:  # placed with the other reset copies by reset()
            self._pending_starts[copy] = (positions, headings, masses, moments)
        elif world is None:
            self._worlds[copy] = world = World(
                cfg.robot, cfg.arena, cfg.physics, cfg.control.dynamics, positions, headings, masses, moments,
                params=self._row_params.rows(self._rows[copy]),
            )
            if self._by_type:
                world.log_contact_pairs()
        else:
            world.reset(positions, headings, masses, moments)
        rows = self._rows[copy]
        self._node_of_row[rows] = self._formations[copy].node_of_robot
        self._offsets_m[rows] = self._formations[copy].offsets_m
        self._step_count[copy] = 0
        self._static_contacts[rows] = 0
        if self._messages is not None:
            self._messages.reset_copies([copy])
        used = self._energy_used_j.copy()  # never in place: the last step's infos hold the old array
        used[rows] = 0.0
        self._energy_used_j = used
        return init_sensor_state(cfg.sensors, n, sensor_rng)

    def _sense(self, first: int, stop: int) -> _Snapshot:
        """Read copies ``first .. stop - 1`` and sense them: the stages from physics to observation.

        Indices in the result count rows from copy ``first``'s first robot.
        """
        cfg = self.config
        n = self.n_robots
        # Row-wise tables of these copies (the whole batch needs no slicing: the hot path).
        whole = first == 0 and stop == self.n_envs
        rows = slice(first * n, stop * n)
        node, offsets = (self._node_of_row, self._offsets_m) if whole else (self._node_of_row[rows], self._offsets_m[rows])
        if self._shared_world is not None:
            positions, headings = self._shared_world.read_pose(first, stop)
        elif stop - first == 1:
            positions, headings = self._worlds[first].read_pose()
        elif whole:  # every copy: one stacked read (the same numbers as copy by copy)
            positions, headings = self._world_reads.read_pose(self._worlds)
        else:
            poses = [self._worlds[copy].read_pose() for copy in range(first, stop)]
            positions = np.concatenate([pose[0] for pose in poses])
            headings = np.concatenate([pose[1] for pose in poses])
        steps = self._step_count[first:stop]
        lockstep = steps.size == 1 or bool((steps == steps[0]).all())
        beacons, own_beacon, active, active_nodes, phase = self._timed(
            steps * cfg.physics.dt_s, first, stop, lockstep, node
        )
        self._mask_sensed[first:stop] = self._external_active is not None
        slots = own_beacon + offsets
        sensing = self._row_params.sensing() if whole else self._row_params.sensing().rows(rows)
        # Sense the nearest few more than the table holds; their fused ranges pick the table.
        prox = proximity.query(
            positions.reshape(stop - first, n, 2),
            cfg.sensors.n_neighbours + cfg.sensors.n_sensed_extra,
            sensing.comm_range_m,
            cfg.metrics.near_miss_rearm_m,
            self._channel.interference_range_m,
        )
        silent = energy.depleted(cfg.energy, self._energy_used_j[rows], self._row_params.battery_capacity_j[rows])
        channel = self._channel
        neighbour_idx = channel.heard_candidates(prox.neighbour_idx, silent)
        radio = channel.radio_inputs(
            first, stop, dt_s=cfg.physics.dt_s, positions_m=positions, beacons_m=beacons, robot_active=active,
            active_nodes=active_nodes, copy_of_row=self._copy_of_row[rows], node=node, silent=silent,
            step=steps, proximity=prox, robot_tx_hz=self._tx_rates_hz(rows, whole),
        )
        # The nearest sensed candidates by fused range make the table (sensors.sensed_order).
        readings, table = sense_table(
            cfg.sensors,
            self._sensor_state if whole else self._sensor_state.copies(first, stop),
            self._noise_rng if self._fast_sensing else self._sensor_rngs[first:stop],
            cfg.sensors.n_neighbours,
            positions_m=positions,
            headings_rad=headings,
            beacon_m=own_beacon,
            neighbour_idx=neighbour_idx,
            occluder_idx=prox.occluder_idx,
            robots=sensing,
            geometry=self._geometry,
            step=steps[0] if lockstep else steps,
            dt_s=cfg.physics.dt_s,
            radio=radio,
            ir_emitting=active if silent is None else active & ~silent,  # a flat battery's emitter is off
            **({"fast": True} if self._fast_sensing else {}),
        )
        # the table replaces the candidates (the constructor: a third of dataclasses.replace's cost)
        prox = Proximity(table, prox.occluder_idx, prox.close_pairs, prox.close_dist_m, prox.nearest_dist_m,
                         prox.radio_pairs)
        readings = channel.sent_readings(readings, silent)
        same_node = node.take(prox.neighbour_idx) == node[:, None]  # padding masked later
        static_rays = None
        if self._static_scene is not None:  # opt-in: IR rays to the walls and obstacles
            static_rays = self._static_rays(first, stop, positions, headings, sensing)
        obs = build_observations(
            self.obs_layout,
            readings,
            commands_normalised=self._commands.normalised if whole else self._commands.normalised[rows],
            active_robot=active,
            phase=phase,
            slot_offsets_m=offsets,
            same_node=same_node,
            **(self._observed_types(rows, prox.neighbour_idx, readings.nbr_valid) if self.obs_layout.robot_types else {}),
            static_rays=static_rays,
            **({"fast_trig": True} if self._fast_sensing else {}),
        )
        if self._messages is not None:  # what each robot heard from its table's neighbours
            self._observe_messages(obs, first, stop, int(steps[0]) if lockstep else steps, prox.neighbour_idx, readings)
        if self._task is not None:  # the task's fields, after the engine's
            self._observe_task(obs, first, stop, positions, headings, slots)
        return _Snapshot(positions, headings, beacons, slots, active, active_nodes, prox, readings, obs)

    def _observed_types(self, rows: slice, neighbour_idx: np.ndarray, listed: np.ndarray) -> dict[str, np.ndarray]:
        """Rows ``rows``' own types and their listed neighbours' (-1 in empty slots), as indices
        into ``obs_layout.robot_types``: every listed neighbour has been heard by radio (the table
        is built from its packets), so its type is known."""
        own = self._row_observed_type[rows]
        return {"robot_type": own, "nbr_type": np.where(listed, own.take(neighbour_idx), -1)}

    def _tx_rates_hz(self, rows: slice, whole: bool) -> tuple[float | np.ndarray, float | np.ndarray]:
        """Each robot's (active, inactive) packet rate of rows ``rows``, Hz (a float where all agree)."""
        rates = self._row_params.tx_rates_hz()
        return rates if whole else tuple(hz if isinstance(hz, float) else hz[rows] for hz in rates)

    def _static_rays(self, first: int, stop: int, positions: np.ndarray, headings: np.ndarray, sensing: Any
                     ) -> tuple[np.ndarray, np.ndarray]:
        """(rows, K_s) sensed ranges and validity of the static IR rays of copies ``first .. stop - 1``."""
        cfg = self.config.sensors
        k = cfg.ir_static_rays
        true_range = ray_ranges_m(self._static_scene, positions, headings, k)
        noise = draw_static_ir_noise(self._static_ir_rngs[first:stop], self.n_robots, k) if cfg.noise else None
        return static_ir_readings(cfg, true_range, noise, radius_m=sensing.radius_m,
                                  ir_min_range_m=sensing.ir_min_range_m, ir_max_range_m=sensing.ir_max_range_m)

    def _observe_messages(self, obs: np.ndarray, first: int, stop: int, steps: int | np.ndarray, sender: np.ndarray,
                          readings: Readings) -> None:
        """Write ``nbr_message`` and ``nbr_message_age_s`` of copies ``first .. stop - 1`` (at
        ``steps``: (copies,), or one int in lockstep) into ``obs`` (their rows): the messages
        their last decoded packets carried (:mod:`swarm_env.messages`)."""
        layout = self.obs_layout
        values, age_s = self._messages.received(
            first, stop, steps, sender, readings.nbr_valid, readings.nbr_age_s, self.config.physics.dt_s
        )
        obs[:, layout.slices["nbr_message"]] = values.reshape(obs.shape[0], -1)
        obs[:, layout.slices["nbr_message_age_s"]] = age_s

    def _timed(
        self, time_s: np.ndarray, first: int, stop: int, lockstep: bool, node: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, Any]:
        """What the clock decides for copies ``first .. stop - 1`` (whose robots' nodes are
        ``node``) at their times ``time_s``.

        Returns the beacons (copies, n_nodes, 2), each robot's own beacon (rows, 2), whether its
        node is active (rows,), the active nodes (copies, n_nodes) and the schedule's phase
        (rows,; one value for one copy).  Copies in ``lockstep`` (all at the same step: the
        usual case) share one evaluation of the ghost paths.  Active nodes given to ``step``
        override the schedule.
        """
        paths = self._formations[first].paths
        one_copy = stop - first == 1
        copy = None if one_copy else self._copy_of_row[first * self.n_robots : stop * self.n_robots] - first
        if lockstep:
            now_s = float(time_s[0])
            nodes_m = paths.positions(now_s)
            beacons = nodes_m[None] if time_s.size == 1 else np.repeat(nodes_m[None], time_s.size, axis=0)
            own_beacon = nodes_m.take(node, axis=0)
        else:
            beacons = np.stack([paths.positions(t) for t in time_s.tolist()])
            own_beacon = beacons[copy, node]
        active_nodes = self._schedule.active(time_s, first, stop)
        phase_of_copy = self._schedule.phase(time_s, first, stop)
        phase = phase_of_copy[0] if one_copy else np.repeat(phase_of_copy, self.n_robots)
        if self._external_active is not None:
            active_nodes = self._external_active[first:stop]
        active = active_nodes[0][node] if one_copy else active_nodes[copy, node]
        return beacons, own_beacon, active, active_nodes, phase

    def _sensed_node_error(self) -> np.ndarray:
        """(M, n_nodes) mean slot error the robots of each node observed (adaptive schedule)."""
        layout, m, n = self.obs_layout, self.n_envs, self.n_robots
        obs = self._snap.obs
        vector = np.stack([layout.get(obs, "slot_body_x_m"), layout.get(obs, "slot_body_y_m")], axis=1)
        return node_slot_error_m(
            vector.reshape(m, n, 2).astype(np.float64), layout.get(obs, "beacon_valid").reshape(m, n) > 0,
            self._node_of_row.reshape(m, n), self.config.n_nodes,
        )

    def _zero_commands(self, n_copies: int) -> Commands:
        rows = n_copies * self.n_robots
        cfg = self.config
        limits = self._row_params.rows(slice(0, rows))  # zero actions give zero commands under any limits
        return commands_from_actions(np.zeros((rows, 2)), limits, np.ones(rows, dtype=bool), cfg.activation)

    def _require_open(self) -> None:
        if self.closed:
            raise RuntimeError("this SwarmVectorEnv is closed: build a new one")

    def _require_snapshot(self) -> _Snapshot:
        if self._snap is None:
            raise RuntimeError("call reset() first")
        return self._snap

    def _validate_actions(self, actions: Any) -> np.ndarray:
        """(M N, 2) float64 actions ((M N,) intp indices in discrete mode), or ValueError naming
        the offending copies and robots."""
        self._require_open()
        if self._snap is None:
            raise RuntimeError("call reset() first")
        require_running(self._ended)
        if self.discrete:
            return checked_indices(actions, self.n_envs, self.n_robots, self.n_actions)
        return checked_actions(actions, self.n_envs, self.n_robots, self.action_width)

    def _validate_active_nodes(self, active_nodes: Any) -> np.ndarray:
        """(M, n_nodes) bool active nodes, or ValueError naming the shape or values allowed."""
        return checked_active_nodes(active_nodes, self.n_envs, self.config.n_nodes)

    def _obstacle_circles(self) -> np.ndarray:
        """(C, 3) bounding circles of the obstacles, for spawning robots clear of them."""
        circles = [
            (*o.center_xy_m, o.radius_m if o.kind.value == "circle" else 0.5 * float(np.hypot(*o.size_xy_m)))
            for o in self.config.arena.obstacles
        ]
        return np.asarray(circles, dtype=np.float64).reshape(-1, 3)


class _RewardInfoNames(dict):
    """Reward term name -> its info key ``reward_<name>``, each built once (read every step)."""

    def __missing__(self, name: str) -> str:
        key = self[name] = f"reward_{name}"
        return key


_REWARD_INFO_NAME = _RewardInfoNames()


def _wrapped(angles_rad: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi], rad (as ``headings_rad`` reports them)."""
    return np.angle(np.exp(1j * angles_rad))


def _frozen(values: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """A read-only view of ``values`` in ``shape`` (``reshape`` gives a new view object, so the
    engine's own array stays writable): a task's hook cannot write the engine's arrays."""
    view = values.reshape(shape)
    view.flags.writeable = False
    return view


def _autoreset_mode(mode: Any) -> str:
    """``autoreset_mode`` as one of :data:`AUTORESET_MODES` (a string or Gymnasium's enum)."""
    name = getattr(mode, "name", mode)  # AutoresetMode.SAME_STEP -> "SAME_STEP"
    name = name.lower() if isinstance(name, str) else name
    if name == "next_step":
        raise ValueError(
            "autoreset_mode = 'next_step' is not supported: the copies step in lockstep, so an ended copy "
            "cannot skip a step to return its reset observation; use 'same_step' (final observations in "
            "info['final_obs']) or 'disabled' (reset ended copies yourself)"
        )
    if name not in AUTORESET_MODES:
        raise ValueError(f"autoreset_mode = {mode!r} is invalid; allowed: {', '.join(AUTORESET_MODES)}")
    return name


def _check_seed(seed: object) -> None:
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0):
        raise ValueError(f"seed = {seed!r} is invalid: must be a non-negative integer or None")


# -- the checks of the API's arguments (pure: the process env runs them in its parent too) ----


def reset_request(
    seed: int | Sequence[int | None] | None,
    options: dict[str, Any] | None,
    copies: Sequence[int] | np.ndarray | None,
    n_envs: int,
    *,
    started: bool,
) -> tuple[list[int], list[int | None]]:
    """The copies ``reset(seed, options, copies=...)`` starts and each one's seed (see
    :meth:`SwarmVectorEnv.reset`), or ValueError naming the bad argument; ``started``: every
    copy has been reset before (else the reset must start them all)."""
    m = n_envs
    if options and "reset_mask" in options:
        if copies is not None:
            raise ValueError("reset: give copies= or options['reset_mask'], not both")
        copies = mask_indices(options["reset_mask"], m)
    targets = list(range(m)) if copies is None else copy_indices(copies, m)
    if not started and len(targets) != m:
        raise ValueError(f"copies = {targets}: the first reset must start all {m} copies")
    if seed is None:
        seeds: list[int | None] = [None] * len(targets)
    elif isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
        _check_seed(seed)
        all_seeds = copy_seeds(int(seed), m)
        seeds = [all_seeds[k] for k in targets]
    else:
        seeds = list(seed)  # type: ignore[arg-type]
        if len(seeds) != len(targets):
            raise ValueError(f"seed lists {len(seeds)} seeds for {len(targets)} copies to reset")
        for value in seeds:
            _check_seed(value)
    return targets, seeds


def mask_indices(mask: Any, n_envs: int) -> np.ndarray:
    """The copies where ``options['reset_mask']`` ((M,) bool) is true, or ValueError."""
    values = np.asarray(mask)
    if values.dtype != bool or values.shape != (n_envs,):
        raise ValueError(
            f"options['reset_mask'] must be a boolean array of shape (num_envs,) = ({n_envs},), "
            f"got dtype {values.dtype} and shape {values.shape}"
        )
    return np.flatnonzero(values)


def copy_indices(copies: Sequence[int] | np.ndarray, n_envs: int) -> list[int]:
    """``copies`` as a list of distinct copy indices in [0, n_envs), or ValueError."""
    values = np.asarray(copies).reshape(-1)
    if values.size == 0:
        return []
    if values.dtype == bool:
        raise ValueError("copies must list copy indices, not a boolean mask (use np.flatnonzero(mask))")
    if not np.issubdtype(values.dtype, np.integer) or np.any(values < 0) or np.any(values >= n_envs):
        raise ValueError(f"copies = {copies!r} is invalid: indices must be integers in [0, {n_envs})")
    if len(set(values.tolist())) != len(values):
        raise ValueError(f"copies = {copies!r} lists a copy twice")
    return [int(v) for v in values]


def require_running(ended: np.ndarray) -> None:
    """RuntimeError naming the copies whose episode has ended ((M,) bool), if any."""
    if ended.any():
        raise RuntimeError(
            f"copies {np.flatnonzero(ended).tolist()} have ended: reset them "
            "(reset(copies=...)) before the next step"
        )


def checked_actions(actions: Any, n_envs: int, n_robots: int, width: int = 2) -> np.ndarray:
    """(M N, W) float64 actions from (M, N, W) ``actions`` (W = ``width``: 2 motion values, then the
    messages), or ValueError naming the offending copies and robots."""
    shape = (n_envs, n_robots, width)
    try:
        stacked = np.asarray(actions, dtype=np.float64)
    except (ValueError, TypeError) as error:
        raise ValueError(f"actions must be a numeric array of shape {shape}: {error}") from None
    if stacked.shape != shape:
        detail = "2 motion values" if width == 2 else f"2 motion values + message_dim = {width - 2} message values"
        raise ValueError(f"actions have shape {stacked.shape}; expected (n_envs, n_robots, {width}) = {shape} ({detail})")
    finite = np.isfinite(stacked).all(axis=2)
    if not finite.all():
        bad = [(int(c), int(r)) for c, r in zip(*np.nonzero(~finite))]
        raise ValueError(f"actions must be finite; NaN or inf for (copy, robot) {bad}")
    return stacked.reshape(-1, width)


def checked_indices(actions: Any, n_envs: int, n_robots: int, n_entries: int) -> np.ndarray:
    """(M N,) intp discrete actions from (M, N) integer ``actions`` in [0, ``n_entries``), or
    ValueError naming the offending (copy, robot) pairs and the allowed range (a float is refused,
    even a whole one: an index is due)."""
    shape = (n_envs, n_robots)
    allowed = f"integer indices into the action table, 0..{n_entries - 1}"
    try:
        stacked = np.asarray(actions)
    except (ValueError, TypeError) as error:
        raise ValueError(f"actions must be an integer array of shape {shape} ({allowed}): {error}") from None
    if stacked.dtype.kind not in "iu":
        raise ValueError(f"actions must be {allowed} of shape (n_envs, n_robots) = {shape}, got dtype {stacked.dtype}")
    if stacked.shape != shape:
        raise ValueError(f"actions have shape {stacked.shape}; expected (n_envs, n_robots) = {shape} ({allowed})")
    outside = (stacked < 0) | (stacked >= n_entries)
    if outside.any():
        bad = [(int(c), int(r), int(stacked[c, r])) for c, r in zip(*np.nonzero(outside))]
        raise ValueError(f"actions must be {allowed}; out of range at (copy, robot, index) {bad[:10]}")
    return stacked.reshape(-1).astype(np.intp, copy=False)


def checked_active_nodes(active_nodes: Any, n_envs: int, n_nodes: int) -> np.ndarray:
    """A new (M, n_nodes) bool array of the active nodes given to ``step``, or ValueError
    naming the shape or values allowed."""
    shape = (n_envs, n_nodes)
    values = np.asarray(active_nodes)
    if values.shape != shape:
        raise ValueError(f"active_nodes has shape {values.shape}; expected (n_envs, n_nodes) = {shape}")
    if values.dtype != bool:
        if not np.issubdtype(values.dtype, np.number) or not np.isin(values, (0, 1)).all():
            raise ValueError("active_nodes must be booleans (or 0/1): one flag per copy and node")
        values = values.astype(bool)
    return values.copy()


def copy_rows(copies: Sequence[int], n_robots: int) -> np.ndarray:
    """The robot rows of ``copies`` (rows copy by copy), copy after copy in ``copies`` order."""
    return (np.asarray(copies, dtype=np.intp)[:, None] * n_robots + np.arange(n_robots)).reshape(-1)


_ROW_FIELDS = ("positions_m", "headings_rad", "slots_m", "active", "obs")
"""The snapshot's fields with one row per robot."""
_COPY_FIELDS = ("beacons_m", "active_nodes")
"""The snapshot's fields with one row per copy."""
_ROW_INDEX_FIELDS = ("neighbour_idx", "occluder_idx")
"""The proximity fields of one row per robot holding robot rows (-1 = none)."""


def _with_copies(full: _Snapshot, parts: Sequence[_Snapshot], copies: list[int], n_robots: int) -> _Snapshot:
    """``full`` with the rows of ``copies`` replaced by their one-copy snapshots ``parts`` (in
    ``copies`` order): a row write into copies of the batch arrays (never in place: the last
    step's observations and infos may be views of them); the pair lists are rebuilt."""
    rows = copy_rows(copies, n_robots)
    copy_index = np.asarray(copies, dtype=np.intp)

    def written(values: np.ndarray, index: np.ndarray, new: list[np.ndarray]) -> np.ndarray:
        merged = np.array(values)
        merged[index] = np.concatenate(new)
        return merged

    fields = {name: written(getattr(full, name), rows, [getattr(p, name) for p in parts]) for name in _ROW_FIELDS}
    fields.update({name: written(getattr(full, name), copy_index, [getattr(p, name) for p in parts])
                   for name in _COPY_FIELDS})
    old = full.proximity
    new_prox = [p.proximity for p in parts]
    row_offset = np.repeat(copy_index * n_robots, n_robots)[:, None]  # a part's row 0 is its copy's first
    shifted = {}
    for name in _ROW_INDEX_FIELDS:
        local = np.concatenate([getattr(q, name) for q in new_prox])
        shifted[name] = np.array(getattr(old, name))
        shifted[name][rows] = np.where(local >= 0, local + row_offset, local)
    pairs, pair_dist = _pairs_with_copies(
        old.close_pairs, old.close_dist_m, [q.close_pairs for q in new_prox], [q.close_dist_m for q in new_prox],
        copies, n_robots,
    )
    order = np.lexsort((pairs[:, 1], pairs[:, 0]))
    radio_pairs, _ = _pairs_with_copies(old.radio_pairs, None, [q.radio_pairs for q in new_prox], None, copies, n_robots)
    fields["proximity"] = Proximity(
        close_pairs=pairs[order],
        close_dist_m=pair_dist[order],
        nearest_dist_m=written(old.nearest_dist_m, rows, [q.nearest_dist_m for q in new_prox]),
        radio_pairs=radio_pairs,
        **shifted,
    )
    fields["readings"] = Readings(
        **{name: written(getattr(full.readings, name), rows, [getattr(p.readings, name) for p in parts])
           for name in Readings.__dataclass_fields__}
    )
    return full._replace(**fields)


def _pairs_with_copies(
    pairs: np.ndarray, values: np.ndarray | None, new_pairs: list[np.ndarray], new_values: list[np.ndarray] | None,
    copies: list[int], n_robots: int,
) -> tuple[np.ndarray, np.ndarray | None]:
    """A batch pair list (P, 2) of robot rows (and its (P,) values, or None) with the pairs of
    ``copies`` replaced by their one-copy lists ``new_pairs`` (rows local to each copy): the
    other copies' pairs in their order, then each reset copy's in ``copies`` order.  A pair never
    spans two copies, so its first robot's copy is the pair's."""
    keep = ~np.isin(pairs[:, 0] // n_robots, copies)
    shifted = [q + copy * n_robots for q, copy in zip(new_pairs, copies)]
    merged = np.concatenate([pairs[keep], *shifted])
    if values is None or new_values is None:
        return merged, None
    return merged, np.concatenate([values[keep], *new_values])
