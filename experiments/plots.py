"""Figures of evaluation runs (matplotlib, Agg, no pyplot state): the paper's Fig. 4-9 kinds.

Every function takes recorded :class:`~swarm_env.episodes.EpisodeResult` objects and writes one
PNG; :func:`make_all` writes the whole set for a ``{label: [episodes]}`` mapping:

======================================  ===========================================================
file                                    content
======================================  ===========================================================
``deviation.png``                       deviation over time, fixed and optimal assignment: mean
                                        over episodes and 95 % t-band per policy (Fig. 6, 8a, 9)
``inter_node_distance.png``             inter-node distance error over time (mean, 95 % band per
                                        policy) and the per-pair distances of episode 0 of the
                                        first policy against their targets (Fig. 8b)
``positions_<label>.png``               initial and final positions of episode 0 with ghost
                                        nodes, slots and sensed links (Fig. 5, 7)
``trajectories_<label>.png``            paths of every robot in episode 0
``commands_<label>.png``                turn-rate and speed commands of five robots over time in
                                        episode 0, activation switches marked (Fig. 4)
======================================  ===========================================================

``<label>`` is the policy label with every character outside ``[A-Za-z0-9_.-]`` replaced by
``_``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from swarm_env import metrics
from swarm_env.episodes import EpisodeResult
from swarm_env.files import AtomicGroup
from swarm_env.render import node_colour

from .stats import mean_ci95_band

__all__ = [
    "band_panels",
    "commands_plot",
    "deviation_plot",
    "inter_node_plot",
    "make_all",
    "positions_plot",
    "slug",
    "trajectories_plot",
]

_LINK_COLOUR = "#00af3c"  # the paper's green links, as in the renderer
_DPI = 120


def slug(label: str) -> str:
    """File-name-safe form of a policy label."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", label).strip("_") or "policy"


def _rgb(node: int) -> tuple[float, float, float]:
    r, g, b = node_colour(node)
    return (r / 255, g / 255, b / 255)


