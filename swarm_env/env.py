"""Swarm formation control as a PettingZoo ``ParallelEnv``.

This docstring is the environment's contract.

Description
-----------
N small differential-drive robots (diameter 0.11 m, top speed 0.2 m/s) move in a walled arena
simulated with pymunk, in SI units.  They are grouped into nodes; each node has a ghost node
(a beacon) and one slot per robot around it.  An activation timer lets the nodes move in
alternation (or all at once, or by an adaptive rule).  Each robot senses only its own beacon
and the robots near it, through RSSI (log-distance model, Kalman-filtered) fused with
infrared ranging, bearings and a magnetometer, all noisy; RSSI and identities travel in radio
packets over a channel that is ideal by default or shared (slotted ALOHA, TDMA).  Its neighbour
table holds the K robots with the shortest *sensed* (fused) range, nearest first, chosen from the
``K + n_sensed_extra`` nearest within radio range; on a shared channel only robots in the radio
table, so the table's order and membership carry no ground truth.  Implements the setting of
"Swarm Control of Mobile Robots Using an Alternating Signal-Based Activation Algorithm".

Agents
------
``robot_0`` ... ``robot_{N-1}``; all act at every step and none leaves before the episode ends.

Action space
------------
``Box(-1, 1, (2,), float32)`` per robot; values outside are clipped.  With
``action_type="discrete"``, ``Discrete(K)`` per robot instead: an integer index into the K rows
of ``swarm_env.action_table(config)`` ((forward speed m/s, turn rate rad/s); docs/actions.md),
which then act as the continuous commands below.  With ``message_dim = D`` > 0,
``Box(-1, 1, (2 + D,))``: indices 2 .. 1 + D are a message that rides in the robot's radio
packets (docs/messages.md); in discrete mode ``Discrete(K S)``, index ``row S + symbol`` of the
S-symbol message alphabet.

| index | meaning                     | maps to                                  |
|-------|-----------------------------|------------------------------------------|
| 0     | forward speed (fraction)    | `a0 * max_speed_mps` (0.2 m/s), reverse allowed |
| 1     | turn rate (fraction)        | `a1 * max_turn_rate_radps` (3.6 rad/s), counter-clockwise positive |

Robots of an inactive node follow ``inactive_mode``: ``"scale"`` (default) multiplies both
commands by ``inactive_command_scale`` (0.25: our choice for the paper's "smaller adjustments",
Fig. 4, not a value from the paper), ``"hold"`` stands still and only backs away from a robot
sensed closer than ``hold_clearance_m`` in front (Fig. 3, "retaining their positions"),
``"turn_only"`` turns at the scaled rate without driving.  A robot with an empty battery
(``battery_depletion``) gets zero commands.  ``step(actions, active_nodes=...)`` ((n_nodes,)
bool) replaces the schedule for one step.  With ``safety_filter="cbf"`` (off by default) the
actions first pass the control-barrier-function filter of :mod:`swarm_env.safety`, on what the
robots sensed, and ``infos[agent]`` gains ``safety_correction`` and ``safety_relaxed``
(docs/safety.md).

Observation space
-----------------
``Box(low, high, (12 + 5 K,), float32)`` on the ideal channel, ``(13 + 6 K,)`` on a shared one
(two packet-age fields added), identical for every robot; read fields by name with
``env.obs_layout`` (:class:`~swarm_env.observation.ObsLayout`).  K = ``n_neighbours`` (6).

| field                                  | width | range          | meaning                                     |
|----------------------------------------|-------|----------------|---------------------------------------------|
| `heading_sin`, `heading_cos`           | 1 + 1 | [-1, 1]        | magnetometer heading                        |
| `command_speed`, `command_turn`        | 1 + 1 | [-1, 1]        | last applied command (after activation scaling) |
| `node_active`                          | 1     | {0, 1}         | own node active now                         |
| `activation_phase`                     | 1     | [0, 1)         | elapsed fraction of the timer interval      |
| `beacon_range_m`                       | 1     | [0, R]         | fused distance to own beacon                |
| `beacon_bearing_sin`, `beacon_bearing_cos` | 1 + 1 | [-1, 1]    | relative bearing to own beacon              |
| `beacon_valid`                         | 1     | {0, 1}         | beacon within radio range                   |
| `slot_body_x_m`, `slot_body_y_m`       | 1 + 1 | [-V, V]        | estimated vector to own slot, body frame    |
| `nbr_range_m`                          | K     | [0, R]         | fused distance per neighbour, shortest first |
| `nbr_bearing_sin`, `nbr_bearing_cos`   | K + K | [-1, 1]        | relative bearing per neighbour              |
| `nbr_valid`                            | K     | {0, 1}         | neighbour slot filled                       |
| `nbr_same_node`                        | K     | {0, 1}         | neighbour in the own node                   |
| `beacon_age_s` (shared channel only)   | 1     | [0, E]         | time since the beacon's last packet         |
| `nbr_age_s` (shared channel only)      | K     | [0, E]         | time since each neighbour's last packet     |
| `static_range_m` (``ir_static_rays``)  | K_s   | [0, R]         | IR range to the wall or obstacle along each static ray (0: none) |
| `static_valid` (``ir_static_rays``)    | K_s   | {0, 1}         | the static ray holds an in-band reading     |

R = 2 x ``comm_range_m`` (noisy RSSI can over-read), V = R + the largest slot offset, E =
``radio_expire_s``; K_s = ``ir_static_rays`` (0 by default: no static-ray fields; rays at the
body-frame bearings 2 pi k / K_s, :mod:`swarm_env.static_ir`).  A task (``task=...``, :mod:`swarm_env.tasks`, docs/tasks.md) appends its own
scalar fields after these, named in ``obs_layout``; with ``message_dim = D`` > 0,
``nbr_message`` (K D) and ``nbr_message_age_s`` (K) come before them (docs/messages.md).  ``state()``
(``state_space``) is the centralised-critic view: true positions (N x 2), heading cos/sin
(N x 2) and ghost-node positions (n_nodes x 2), flattened.

Rewards
-------
Per robot, the sum of the terms in :mod:`swarm_env.rewards` (potential-based formation shaping,
own slot distance, distance travelled, energy (weight 0 by default), near-miss events, physical
collisions, success bonus) and the task's terms (none by default), optionally mixed with the
team mean.  Every term is logged in
``infos[agent]`` as ``reward_<term>``, together with the step's metrics (``slot_distance_m``,
``near_miss_events``, ``contacts``, ``packets_sent``, ``packets_received``, ``energy_j`` (used
since reset), ``battery_frac``, ``team_deviation_m``, ``team_min_separation_m``,
``team_near_miss_events``, ``team_collisions``, ``team_packet_delivery_ratio``,
``team_age_of_information_s``, ``team_energy_j``; each key's dtype, unit and reset value are
declared in :mod:`swarm_env.infos`).  ``reset`` returns infos with the same keys
and types: reward terms and event counts 0, the distances, packet counts, energy (0) and team
metrics of the starting state (TorchRL's ``PettingZooWrapper`` builds its info spec from them).

Radio and energy
----------------
``radio_mac="ideal"`` (default): every listed link is heard every step.  ``"aloha"`` / ``"tdma"``:
packets collide, weak links fail, and a neighbour unheard for ``radio_expire_s`` leaves the
table (:mod:`swarm_env.radio`).  ``ir_crosstalk_per_emitter`` > 0 (default 0): each other active
robot within IR range adds dropout and outlier probability to a reading.  Energy per robot and
step: locomotion, driving, idle and per-packet costs (:mod:`swarm_env.energy`).

Starting state
--------------
Robots start at random non-overlapping positions in the scenario's spawn region with uniform
random headings; slots are assigned by index or by the Hungarian method on those positions.

Episode end
-----------
Truncation after ``max_cycles`` steps (600 = 60 s).  With ``terminate_on_success`` the episode
terminates for all robots once the mean slot distance is below ``convergence_tol_m``; a task's
termination rule ends it too.  After
the last step ``agents`` is empty; ``step`` then raises until ``reset`` is called.

Seeding
-------
``reset(seed=s)`` seeds one ``SeedSequence`` from which independent generators for the layout,
the sensor noise and the disturbances are spawned (and, on a shared channel, the radio's from
the sensor one); ``reset()`` without a seed continues the
sequence.  No global random state is used.  Same seed, same trajectory, bit for bit.

Vector form
-----------
The stages run in :class:`swarm_env.vector.SwarmVectorEnv`, here with one copy.
``swarm_env.vector_env(n_envs=M, ...)`` steps M copies as one batch of arrays; copy m is this
env reset with its own seed, bit for bit.
"""

