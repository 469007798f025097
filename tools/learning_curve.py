"""Print learning curves from a run folder's TensorBoard scalars (any backend's ``tb/``).

    python tools/learning_curve.py RUN_FOLDER [--tag TAG ...] [--every K]

Without ``--tag`` it lists the tags.  Each row is one logged step (BenchMARL logs one per
iteration, its x axis; the ``counters_total_frames`` tag, when present, gives the env-steps at
that iteration, and the table shows them).
"""

from __future__ import annotations

import argparse
from pathlib import Path


def scalars(folder: Path) -> dict[str, dict[int, float]]:
    """Every scalar tag under ``folder/tb`` -> {step: value} (the last value of a step wins)."""
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    out: dict[str, dict[int, float]] = {}
    for path in sorted((folder / "tb").rglob("events.out.tfevents.*")):
        events = EventAccumulator(str(path), size_guidance={"scalars": 0})
        events.Reload()
        for tag in events.Tags()["scalars"]:
            out.setdefault(tag, {}).update({e.step: e.value for e in events.Scalars(tag)})
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--tag", action="append", default=[])
    parser.add_argument("--every", type=int, default=1, help="print every K-th row (and the last)")
    args = parser.parse_args()
    data = scalars(args.run)
    if not args.tag:
        print("\n".join(sorted(data)))
        return 0
    missing = [t for t in args.tag if t not in data]
    if missing:
        parser.error(f"no such tag(s): {', '.join(missing)}; run without --tag to list them")
    frames = data.get("counters_total_frames", {})
    steps = sorted(set().union(*(data[t] for t in args.tag)))
    print("| step | env-steps | " + " | ".join(args.tag) + " |")
    print("|---|---|" + "---|" * len(args.tag))
    for k, step in enumerate(steps):
        if k % args.every and k != len(steps) - 1:
            continue
        values = [f"{data[t][step]:.3f}" if step in data[t] else "" for t in args.tag]
        print(f"| {step} | {int(frames[step]) if step in frames else ''} | " + " | ".join(values) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