def _stack(results: Sequence[EpisodeResult], series: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Series of unequal length cut to the shortest; returns (times, (E, T) array)."""
    length = min(len(s) for s in series)
    return results[0].time_s[:length], np.stack([s[:length] for s in series])


def _save(fig: Figure, path: Path) -> Path:
    fig.savefig(path, dpi=_DPI)
    return path


# ----------------------------------------------------------------------------------------------
# Over episodes
# ----------------------------------------------------------------------------------------------


def band_panels(axes_full, axes_zoom, series_by_label: dict[str, tuple[np.ndarray, np.ndarray]], zoom_m: float) -> None:
    """Mean and 95 % t-band per label on a full linear axis and on a zoom to ``[0, zoom_m]``.

    ``series_by_label`` maps a label to ``(times, (E, T) data)``.  A linear axis, because the
    t-band of a quantity near 0 dips below 0 and a log axis would hide that.
    """
    for c, (label, (t, data)) in enumerate(series_by_label.items()):
        mean, low, high = mean_ci95_band(data)
        for ax in (axes_full, axes_zoom):
            ax.plot(t, mean, color=f"C{c}", label=f"{label} (n={data.shape[0]})")
            ax.fill_between(t, low, high, color=f"C{c}", alpha=0.2, linewidth=0)
    axes_zoom.set_ylim(0.0, zoom_m)
    axes_full.set_ylim(bottom=0.0)
    for ax in (axes_full, axes_zoom):
        ax.grid(True, alpha=0.3)


def deviation_plot(results: dict[str, list[EpisodeResult]], path: str | Path) -> Path:
    """Deviation over time (fixed and optimal assignment), mean and 95 % band per policy.

    Top row: full range; bottom row: zoom on ``[0, 4 x tolerance]``.
    """
    fig = Figure(figsize=(11, 7), layout="constrained")
    axes = fig.subplots(2, 2, sharex=True)
    first = next(iter(results.values()))[0]
    tol = first.convergence_tol_m
    fixed, optimal = {}, {}
    for label, episodes in results.items():
        fixed[label] = _stack(episodes, [metrics.deviation_series(r.positions_m, r.slots_m) for r in episodes])
        optimal[label] = _stack(episodes, [metrics.deviation_optimal_series(r.positions_m, r.slots_m) for r in episodes])
    for col, (series, title) in enumerate(((fixed, "own slot (fixed assignment)"), (optimal, "optimal assignment (Hungarian)"))):
        band_panels(axes[0, col], axes[1, col], series, 4 * tol)
        axes[0, col].set_title(f"deviation, {title}", fontsize=10)
        axes[1, col].axhline(tol, color="0.3", linestyle=":", linewidth=1, label=f"tolerance {tol:g} m")
        axes[1, col].set_xlabel("time (s)")
    axes[0, 0].set_ylabel("mean robot-slot distance (m)")
    axes[1, 0].set_ylabel("zoom (m)")
    axes[0, 0].legend(fontsize=8)
    axes[1, 0].legend(fontsize=8)
    fig.suptitle(f"{first.scenario}: deviation over time (mean and 95 % CI over seeds)", fontsize=10)
    return _save(fig, Path(path))


def inter_node_plot(results: dict[str, list[EpisodeResult]], path: str | Path) -> Path:
    """Inter-node centroid distance error over time, and episode 0's per-pair distances."""
    fig = Figure(figsize=(10, 4.2), layout="constrained")
    ax_err, ax_pairs = fig.subplots(1, 2)
    first_label, first_eps = next(iter(results.items()))
    ep0 = first_eps[0]
    if ep0.n_nodes < 2:
        for ax in (ax_err, ax_pairs):
            ax.text(0.5, 0.5, "one node: no inter-node distances", ha="center", va="center", transform=ax.transAxes)
            ax.set_axis_off()
        return _save(fig, Path(path))
    for c, (label, episodes) in enumerate(results.items()):
        errors = []
        for r in episodes:
            d = metrics.inter_node_distance_series(r.positions_m, r.node_of_robot, r.n_nodes)
            target = metrics.inter_node_distance_series(r.slots_m, r.node_of_robot, r.n_nodes)
            errors.append(np.abs(d - target).mean(axis=1))
        t, data = _stack(episodes, errors)
        mean, low, high = mean_ci95_band(data)
        ax_err.plot(t, mean, color=f"C{c}", label=label)
        ax_err.fill_between(t, low, high, color=f"C{c}", alpha=0.2, linewidth=0)
    ax_err.set_xlabel("time (s)")
    ax_err.set_ylabel("mean |d - d*| over node pairs (m)")
    ax_err.set_title("inter-node distance error (mean, 95 % CI)")
    ax_err.grid(True, alpha=0.3)
    ax_err.legend(fontsize=8)

    d = metrics.inter_node_distance_series(ep0.positions_m, ep0.node_of_robot, ep0.n_nodes)
    target = metrics.inter_node_distance_series(ep0.slots_m, ep0.node_of_robot, ep0.n_nodes)
    a, b = np.triu_indices(ep0.n_nodes, k=1)
    show = min(d.shape[1], 10)
    for p in range(show):
        ax_pairs.plot(ep0.time_s, d[:, p], color=f"C{p}", linewidth=1.2, label=f"nodes {a[p]}-{b[p]}")
        ax_pairs.plot(ep0.time_s, target[:, p], color=f"C{p}", linewidth=0.8, linestyle="--")
    ax_pairs.set_xlabel("time (s)")
    ax_pairs.set_ylabel("centroid distance (m)")
    extra = f", first {show} of {d.shape[1]} pairs" if show < d.shape[1] else ""
    ax_pairs.set_title(f"{first_label}, seed {ep0.seed}: inter-node distances (dashed: target{extra})", fontsize=9)
    ax_pairs.grid(True, alpha=0.3)
    ax_pairs.legend(fontsize=7, ncol=2)
    return _save(fig, Path(path))


# ----------------------------------------------------------------------------------------------
# One episode
# ----------------------------------------------------------------------------------------------


def _arena(ax, r: EpisodeResult) -> None:
    lo = np.minimum(r.positions_m.min(axis=(0, 1)), r.slots_m.min(axis=(0, 1))) - 0.2
    hi = np.maximum(r.positions_m.max(axis=(0, 1)), r.slots_m.max(axis=(0, 1))) + 0.2
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, alpha=0.25)


