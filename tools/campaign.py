"""Keep every core on the declared long runs until a deadline (a session's end), one command.

Usage::

    python tools/campaign.py experiments/campaign.yml --until 13:30 [--lanes 2] [--logs DIR] [--dry-run]
    python tools/campaign.py experiments/campaign.yml --status

The plan (YAML, :func:`load_plan`) lists the long runs in order of priority, each a command that
takes ``--max-hours H`` and stops by itself within them, committing what it finished:
``swarm-tune ... --commit`` (between trials) and ``swarm-eval study run ... --commit
--carry-over`` (it interrupts its run at the end and commits the checkpoint, which the next
session resumes).  Each of ``--lanes`` lanes (one per core) runs one item at a time, and when it
ends, the first item that

- is not running in another lane, unless the item says ``parallel: true`` (a study runner: its
  runs are claimed one by one, so two runners share a study);
- has not failed (a nonzero exit) in this campaign;
- did not just end with nothing to do: an item that ends within ``idle_s`` seconds (a finished
  search, a study whose methods all wait on searches) is left out until some other item has run
  for longer than that since (a search that finishes may make a study's methods runnable),

with ``--max-hours`` set to the hours left until ``--until``.  So a search that stops early (its
next trial would not fit) hands the rest of its core to the next item instead of leaving it
idle.  No item starts with less than ``min_hours`` left.  The children run under ``nice``, each in a
process group of its own; Ctrl-C or SIGTERM of the campaign sends them SIGINT (they checkpoint
and carry their runs over, as at their own deadline) and waits for them.  Each launch writes its
output to ``LOGS/HHMMSS_<item>.log``; the campaign prints a line per launch and per end.

``--status`` prints, instead, where each item stands, read from what its folder holds (a search's
``study.db`` and ``best.yml``, a study's run records and carried copies: what is committed), as
Markdown tables (:func:`status_tables`).
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime as dt
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import yaml

PROG = "campaign"


@dataclasses.dataclass(frozen=True)
class Item:
    """One long run of the plan."""

    name: str
    """Unique name (the log files and the campaign's lines use it)."""
    command: tuple[str, ...]
    """The command without ``--max-hours`` (the campaign appends it)."""
    parallel: bool = False
    """Whether two lanes may run it at once."""


@dataclasses.dataclass(frozen=True)
class Plan:
    """A campaign's items, in order of priority, and its rules."""

    items: tuple[Item, ...]
    """The long runs, the first the most urgent."""
    idle_s: float = 60.0
    """An item that ends within this many seconds had nothing to do, s."""
    min_hours: float = 0.25
    """No item starts with fewer hours left, h."""
    nice: int = 10
    """The children's niceness (the developer's own commands keep the machine responsive)."""


def load_plan(path: str | Path) -> Plan:
    """The plan in ``path``; ValueError naming the file and the field for a bad one."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("items"), list) or not data["items"]:
        raise ValueError(f"{path}: a mapping with a non-empty list 'items' expected")
    unknown = set(data) - {"items", "idle_s", "min_hours", "nice"}
    if unknown:
        raise ValueError(f"{path}: unknown field(s) {', '.join(sorted(unknown))} (allowed: items, idle_s, min_hours, nice)")
    items = []
    for index, raw in enumerate(data["items"]):
        where = f"{path}: items[{index}]"
        if not isinstance(raw, dict) or set(raw) - {"name", "command", "parallel"} or "name" not in raw or "command" not in raw:
            raise ValueError(f"{where}: a mapping of name, command and optionally parallel expected, got {raw!r}")
        command = shlex.split(raw["command"]) if isinstance(raw["command"], str) else raw["command"]
        if not command or not all(isinstance(part, str) for part in command):
            raise ValueError(f"{where}.command: a command line or a list of strings expected, got {raw['command']!r}")
        if "--max-hours" in command:
            raise ValueError(f"{where}.command: leave --max-hours out (the campaign sets it to the hours left)")
        if not isinstance(raw.get("parallel", False), bool):
            raise ValueError(f"{where}.parallel: true or false expected, got {raw['parallel']!r}")
        items.append(Item(str(raw["name"]), tuple(command), raw.get("parallel", False)))
    names = [item.name for item in items]
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: item names must be unique, got {names}")
    rules = {key: data[key] for key in ("idle_s", "min_hours", "nice") if key in data}
    for key, value in rules.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
            raise ValueError(f"{path}: {key} must be a number >= 0, got {value!r}")
    return Plan(tuple(items), **rules)


def _option(command: Sequence[str], flag: str) -> str | None:
    return command[command.index(flag) + 1] if flag in command[:-1] else None


def status_tables(plan: Plan) -> str:
    """Markdown tables of where the plan's searches (``swarm-tune SEARCH --out DIR``) and studies
    (``swarm-eval study run --spec SPEC --runs DIR``) stand: per search its finished trials
    (:func:`training.tuning.search_progress`), per study its runs by state, robot-steps and hours
    (:func:`experiments.study.runner.study_progress`).  Other items are listed as not read."""
    from experiments.study import load_study
    from experiments.study.runner import study_progress
    from training.tuning import search_progress

    searches, studies, other = [], [], []
    for item in plan.items:
        command = list(item.command)
        if command[0] == "swarm-tune" and len(command) > 1 and _option(command, "--out"):
            searches.append((item.name, search_progress(command[1], _option(command, "--out"))))
        elif command[:3] == ["swarm-eval", "study", "run"] and _option(command, "--spec") and _option(command, "--runs"):
            rows = study_progress(load_study(_option(command, "--spec")), Path(_option(command, "--runs")))
            studies.append((item.name, rows))
        else:
            other.append(item.name)
    lines = []
    if searches:
        lines += ["| search | finished of the budget | complete / pruned / failed | interrupted (not counted) | running | "
                  "best trial, score | hours of the finished trials |", "|---|---|---|---|---|---|---|"]
        for name, p in searches:
            finished = p["complete"] + p["pruned"] + p["failed"]
            best = f"{p['best_trial']}, {p['best_score']:.4f}" if p["best_trial"] is not None else "-"
            lines.append(f"| {name}{' (done)' if p['done'] else ''} | {finished} of {p['n_trials']} | {p['complete']} / "
                         f"{p['pruned']} / {p['failed']} | {p['interrupted']} | {p['running']} | {best} | {p['wall_h']:.2f} |")
        lines.append("")
    if studies:
        lines += ["| study | runs | finished | carried (robot-steps of the checkpoint) | waiting on a search | not started | "
                  "hours of the finished and carried runs | on this machine, not committed (robot-steps) |",
                  "|---|---|---|---|---|---|---|---|"]
        for name, rows in studies:
            by = {state: [r for r in rows if r["state"] == state] for state in ("finished", "carried", "waiting", "not started")}
            carried = ", ".join(f"{r['run']} ({r['timesteps']:,})" for r in by["carried"]) or "-"
            here = ", ".join(f"{r['run']} ({r['here']:,})" for r in rows if r["here"] is not None) or "-"
            hours = sum(r["wall_h"] or 0.0 for r in rows)
            lines.append(f"| {name} | {len(rows)} | {len(by['finished'])} | {len(by['carried'])}: {carried} | "
                         f"{len(by['waiting'])} | {len(by['not started'])} | {hours:.2f} | {here} |")
        lines.append("")
        for name, rows in studies:
            done = [r for r in rows if r["state"] == "finished"]
            if done:
                lines.append(f"{name}, finished: " + ", ".join(f"{r['run']} ({r['timesteps']:,} robot-steps, {r['wall_h']} h)"
                                                             for r in done))
    if other:
        lines.append(f"not read (neither a swarm-tune nor a swarm-eval study run command): {', '.join(other)}")
    return "\n".join(lines).rstrip() + "\n"


def hours_left(deadline_s: float, now_s: float) -> float:
    """The hours from ``now_s`` to ``deadline_s`` (epoch seconds), rounded down to 0.01 h so a
    child never gets more than is left."""
    return max(0.0, int((deadline_s - now_s) / 36.0) / 100.0)


def next_item(plan: Plan, running: Sequence[str], failed: set[str], idle_since: dict[str, int], epoch: int) -> Item | None:
    """The first item a free lane may start (module docstring), None if none: ``running`` the
    items the other lanes run, ``idle_since[name]`` the epoch at which the item last ended with
    nothing to do, ``epoch`` the number of ends after real work so far."""
    for item in plan.items:
        if item.name in failed or idle_since.get(item.name) == epoch:
            continue
        if item.name in running and not item.parallel:
            continue
        return item
    return None


@dataclasses.dataclass
class _Launch:
    item: Item
    process: subprocess.Popen
    started_s: float


def run_campaign(plan: Plan, deadline_s: float, lanes: int, logs: Path, *, dry_run: bool = False,
                 clock: Callable[[], float] = time.time, poll_s: float = 1.0,
                 echo: Callable[[str], None] = lambda line: print(line, flush=True)) -> int:
    """Run ``plan`` on ``lanes`` lanes until ``deadline_s`` (epoch seconds); returns 0, or 1 if an
    item failed.  ``dry_run`` prints what the first round would start and starts nothing."""
    if lanes < 1:
        raise ValueError(f"--lanes must be >= 1, got {lanes}")
    missing = [f"{item.name} ({item.command[0]!r})" for item in plan.items if shutil.which(item.command[0]) is None]
    if missing:  # else each would "fail" at once with status 127 and the campaign end with nothing run
        raise ValueError(f"command(s) not found on PATH: {', '.join(missing)} (activate the environment that "
                         "installs swarm-env, or name the command by its path)")
    logs.mkdir(parents=True, exist_ok=True)
    running: dict[int, _Launch] = {}
    failed: set[str] = set()
    idle_since: dict[str, int] = {}
    epoch = 0
    stopping = False

    def on_signal(signum: int, frame: object) -> None:
        nonlocal stopping
        stopping = True

    previous = {sig: signal.signal(sig, on_signal) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        while True:
            for lane, launch in list(running.items()):
                status = launch.process.poll()
                if status is None:
                    continue
                del running[lane]
                took_s = clock() - launch.started_s
                echo(f"{PROG}: lane {lane}: {launch.item.name} ended with status {status} after {took_s / 3600:.2f} h")
                if status != 0:
                    failed.add(launch.item.name)
                elif took_s < plan.idle_s:
                    idle_since[launch.item.name] = epoch
                else:
                    epoch += 1
            left_h = hours_left(deadline_s, clock())
            if not stopping and left_h >= plan.min_hours:
                for lane in range(lanes):
                    if lane in running:
                        continue
                    item = next_item(plan, [r.item.name for r in running.values()], failed, idle_since, epoch)
                    if item is None:
                        break
                    command = ["nice", "-n", str(plan.nice), *item.command, "--max-hours", f"{left_h:g}"]
                    echo(f"{PROG}: lane {lane}: {'would start' if dry_run else 'starting'} {item.name}: "
                         f"{shlex.join(command)}")
                    if dry_run:
                        running[lane] = _Launch(item, _Done(), clock())
                        continue
                    log = logs / f"{dt.datetime.now().strftime('%H%M%S')}_{item.name}.log"
                    with open(log, "ab") as out:
                        process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
                    running[lane] = _Launch(item, process, clock())
            if dry_run:
                return 0
            if stopping:
                for launch in running.values():
                    _interrupt(launch.process)
            if not running:
                if stopping or left_h < plan.min_hours or next_item(plan, [], failed, idle_since, epoch) is None:
                    break
            time.sleep(poll_s)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    echo(f"{PROG}: done ({'stopped' if stopping else f'{hours_left(deadline_s, clock()):g} h left'}); "
         f"failed: {', '.join(sorted(failed)) or 'none'}")
    return 1 if failed else 0


class _Done:
    """A dry run's stand-in for a started process."""

    def poll(self) -> int:
        return 0


def _interrupt(process: subprocess.Popen) -> None:
    """SIGINT to the process's group (once): it stops as at its own deadline."""
    if getattr(process, "_campaign_interrupted", False) or process.poll() is not None:
        return
    try:
        os.killpg(process.pid, signal.SIGINT)
    except ProcessLookupError:
        pass
    process._campaign_interrupted = True  # type: ignore[attr-defined]


def deadline_of(until: str, now: dt.datetime) -> float:
    """Epoch seconds of ``until`` (``HH:MM``, today in local time, or tomorrow if already past);
    ValueError for a malformed time."""
    try:
        clock_time = dt.datetime.strptime(until, "%H:%M").time()
    except ValueError:
        raise ValueError(f"--until {until!r}: a time HH:MM expected") from None
    moment = now.replace(hour=clock_time.hour, minute=clock_time.minute, second=0, microsecond=0)
    if moment <= now:
        moment += dt.timedelta(days=1)
    return moment.timestamp()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    parser.add_argument("plan", help="the plan YAML (e.g. experiments/campaign.yml)")
    parser.add_argument("--until", metavar="HH:MM", help="the deadline, local time (the session's end "
                        "less the time the final checks need)")
    parser.add_argument("--status", action="store_true", help="print where each item stands (its folder's records), "
                        "start nothing")
    parser.add_argument("--lanes", type=int, default=os.cpu_count() or 1, help="items at once (default: the cores)")
    parser.add_argument("--logs", default="runs/campaign_logs", help="folder of the items' output (default: %(default)s)")
    parser.add_argument("--dry-run", action="store_true", help="print what would start first, start nothing")
    args = parser.parse_args(argv)
    if not args.status and args.until is None:
        parser.error("--until HH:MM is required (or --status)")
    try:
        plan = load_plan(args.plan)
        if args.status:
            print(status_tables(plan), end="")
            return 0
        deadline = deadline_of(args.until, dt.datetime.now())
        return run_campaign(plan, deadline, args.lanes, Path(args.logs), dry_run=args.dry_run)
    except ValueError as exc:
        parser.exit(2, f"{PROG}: {exc}\n")


if __name__ == "__main__":
    sys.exit(main())
