"""Render stage: the only module that draws pixels (pygame-ce, imported lazily).

The environment packs everything one picture shows into a :class:`Frame` (plain numpy arrays)
and hands it to a :class:`Renderer`, which draws it

- in ``"rgb_array"`` mode onto an off-screen surface and returns an ``(H, W, 3)`` ``uint8``
  array (headless: ``SDL_VIDEODRIVER`` defaults to ``dummy``), or
- in ``"human"`` mode into a window, pumping window events and ticking at
  ``RenderConfig.render_fps``.

:func:`save_animation` writes a list of such arrays as a GIF or MP4 (imageio).

What a picture shows, bottom layer first (the look of the paper's figures 2 and 3):

==================  =============================================================================
arena               white floor, faint 0.5 m (or 1 m, ...) grid, dark walls on the border
obstacles           grey filled circles and (rotated) boxes
trails              each robot's recent path, fading from the background to its node's colour
slots               faint dot per slot, thin faint line from each robot to its slot
links               sensed robot pairs as thin green lines (the paper's communication links)
ghost nodes         hollow diamond with a cross, in the node's colour (dimmed while inactive)
robots              filled discs in the node's colour with a white heading tick; robots of an
                    active node are saturated, outlined and haloed, inactive ones pale; each
                    body drawn to scale (its own radius, robots of several types)
type marks          robots of several types (``Frame.type_names``): each type after the first
                    has a mark on its bodies (a dot, a ring, a bar, ...)
text                time, step, title, active node(s) and a scale bar, above the arena
type legend         with several types: a box in the arena's lower left corner naming each type
                    beside a body of its size and mark (and its diameter)
==================  =============================================================================

Coordinates: the world frame is in metres with y pointing up; the picture keeps the arena's
aspect ratio, the frame width is ``RenderConfig.width_px`` rounded up to a multiple of 16 and the
height is rounded up to a multiple of 16 too (video codecs need it).

Importing this module does not import pygame; constructing a :class:`Renderer` does, and
raises :class:`swarm_env.extras.MissingExtraError` (an ``ImportError``) naming the optional
extra ``[render]`` and its pip command if pygame-ce is missing; so does :func:`save_animation`
without imageio (or imageio-ffmpeg, for .mp4).
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from swarm_env.config import ArenaConfig, ObstacleKind, RenderConfig
from swarm_env.extras import require_extra
from swarm_env.files import atomic_path

if TYPE_CHECKING:  # pragma: no cover
    import pygame

__all__ = ["Frame", "Renderer", "save_animation"]

RenderMode = Literal["human", "rgb_array"]

_ANIMATION_SUFFIXES = (".gif", ".mp4")

# ----------------------------------------------------------------------------------------------
# Colours (RGB)
# ----------------------------------------------------------------------------------------------

_MARGIN_BG = (232, 232, 228)  #: outside the arena
_FLOOR = (255, 255, 255)  #: arena floor
_GRID = (236, 236, 236)  #: faint grid lines
_WALL = (105, 105, 110)  #: arena walls
_OBSTACLE_FILL = (150, 150, 155)
_OBSTACLE_EDGE = (90, 90, 95)
_LINK = (0, 175, 60)  #: sensed links (the paper's green lines)
_TEXT = (30, 30, 30)
_OUTLINE = (25, 25, 25)  #: outline of active robots
_TICK = (255, 255, 255)  #: heading tick
_TYPE_MARK = (20, 20, 20)  #: the mark of a robot's type on its body
_LEGEND_BODY = (170, 170, 175)  #: a type's sample body in the legend
_LEGEND_EDGE = (120, 120, 125)  #: the legend box's border

#: Node colours: the tab10 palette without its green, so links stay unambiguous.
_NODE_COLOURS: tuple[tuple[int, int, int], ...] = (
    (31, 119, 180),  # blue
    (255, 127, 14),  # orange
    (214, 39, 40),  # red
    (148, 103, 189),  # purple
    (140, 86, 75),  # brown
    (227, 119, 194),  # pink
    (23, 190, 207),  # cyan
    (188, 189, 34),  # olive
    (127, 127, 127),  # grey
)

_INACTIVE_FADE = 0.6  #: share of the floor colour mixed into inactive robots
_GHOST_INACTIVE_FADE = 0.45  #: share of the floor colour mixed into inactive ghost nodes
_SLOT_FADE = 0.65  #: share of the floor colour mixed into slot dots and slot lines
_HALO_FADE = 0.75  #: share of the floor colour mixed into the halo of active robots
_TRAIL_FADE_MAX = 0.85  #: floor share of the oldest trail segment (the newest gets 0.25)
_TRAIL_FADE_MIN = 0.25


def _mix(colour: Sequence[int], towards: Sequence[int], share: float) -> tuple[int, int, int]:
    """``colour`` moved ``share`` of the way to ``towards`` (0 = unchanged, 1 = ``towards``)."""
    c = np.asarray(colour, float) * (1.0 - share) + np.asarray(towards, float) * share
    r, g, b = (int(round(v)) for v in np.clip(c, 0, 255))
    return (r, g, b)


def node_colour(node: int) -> tuple[int, int, int]:
    """The full (active) colour of node ``node``; the palette repeats after nine nodes."""
    return _NODE_COLOURS[int(node) % len(_NODE_COLOURS)]


def _round_up_16(n: float) -> int:
    return int(math.ceil(n / 16.0) * 16)


# ----------------------------------------------------------------------------------------------
# The frame
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Frame:
    """Everything one picture shows, as arrays (world frame, metres, y up).

    ``__post_init__`` converts the fields to numpy arrays of the right dtype and checks their
    shapes, raising ``ValueError`` naming the field.  ``links`` may be empty (any empty array is
    read as shape ``(0, 2)``); ``trails_m`` may have ``T = 0`` rows.
    """

    positions_m: np.ndarray
    """Robot centres, (N, 2), m."""
    headings_rad: np.ndarray
    """Robot headings, (N,), rad (0 = +x, counter-clockwise)."""
    robot_radius_m: float | np.ndarray
    """Robot body radius, m: one for every robot, or (N,) each robot's (robots of several types)."""
    node_of_robot: np.ndarray
    """Node index of each robot, (N,) int."""
    active_nodes: np.ndarray
    """Whether each node is active now, (n_nodes,) bool."""
    ghost_m: np.ndarray
    """Ghost node / beacon position of each node, (n_nodes, 2), m."""
    slots_m: np.ndarray
    """Each robot's target slot, (N, 2), m."""
    links: np.ndarray
    """Robot index pairs currently sensed, (L, 2) int; may be empty."""
    trails_m: np.ndarray
    """Recent robot positions, oldest first, (T, N, 2), m; T may be 0."""
    time_s: float
    """Simulated time, s."""
    step: int
    """Env step count."""
    title: str = ""
    """Free text shown in the header, e.g. the scenario name and activation mode."""
    type_names: tuple[str, ...] = ()
    """Names of the robot types the legend shows (two or more; () or one name: no legend, no marks)."""
    robot_type: np.ndarray | None = None
    """Each robot's type as an index into ``type_names``, (N,) int; needed with two or more names."""

    def __post_init__(self) -> None:
        def put(name: str, value: Any) -> None:
            object.__setattr__(self, name, value)

        positions = np.asarray(self.positions_m, dtype=float)
        if positions.ndim != 2 or positions.shape[1] != 2:
            raise ValueError(f"Frame.positions_m must have shape (N, 2), got {positions.shape}")
        n = positions.shape[0]
        put("positions_m", positions)

        def check(name: str, dtype: Any, shape: tuple[int, ...]) -> np.ndarray:
            arr = np.asarray(getattr(self, name), dtype=dtype)
            if arr.shape != shape:
                raise ValueError(f"Frame.{name} must have shape {shape}, got {arr.shape}")
            put(name, arr)
            return arr

        check("headings_rad", float, (n,))
        check("slots_m", float, (n, 2))
        nodes = check("node_of_robot", int, (n,))
        active = np.asarray(self.active_nodes, dtype=bool)
        if active.ndim != 1:
            raise ValueError(f"Frame.active_nodes must have shape (n_nodes,), got {active.shape}")
        put("active_nodes", active)
        check("ghost_m", float, (active.shape[0], 2))
        if n and (nodes.min() < 0 or nodes.max() >= active.shape[0]):
            raise ValueError(
                f"Frame.node_of_robot values must lie in [0, {active.shape[0] - 1}], "
                f"got {nodes.min()}..{nodes.max()}"
            )

        links = np.asarray(self.links, dtype=int)
        if links.size == 0:
            links = np.zeros((0, 2), dtype=int)
        if links.ndim != 2 or links.shape[1] != 2:
            raise ValueError(f"Frame.links must have shape (L, 2), got {links.shape}")
        if links.size and (links.min() < 0 or links.max() >= n):
            raise ValueError(f"Frame.links must index robots 0..{n - 1}")
        put("links", links)

        trails = np.asarray(self.trails_m, dtype=float)
        if trails.size == 0:
            trails = np.zeros((0, n, 2), dtype=float)
        if trails.ndim != 3 or trails.shape[1:] != (n, 2):
            raise ValueError(f"Frame.trails_m must have shape (T, {n}, 2), got {trails.shape}")
        put("trails_m", trails)

        if np.ndim(self.robot_radius_m) == 0:
            radius = float(self.robot_radius_m)
            if not (math.isfinite(radius) and radius > 0):
                raise ValueError(f"Frame.robot_radius_m must be a finite number > 0, got {radius!r}")
        else:
            radius = np.array(self.robot_radius_m, dtype=float)
            if radius.shape != (n,) or not (np.isfinite(radius).all() and (radius > 0).all()):
                raise ValueError(f"Frame.robot_radius_m must be a number or ({n},) finite numbers > 0, "
                                 f"got shape {radius.shape}")
        put("robot_radius_m", radius)
        put("time_s", float(self.time_s))
        put("step", int(self.step))
        put("title", str(self.title))
        names = tuple(str(name) for name in self.type_names)
        put("type_names", names)
        if len(names) > 1:
            types = None if self.robot_type is None else np.asarray(self.robot_type)
            if (types is None or types.shape != (n,) or not np.issubdtype(types.dtype, np.integer)
                    or (n and (types.min() < 0 or types.max() >= len(names)))):
                raise ValueError(f"Frame.robot_type must be ({n},) integers in [0, {len(names)}) with "
                                 f"{len(names)} type_names, got {None if types is None else types.shape}")
            put("robot_type", types.astype(int))
        else:
            put("robot_type", None)

    @property
    def n_robots(self) -> int:
        """Number of robots N."""
        return int(self.positions_m.shape[0])