_TYPE_HATCHES = ("", "....", "////", "xxxx", "----")
"""Each robot type's hatch on its bodies (first type plain), repeating after five types."""


def _snapshot(ax, r: EpisodeResult, k: int, links: np.ndarray, title: str) -> None:
    positions, slots, ghosts = r.positions_m[k], r.slots_m[k], r.ghost_m[k]
    radii = np.full(r.n_robots, 0.5 * r.robot_diameter_m) if r.robot_radius_m is None else r.robot_radius_m
    several = len(r.type_names) > 1
    for i, j in links:
        ax.plot(*positions[[i, j]].T, color=_LINK_COLOUR, linewidth=0.8, alpha=0.8, zorder=1)
    for i in range(r.n_robots):
        colour = _rgb(r.node_of_robot[i])
        ax.plot(*np.stack([positions[i], slots[i]]).T, color=colour, linewidth=0.6, alpha=0.4, zorder=1)
        radius = radii[i]  # each body to scale
        ax.add_patch(Circle(tuple(slots[i]), radius, fill=False, edgecolor=colour, linestyle=":", linewidth=0.8, zorder=2))
        hatch = {"hatch": _TYPE_HATCHES[int(r.robot_type[i]) % len(_TYPE_HATCHES)]} if several else {}
        ax.add_patch(Circle(tuple(positions[i]), radius, facecolor=colour, edgecolor="k", linewidth=0.5, zorder=3, **hatch))
        tip = positions[i] + radius * np.array([np.cos(r.headings_rad[k, i]), np.sin(r.headings_rad[k, i])])
        ax.plot(*np.stack([positions[i], tip]).T, color="white", linewidth=1.2, zorder=4)
    for g in range(r.n_nodes):
        ax.plot(*ghosts[g], marker="D", markersize=8, markerfacecolor="none", markeredgecolor=_rgb(g), markeredgewidth=1.8, zorder=5)
        ax.plot(*ghosts[g], marker="+", markersize=8, color=_rgb(g), zorder=5)
    if several:  # a legend naming each type, with its hatch and diameter
        handles = [Circle((0, 0), 1, facecolor="0.8", edgecolor="k", linewidth=0.5,
                          hatch=_TYPE_HATCHES[t % len(_TYPE_HATCHES)],
                          label=f"{name} (d = {200 * radii[np.flatnonzero(r.robot_type == t)[0]]:.0f} cm)")
                   for t, name in enumerate(r.type_names)]
        ax.legend(handles=handles, fontsize=7, loc="best", title="robot types", title_fontsize=7)
    deviation = metrics.deviation_fixed(positions, slots)
    ax.set_title(f"{title}, t = {k * r.dt_s:.1f} s, deviation {100 * deviation:.1f} cm", fontsize=9)
    _arena(ax, r)


def positions_plot(r: EpisodeResult, path: str | Path, label: str = "") -> Path:
    """Initial and final positions with ghost nodes (diamonds), slots (dotted) and sensed links."""
    fig = Figure(figsize=(11, 4.6), layout="constrained")
    ax0, ax1 = fig.subplots(1, 2, sharex=True, sharey=True)
    _snapshot(ax0, r, 0, r.links_start, "initial")
    _snapshot(ax1, r, r.n_steps, r.links_end, "final")
    fig.suptitle(f"{label or r.policy} on {r.scenario}, seed {r.seed}: ghost nodes, slots and sensed links (green)", fontsize=10)
    return _save(fig, Path(path))


def trajectories_plot(r: EpisodeResult, path: str | Path, label: str = "") -> Path:
    """Every robot's path (start: hollow circle, end: filled), slots and ghost nodes."""
    fig = Figure(figsize=(7, 5), layout="constrained")
    ax = fig.subplots()
    for i in range(r.n_robots):
        colour = _rgb(r.node_of_robot[i])
        ax.plot(r.positions_m[:, i, 0], r.positions_m[:, i, 1], color=colour, linewidth=1.0, alpha=0.85)
        ax.plot(*r.positions_m[0, i], marker="o", markerfacecolor="none", markeredgecolor=colour, markersize=6)
        ax.plot(*r.positions_m[-1, i], marker="o", color=colour, markersize=6)
        ax.plot(*r.slots_m[-1, i], marker="x", color=colour, markersize=5, alpha=0.7)
    for g in range(r.n_nodes):
        ax.plot(r.ghost_m[:, g, 0], r.ghost_m[:, g, 1], color=_rgb(g), linestyle=":", linewidth=0.8)
        ax.plot(*r.ghost_m[-1, g], marker="D", markerfacecolor="none", markeredgecolor=_rgb(g), markersize=8, markeredgewidth=1.5)
    _arena(ax, r)
    ax.set_title(
        f"{label or r.policy} on {r.scenario}, seed {r.seed}: trajectories over {r.duration_s:.0f} s\n"
        "(hollow: start, filled: end, x: slot, diamond: ghost node)", fontsize=9,
    )
    return _save(fig, Path(path))


