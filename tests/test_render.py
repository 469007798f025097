"""Tests of the render stage (pygame-ce, headless through SDL's dummy video driver)."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
pytest.importorskip("pygame", reason='rendering needs pip install "swarm-env[render]"')
iio = pytest.importorskip("imageio.v3")

from swarm_env.config import ArenaConfig, Obstacle, RenderConfig  # noqa: E402
from swarm_env.render import Frame, Renderer, node_colour, save_animation  # noqa: E402

ARENA = ArenaConfig(width_m=3.2, height_m=2.0)
RADIUS = 0.055


@pytest.fixture(autouse=True)
def _headless(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    monkeypatch.setenv("PYGAME_HIDE_SUPPORT_PROMPT", "1")


@pytest.fixture
def renderer():
    r = Renderer(RenderConfig(width_px=640), ARENA, "rgb_array")
    yield r
    r.close()


def make_frame(
    positions,
    nodes=None,
    active=None,
    links=None,
    trails=None,
    headings=None,
    slots=None,
    ghosts=None,
    title="test",
) -> Frame:
    pos = np.asarray(positions, float).reshape(-1, 2)
    n = len(pos)
    nodes = np.zeros(n, int) if nodes is None else np.asarray(nodes, int)
    n_nodes = int(nodes.max()) + 1 if n else 1
    active = np.ones(n_nodes, bool) if active is None else np.asarray(active, bool)
    # ghost nodes off the canvas unless given, so they never cover what a test looks at
    ghosts = np.full((len(active), 2), -100.0) if ghosts is None else ghosts
    return Frame(
        positions_m=pos,
        headings_rad=np.zeros(n) if headings is None else headings,
        robot_radius_m=RADIUS,
        node_of_robot=nodes,
        active_nodes=active,
        ghost_m=ghosts,
        slots_m=pos.copy() if slots is None else slots,  # slot on the robot: no slot line
        links=np.zeros((0, 2), int) if links is None else links,
        trails_m=np.zeros((0, n, 2)) if trails is None else trails,
        time_s=1.5,
        step=15,
        title=title,
    )


def colour_mask(img: np.ndarray, colour, tol: int = 12) -> np.ndarray:
    return np.all(np.abs(img.astype(int) - np.asarray(colour)) <= tol, axis=-1)


def arena_mask(renderer: Renderer, img: np.ndarray, colour, tol: int = 12) -> np.ndarray:
    """Pixels of ``colour`` on the arena floor (the header text uses node colours too)."""
    mask = colour_mask(img, colour, tol)
    top_row = int(renderer.world_to_px([0.0, ARENA.height_m])[1])
    mask[:top_row] = False
    return mask


def green_mask(img: np.ndarray) -> np.ndarray:
    r, g, b = (img[..., c].astype(int) for c in range(3))
    return (g > r + 50) & (g > b + 30)


# -- frame geometry --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("width_px", "arena"),
    [
        (640, ArenaConfig()),
        (650, ArenaConfig(width_m=3.2, height_m=2.0)),
        (500, ArenaConfig(width_m=1.0, height_m=1.0)),
        (333, ArenaConfig(width_m=10.0, height_m=1.7)),
        (800, ArenaConfig(width_m=1.3, height_m=4.1, wall_thickness_m=0.1)),
    ],
)
def test_frame_size_multiple_of_16_and_keeps_aspect(width_px: int, arena: ArenaConfig) -> None:
    r = Renderer(RenderConfig(width_px=width_px), arena, "rgb_array")
    try:
        w, h = r.frame_size_px
        assert w % 16 == 0 and h % 16 == 0
        assert width_px <= w < width_px + 16  # width rounded up, not changed otherwise
        corners = r.world_to_px(np.array([[0.0, 0.0], [arena.width_m, arena.height_m]]))
        span = np.abs(corners[1] - corners[0])
        assert span[0] / span[1] == pytest.approx(arena.width_m / arena.height_m, rel=1e-9)
        # the whole arena (walls included) lies inside the frame
        assert corners[:, 0].min() >= 0 and corners[:, 0].max() <= w
        assert corners[:, 1].min() >= 0 and corners[:, 1].max() <= h
    finally:
        r.close()


def test_rgb_array_is_uint8_hw3_matching_frame_size(renderer: Renderer) -> None:
    img = renderer.draw(make_frame([[1.6, 1.0]]))
    w, h = renderer.frame_size_px
    assert isinstance(img, np.ndarray)
    assert img.dtype == np.uint8
    assert img.shape == (h, w, 3)
    assert img.flags.writeable  # a copy, not a view of pygame's buffer


def test_world_to_px_has_y_up(renderer: Renderer) -> None:
    (x0, y0), (x1, y1) = renderer.world_to_px(np.array([[0.0, 0.0], [1.0, 1.0]]))
    assert x1 - x0 == pytest.approx(renderer.scale_px_per_m)
    assert y0 - y1 == pytest.approx(renderer.scale_px_per_m)  # larger y -> smaller row


# -- robots ----------------------------------------------------------------------------------


def test_robot_is_drawn_at_its_transformed_position(renderer: Renderer) -> None:
    xy = np.array([2.1, 0.7])
    img = renderer.draw(make_frame([xy]))
    mask = arena_mask(renderer, img, node_colour(0))
    assert mask.sum() > 50  # a disc, not a speck
    rows, cols = np.nonzero(mask)
    col, row = renderer.world_to_px(xy)
    assert abs(cols.mean() - col) < 3 and abs(rows.mean() - row) < 3
    # and nowhere else: every pixel of the robot's colour lies within its radius (+ halo)
    reach = RADIUS * renderer.scale_px_per_m + 2
    assert np.hypot(cols - col, rows - row).max() <= reach


def test_y_axis_points_up_in_the_image(renderer: Renderer) -> None:
    h = renderer.frame_size_px[1]
    w = renderer.frame_size_px[0]
    high = renderer.draw(make_frame([[0.4, 0.9 * ARENA.height_m]]))
    rows, cols = np.nonzero(arena_mask(renderer, high, node_colour(0)))
    assert rows.size and rows.mean() < 0.4 * h  # high y -> near the top
    assert cols.mean() < 0.3 * w  # small x -> near the left
    low = renderer.draw(make_frame([[2.8, 0.1 * ARENA.height_m]]))
    rows, cols = np.nonzero(arena_mask(renderer, low, node_colour(0)))
    assert rows.size and rows.mean() > 0.6 * h  # low y -> near the bottom
    assert cols.mean() > 0.7 * w


def test_active_and_inactive_robots_differ(renderer: Renderer) -> None:
    xy = np.array([1.6, 1.0])
    col, row = np.round(renderer.world_to_px(xy)).astype(int)
    probe = (row, col - 4)  # left of the centre, away from the heading tick (heading 0 = +x)
    on = renderer.draw(make_frame([xy], active=[True]))[probe].astype(int)
    off = renderer.draw(make_frame([xy], active=[False]))[probe].astype(int)
    assert np.abs(on - off).sum() > 60
    white = np.array([255, 255, 255])
    assert np.abs(on - white).sum() > np.abs(off - white).sum()  # inactive is paler
    assert np.abs(on - np.asarray(node_colour(0))).sum() < 30


def test_active_robot_has_a_highlight_ring(renderer: Renderer) -> None:
    xy = np.array([1.63, 1.07])  # off the grid lines
    col, row = renderer.world_to_px(xy)
    r_px = RADIUS * renderer.scale_px_per_m
    probe = (int(round(row)), int(round(col - r_px - 2.5)))  # just outside the body
    on = renderer.draw(make_frame([xy], active=[True]))[probe].astype(int)
    off = renderer.draw(make_frame([xy], active=[False]))[probe].astype(int)
    floor = np.array([255, 255, 255])
    assert np.abs(off - floor).sum() < 10  # nothing around an inactive robot
    tint = np.asarray(node_colour(0))
    assert np.abs(on - tint).sum() < np.abs(off - tint).sum() - 30  # a halo in the node colour


def test_heading_tick_follows_the_heading(renderer: Renderer) -> None:
    xy = np.array([1.6, 1.0])
    col, row = renderer.world_to_px(xy)
    r_px = RADIUS * renderer.scale_px_per_m
    right = (int(round(row)), int(round(col + 0.6 * r_px)))
    up = (int(round(row - 0.6 * r_px)), int(round(col)))
    east = renderer.draw(make_frame([xy], headings=np.array([0.0])))
    north = renderer.draw(make_frame([xy], headings=np.array([np.pi / 2])))
    white = np.array([255, 255, 255])
    assert np.abs(east[right].astype(int) - white).sum() < 40  # tick towards +x
    assert np.abs(north[up].astype(int) - white).sum() < 40  # tick towards +y = up
    assert np.abs(north[right].astype(int) - white).sum() > 100


# -- links, trails, slots, obstacles ---------------------------------------------------------


def test_links_draw_green_pixels_between_robots(renderer: Renderer) -> None:
    a, b = np.array([0.8, 0.6]), np.array([2.4, 1.4])
    without = renderer.draw(make_frame([a, b]))
    with_link = renderer.draw(make_frame([a, b], links=np.array([[0, 1]])))
    assert not green_mask(without).any()
    green = green_mask(with_link)
    # green along the segment between the robots, e.g. around its midpoint
    col, row = np.round(renderer.world_to_px((a + b) / 2)).astype(int)
    assert green[row - 2 : row + 3, col - 2 : col + 3].any()
    rows, cols = np.nonzero(green)
    pa, pb = renderer.world_to_px(np.stack([a, b]))
    assert cols.min() >= min(pa[0], pb[0]) - 1 and cols.max() <= max(pa[0], pb[0]) + 1


def test_empty_links_are_accepted(renderer: Renderer) -> None:
    frame = make_frame([[1.0, 1.0], [2.0, 1.0]], links=np.zeros((0, 2), int))
    assert frame.links.shape == (0, 2)
    assert renderer.draw(frame) is not None


def test_trails_and_slot_lines_change_pixels(renderer: Renderer) -> None:
    pos = np.array([[2.4, 1.0]])
    plain = renderer.draw(make_frame(pos))
    trail = np.stack([np.array([[0.6 + 0.1 * t, 1.0]]) for t in range(10)])  # (10, 1, 2)
    trailed = renderer.draw(make_frame(pos, trails=trail))
    col, row = np.round(renderer.world_to_px([1.0, 1.0])).astype(int)
    rows = slice(row - 1, row + 2)
    assert np.abs(trailed[rows, col].astype(int) - plain[rows, col]).sum() > 0
    slotted = renderer.draw(make_frame(pos, slots=np.array([[2.4, 0.3]])))
    col, row = np.round(renderer.world_to_px([2.4, 0.6])).astype(int)
    cols = slice(col - 1, col + 2)
    assert np.abs(slotted[row, cols].astype(int) - plain[row, cols]).sum() > 0


def test_ghost_nodes_are_drawn_in_their_node_colour(renderer: Renderer) -> None:
    ghosts = np.array([[1.0, 1.0], [2.2, 1.0]])
    img = renderer.draw(
        make_frame([[0.3, 1.8], [0.6, 1.8]], nodes=[0, 1], active=[True, True], ghosts=ghosts)
    )
    for k, g in enumerate(ghosts):
        col, row = np.round(renderer.world_to_px(g)).astype(int)
        patch = img[row - 14 : row + 15, col - 14 : col + 15]
        assert colour_mask(patch, node_colour(k), tol=20).sum() > 10


def test_obstacles_are_drawn() -> None:
    arena = ArenaConfig(
        obstacles=(
            Obstacle(kind="circle", center_xy_m=(1.0, 1.0), radius_m=0.2),
            Obstacle(kind="box", center_xy_m=(2.3, 1.0), size_xy_m=(0.4, 0.2), angle_rad=0.4),
        )
    )
    plain = Renderer(RenderConfig(), ARENA, "rgb_array")
    with_obstacles = Renderer(RenderConfig(), arena, "rgb_array")
    try:
        frame = make_frame([[0.4, 1.7]])
        a, b = plain.draw(frame), with_obstacles.draw(frame)
        for centre in ([1.0, 1.0], [2.3, 1.0]):
            col, row = np.round(with_obstacles.world_to_px(centre)).astype(int)
            assert np.abs(a[row, col].astype(int) - b[row, col]).sum() > 100
    finally:
        plain.close()
        with_obstacles.close()


# -- text ------------------------------------------------------------------------------------


def test_header_text_is_drawn_and_skipped_gracefully_without_font(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import pygame

    frame = make_frame([[1.6, 1.0]])
    with_font = Renderer(RenderConfig(), ARENA, "rgb_array")
    img_font = with_font.draw(frame)
    with_font.close()

    def broken_font(*args, **kwargs):
        raise pygame.error("font module unavailable")

    monkeypatch.setattr(pygame.font, "Font", broken_font)
    no_font = Renderer(RenderConfig(), ARENA, "rgb_array")
    img_plain = no_font.draw(frame)
    no_font.close()
    assert img_plain.shape == img_font.shape
    header = slice(0, 14)  # the text band above the arena
    dark_font = (img_font[header].max(axis=-1) < 100).sum()
    dark_plain = (img_plain[header].max(axis=-1) < 100).sum()
    assert dark_plain == 0
    assert dark_font > 50


# -- validation and lifecycle ----------------------------------------------------------------


def test_frame_rejects_bad_shapes() -> None:
    with pytest.raises(ValueError, match="headings_rad"):
        Frame(
            positions_m=np.zeros((3, 2)),
            headings_rad=np.zeros(2),
            robot_radius_m=RADIUS,
            node_of_robot=np.zeros(3, int),
            active_nodes=np.ones(1, bool),
            ghost_m=np.zeros((1, 2)),
            slots_m=np.zeros((3, 2)),
            links=np.zeros((0, 2), int),
            trails_m=np.zeros((0, 3, 2)),
            time_s=0.0,
            step=0,
        )
    with pytest.raises(ValueError, match="node_of_robot"):
        make_frame([[1.0, 1.0]], nodes=[1], active=[True])


def test_bad_mode_is_rejected() -> None:
    with pytest.raises(ValueError, match="mode"):
        Renderer(RenderConfig(), ARENA, "ansi")  # type: ignore[arg-type]


def test_close_twice_is_fine_and_draw_after_close_raises() -> None:
    r = Renderer(RenderConfig(), ARENA, "rgb_array")
    r.close()
    r.close()
    with pytest.raises(RuntimeError):
        r.draw(make_frame([[1.0, 1.0]]))


def test_human_mode_draws_to_a_window_and_returns_none() -> None:
    r = Renderer(RenderConfig(render_fps=60), ARENA, "human")
    try:
        assert r.draw(make_frame([[1.0, 1.0]])) is None
        assert r.draw(make_frame([[1.1, 1.0]])) is None
    finally:
        r.close()
        r.close()


def test_import_does_not_import_pygame() -> None:
    code = "import swarm_env.render, sys; assert 'pygame' not in sys.modules"
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 0, result.stderr


def test_missing_pygame_raises_import_error_with_hint(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pygame", None)  # makes `import pygame` fail
    with pytest.raises(ImportError, match=r'optional extra \[render\]: pip install -c constraints.txt -e "\.\[render\]"'):
        Renderer(RenderConfig(), ARENA, "rgb_array")


# -- animations ------------------------------------------------------------------------------


def _frames(renderer: Renderer, n: int) -> list[np.ndarray]:
    # distinct frames: Pillow merges identical consecutive GIF frames
    return [renderer.draw(make_frame([[0.5 + 0.2 * k, 1.0]])) for k in range(n)]


def test_save_animation_writes_a_readable_gif(renderer: Renderer, tmp_path) -> None:
    frames = _frames(renderer, 4)
    out = save_animation(frames, tmp_path / "anim.gif", fps=10)
    assert out == tmp_path / "anim.gif" and out.stat().st_size > 0
    back = iio.imread(out, index=None)
    assert back.shape[0] == len(frames)
    assert back.shape[1:3] == frames[0].shape[:2]


def test_save_animation_rejects_bad_input(renderer: Renderer, tmp_path) -> None:
    frames = _frames(renderer, 2)
    with pytest.raises(ValueError, match="suffix"):
        save_animation(frames, tmp_path / "anim.avi", fps=10)
    with pytest.raises(ValueError, match="no frames"):
        save_animation([], tmp_path / "anim.gif", fps=10)
    with pytest.raises(ValueError, match="shape"):
        save_animation([frames[0], frames[1][:-16]], tmp_path / "anim.gif", fps=10)
    with pytest.raises(ValueError, match="fps"):
        save_animation(frames, tmp_path / "anim.gif", fps=0)
    assert not any(tmp_path.iterdir())


def test_save_mp4_without_imageio_ffmpeg_names_the_extra(
    renderer: Renderer, tmp_path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    with pytest.raises(ImportError, match="imageio-ffmpeg"):
        save_animation(_frames(renderer, 2), tmp_path / "anim.mp4", fps=10)


def test_save_animation_writes_an_mp4(renderer: Renderer, tmp_path) -> None:
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    frames = _frames(renderer, 5)
    out = save_animation(frames, tmp_path / "anim.mp4", fps=10)
    assert out.read_bytes()[4:8] == b"ftyp"  # an MP4 container
    # (imageio's FFMPEG reader leaks its pipes, a ResourceWarning: count with ffmpeg itself)
    n_frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert n_frames == len(frames)
    assert seconds == pytest.approx(len(frames) / 10, abs=0.15)


@pytest.mark.parametrize(("preset", "expected"), [(None, "dummy"), ("offscreen", "offscreen")])
def test_rgb_array_defaults_to_the_dummy_video_driver(preset, expected) -> None:
    code = (
        "import os\n"
        "from swarm_env.config import ArenaConfig, RenderConfig\n"
        "from swarm_env.render import Renderer\n"
        "r = Renderer(RenderConfig(), ArenaConfig(), 'rgb_array')\n"
        "print(os.environ['SDL_VIDEODRIVER'])\n"
        "r.close()\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "SDL_VIDEODRIVER"}
    if preset is not None:
        env["SDL_VIDEODRIVER"] = preset
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == expected


# -- robot types: marks and the legend -------------------------------------------------------


def typed_frame(positions, type_names, robot_type, radii=RADIUS) -> Frame:
    base = make_frame(positions)
    return Frame(**{**{f: getattr(base, f) for f in base.__dataclass_fields__}, "robot_radius_m": radii,
                    "type_names": type_names, "robot_type": robot_type})


LEGEND_ROBOTS = [[2.6, 1.6], [2.8, 1.6], [3.0, 1.6]]  # upper right: the legend goes to the lower left


def test_one_type_draws_the_picture_as_before(renderer: Renderer) -> None:
    plain = renderer.draw(make_frame(LEGEND_ROBOTS))
    one = renderer.draw(typed_frame(LEGEND_ROBOTS, ("default",), None))
    assert np.array_equal(plain, one)


def test_a_legend_names_the_types_only_when_there_are_several(renderer: Renderer) -> None:
    plain = renderer.draw(make_frame(LEGEND_ROBOTS))
    radii = np.array([RADIUS, 2 * RADIUS, RADIUS])
    typed = renderer.draw(typed_frame(LEGEND_ROBOTS, ("default", "big"), np.array([0, 1, 0]), radii))
    changed = np.any(plain != typed, axis=-1)
    # the lower left corner holds the legend box: its border is drawn there and nowhere on the plain picture
    (x0, y0), = renderer.world_to_px(np.array([[0.0, 0.0]]))
    corner = changed[int(y0) - 60:int(y0), int(x0):int(x0) + 120]
    assert corner.sum() > 300
    assert colour_mask(typed, (120, 120, 125), tol=2)[int(y0) - 80:int(y0), int(x0):int(x0) + 200].sum() > 50
    assert not colour_mask(plain, (120, 120, 125), tol=2)[int(y0) - 80:int(y0), int(x0):int(x0) + 200].any()
    # the second type's body carries its mark (a dark dot at its centre), the first's does not
    (bx, by), = renderer.world_to_px(np.array([LEGEND_ROBOTS[1]]))
    assert colour_mask(typed, (20, 20, 20), tol=10)[int(by) - 2:int(by) + 3, int(bx) - 2:int(bx) + 3].sum() >= 9
    (ax, ay), = renderer.world_to_px(np.array([LEGEND_ROBOTS[0]]))
    assert not colour_mask(typed, (20, 20, 20), tol=10)[int(ay) - 2:int(ay) + 3, int(ax) - 2:int(ax) + 3].any()


def test_the_legend_avoids_the_corner_the_robots_are_in(renderer: Renderer) -> None:
    lower_left = [[0.2, 0.2], [0.35, 0.2], [0.5, 0.2]]
    types = ("default", "big")
    img = renderer.draw(typed_frame(lower_left, types, np.array([0, 1, 0])))
    (x0, y0), (x1, _) = renderer.world_to_px(np.array([[0.0, 0.0], [ARENA.width_m, 0.0]]))
    edge = colour_mask(img, (120, 120, 125), tol=2)
    assert not edge[int(y0) - 80:int(y0), int(x0):int(x0) + 150].any()
    assert edge[int(y0) - 80:int(y0), int(x1) - 250:int(x1)].sum() > 50  # the lower right instead


def test_bad_robot_types_are_refused() -> None:
    with pytest.raises(ValueError, match=r"Frame.robot_type must be \(3,\) integers in \[0, 2\)"):
        typed_frame(LEGEND_ROBOTS, ("a", "b"), np.array([0, 2, 0]))
    with pytest.raises(ValueError, match=r"Frame.robot_type must be \(3,\) integers"):
        typed_frame(LEGEND_ROBOTS, ("a", "b"), None)


def test_the_env_renders_its_types_with_a_legend_and_the_default_env_without() -> None:
    import swarm_env

    base = swarm_env.make_config("one_node_4")
    typed = base.with_overrides(types=[{"name": "big", "diameter_m": 0.15}],
                                formation={"nodes": [{"beacon_xy_m": [1.6, 1.0], "n_robots": 4,
                                                      "robot_types": [["big", 2], ["default", 2]]}]})
    images = []
    for config in (base, typed):
        env = swarm_env.parallel_env(config=config, render_mode="rgb_array")
        env.reset(seed=0)
        images.append(env.render())
        env.close()
    edge = [colour_mask(img, (120, 120, 125), tol=0) for img in images]
    assert not edge[0].any() and edge[1].sum() > 100  # the legend box's border, with two types only