# ----------------------------------------------------------------------------------------------
# The renderer
# ----------------------------------------------------------------------------------------------


def _import_pygame(mode: RenderMode) -> Any:
    """Import pygame-ce lazily; headless (dummy video driver) unless a window is wanted."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    if mode == "rgb_array":
        os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    require_extra("rendering (pygame-ce)", "render", "pygame")
    import pygame

    return pygame


class Renderer:
    """Draws :class:`Frame` objects for one arena, into an array or a window.

    Parameters
    ----------
    render_cfg:
        Frame width (``width_px``) and the window frame rate (``render_fps``).
    arena:
        Arena size, wall thickness and obstacles; the static layer is drawn once from it.
    mode:
        ``"rgb_array"``: :meth:`draw` returns an ``(H, W, 3)`` ``uint8`` array.
        ``"human"``: :meth:`draw` shows the frame in a window and returns ``None``.
    """

    def __init__(self, render_cfg: RenderConfig, arena: ArenaConfig, mode: RenderMode) -> None:
        if mode not in ("human", "rgb_array"):
            raise ValueError(f"Renderer mode = {mode!r} is invalid: use 'human' or 'rgb_array'")
        self._cfg = render_cfg
        self._arena = arena
        self._mode: RenderMode = mode
        self._closed = False
        self._pg = _import_pygame(mode)
        pg = self._pg

        # -- geometry: metres -> pixels, y up ---------------------------------------------
        width = _round_up_16(render_cfg.width_px)
        self._pad_px = max(6, int(round(0.015 * width)))
        self._header_px = max(18, int(round(0.035 * width)))
        wall = arena.wall_thickness_m
        span_x = arena.width_m + 2.0 * wall
        span_y = arena.height_m + 2.0 * wall
        self._scale = (width - 2 * self._pad_px) / span_x  # px per metre
        body_px = self._header_px + 2 * self._pad_px + span_y * self._scale
        height = _round_up_16(body_px)
        slack = height - body_px
        self._origin_x = self._pad_px + wall * self._scale
        # pixel row of y = 0: below the header and the top padding, slack split evenly
        self._origin_y = (
            self._header_px + self._pad_px + slack / 2.0 + (arena.height_m + wall) * self._scale
        )
        self._size = (width, height)

        # -- pygame objects --------------------------------------------------------------
        self._window: Any = None
        self._clock: Any = None
        if mode == "human":
            pg.display.init()
            self._window = pg.display.set_mode(self._size)
            pg.display.set_caption("swarm-env")
            self._clock = pg.time.Clock()
        self._canvas = pg.Surface(self._size)
        self._font = self._load_font()
        self._static = self._draw_static()

    # -- public API ---------------------------------------------------------------------

    @property
    def frame_size_px(self) -> tuple[int, int]:
        """(width, height) of every frame in pixels, both multiples of 16."""
        return self._size

    @property
    def mode(self) -> RenderMode:
        """``"human"`` or ``"rgb_array"``."""
        return self._mode

    @property
    def scale_px_per_m(self) -> float:
        """Pixels per metre (the same along x and y)."""
        return self._scale

    def world_to_px(self, points_m: np.ndarray) -> np.ndarray:
        """Map world points (..., 2) in metres to pixel coordinates (..., 2) as (column, row).

        Rows grow downwards, so a larger y gives a smaller row (the picture's y points up).
        """
        pts = np.asarray(points_m, dtype=float)
        out = np.empty_like(pts)
        out[..., 0] = self._origin_x + pts[..., 0] * self._scale
        out[..., 1] = self._origin_y - pts[..., 1] * self._scale
        return out

    def draw(self, frame: Frame) -> np.ndarray | None:
        """Draw ``frame``; return the RGB array (``"rgb_array"``) or show it (``"human"``)."""
        if self._closed:
            raise RuntimeError("Renderer.draw() called after close()")
        canvas = self._canvas
        canvas.blit(self._static, (0, 0))
        self._draw_dynamic(canvas, frame)
        self._draw_header(canvas, frame)
        if len(frame.type_names) > 1:  # one type: the picture as it always was
            self._draw_type_legend(canvas, frame)

        if self._mode == "human":
            pg = self._pg
            self._window.blit(canvas, (0, 0))
            pg.event.pump()
            pg.display.flip()
            self._clock.tick(self._cfg.render_fps)
            return None
        raw = self._pg.image.tobytes(canvas, "RGB")
        width, height = self._size
        return np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 3).copy()

    def close(self) -> None:
        """Release the window (human mode); safe to call more than once."""
        if self._closed:
            return
        self._closed = True
        if self._window is not None:
            self._pg.display.quit()
            self._window = None
        # The font module and off-screen surfaces are left alone: other renderers in this
        # process may still be using them.

    def __del__(self) -> None:  # pragma: no cover - best effort at interpreter exit
        try:
            self.close()
        except Exception:
            pass

    # -- static layer: margin, floor, grid, walls, obstacles ------------------------------

    def _load_font(self) -> Any:
        """pygame's default font, or ``None`` if the font module is unavailable."""
        pg = self._pg
        try:
            pg.font.init()
            return pg.font.Font(None, max(12, self._header_px - 2))
        except Exception:  # no SDL_ttf, no default font: draw without text
            return None

    def _draw_static(self) -> Any:
        pg = self._pg
        arena = self._arena
        surf = pg.Surface(self._size)
        surf.fill(_MARGIN_BG)

        corners = np.array([[0.0, 0.0], [arena.width_m, arena.height_m]])
        (x0, y1), (x1, y0) = self.world_to_px(corners)
        floor = pg.Rect(int(round(x0)), int(round(y0)), int(round(x1 - x0)), int(round(y1 - y0)))
        surf.fill(_FLOOR, floor)

        step = self._grid_step_m()
        for gx in np.arange(step, arena.width_m - 1e-9, step):
            (px, _), = self.world_to_px(np.array([[gx, 0.0]]))
            pg.draw.line(surf, _GRID, (px, y0), (px, y1), 1)
        for gy in np.arange(step, arena.height_m - 1e-9, step):
            (_, py), = self.world_to_px(np.array([[0.0, gy]]))
            pg.draw.line(surf, _GRID, (x0, py), (x1, py), 1)

        # walls: segments on the border with radius wall_thickness_m (as in the physics)
        wall_px = max(2, int(round(2.0 * arena.wall_thickness_m * self._scale)))
        half = arena.wall_thickness_m * self._scale
        pg.draw.rect(
            surf,
            _WALL,
            pg.Rect(
                int(round(x0 - half)),
                int(round(y0 - half)),
                int(round(x1 - x0 + 2 * half)),
                int(round(y1 - y0 + 2 * half)),
            ),
            wall_px,
        )

        for obstacle in arena.obstacles:
            centre = np.asarray(obstacle.center_xy_m, float)
            if obstacle.kind is ObstacleKind.CIRCLE:
                (cx, cy), = self.world_to_px(centre[None])
                r_px = max(1.0, obstacle.radius_m * self._scale)
                self._disc(surf, _OBSTACLE_FILL, (cx, cy), r_px)
                self._ring(surf, _OBSTACLE_EDGE, (cx, cy), r_px, 1)
            else:
                hx, hy = (0.5 * s for s in obstacle.size_xy_m)
                c, s = math.cos(obstacle.angle_rad), math.sin(obstacle.angle_rad)
                local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
                rot = np.array([[c, -s], [s, c]])
                corners = self.world_to_px(centre + local @ rot.T)
                poly = [tuple(p) for p in corners]
                pg.draw.polygon(surf, _OBSTACLE_FILL, poly)
                pg.draw.aalines(surf, _OBSTACLE_EDGE, True, poly)
        return surf

    def _grid_step_m(self) -> float:
        """A round grid spacing giving roughly 4-10 cells across the longer side."""
        longest = max(self._arena.width_m, self._arena.height_m)
        for step in (0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 2.5, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0):
            if longest / step <= 10:
                return step
        return 10.0 ** math.ceil(math.log10(longest / 10))

    # -- dynamic layer -----------------------------------------------------------------

    def _draw_dynamic(self, surf: Any, frame: Frame) -> None:
        pg = self._pg
        n = frame.n_robots
        n_nodes = frame.active_nodes.shape[0]
        robot_px = self.world_to_px(frame.positions_m)
        slot_px = self.world_to_px(frame.slots_m)
        ghost_px = self.world_to_px(frame.ghost_m)
        trail_px = self.world_to_px(frame.trails_m)
        heading = np.stack([np.cos(frame.headings_rad), np.sin(frame.headings_rad)], axis=-1)
        radius = frame.robot_radius_m
        each = isinstance(radius, np.ndarray)  # robots of several sizes, each drawn to scale
        tip_px = self.world_to_px(frame.positions_m + (radius[:, None] if each else radius) * heading)
        if each:
            robot_r_px = np.maximum(3.0, radius * self._scale).tolist()
            r_px = min(robot_r_px, default=3.0)  # slots and ghosts at the smallest body's scale
        else:
            r_px = max(3.0, radius * self._scale)
            robot_r_px = [r_px] * n

        full = [node_colour(k) for k in range(n_nodes)]
        robot_active = frame.active_nodes[frame.node_of_robot] if n else np.zeros(0, bool)

        # trails: older segments closer to the floor colour
        t_len = trail_px.shape[0]
        if t_len:
            # the last trail point joins the robot's current position
            path = np.concatenate([trail_px, robot_px[None]], axis=0)
            fades = np.linspace(_TRAIL_FADE_MAX, _TRAIL_FADE_MIN, path.shape[0] - 1)
            for i in range(n):
                base = full[frame.node_of_robot[i]]
                for k in range(path.shape[0] - 1):
                    pg.draw.aaline(surf, _mix(base, _FLOOR, fades[k]), path[k, i], path[k + 1, i])

        # slots: faint line robot -> slot, faint dot on the slot
        slot_r = max(2.0, 0.3 * r_px)
        for i in range(n):
            faint = _mix(full[frame.node_of_robot[i]], _FLOOR, _SLOT_FADE)
            pg.draw.aaline(surf, faint, robot_px[i], slot_px[i])
            self._disc(surf, faint, slot_px[i], slot_r)

        # sensed links: thin green lines
        for a, b in frame.links:
            pg.draw.aaline(surf, _LINK, robot_px[a], robot_px[b])

        # ghost nodes: hollow diamond with a cross
        g = max(5.0, 1.3 * r_px)
        for k in range(n_nodes):
            colour = full[k]
            if not frame.active_nodes[k]:
                colour = _mix(colour, _FLOOR, _GHOST_INACTIVE_FADE)
            cx, cy = ghost_px[k]
            diamond = [(cx, cy - g), (cx + g, cy), (cx, cy + g), (cx - g, cy)]
            pg.draw.polygon(surf, colour, diamond, 2)
            pg.draw.line(surf, colour, (cx - 0.55 * g, cy), (cx + 0.55 * g, cy), 2)
            pg.draw.line(surf, colour, (cx, cy - 0.55 * g), (cx, cy + 0.55 * g), 2)

        # robots: inactive first (pale), then active on top (saturated, halo, outline)
        for i in np.argsort(robot_active, kind="stable"):
            base = full[frame.node_of_robot[i]]
            centre = robot_px[i]
            r_px = robot_r_px[i]
            tick_w = max(1, int(round(r_px / 5)))
            if robot_active[i]:
                halo_px = r_px + max(3.0, 0.45 * r_px)
                self._disc(surf, _mix(base, _FLOOR, _HALO_FADE), centre, halo_px)
                self._disc(surf, base, centre, r_px)
                self._ring(surf, _OUTLINE, centre, r_px, max(1, int(round(r_px / 8))))
                tick = _TICK
            else:
                self._disc(surf, _mix(base, _FLOOR, _INACTIVE_FADE), centre, r_px)
                tick = base
            pg.draw.line(surf, tick, centre, tip_px[i], tick_w)
            if frame.robot_type is not None:
                self._type_mark(surf, int(frame.robot_type[i]), centre, r_px)

    def _type_mark(self, surf: Any, kind: int, centre: Sequence[float], r_px: float) -> None:
        """The mark of type ``kind`` on a body of ``r_px`` pixels: none for the first type, then a
        dot, a ring, a bar across, a square (repeating after five types)."""
        pg = self._pg
        kind %= 5
        if kind == 0:
            return
        cx, cy = float(centre[0]), float(centre[1])
        inner = max(1.5, 0.35 * r_px)
        if kind == 1:
            self._disc(surf, _TYPE_MARK, (cx, cy), inner)
        elif kind == 2:
            self._ring(surf, _TYPE_MARK, (cx, cy), max(2.0, 0.55 * r_px), max(1, int(round(r_px / 6))))
        elif kind == 3:
            pg.draw.line(surf, _TYPE_MARK, (cx, cy - 0.7 * r_px), (cx, cy + 0.7 * r_px), max(2, int(round(r_px / 4))))
        else:
            side = max(3, int(round(0.8 * r_px)))
            pg.draw.rect(surf, _TYPE_MARK, pg.Rect(int(round(cx - side / 2)), int(round(cy - side / 2)), side, side))

    # -- type legend: a box naming each type beside a body of its size ----------------------

    def _draw_type_legend(self, surf: Any, frame: Frame) -> None:
        if self._font is None:  # no font: the marks alone (as the header, skipped gracefully)
            return
        pg = self._pg
        radius = frame.robot_radius_m
        sizes = []
        for k in range(len(frame.type_names)):  # a few types: one entry each
            members = np.flatnonzero(frame.robot_type == k)
            if isinstance(radius, np.ndarray):
                sizes.append(float(radius[members[0]]) if members.size else math.nan)  # a type's robots share a size
            else:
                sizes.append(float(radius))
        try:
            labels = [self._font.render(f"{name}" + (f"  d = {200 * r:.0f} cm" if math.isfinite(r) else ""), True, _TEXT)
                      for name, r in zip(frame.type_names, sizes)]
        except Exception:  # a font that fails at render time: skip the legend
            return
        body_px = [max(3.0, r * self._scale) if math.isfinite(r) else 3.0 for r in sizes]
        row_px = [max(label.get_height(), 2.0 * b) + 4 for label, b in zip(labels, body_px)]
        swatch_px = 2.0 * max(body_px) + 6
        width = int(round(6 + swatch_px + max(label.get_width() for label in labels) + 8))
        height = int(round(sum(row_px) + 8))
        left, top = self._legend_corner(frame, width, height)
        box = pg.Rect(left, top, width, height)
        pg.draw.rect(surf, _FLOOR, box)
        pg.draw.rect(surf, _LEGEND_EDGE, box, 1)
        y = float(top + 4)
        for k, (label, b, row) in enumerate(zip(labels, body_px, row_px)):
            centre = (left + 4 + swatch_px / 2.0, y + row / 2.0)
            self._disc(surf, _LEGEND_BODY, centre, b)
            self._type_mark(surf, k, centre, b)
            surf.blit(label, (left + 6 + swatch_px, y + (row - label.get_height()) / 2.0))
            y += row

    def _legend_corner(self, frame: Frame, width: int, height: int) -> tuple[int, int]:
        """(left, top) pixel of the legend box: the arena corner whose box covers the fewest robots
        (lower left first on a tie), so the legend hides as little of the swarm as it can."""
        (x0, y0), (x1, y1) = self.world_to_px(np.array([[0.0, 0.0], [self._arena.width_m, self._arena.height_m]]))
        corners = [(x0 + 4, y0 - 4 - height), (x1 - 4 - width, y0 - 4 - height), (x0 + 4, y1 + 4), (x1 - 4 - width, y1 + 4)]
        robots = self.world_to_px(frame.positions_m)
        covered = [int(((robots[:, 0] >= x) & (robots[:, 0] <= x + width) & (robots[:, 1] >= y)
                        & (robots[:, 1] <= y + height)).sum()) for x, y in corners]
        x, y = corners[int(np.argmin(covered))]
        return int(round(x)), int(round(y))

    # -- header: time, step, title, active node(s), scale bar ---------------------------

    def _draw_header(self, surf: Any, frame: Frame) -> None:
        if self._font is None:
            return
        active = np.flatnonzero(frame.active_nodes)
        n_nodes = frame.active_nodes.shape[0]
        parts: list[tuple[str, tuple[int, int, int]]] = [
            (f"t = {frame.time_s:.1f} s   step {frame.step}", _TEXT)
        ]
        if frame.title:
            parts.append((f"   {frame.title}", _TEXT))
        if active.size == 0:
            parts.append(("   no node active", _TEXT))
        elif active.size == n_nodes and n_nodes > 1:
            parts.append(("   all nodes active", _TEXT))
        else:
            parts.append(("   active node" + ("s" if active.size > 1 else "") + ": ", _TEXT))
            for j, k in enumerate(active):
                parts.append(((", " if j else "") + str(int(k)), node_colour(int(k))))
        try:
            x = float(self._pad_px)
            for text, colour in parts:
                img = self._font.render(text, True, colour)
                y = (self._header_px + self._pad_px - img.get_height()) / 2.0
                surf.blit(img, (x, y))
                x += img.get_width()
            self._draw_scale_bar(surf, x)
        except Exception:  # a font that fails at render time: skip the text
            return

    def _draw_scale_bar(self, surf: Any, text_end_px: float) -> None:
        pg = self._pg
        length_m = self._grid_step_m()
        length_px = length_m * self._scale
        label = self._font.render(f"{length_m:g} m", True, _TEXT)
        right = self._size[0] - self._pad_px
        left = right - label.get_width() - 6 - length_px
        if left < text_end_px + 10:  # no room beside the text
            return
        mid_y = (self._header_px + self._pad_px) / 2.0
        pg.draw.line(surf, _TEXT, (left, mid_y), (left + length_px, mid_y), 2)
        pg.draw.line(surf, _TEXT, (left, mid_y - 4), (left, mid_y + 4), 2)
        pg.draw.line(surf, _TEXT, (left + length_px, mid_y - 4), (left + length_px, mid_y + 4), 2)
        surf.blit(label, (right - label.get_width(), mid_y - label.get_height() / 2.0))

    # -- primitives ---------------------------------------------------------------------

    def _disc(
        self, surf: Any, colour: Sequence[int], centre: Sequence[float], radius: float
    ) -> None:
        draw = self._pg.draw
        if hasattr(draw, "aacircle"):  # pygame-ce >= 2.5
            draw.aacircle(surf, colour, (float(centre[0]), float(centre[1])), radius)
        else:  # pragma: no cover - older pygame-ce
            draw.circle(surf, colour, (float(centre[0]), float(centre[1])), radius)

    def _ring(
        self, surf: Any, colour: Sequence[int], centre: Sequence[float], radius: float, width: int
    ) -> None:
        draw = self._pg.draw
        if hasattr(draw, "aacircle"):
            draw.aacircle(surf, colour, (float(centre[0]), float(centre[1])), radius, width)
        else:  # pragma: no cover - older pygame-ce
            draw.circle(surf, colour, (float(centre[0]), float(centre[1])), radius, width)


# ----------------------------------------------------------------------------------------------
# Animations
# ----------------------------------------------------------------------------------------------


def save_animation(frames: Sequence[np.ndarray], path: str | Path, fps: int) -> Path:
    """Write ``frames`` (each ``(H, W, 3)`` ``uint8``, all the same size) as a GIF or MP4.

    The format follows the suffix of ``path``: ``.gif`` (Pillow, loops forever) or ``.mp4``
    (H.264 through imageio-ffmpeg; frame sides should be multiples of 16, which
    :class:`Renderer` frames are).  Returns the path written.

    Raises ``ValueError`` for another suffix, no frames, mismatched or malformed frames or a
    non-positive ``fps``; ``ImportError`` naming the extra to install if a writer is missing.
    Note that Pillow merges identical consecutive GIF frames (adding up their durations), so a
    GIF of a still scene may hold fewer frames than were given; playback time is unchanged.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in _ANIMATION_SUFFIXES:
        raise ValueError(
            f"save_animation: unsupported suffix {path.suffix!r} in {str(path)!r}; "
            f"use one of {', '.join(_ANIMATION_SUFFIXES)}"
        )
    if isinstance(fps, bool) or not isinstance(fps, (int, np.integer)) or fps < 1:
        raise ValueError(f"save_animation: fps = {fps!r} is invalid: must be an integer >= 1")
    if len(frames) == 0:
        raise ValueError("save_animation: no frames to write")
    stack = np.stack([np.asarray(f) for f in frames]) if _same_shape(frames) else None
    if stack is None or stack.ndim != 4 or stack.shape[-1] != 3:
        shapes = sorted({np.asarray(f).shape for f in frames})
        raise ValueError(
            f"save_animation: frames must all have one shape (H, W, 3), got shapes {shapes}"
        )
    if stack.dtype != np.uint8:
        raise ValueError(f"save_animation: frames must be uint8, got {stack.dtype}")

    require_extra("save_animation (imageio)", "render", "imageio.v3")
    import imageio.v3 as iio

    if suffix == ".mp4":  # the FFMPEG plugin's backend
        require_extra("writing .mp4 (imageio-ffmpeg)", "render", "imageio_ffmpeg")
    with atomic_path(path) as temporary:  # an interrupt leaves no empty or half-written file
        if suffix == ".gif":
            iio.imwrite(temporary, stack, plugin="pillow", extension=".gif", duration=1000.0 / fps, loop=0)
        else:
            iio.imwrite(temporary, stack, plugin="FFMPEG", fps=fps, codec="libx264", macro_block_size=16)
    return path


def _same_shape(frames: Sequence[np.ndarray]) -> bool:
    first = np.shape(frames[0])
    return all(np.shape(f) == first for f in frames)