from __future__ import annotations

import collections
import functools
from typing import Any

import gymnasium
import numpy as np
from pettingzoo import ParallelEnv

from .actuation import Commands, DynamicDrive
from .config import SwarmConfig
from .infos import InfoKey
from .metrics import EpisodeSummary
from .robots import robot_params
from .sensors import Readings
from .vector import SwarmVectorEnv

ENV_NAME = "swarm_formation_v0"


class SwarmEnv(ParallelEnv):
    """PettingZoo parallel environment of a robot swarm keeping a formation.

    The stages run in :class:`~swarm_env.vector.SwarmVectorEnv` (here with one copy); this
    class translates between PettingZoo's per-agent dicts and its arrays.
    """

    metadata = {
        "name": ENV_NAME,
        "render_modes": ["human", "rgb_array"],
        "render_fps": 10,
        "is_parallelizable": True,
    }

    def __init__(self, config: SwarmConfig | None = None, render_mode: str | None = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode = {render_mode!r} is invalid; allowed: None, "
                + ", ".join(repr(m) for m in self.metadata["render_modes"])
            )
        self._engine = SwarmVectorEnv(config, n_envs=1)  # checks the config (None: the default)
        self.config = config = self._engine.config
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": config.render.render_fps}
        n = config.n_robots
        self.possible_agents = [f"robot_{i}" for i in range(n)]
        self.agents: list[str] = []
        self._agent_set = frozenset(self.possible_agents)
        self.obs_layout = self._engine.obs_layout
        # One space object per agent, built once: PettingZoo expects the same object every call.
        self.observation_spaces = {a: self._engine.robot_observation_space for a in self.possible_agents}
        self.action_spaces = {a: self._engine.robot_action_space for a in self.possible_agents}
        self.state_space = self._build_state_space()
        self._renderer: Any = None

    # -- PettingZoo API --------------------------------------------------------------------

    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> gymnasium.spaces.Space:
        return self.action_spaces[agent]

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict[str, Any]]]:
        """Start an episode.  Unknown ``options`` keys are ignored (PettingZoo's tests pass some)."""
        _, info = self._engine.reset(seed=[seed])
        self._trail: collections.deque[np.ndarray] = collections.deque(maxlen=self.config.render.trail_steps)
        self.agents = self.possible_agents[:]
        obs = self._observation_dict()
        infos = _agent_infos(self.agents, info, self._engine.info_schema)  # the keys and types of step's infos (reward terms 0)
        if self.render_mode == "human":
            self.render()
        return obs, infos

    def step(
        self, actions: dict[str, Any], active_nodes: Any = None
    ) -> tuple[dict, dict, dict, dict, dict]:
        """Advance the swarm by one control period ``dt_s``.

        ``active_nodes`` ((n_nodes,) bool), if given, replaces the activation schedule for this
        step, for research on learned schedules (see ``SwarmVectorEnv.step``).
        """
        if not self.agents:
            raise RuntimeError("the episode has ended (or reset() was never called): call reset() first")
        engine = self._engine
        # The actions are checked here, per agent (the engine's own check would repeat it).
        action_array = self._validate_actions(actions)
        external = None if active_nodes is None else engine._validate_active_nodes(np.asarray(active_nodes)[None])
        out = engine._step_checked(action_array, external)
        terminated, truncated = bool(out.terminated[0]), bool(out.truncated[0])
        agents = self.agents
        obs = dict(zip(self.possible_agents, out.observations[0]))
        rewards = dict(zip(agents, out.rewards[0].tolist()))
        terminations = dict.fromkeys(agents, terminated)
        truncations = dict.fromkeys(agents, truncated)
        infos = _agent_infos(agents, out.info, engine.info_schema)
        if terminated or truncated:
            self.agents = []
        if self.render_mode is not None:
            self._trail.append(self.positions_m)
            if self.render_mode == "human":
                self.render()
        return obs, rewards, terminations, truncations, infos

    def state(self) -> np.ndarray:
        """Centralised view: true positions, heading cos/sin and ghost positions, flattened."""
        return self._engine.state()[0]

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gymnasium.logger.warn("render() called without render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        engine = self._engine
        readings = engine.readings  # raises before the first reset
        from .render import Frame, Renderer

        if self._renderer is None:
            self._renderer = Renderer(self.config.render, self.config.arena, self.render_mode)
        rows, cols = np.nonzero(readings.nbr_valid)
        links = np.stack([rows, self.sensed_neighbours[rows, cols]], axis=1)
        frame = Frame(
            positions_m=self.positions_m,
            headings_rad=self.headings_rad,
            robot_radius_m=self._engine._robot_params.value("radius_m"),  # a float, or each robot's
            node_of_robot=self.node_of_robot,
            active_nodes=self.active_nodes,
            ghost_m=self.ghost_m,
            slots_m=self.slots_m,
            links=links,
            trails_m=np.array(self._trail) if self._trail else np.zeros((0, self.num_agents_total, 2)),
            time_s=self.time_s,
            step=int(engine.step_count[0]),
            title=f"{self.config.scenario} | {self.config.activation.activation.value}",
            **self._render_types(),
        )
        return self._renderer.draw(frame)

    def _render_types(self) -> dict[str, Any]:
        """The frame's ``type_names`` and ``robot_type`` with several robot types (the legend); none with one."""
        names = self._engine.obs_layout.robot_types  # the types the swarm holds, when several
        if not names:
            return {}
        return {"type_names": names, "robot_type": self._engine._row_observed_type[:self.num_agents_total]}

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # -- read-only views for evaluation, baselines and tests -------------------------------

    @property
    def num_agents_total(self) -> int:
        """N, the number of robots."""
        return len(self.possible_agents)

    @property
    def positions_m(self) -> np.ndarray:
        """(N, 2) true robot positions, m."""
        return self._engine.positions_m[0]

    @property
    def headings_rad(self) -> np.ndarray:
        """(N,) true headings wrapped to (-pi, pi], rad."""
        return self._engine.headings_rad[0]

    @property
    def slots_m(self) -> np.ndarray:
        """(N, 2) each robot's current target slot, m."""
        return self._engine.slots_m[0]

    @property
    def ghost_m(self) -> np.ndarray:
        """(n_nodes, 2) current ghost node / beacon positions, m."""
        return self._engine.ghost_m[0]

    @property
    def node_of_robot(self) -> np.ndarray:
        """(N,) node index of each robot."""
        return self._engine.node_of_robot[0]

    @property
    def active_nodes(self) -> np.ndarray:
        """(n_nodes,) bool: nodes active at the current time."""
        return self._engine.active_nodes[0]

    @property
    def time_s(self) -> float:
        """Simulated time since reset, s."""
        return float(self._engine.time_s[0])

    @property
    def readings(self) -> Readings:
        """The latest sensor readings (diagnostics; policies should use observations)."""
        return self._engine.readings

    @property
    def sensed_neighbours(self) -> np.ndarray:
        """(N, K) indices of the robots listed in each observation (-1 = empty)."""
        return self._engine.sensed_neighbours[0]

    @property
    def commands(self) -> Commands:
        """The commands applied in the last step."""
        return self._engine.commands

    def episode_summary(self) -> EpisodeSummary:
        """The team metrics of the current (or just ended) episode so far, from the engine's
        episode ledger (:class:`swarm_env.metrics.EpisodeLedger`)."""
        return self._engine.episode_summaries([0])[0]

    @property
    def drive(self) -> DynamicDrive | None:
        """The dynamic model's drive: its low-level controller (``drive.tracker``, with the RLS
        estimates), the episode's true plant parameters (``drive.plant``) and disturbances;
        None in the kinematic model.  For diagnostics: do not change it during an episode."""
        return self._engine.drives[0]

    # -- internals -------------------------------------------------------------------------

    def _observation_dict(self) -> dict[str, np.ndarray]:
        return dict(zip(self.possible_agents, self._engine.observations[0]))

    def check_action(self, agent: str, action: Any) -> None:
        """ValueError naming ``agent`` unless ``action`` is a finite (2 + D,) action (D =
        ``message_dim``), or in discrete mode an integer index into the action table (state unchanged)."""
        if self._engine.discrete:
            _check_index(agent, action, self._engine.n_actions)
            return
        shape = (self._engine.action_width,)
        try:
            array = np.asarray(action, dtype=np.float64)
        except (ValueError, TypeError):
            raise ValueError(f"the action of {agent} must be a numeric array of shape {shape}{self._width_note}, "
                             f"got {action!r:.80}") from None
        if array.shape != shape:
            raise ValueError(f"the action of {agent} must have shape {shape}{self._width_note}, got shape {array.shape}")
        if not np.all(np.isfinite(array)):
            raise ValueError(f"the action of {agent} must be finite, got {array.tolist()}")

    def _validate_actions(self, actions: dict[str, Any]) -> np.ndarray:
        """(N, 2 + D) float64 actions in agent order, or ValueError naming the offending agents."""
        if not isinstance(actions, dict):
            raise ValueError(f"actions must be a dict agent -> action, got {type(actions).__name__}")
        if len(actions) != len(self.agents) or actions.keys() != self._agent_set:
            missing = sorted(self._agent_set - actions.keys())
            unknown = sorted(map(str, actions.keys() - self._agent_set))
            raise ValueError(
                "actions must have exactly one entry per live agent; "
                f"missing: {missing or 'none'}; unknown: {unknown or 'none'}"
            )
        if self._engine.discrete:
            return self._validate_indices([actions[a] for a in self.possible_agents])
        try:
            stacked = np.asarray([actions[a] for a in self.possible_agents], dtype=np.float64)
        except (ValueError, TypeError):
            stacked = None
        width = self._engine.action_width
        if stacked is None or stacked.shape != (len(self.possible_agents), width):
            bad = [a for a in self.possible_agents if np.shape(actions[a]) != (width,)]
            raise ValueError(f"each action must have shape ({width},){self._width_note}; wrong shape for agents {bad}")
        if not np.isfinite(stacked).all():
            bad_rows = np.nonzero(~np.all(np.isfinite(stacked), axis=1))[0]
            raise ValueError(
                f"actions must be finite; NaN or inf for agents {[self.possible_agents[i] for i in bad_rows]}"
            )
        return stacked

    @property
    def _width_note(self) -> str:
        """What an action's values are, for the errors: empty without messages."""
        d = self._engine.message_dim
        return f" (2 motion values + message_dim = {d} message values)" if d else ""

    def _validate_indices(self, values: list[Any]) -> np.ndarray:
        """(N,) intp discrete actions from the agents' values in agent order, checked as one
        array; on a bad one, ValueError from :func:`_check_index` naming the first bad agent."""
        n_entries = self._engine.n_actions
        try:
            stacked = np.asarray(values)
        except (ValueError, TypeError):
            stacked = None
        if (stacked is not None and stacked.dtype.kind in "iu" and stacked.shape == (len(values),)
                and bool not in map(type, values)):  # np.asarray([1, True]) is an int array
            if ((stacked >= 0) & (stacked < n_entries)).all():
                return stacked.astype(np.intp, copy=False)
        for agent, value in zip(self.possible_agents, values):  # the error path: find whom to name
            _check_index(agent, value, n_entries)
        raise AssertionError("unreachable: some action failed the array check")  # pragma: no cover

    def _build_state_space(self) -> gymnasium.spaces.Box:
        cfg = self.config
        n, n_nodes = cfg.n_robots, cfg.n_nodes
        margin = cfg.arena.wall_thickness_m + 2.0 * float(robot_params(cfg).radius_m.max())  # the largest body
        position_low = np.tile([-margin, -margin], n)
        position_high = np.tile([cfg.arena.width_m + margin, cfg.arena.height_m + margin], n)
        # Moving beacons stay within the arena plus their slot offsets; bound them generously.
        ghost_bound = cfg.arena.diagonal_m
        low = np.concatenate([position_low, -np.ones(2 * n), np.full(2 * n_nodes, -ghost_bound)])
        high = np.concatenate([position_high, np.ones(2 * n), np.full(2 * n_nodes, cfg.arena.diagonal_m + ghost_bound)])
        return gymnasium.spaces.Box(low=low.astype(np.float32), high=high.astype(np.float32), dtype=np.float32)

    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        state["_renderer"] = None  # windows and fonts do not pickle
        return state


def _check_index(agent: str, action: Any, n_entries: int) -> None:
    """ValueError naming ``agent`` and the allowed range unless ``action`` is one integer (a
    Python or numpy integer, or a 0-d integer array) in [0, ``n_entries``)."""
    allowed = f"an integer index into the action table, 0..{n_entries - 1}"
    array = np.asarray(action) if isinstance(action, (int, np.integer, np.ndarray)) and not isinstance(action, bool) else None
    if array is None or array.dtype.kind not in "iu" or array.ndim != 0:
        raise ValueError(f"the action of {agent} must be {allowed}, got {action!r:.80}")
    if not 0 <= int(array) < n_entries:
        raise ValueError(f"the action of {agent} must be {allowed}, got {int(array)}")


SPARSE_MIN_ROBOTS = 64
"""From this many robots on, a per-robot key's values are written only into the dicts of the
robots whose value differs (bit for bit) from robot 0's, which the template already holds:
below it the numpy comparison costs more than writing every dict."""

SPARSE_MAX_FRACTION = 0.25
"""A key is written sparsely when at most this fraction of the robots differ from robot 0 (more:
the per-index writes cost more than writing every dict from one ``tolist``)."""


def _agent_infos(agents: list[str], info: dict[str, np.ndarray], schema: tuple[InfoKey, ...]) -> dict[str, dict[str, Any]]:
    """Per-agent info dicts of copy 0 of a vector-env step's ``info``, keys in ``schema``
    order: each robot's own values of the per-robot keys and its copy's of the per-copy keys,
    as Python numbers.

    Cheap at 10,000 robots: every dict is a copy of one template holding the per-copy values and
    robot 0's value of each per-robot key; a per-robot key is then written column by column
    (one ``tolist``) into every dict, or, with many robots and few of them differing from robot
    0 (a key constant over the swarm, or events such as contacts), only into those robots' dicts."""
    names, copy_keys, robot_keys = _schema_names(schema)
    columns = [info[name][0] for name in robot_keys]
    template = dict.fromkeys(names)  # schema order
    for name in copy_keys:
        template[name] = info[name][0].item()
    n_agents = len(agents)
    sparse = n_agents >= SPARSE_MIN_ROBOTS
    if sparse:
        for name, column in zip(robot_keys, columns):
            template[name] = column[0].item()
    copy_template = template.copy
    infos = {agent: copy_template() for agent in agents}
    dicts = list(infos.values())
    for name, column in zip(robot_keys, columns):
        if sparse:
            differs = _differs_from_first(column)
            n_differing = np.count_nonzero(differs)
            if n_differing <= SPARSE_MAX_FRACTION * n_agents:
                if n_differing:
                    differing = np.flatnonzero(differs)
                    for index, value in zip(differing.tolist(), column[differing].tolist()):
                        dicts[index][name] = value
                continue
        for agent_info, value in zip(dicts, column.tolist()):
            agent_info[name] = value
    return infos


def _differs_from_first(column: np.ndarray) -> np.ndarray:
    """(N,) bool: which entries of the (N,) ``column`` have other bits than entry 0 (so -0.0
    differs from 0.0, and a NaN equals a NaN of the same bits)."""
    bits = column.view(f"i{column.dtype.itemsize}") if column.dtype.kind == "f" else column
    return bits != bits[0]


@functools.lru_cache(maxsize=8)
def _schema_names(schema: tuple[InfoKey, ...]) -> tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
    """The schema's key names, its per-copy names and its per-robot names, each in schema
    order (found once per schema: read on every step)."""
    names = tuple(key.name for key in schema)
    return names, tuple(key.name for key in schema if not key.per_robot), tuple(key.name for key in schema if key.per_robot)
