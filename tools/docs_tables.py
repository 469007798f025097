"""The generated reference pages of docs/: the observation layout and the info schema, from code.

    PYTHONPATH=$PWD python tools/docs_tables.py          # rewrites docs/observation.md, docs/infos.md
    PYTHONPATH=$PWD python tools/docs_tables.py --check  # exit 1 if a committed page differs

The observation table comes from ``swarm_env.obs_layout(config)`` (names, widths, slices,
bounds, ``ObsLayout.describe()``), the info table from ``swarm_env.infos.info_schema``.
``tests/test_docs.py`` checks that the committed pages equal these functions' output.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

import swarm_env
from swarm_env.infos import info_schema

ROOT = Path(__file__).resolve().parents[1]
REGENERATE = "PYTHONPATH=$PWD python tools/docs_tables.py"


def _slice_text(where: slice) -> str:
    return f"{where.start}" if where.stop - where.start == 1 else f"{where.start}-{where.stop - 1}"


def _bound_text(value: float) -> str:
    return f"{float(value):.6g}"


def _layout_rows(layout: swarm_env.ObsLayout) -> list[str]:
    text = layout.describe()
    low, high = layout.bounds
    rows = ["| field | width | indices | low | high | meaning |", "|---|---|---|---|---|---|"]
    for name in layout.names:
        where = layout.slices[name]
        width = ("1" if name in layout.scalar_names else "K_s" if name in layout.static_names
                 else "K D" if name == "nbr_message" else "K")
        rows.append(f"| `{name}` | {width} | {_slice_text(where)} | {_bound_text(low[where.start])} | "
                    f"{_bound_text(high[where.start])} | {text[name]} |")
    return rows


def observation_markdown() -> str:
    """docs/observation.md: the observation layout of the default scenario, ideal and shared channel."""
    ideal = swarm_env.obs_layout(swarm_env.make_config())
    shared = swarm_env.obs_layout(swarm_env.make_config(radio_mac="aloha"))
    static = swarm_env.obs_layout(swarm_env.make_config(ir_static_rays=8))
    k = ideal.n_neighbours
    lines = [
        "# Observation reference",
        "",
        f"Generated from `swarm_env.obs_layout(config)` by `tools/docs_tables.py` (regenerate: `{REGENERATE}`).",
        "Every robot gets one `float32` vector with this layout; read it by name, never by index:",
        "`env.obs_layout.get(obs, \"nbr_range_m\")` gives the scalar fields with shape `(B,)` and the",
        "neighbour fields with shape `(B, K)`. The scalar fields come first, then each neighbour",
        "field's K entries (the K neighbours with the shortest sensed range, shortest first).",
        f"K is `n_neighbours` (default {k}); the size is `{len(ideal.scalar_names)} + {len(ideal.neighbour_names)} K`"
        f" ({ideal.size} at K = {k}) on the ideal channel and `{len(shared.scalar_names)} + "
        f"{len(shared.neighbour_names)} K` ({shared.size}) on a shared radio channel.",
        "Indices and bounds are those of the default scenario `four_nodes_10` (the range and vector",
        "bounds follow the radio range and the formation; the age bound is the radio's expiry).",
        "",
        "## The ideal channel (default)",
        "",
        *_layout_rows(ideal),
        "",
        "## A shared radio channel (`radio_mac=\"aloha\"` or `\"tdma\"`)",
        "",
        "The packet ages join the layout: `beacon_age_s` after the scalar fields, `nbr_age_s` after the",
        "neighbour fields.",
        "",
        *_layout_rows(shared),
        "",
        "## Static IR rays (`ir_static_rays=K_s`, opt-in)",
        "",
        "With `ir_static_rays` = K_s > 0 two blocks of K_s entries follow the neighbour fields (before",
        "a task's fields): ray k looks along the body-frame bearing `2 pi k / K_s` (wrapped to (-pi, pi];",
        "`obs_layout.static_bearings_rad`), k = 0 straight ahead, and reads the IR range from the robot's",
        "centre to the first wall or obstacle surface along it (`swarm_env.static_ir`, docs/safety.md).",
        f"The ideal channel with K_s = {static.n_static_rays}:",
        "",
        *_layout_rows(static)[:2],
        *_layout_rows(static)[2 + len(ideal.names):],
        "",
        "## Messages (`message_dim` = D > 0, here 4 on a shared channel)",
        "",
        "The message block follows the neighbour fields (and comes before a task's fields):",
        "`nbr_message`, K D values slot-major (`obs_layout.get(obs, \"nbr_message\")` gives `(B, K, D)`), and",
        "`nbr_message_age_s`, K values. The size grows by `(D + 1) K`. See [messages](messages.md).",
        "",
        *_layout_rows(swarm_env.obs_layout(swarm_env.make_config(radio_mac="aloha", message_dim=4))),
    ]
    return "\n".join(lines) + "\n"


def infos_markdown() -> str:
    """docs/infos.md: every info key of the default scenario's env, with the safety filter's keys."""
    config = swarm_env.make_config()
    keys = info_schema(config.reward, safety_filter=True)
    safety = {key.name for key in keys} - {key.name for key in info_schema(config.reward)}
    lines = [
        "# Info reference",
        "",
        f"Generated from `swarm_env.infos.info_schema` by `tools/docs_tables.py` (regenerate: `{REGENERATE}`).",
        "Every key of the step and reset infos, in the engine's order. `SwarmEnv` gives each agent a",
        "dict (a per-robot key as the robot's own value, a per-copy key as its copy's);",
        "`SwarmVectorEnv` gives arrays, `(M, N)` per robot and `(M,)` per copy. The reward terms",
        "`reward_<term>` are those the reward config yields (the default's below). A reset writes",
        "`0` for the keys that count or sum what a step did, and the value measured in the state the",
        "reset started for the others.",
        "",
        "| key | dtype | per | at a reset | meaning |",
        "|---|---|---|---|---|",
    ]
    for key in keys:
        per = "robot" if key.per_robot else "copy"
        reset = "0" if key.on_reset == "zero" else "measured"
        note = " (safety filter on only)" if key.name in safety else ""
        lines.append(f"| `{key.name}` | `{np.dtype(key.dtype).name}` | {per} | {reset} | {key.meaning}{note} |")
    lines += [
        "",
        "The metrics by robot type of a swarm of several types (contacts by type pair, energy and settled",
        "flag by type) are no step infos: they are end-of-episode figures of the episode ledger",
        "(`EpisodeSummary.typed()`), in the training adapters' end-of-episode `team` dict and the",
        "TensorBoard `team/` scalars; [Robot types](robot_types.md#metrics-by-type) lists where each is logged.",
    ]
    return "\n".join(lines) + "\n"


PAGES = {"docs/observation.md": observation_markdown, "docs/infos.md": infos_markdown}
"""Each generated page (path under the repository root) and the function that writes it."""


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="compare instead of writing; exit 1 on a difference")
    args = parser.parse_args(argv)
    stale = []
    for relative, make in PAGES.items():
        path, text = ROOT / relative, make()
        if args.check:
            if not path.exists() or path.read_text() != text:
                stale.append(relative)
        else:
            path.write_text(text)
            print(f"wrote {relative}")
    if stale:
        print(f"stale: {', '.join(stale)}; regenerate: {REGENERATE}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