def _pick_robots(node_of_robot: np.ndarray, count: int) -> list[int]:
    """Up to ``count`` robots dealt round-robin over the nodes, so several nodes are shown."""
    by_node = [list(np.flatnonzero(node_of_robot == k)) for k in range(int(node_of_robot.max()) + 1)]
    picked: list[int] = []
    while len(picked) < min(count, len(node_of_robot)):
        for members in by_node:
            if members and len(picked) < count:
                picked.append(int(members.pop(0)))
    return sorted(picked)


def commands_plot(r: EpisodeResult, path: str | Path, label: str = "", n_robots: int = 5) -> Path:
    """Turn-rate and speed commands of five robots over time (the paper's Fig. 4)."""
    fig = Figure(figsize=(10, 6), layout="constrained")
    ax_turn, ax_speed = fig.subplots(2, 1, sharex=True)
    t = np.arange(r.n_steps) * r.dt_s
    robots = _pick_robots(r.node_of_robot, n_robots)
    for c, i in enumerate(robots):
        name = f"robot {i} (node {r.node_of_robot[i]})"
        ax_turn.plot(t, r.commands[:, i, 1] * r.max_turn_rate_radps, color=f"C{c}", linewidth=0.9, label=name)
        ax_speed.plot(t, r.commands[:, i, 0] * r.max_speed_mps, color=f"C{c}", linewidth=0.9, label=name)
    # activation switches: where the set of active nodes changes
    if r.n_steps > 1:
        changes = np.flatnonzero(np.any(r.active_nodes[1:] != r.active_nodes[:-1], axis=1)) + 1
        for k in changes:
            for ax in (ax_turn, ax_speed):
                ax.axvline(k * r.dt_s, color="0.6", linewidth=0.6, linestyle=":")
    ax_turn.set_ylabel("turn-rate command (rad/s)")
    ax_turn.set_title("(a) heading adjustments", fontsize=9, loc="left")
    ax_speed.set_ylabel("speed command (m/s)")
    ax_speed.set_title("(b) velocity changes", fontsize=9, loc="left")
    ax_speed.set_xlabel("time (s); dotted: activation switches")
    for ax in (ax_turn, ax_speed):
        ax.grid(True, alpha=0.3)
    ax_turn.legend(fontsize=7, ncol=len(robots), loc="upper right")
    fig.suptitle(f"{label or r.policy} on {r.scenario}, seed {r.seed}: applied commands of {len(robots)} robots", fontsize=10)
    return _save(fig, Path(path))


def make_all(results: dict[str, list[EpisodeResult]], directory: str | Path) -> list[Path]:
    """Write the full set of figures (see the module docstring) as one set: all of them or, if
    drawing fails or is interrupted, none (:class:`swarm_env.files.AtomicGroup`); returns the
    paths written."""
    out = Path(directory)
    targets = [out / "deviation.png", out / "inter_node_distance.png"]
    used: set[str] = set()
    per_policy = []
    for label, episodes in results.items():
        name = slug(label)
        while name in used:
            name += "_"
        used.add(name)
        per_policy.append((label, episodes[0], name))
    with AtomicGroup() as group:
        deviation_plot(results, group.stage(targets[0]))
        inter_node_plot(results, group.stage(targets[1]))
        for label, episode, name in per_policy:
            for kind, draw in (("positions", positions_plot), ("trajectories", trajectories_plot),
                               ("commands", commands_plot)):
                target = out / f"{kind}_{name}.png"
                draw(episode, group.stage(target), label)
                targets.append(target)
    return targets
