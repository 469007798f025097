"""Grid v2 of the mechanisms experiment (issue 32): is it taking turns, or transmitting less?

v1 (``experiments/grids/mechanisms.yml``) found that alternating activation pays when the shared
channel saturates and inactive robots transmit a quarter as often, but it ran no simultaneous
swarm at the alternating swarm's packet rate, so "taking turns pays" could not be told from
"sending fewer packets pays".  v2 (``experiments/grids/mechanisms_v2.yml``, declared before any
of its results) runs v1's saturated and near-saturated cells with three controls:

- ``simultaneous_equal_load``: every node active, every robot transmitting at the alternating
  swarm's mean per-robot packet rate (:func:`equal_load_tx_hz`), so the channel carries what it
  carries under alternation;
- ``simultaneous_tdma``: every node active on TDMA with the same slots per step (the channel
  takes turns instead of the swarm);
- the adaptive schedule, compared with the equal-load simultaneous swarm.

"Saturated" is a property of a cell's channel load (:func:`channel_load`), not of a scenario:

    load = min(1, pi r^2 / A) * dt * (sum of the packet rates of the robots and beacons) / S

transmitters per slot within a receiver's interference range: r the interference range, A the
arena's area (the share of the arena within range of a receiver, for a swarm spread over it),
dt the step, S the slots per step; the rates are the mean rates of the cell's schedule (active
robots ``radio_active_tx_hz``, inactive ones ``radio_inactive_tx_hz``, a fraction 1 / n_nodes of
the robots active under alternating and adaptive schedules, all under simultaneous activation;
beacons count when they share the channel).  ALOHA delivers a packet with probability about
exp(-load), so 2 transmitters per slot deliver about 14 %, 4 about 2 % (v1 measured 6 % and
0.5 %: the two cells' neighbours are clustered).  The grid file's ``saturation`` block gives the
thresholds; the groups of v2 are exactly v1's (scenario, horizon, channel) whose simultaneous
swarm's load reaches ``near_saturated_at`` (:func:`load_grid_v2` checks it).

``swarm-eval mechanisms --grid experiments/grids/mechanisms_v2.yml --dry-run`` lists its cells
with their loads, its declared tests and the machine hours they are estimated to take
(:func:`dry_run_text`); without ``--dry-run`` it runs the grid (``--workers``, ``--cache DIR`` to
resume a killed run, ``--ray-address``) and writes ``--json`` and ``--markdown`` atomically.  The
report's format was fixed before any result: :func:`experiments.mechanisms.run_grid_v2` (the
declared tests with their p-values and Benjamini-Hochberg over them, success with Newcombe's
paired interval) and :func:`format_markdown_v2` (with v1's success fractions re-reported,
:func:`v1_success_markdown`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from swarm_env.config import SwarmConfig
from swarm_env.metrics import EPISODE_METRICS as REGISTRY

from .configs import build_config
from .policies import policy_spec_error
from .seeds import seed_range_use, seeds_block
from .stats import newcombe_paired_ci95

DEFAULT_GRID_V2 = Path(__file__).parent / "grids" / "mechanisms_v2.yml"
ACTIVE_TX_HZ = 10.0
"""Packet rate of an active robot, Hz (v1's)."""
CPU_S_PER_ROBOT_STEP = 1201.9 / 32_400_000
"""CPU seconds per robot and step of an episode, measured by grid v2's own run (1,201.9 CPU-s for
its 1,980 episodes, 32.4 M robot-steps: ``cpu_s`` in docs/results/mechanisms_v2.json; 37 CPU-us;
v1's run on the engine of its day took 130): the cost model of :func:`estimated_hours`."""
SCHEDULES = ("simultaneous", "simultaneous_equal_load", "simultaneous_tdma", "alternating", "adaptive")
"""The schedules of a v2 group: the baseline, the two controls, the two compared schedules."""
WITH_INACTIVE_ROBOTS = ("alternating", "adaptive")
"""Schedules that have inactive robots (one cell per inactive mode); the others run once per group."""
ENDPOINTS = tuple(REGISTRY[name].key for name in (
    "convergence_time_s", "deviation_m", "distance_travelled_m", "near_miss_events", "energy_j"))
"""The primary endpoints that v2 must declare (``endpoints.primary``): the per-episode keys
(:attr:`swarm_env.metrics.EpisodeMetric.key`) of these registry metrics."""


# -- channel load ---------------------------------------------------------------------------


def channel_load(packets_per_step: float, slots_per_step: int, interference_range_m: float, arena_area_m2: float) -> float:
    """Transmitters per slot within a receiver's interference range (see the module docstring):
    ``min(1, pi r^2 / A) * packets_per_step / slots_per_step``.

    ``packets_per_step``: mean packets sent per step by the whole swarm and its beacons;
    ``slots_per_step``: S; ``interference_range_m``: r, m; ``arena_area_m2``: A, m^2."""
    if not (packets_per_step >= 0 and slots_per_step >= 1 and interference_range_m > 0 and arena_area_m2 > 0):
        raise ValueError(f"channel_load: need packets_per_step >= 0, slots_per_step >= 1, interference_range_m > 0, "
                         f"arena_area_m2 > 0; got {packets_per_step}, {slots_per_step}, {interference_range_m}, {arena_area_m2}")
    share_in_range = min(1.0, math.pi * interference_range_m**2 / arena_area_m2)
    return share_in_range * packets_per_step / slots_per_step


def mean_active_fraction(config: SwarmConfig) -> float:
    """Mean share of the robots whose node is active: 1 under simultaneous activation, 1 / n_nodes
    under a schedule that activates one node at a time (alternating, adaptive; the adaptive
    schedule's turns differ in length, so this is its mean only when they even out)."""
    activation = str(getattr(config.activation.activation, "value", config.activation.activation))
    return 1.0 if activation == "simultaneous" else 1.0 / config.formation.n_nodes


def packets_per_step(config: SwarmConfig) -> float:
    """Mean packets per step of ``config``'s robots and beacons (beacons when they share the channel)."""
    radio, dt = config.radio, config.physics.dt_s
    active = mean_active_fraction(config)
    robots_hz = config.formation.n_robots * (active * radio.radio_active_tx_hz + (1 - active) * radio.radio_inactive_tx_hz)
    beacons_hz = config.formation.n_nodes * radio.radio_beacon_tx_hz if radio.radio_beacons_share_channel else 0.0
    # at most one packet per step and sender: a rate above 1 / dt sends every step
    cap = 1.0 / dt
    robots_hz = config.formation.n_robots * min(robots_hz / config.formation.n_robots, cap)
    return dt * (robots_hz + min(beacons_hz, config.formation.n_nodes * cap))


def config_channel_load(config: SwarmConfig) -> float | None:
    """:func:`channel_load` of ``config``; None on the ideal channel (it has no slots to share)."""
    radio = config.radio
    if str(getattr(radio.radio_mac, "value", radio.radio_mac)) == "ideal":
        return None
    arena = config.arena
    return channel_load(packets_per_step(config), radio.radio_slots_per_step, radio.radio_interference_range_m,
                        arena.width_m * arena.height_m)


def equal_load_tx_hz(n_nodes: int, inactive_duty: float, active_tx_hz: float = ACTIVE_TX_HZ) -> float:
    """Per-robot packet rate at which a simultaneous swarm loads the channel as an alternating one
    does: ``active_tx_hz * (1 / n_nodes + (1 - 1 / n_nodes) * inactive_duty)``, Hz (one node of
    ``n_nodes`` active at a time, inactive robots at ``inactive_duty`` of the active rate)."""
    if n_nodes < 1 or not 0.0 <= inactive_duty <= 1.0:
        raise ValueError(f"equal_load_tx_hz: need n_nodes >= 1 and inactive_duty in [0, 1], got {n_nodes}, {inactive_duty}")
    return active_tx_hz * (1.0 / n_nodes + (1.0 - 1.0 / n_nodes) * inactive_duty)


def regime(load: float | None, saturated_at: float, near_saturated_at: float) -> str:
    """``"saturated"``, ``"near-saturated"`` or ``"unsaturated"`` (``"ideal"`` for None) by load."""
    if load is None:
        return "ideal"
    return "saturated" if load >= saturated_at else "near-saturated" if load >= near_saturated_at else "unsaturated"


# -- the declared grid ----------------------------------------------------------------------


@dataclass(frozen=True)
class CellV2:
    """One configuration of grid v2."""

    scenario: str
    horizon_s: float
    channel: str
    """The group's ALOHA channel (the TDMA control runs on its ``tdma`` twin)."""
    schedule: str
    inactive_mode: str | None
    """None for the schedules without inactive robots."""


@dataclass(frozen=True)
class DeclaredTest:
    """One declared comparison: ``compared - baseline`` in a group, per inactive mode of
    ``compared`` (None when neither has inactive robots), on every primary endpoint."""

    scenario: str
    horizon_s: float
    channel: str
    compared: str
    baseline: str
    inactive_mode: str | None


@dataclass(frozen=True)
class MechanismsGridV2:
    """Grid v2 as declared in its YAML file."""

    path: str
    policy: str
    seeds: range
    groups: tuple[tuple[str, float, str], ...]
    """(scenario, horizon_s, channel) of every group."""
    channels: dict[str, dict[str, Any]]
    tdma_twin: dict[str, str]
    """ALOHA channel -> the TDMA channel of the same slots (``controls.simultaneous_tdma``)."""
    inactive_modes: dict[str, dict[str, Any]]
    duty: float
    tests: tuple[tuple[str, str], ...]
    """(compared, baseline) schedules."""
    primary: tuple[str, ...]
    secondary: tuple[str, ...]
    q: float
    saturated_at: float
    near_saturated_at: float

    def cells(self) -> list[CellV2]:
        cells = []
        for scenario, horizon, channel in self.groups:
            for schedule in SCHEDULES:
                modes = list(self.inactive_modes) if schedule in WITH_INACTIVE_ROBOTS else [None]
                cells += [CellV2(scenario, horizon, channel, schedule, mode) for mode in modes]
        return cells

    def config(self, cell: CellV2) -> SwarmConfig:
        dt_s = build_config(cell.scenario).physics.dt_s
        n_nodes = build_config(cell.scenario).formation.n_nodes
        channel = self.tdma_twin[cell.channel] if cell.schedule == "simultaneous_tdma" else cell.channel
        activation = cell.schedule if cell.schedule in WITH_INACTIVE_ROBOTS else "simultaneous"
        tx_hz = equal_load_tx_hz(n_nodes, self.duty) if cell.schedule == "simultaneous_equal_load" else ACTIVE_TX_HZ
        overrides: list[tuple[str, Any]] = [
            ("max_cycles", int(round(cell.horizon_s / dt_s))),
            ("activation", activation),
            ("radio_active_tx_hz", tx_hz),
            ("radio_inactive_tx_hz", ACTIVE_TX_HZ * self.duty),
            *self.channels[channel].items(),
            *(self.inactive_modes[cell.inactive_mode].items() if cell.inactive_mode else ()),
        ]
        return build_config(cell.scenario, overrides)

    def declared_tests(self) -> list[DeclaredTest]:
        tests = []
        for scenario, horizon, channel in self.groups:
            for compared, baseline in self.tests:
                modes = list(self.inactive_modes) if compared in WITH_INACTIVE_ROBOTS else [None]
                tests += [DeclaredTest(scenario, horizon, channel, compared, baseline, mode) for mode in modes]
        return tests


def _fail(where: str, message: str) -> None:
    raise ValueError(f"{where}: {message}")


def load_grid_v2(path: str | Path = DEFAULT_GRID_V2) -> MechanismsGridV2:
    """Read and check a v2 grid file; ``ValueError`` naming the key and what is allowed.

    Besides the shape, it checks the declaration against its own rule: the listed groups must be
    exactly the candidates (``candidates``: v1's scenarios and shared channels) whose simultaneous
    swarm's :func:`config_channel_load` reaches ``saturation.near_saturated_at``."""
    where = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{where}: cannot read the grid: {exc}") from exc
    required = ("version", "policy", "seeds", "saturation", "candidates", "groups", "channels", "controls",
                "inactive_modes", "inactive_tx_duty", "tests", "endpoints", "multiplicity")
    if not isinstance(data, dict):
        _fail(where, f"expected a mapping with keys {list(required)}")
    missing = [key for key in required if key not in data]
    if missing:
        _fail(where, f"missing key(s) {missing}")
    if data["version"] != 2:
        _fail(where, f"version: {data['version']!r}, expected 2")
    problem = policy_spec_error(str(data["policy"]))
    if problem:
        _fail(where, f"policy: {problem}")
    seeds = seeds_block(data["seeds"], f"{where}: seeds", min_count=2)
    sat = data["saturation"]
    if not (isinstance(sat, dict) and {"saturated_at", "near_saturated_at"} <= set(sat)
            and 0 < float(sat["near_saturated_at"]) <= float(sat["saturated_at"])):
        _fail(where, "saturation must give 0 < near_saturated_at <= saturated_at (transmitters per slot)")
    for key in ("channels", "inactive_modes"):
        if not isinstance(data[key], dict) or not data[key] or not all(isinstance(v, dict) for v in data[key].values()):
            _fail(where, f"{key} must map names to config overrides")
    channels = dict(data["channels"])
    twin = (data["controls"] or {}).get("simultaneous_tdma")
    if not isinstance(twin, dict) or not all(k in channels and v in channels for k, v in twin.items()):
        _fail(where, "controls.simultaneous_tdma must map each group channel to a TDMA channel of channels")
    for aloha, tdma in twin.items():
        if channels[tdma].get("radio_mac") != "tdma" or channels[tdma].get("radio_slots_per_step") != channels[aloha].get("radio_slots_per_step"):
            _fail(where, f"controls.simultaneous_tdma: {tdma} must be radio_mac tdma with {aloha}'s radio_slots_per_step")
    duty = float(data["inactive_tx_duty"])
    if not 0.0 <= duty < 1.0:
        _fail(where, f"inactive_tx_duty: {duty} must be in [0, 1) (at 1 the equal-load control is the baseline)")
    tests = []
    for entry in data["tests"] or []:
        if not (isinstance(entry, dict) and set(entry) == {"compared", "baseline"}
                and entry["compared"] in SCHEDULES and entry["baseline"] in SCHEDULES and entry["compared"] != entry["baseline"]):
            _fail(where, f"each test must be {{compared: S, baseline: S}} with two different schedules of {list(SCHEDULES)}, got {entry!r}")
        tests.append((entry["compared"], entry["baseline"]))
    endpoints = data["endpoints"]
    primary = tuple((endpoints or {}).get("primary") or ())
    if set(primary) != set(ENDPOINTS):
        _fail(where, f"endpoints.primary must be {list(ENDPOINTS)}, got {list(primary)}")
    multiplicity = data["multiplicity"]
    if not (isinstance(multiplicity, dict) and multiplicity.get("method") == "benjamini-hochberg"
            and 0 < float(multiplicity.get("q", 0)) < 1):
        _fail(where, "multiplicity must be {method: benjamini-hochberg, q: Q in (0, 1), ...}")
    groups = []
    for entry in data["groups"] or []:
        if not (isinstance(entry, dict) and {"scenario", "horizon_s", "channel"} <= set(entry) and entry["channel"] in twin):
            _fail(where, f"each group must be {{scenario, horizon_s, channel}} with a channel of controls.simultaneous_tdma, got {entry!r}")
        groups.append((str(entry["scenario"]), float(entry["horizon_s"]), str(entry["channel"])))
    grid = MechanismsGridV2(
        path=where, policy=str(data["policy"]), seeds=seeds, groups=tuple(groups), channels=channels, tdma_twin=dict(twin),
        inactive_modes=dict(data["inactive_modes"]), duty=duty, tests=tuple(tests), primary=primary,
        secondary=tuple(endpoints.get("secondary") or ()), q=float(multiplicity["q"]),
        saturated_at=float(sat["saturated_at"]), near_saturated_at=float(sat["near_saturated_at"]),
    )
    selected = _selected_by_rule(grid, data["candidates"], where)
    if sorted(selected) != sorted(grid.groups):
        _fail(where, f"groups {sorted(grid.groups)} are not the candidates whose simultaneous load reaches "
                     f"near_saturated_at = {grid.near_saturated_at}: {sorted(selected)}")
    return check_cell_configs(grid, where)


def check_cell_configs(grid: Any, where: str) -> Any:
    """``grid`` (v1 or v2) once every cell's config is valid, before anything runs; else
    ValueError naming the grid file and the cell."""
    for cell in grid.cells():
        try:
            grid.config(cell)
        except ValueError as exc:
            raise ValueError(f"{where}: cell {cell}: {exc}") from exc
    return grid


def _selected_by_rule(grid: MechanismsGridV2, candidates: Any, where: str) -> list[tuple[str, float, str]]:
    if not (isinstance(candidates, dict) and candidates.get("scenarios") and candidates.get("channels")):
        _fail(where, "candidates must list scenarios ({scenario, horizon_s}) and channels (names in channels)")
    selected = []
    for entry in candidates["scenarios"]:
        for channel in candidates["channels"]:
            if channel not in grid.channels:
                _fail(where, f"candidates.channels: {channel!r} is not in channels")
            cell = CellV2(str(entry["scenario"]), float(entry["horizon_s"]), channel, "simultaneous", None)
            config = build_config(cell.scenario, [("activation", "simultaneous"), *grid.channels[channel].items()])
            load = config_channel_load(config)
            if load is not None and load >= grid.near_saturated_at:
                selected.append((cell.scenario, cell.horizon_s, channel))
    return selected


# -- what it costs, and the dry run ---------------------------------------------------------


def grid_version(path: str | Path) -> int:
    """The ``version`` a grid file declares (1 when it declares none, as v1's file does);
    ``ValueError`` when it cannot be read."""
    try:
        data = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the grid: {exc}") from exc
    version = data.get("version", 1) if isinstance(data, dict) else 1
    if version not in (1, 2):
        raise ValueError(f"{path}: version: {version!r}, expected 1 (or absent) or 2")
    return int(version)


def estimated_cpu_s(config: SwarmConfig, episodes: int) -> float:
    """CPU seconds of ``episodes`` episodes of ``config`` by :data:`CPU_S_PER_ROBOT_STEP`."""
    return CPU_S_PER_ROBOT_STEP * episodes * config.episode.max_cycles * config.formation.n_robots


def estimated_hours(grid: MechanismsGridV2, workers: int = 2) -> float:
    """Wall hours of the whole grid with ``workers`` workers (CPU time / workers; no cell is cached)."""
    total = sum(estimated_cpu_s(grid.config(cell), len(grid.seeds)) for cell in grid.cells())
    return total / workers / 3600.0


def dry_run_text_v1(grid: Any, workers: int = 2) -> str:
    """A v1 grid's (:class:`experiments.mechanisms.MechanismsGrid`) cells with their channel load,
    and its estimated cost; v1 declared no tests (its report compares every cell)."""
    lines = [f"grid v1: policy {grid.policy}, seeds {grid.seeds.start}-{grid.seeds.stop - 1}", "",
             "cells (scenario, horizon, channel, duty, inactive mode, schedule: load):"]
    total = 0.0
    for cell in grid.cells():
        config = grid.config(cell)
        load = config_channel_load(config)
        total += estimated_cpu_s(config, len(grid.seeds))
        lines.append(f"  {cell.scenario} {cell.horizon_s:g} s {cell.channel} {cell.duty:g} {cell.inactive_mode} {cell.schedule}: "
                     f"load {'-' if load is None else f'{load:.2f}'}")
    lines += ["", f"{len(grid.cells())} cells x {len(grid.seeds)} seeds; estimated {total / workers / 3600:.2f} h of wall "
              f"time with {workers} worker(s) ({total / 3600:.2f} CPU-h)"]
    return "\n".join(lines) + "\n"


def dry_run_text(grid: MechanismsGridV2, workers: int = 2) -> str:
    """The grid's cells with their channel load and regime, its declared tests, and its cost."""
    seeds = f"{grid.seeds.start}-{grid.seeds.stop - 1} ({seed_range_use(grid.seeds.start, grid.seeds.stop - 1)})"
    lines = [f"grid v2 {grid.path}: policy {grid.policy}, seeds {seeds}",
             f"saturated: load >= {grid.saturated_at:g}, near-saturated: load >= {grid.near_saturated_at:g} transmitters "
             "per slot within the interference range", "",
             "cells (scenario, horizon, channel, schedule, inactive mode: load, regime):"]
    for cell in grid.cells():
        config = grid.config(cell)
        load = config_channel_load(config)
        channel = grid.tdma_twin[cell.channel] if cell.schedule == "simultaneous_tdma" else cell.channel
        lines.append(f"  {cell.scenario} {cell.horizon_s:g} s {channel} {cell.schedule} {cell.inactive_mode or '-'}: "
                     f"load {load:.2f}, {regime(load, grid.saturated_at, grid.near_saturated_at)}")
    tests = grid.declared_tests()
    lines += ["", f"declared tests (compared - baseline, on {len(grid.primary)} primary endpoints {', '.join(grid.primary)}):"]
    lines += [f"  {t.scenario} {t.horizon_s:g} s {t.channel}: {t.compared} - {t.baseline} {t.inactive_mode or ''}".rstrip()
              for t in tests]
    lines += ["", f"{len(grid.cells())} cells x {len(grid.seeds)} seeds; {len(tests)} comparisons x {len(grid.primary)} "
              f"endpoints = {len(tests) * len(grid.primary)} tests under Benjamini-Hochberg, q = {grid.q:g}"
              f" (secondary, not in the family: {', '.join(grid.secondary) or 'none'})",
              f"estimated {estimated_hours(grid, workers):.2f} h of wall time with {workers} worker(s) "
              f"({estimated_hours(grid, 1):.2f} CPU-h at {CPU_S_PER_ROBOT_STEP * 1e6:.0f} CPU-us per robot-step, grid v2's measured rate)"]
    return "\n".join(lines) + "\n"


# -- v1's success fractions, re-reported with Newcombe intervals ----------------------------


def paired_table_from_v1(difference: dict[str, Any], n_compared: int, n_baseline: int) -> tuple[int, int, int, int]:
    """The paired 2 x 2 table (both, compared only, baseline only, neither) of a v1 success
    difference, recovered from what v1's JSON kept: the mean and t-interval of the per-seed
    differences (each -1, 0 or 1) and each cell's settled count.  The t-interval's half-width
    ``t_{0.975, n-1} s / sqrt(n)`` gives the variance ``s^2 = (b + c - n m^2) / (n - 1)``, so the
    discordant count ``b + c``; the mean gives ``b - c``; the counts give the rest.  ``ValueError``
    when the numbers admit no table (they do not come from one)."""
    from scipy.stats import t as student_t

    n = int(difference["n"])
    mean = float(difference["mean"])
    low, high = difference["ci95"]
    if n < 2:
        raise ValueError(f"paired_table_from_v1: n = {n}: need 2 seeds or more")
    s = (high - low) / 2 * math.sqrt(n) / float(student_t.ppf(0.975, n - 1))
    discordant = (n - 1) * s**2 + n * mean**2
    b_minus_c = n_compared - n_baseline
    b_plus_c = round(discordant)
    if abs(discordant - b_plus_c) > 1e-6 or abs(mean * n - b_minus_c) > 1e-6 or (b_plus_c - b_minus_c) % 2:
        raise ValueError(f"paired_table_from_v1: no 2 x 2 table gives mean {mean}, [{low}, {high}], counts {n_compared}, {n_baseline}")
    b, c = (b_plus_c + b_minus_c) // 2, (b_plus_c - b_minus_c) // 2
    a, d = n_compared - b, n - n_compared - c
    if min(a, b, c, d) < 0:
        raise ValueError(f"paired_table_from_v1: negative count in ({a}, {b}, {c}, {d})")
    return a, b, c, d


def v1_success_rows(report: dict[str, Any]) -> list[dict[str, Any]]:
    """Every success difference of v1's report with its t-interval as published and Newcombe's
    paired interval (:func:`experiments.stats.newcombe_paired_ci95`) from the recovered table."""
    settled = {(c["scenario"], c["horizon_s"], c["channel"], c["inactive_mode"], c["duty"], c["schedule"]):
               c["convergence"]["success_rate"]["n_converged"] for c in report["cells"]}
    first_mode = next(iter(report["grid"]["inactive_modes"]))
    first_duty = report["grid"]["inactive_tx_duty"][0]
    rows = []
    for comp in report["comparisons"]:
        key = (comp["scenario"], comp["horizon_s"], comp["channel"])
        mine = settled[(*key, comp["inactive_mode"], comp["duty"], comp["schedule"])]
        base = settled[(*key, first_mode, first_duty, comp["versus"])]
        block = comp["difference"]["success"]
        table = paired_table_from_v1(block, mine, base)
        difference, low, high = newcombe_paired_ci95(*table)
        rows.append({**{k: comp[k] for k in ("scenario", "horizon_s", "channel", "duty", "inactive_mode", "schedule")},
                     "n": block["n"], "settled": (mine, base), "table": table, "t_ci95": tuple(block["ci95"]),
                     "difference": difference, "newcombe_ci95": (low, high),
                     "significant_t": block["significant"], "significant_newcombe": low > 0 or high < 0})
    return rows


def v1_success_markdown(report: dict[str, Any]) -> str:
    """The v2 report's section on v1's success fractions: the t-interval v1 published beside
    Newcombe's paired interval, per comparison."""
    rows = v1_success_rows(report)
    left = sum(1 for r in rows if r["t_ci95"][0] < -1 or r["t_ci95"][1] > 1)
    changed = sum(1 for r in rows if r["significant_t"] != r["significant_newcombe"])
    lines = [
        "# Grid v1's success fractions with an interval for paired proportions",
        "",
        "Generated by `python tools/mechanisms_claims.py --success-markdown PATH` from "
        "docs/results/mechanisms.json (v1, seeds 10000-10019; v1's files are unchanged).  v1 gave each "
        "success difference (schedule - simultaneous, settled fraction, per seed 1, 0 or -1) a Student-t "
        "interval, which can leave [-1, 1].  Here each gets Newcombe's (1998) paired interval (method 10, "
        "Wilson score; `experiments.stats.newcombe_paired_ci95`) from the paired table, recovered exactly from "
        "the JSON (`experiments.mechanisms_v2.paired_table_from_v1`).  Table: both settled / only the schedule / "
        "only simultaneous / neither.",
        "",
        f"{len(rows)} differences; {left} t-intervals leave [-1, 1]; {changed} change significance "
        "(95 % interval excluding 0) under Newcombe's interval.",
        "",
        "| scenario | channel | duty | inactive mode | schedule | settled | table | difference | t-interval (v1) | Newcombe 95 % |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        mark_t = "*" if r["significant_t"] else ""
        mark_n = "*" if r["significant_newcombe"] else ""
        lines.append(
            f"| {r['scenario']} {r['horizon_s']:g} s | {r['channel']} | {r['duty']:g} | {r['inactive_mode']} | {r['schedule']} | "
            f"{r['settled'][0]}/{r['n']} vs {r['settled'][1]}/{r['n']} | {'/'.join(str(k) for k in r['table'])} | "
            f"{r['difference']:+.2f} | [{r['t_ci95'][0]:.2f}, {r['t_ci95'][1]:.2f}]{mark_t} | "
            f"[{r['newcombe_ci95'][0]:.2f}, {r['newcombe_ci95'][1]:.2f}]{mark_n} |")
    return "\n".join(lines) + "\n"


# -- the report (its format fixed before any result; the declared grid is not run here) ------


def cell_key(cell: CellV2) -> tuple[Any, ...]:
    return dataclasses.astuple(cell)


def comparison_blocks(mine: dict[str, list[float]], base: dict[str, list[float]], primary: tuple[str, ...]) -> dict[str, Any]:
    """The paired differences of one declared test (compared ``mine`` - baseline ``base``, per-seed
    numbers): each primary endpoint with its interval and two-sided ``p`` (paired t-test from the
    t-interval, :func:`experiments.stats.p_value_from_interval`; ``time_s``: the paired bootstrap's,
    :func:`experiments.stats.paired_bootstrap_p_value`), and ``success`` with Newcombe's interval."""
    from .stats import (
        p_value_from_interval,
        paired_bootstrap_difference,
        paired_bootstrap_p_value,
        paired_difference,
        paired_success_difference,
    )

    blocks: dict[str, Any] = {}
    for name in primary:
        if name == REGISTRY["convergence_time_s"].key:  # restricted times: bootstrap, not t
            block = paired_bootstrap_difference(mine[name], base[name])
            block["p"] = paired_bootstrap_p_value(mine[name], base[name])
        else:
            block = paired_difference(mine[name], base[name])
            block["p"] = (1.0 if block["mean"] is None or None in block["ci95"]
                          else p_value_from_interval(block["mean"], *block["ci95"], block["n"]))
        blocks[name] = block
    blocks["success"] = paired_success_difference(mine["success"], base["success"])
    return blocks


def _difference_cell(block: dict[str, Any], scale: float = 1.0) -> str:
    if block["mean"] is None:
        return "n/a"
    low, high = block["ci95"]
    marks = ("*" if block["significant"] else "") + (" BH" if block.get("bh") else "")
    ends = "n/a" if low is None or high is None else f"{low * scale:.2f}, {high * scale:.2f}"
    return f"{block['mean'] * scale:+.2f} [{ends}]{marks}"


def format_markdown_v2(report: dict[str, Any], v1_report: dict[str, Any] | None = None) -> str:
    """The v2 report: per group a table of the declared tests (every primary endpoint with its
    95 % interval, ``*`` excluding 0, ``BH`` surviving the correction; success with Newcombe's
    paired interval), the cells with their load and convergence, and (given ``v1_report``) v1's
    success fractions re-reported with Newcombe's interval."""
    grid = report["grid"]
    primary = grid["primary"]
    lines = [
        "# Mechanisms grid v2: taking turns, or transmitting less?",
        "",
        f"Generated by `swarm-eval mechanisms --grid {Path(grid['path']).name}`; policy `{grid['policy']}`, seeds "
        f"{grid['seeds'][0]}-{grid['seeds'][1]} ({grid['seed_range']}), n = {grid['seeds'][1] - grid['seeds'][0] + 1} paired "
        f"seeds per cell, inactive robots at duty {grid['duty']:g}.  Each entry is the mean over seeds of (compared - baseline) "
        "with its 95 % interval (paired t; time_s: paired bootstrap; success: Newcombe's paired interval); `*` the interval "
        f"excludes 0, `BH` the test survives Benjamini-Hochberg at q = {report['multiplicity']['q']:g} over the "
        f"{report['multiplicity']['tests']} declared tests ({report['multiplicity']['survive']} survive).  "
        "Deviation in cm.",
    ]
    if "wall_s" in report:
        lines += ["", f"{len(report['cells'])} cells, {report['episodes']} episodes in {report['wall_s']:.0f} s of wall time "
                  f"and {report['cpu_s']:.0f} CPU-s with {report['workers']} worker(s) ({report['cells_from_cache']} of "
                  f"{len(report['cells'])} cells read from the cache of an earlier, interrupted run)."]
    header = "| compared - baseline | inactive mode | " + " | ".join(primary) + " | success |"
    rule = "|---|---|" + "---|" * (len(primary) + 1)
    for group in grid["groups"]:
        rows = [c for c in report["comparisons"] if (c["scenario"], c["horizon_s"], c["channel"]) ==
                (group["scenario"], group["horizon_s"], group["channel"])]
        lines += ["", f"## {group['scenario']} {group['horizon_s']:g} s, {group['channel']}", "", header, rule]
        for row in rows:
            values = " | ".join(_difference_cell(row["difference"][m], 100.0 if m == "deviation_m" else 1.0) for m in primary)
            lines.append(f"| {row['compared']} - {row['baseline']} | {row['inactive_mode'] or '-'} | {values} | "
                         f"{_difference_cell(row['difference']['success'])} |")
    lines += ["", "## Cells", "", "| scenario | channel | schedule | inactive mode | load | regime | settled | delivery |",
              "|---|---|---|---|---|---|---|---|"]
    for c in report["cells"]:
        rate = c["convergence"]["success_rate"]
        load = "-" if c["load"] is None else f"{c['load']:.2f}"
        lines.append(f"| {c['scenario']} {c['horizon_s']:g} s | {c['channel']} | {c['schedule']} | {c['inactive_mode'] or '-'} | "
                     f"{load} | {c['regime']} | {rate['n_converged']}/{rate['n_episodes']} | {c['packet_delivery_ratio']['mean']:.3f} |")
    text = "\n".join(lines) + "\n"
    if v1_report is not None:
        section = v1_success_markdown(v1_report).replace("# Grid v1's success fractions", "## Grid v1's success fractions", 1)
        text += "\n" + section
    return text
