"""Run folders: the records ``swarm-train`` writes beside a model, and reading them back.

A run folder (``--out``) holds ``config.yml`` (the env's ``SwarmConfig``), ``args.yml`` (the
resolved arguments), ``command.txt``, ``hyperparams.yml``, ``policy.yml`` (the observation layout
and action semantics the model depends on), ``mix.yml`` (mixed runs), ``evaluations.yml``,
``timing.yml``, ``bc.yml`` (behaviour cloning), the models with their ``VecNormalize``
statistics, ``tb/``, and ``status.yml``: the run's state (``training``, ``interrupted``,
``complete``) and the sha256 of every model and statistics file it saved.  This module writes
and reads the records; it imports neither torch nor SB3.  Loading a model as a controller is
:mod:`training.policies`.

Every record and model is written atomically (a temporary file, then a rename), so a folder
never holds half a file.  :class:`RunFolder` is a run's folder while it trains: it refuses a
non-empty folder unless the run resumes it or overwrites it, and it hashes each model it saves
into ``status.yml``.  :func:`check_model_belongs` is what a reader checks before trusting a model
file: that the folder's status names it with the same hash, so a model left by an earlier run
(in a folder whose records a later run rewrote) is refused.
"""

from __future__ import annotations

import hashlib
import io
import os
import shutil
import uuid
from pathlib import Path
from typing import Any

import yaml

from swarm_env import ObsLayout, SwarmConfig, obs_layout
from swarm_env.files import atomic_directory, atomic_path, atomic_write_text

__all__ = [
    "POLICY_FILE",
    "RUN_FILES",
    "STATUS_FILE",
    "PolicyLayoutError",
    "RunFolder",
    "RunFolderError",
    "RunRecords",
    "check_model_belongs",
    "check_layout",
    "config_label",
    "layout_record",
    "mix_record",
    "model_file",
    "policy_record",
    "read_yaml",
    "recorded_path",
    "stored_path",
    "software_versions",
    "stats_path_for",
    "timing_record",
    "write_start_records",
    "write_yaml",
]

POLICY_FILE = "policy.yml"
"""Run-folder file with the observation layout (and action semantics) the model expects."""
STATUS_FILE = "status.yml"
"""Run-folder file with the run's state and the sha256 of each model and statistics file."""
RUN_FILES = (
    "config.yml", "args.yml", "command.txt", "hyperparams.yml", POLICY_FILE, "mix.yml", "evaluations.yml",
    "timing.yml", "bc.yml", STATUS_FILE, "model.zip", "vecnormalize.pkl", "best_model.zip", "best_vecnormalize.pkl",
    "tb", "policy.pt", "best_policy.pt", "benchmarl", "checkpoint", "checkpoints", "bc_model.zip", "bc_vecnormalize.pkl",
    "bc_policy.pt",
)
"""Everything a run of any backend writes into its folder (``--overwrite`` removes these and
nothing else): SB3's models and statistics (``bc_model.zip``: the policy behaviour cloning made,
before PPO) and its periodic ``checkpoints/``; BenchMARL's ``policy.pt``,
``best_policy.pt``, ``bc_policy.pt`` (its clone) and ``benchmarl/``; RLlib's ``checkpoint/``.  A temporary file of one of them that a
SIGKILL left behind (``.model.zip.<random>.tmp.zip``, :func:`swarm_env.files.atomic_path`) counts as
the run's too."""
PERIODIC_DIR = "checkpoints"
"""Run-folder subfolder of the SB3 backend's periodic checkpoints, one folder per checkpoint
(``checkpoints/<timesteps>/``: ``model.zip``, ``vecnormalize.pkl``, ``evaluations.yml``); ``status.yml``
names the one to resume from, older ones are removed once it is recorded."""


def is_run_temporary(name: str) -> bool:
    """Whether ``name`` is a temporary file or folder of :mod:`swarm_env.files` for one of
    :data:`RUN_FILES` (``.<name>.<random>.tmp...``): what a SIGKILL during an atomic write leaves."""
    return name.startswith(".") and ".tmp" in name and any(name.startswith(f".{run}.") for run in RUN_FILES)


def remove_stale_temporaries(folder: Path) -> list[str]:
    """Remove the temporaries a killed run left in ``folder`` and in its ``checkpoints/`` (names
    relative to ``folder``, sorted): no process writes them any more (the run is not running)."""
    removed = []
    for directory in (folder, folder / PERIODIC_DIR):
        if not directory.is_dir():
            continue
        for entry in sorted(directory.iterdir()):
            if entry.name.startswith(".") and ".tmp" in entry.name and (directory != folder or is_run_temporary(entry.name)):
                shutil.rmtree(entry, ignore_errors=True) if entry.is_dir() else entry.unlink(missing_ok=True)
                removed.append(entry.relative_to(folder).as_posix())
    return removed


def process_alive(pid: int | None, host: str | None) -> bool:
    """Whether the process ``pid`` recorded on ``host`` may still be running (a record from
    another host counts as alive: it cannot be checked from here)."""
    import socket

    if pid is None:
        return False
    if host != socket.gethostname():
        return True
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return int(pid) != os.getpid()  # this process's own record is stale (a run of an earlier call)
MODEL_FILES = ("model.zip", "vecnormalize.pkl", "best_model.zip", "best_vecnormalize.pkl")


class RunFolderError(ValueError):
    """A run folder that cannot be used as asked (not empty, inconsistent, no checkpoint)."""


class PolicyLayoutError(ValueError):
    """The env's observation layout differs from the one a saved model was trained on."""


def layout_record(layout: ObsLayout) -> dict[str, Any]:
    """What a model depends on in the observation layout (written to ``policy.yml``)."""
    return {
        "obs_size": int(layout.size),
        "n_neighbours": int(layout.n_neighbours),
        "obs_fields": list(layout.names),
        "range_bound_m": float(layout.range_bound_m),
        "vector_bound_m": float(layout.vector_bound_m),
    }


def stats_path_for(model_path: Path) -> Path:
    """The ``VecNormalize`` statistics saved with ``model_path`` (``<prefix>vecnormalize.pkl``)."""
    name = model_path.name
    prefix = name[: -len("model.zip")] if name.endswith("model.zip") else f"{model_path.stem}_"
    return model_path.with_name(f"{prefix}vecnormalize.pkl")


def check_layout(expected: dict[str, Any], layout: ObsLayout, model_path: Path | str) -> None:
    """Raise :class:`PolicyLayoutError` unless ``layout`` matches the stored ``expected`` one."""
    actual = layout_record(layout)
    problems = []
    for key in ("obs_size", "n_neighbours"):
        if int(expected[key]) != actual[key]:
            problems.append(f"{key} {expected[key]} (model) != {actual[key]} (env)")
    if list(expected["obs_fields"]) != actual["obs_fields"]:
        problems.append("observation field names/order differ")
    if problems:
        raise PolicyLayoutError(
            f"cannot run the model {str(model_path)!r} on this env: it was trained on observations of size "
            f"{expected['obs_size']} with n_neighbours={expected['n_neighbours']}, but the env gives size "
            f"{actual['obs_size']} with n_neighbours={actual['n_neighbours']} ({'; '.join(problems)}). "
            f"Build the env with n_neighbours={expected['n_neighbours']} (e.g. --set n_neighbours="
            f"{expected['n_neighbours']}); a different robot count with the same layout is fine."
        )


def config_label(config: SwarmConfig) -> str:
    """``SCENARIO:N_ROBOTS``, the name of one config of a mixed run."""
    return f"{config.scenario}:{config.n_robots}"


CHECKED_RECORDS = ("config.yml", "args.yml", "hyperparams.yml")
"""Records a run writes once, at its start, whose sha256 ``status.yml`` keeps (``records``):
:func:`read_yaml` refuses one changed after that (a resume must not take an edited or truncated
``args.yml`` for the run's arguments)."""


def read_yaml(path: Path) -> dict[str, Any]:
    """A YAML record as a dict ({} for an empty file); :class:`RunFolderError` naming the file
    (and the line) when it does not parse or is not a mapping, and for a :data:`CHECKED_RECORDS`
    file whose sha256 differs from the one its folder's ``status.yml`` recorded."""
    path = Path(path)
    try:
        with open(path, encoding="utf-8") as handle:
            data = yaml.safe_load(handle)
    except UnicodeDecodeError as exc:
        raise RunFolderError(f"{path}: not a text file ({exc.reason} at byte {exc.start})") from exc
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f", line {mark.line + 1}" if mark is not None else ""
        raise RunFolderError(f"{path}{where}: malformed YAML ({getattr(exc, 'problem', None) or exc})") from exc
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise RunFolderError(f"{path}: expected a mapping of fields, got a {type(data).__name__}")
    if path.name in CHECKED_RECORDS and path.name != STATUS_FILE and (path.parent / STATUS_FILE).is_file():
        records = read_yaml(path.parent / STATUS_FILE).get("records")
        recorded = records.get(path.name) if isinstance(records, dict) else None  # a bad map: _check_status names it
        if isinstance(recorded, str) and sha256_of(path) != recorded:
            raise RunFolderError(f"{path}: changed after the run wrote it (its sha256 differs from the one "
                                 f"{path.parent / STATUS_FILE} records); restore it, or start a new run")
    return data


def _check_status(status: dict[str, Any], path: Path) -> None:
    """:class:`RunFolderError` naming ``path`` and the field for a ``status.yml`` whose fields a
    resume reads are not what a run writes (a hand-edited or foreign file)."""
    def bad(field: str, what: str) -> RunFolderError:
        return RunFolderError(f"{path}: {field} = {status.get(field)!r} is invalid: {what}")

    if status.get("state") not in ("training", "interrupted", "complete"):
        raise bad("state", "must be one of training, interrupted, complete")
    timesteps = status.get("timesteps", 0)
    if isinstance(timesteps, bool) or not isinstance(timesteps, int) or timesteps < 0:
        raise bad("timesteps", "must be an integer >= 0")
    for field, kind in (("files", dict), ("records", dict), ("resumes", list)):
        if status.get(field) is not None and not isinstance(status[field], kind):
            raise bad(field, f"must be a {'mapping' if kind is dict else 'list'}")
    for field in ("files", "records"):
        if any(not isinstance(k, str) or not isinstance(v, str) for k, v in (status.get(field) or {}).items()):
            raise bad(field, "must map file names to sha256 strings")
    checkpoint = status.get("checkpoint")
    if checkpoint is not None:
        if not isinstance(checkpoint, dict) or not all(isinstance(checkpoint.get(k), str) for k in ("path", "sha256")):
            raise bad("checkpoint", "must be a mapping with the path and sha256 of a checkpoint folder")
        if Path(checkpoint["path"]).is_absolute() or ".." in Path(checkpoint["path"]).parts:
            raise bad("checkpoint", "its path must lie inside the run folder")
        if status.get("state") == "training" and checkpoint.get("timesteps") != timesteps:
            raise bad("timesteps", f"differs from the checkpoint's timesteps = {checkpoint.get('timesteps')!r}")
    if status.get("pid") is not None and (isinstance(status["pid"], bool) or not isinstance(status["pid"], int)):
        raise bad("pid", "must be a process id (an integer)")
    if status.get("host") is not None and not isinstance(status["host"], str):
        raise bad("host", "must be a host name")


def write_yaml(path: Path, data: Any) -> None:
    """Write a YAML record (keys in the order given), atomically."""
    atomic_write_text(path, yaml.safe_dump(data, sort_keys=False))


def sha256_of(path: Path) -> str:
    """The sha256 of a file's bytes, hex; of a folder (an RLlib checkpoint), of every file's
    relative path and bytes in sorted order."""
    digest = hashlib.sha256()
    files = sorted(p for p in Path(path).rglob("*") if p.is_file()) if Path(path).is_dir() else [Path(path)]
    for file in files:
        if file != Path(path):
            digest.update(file.relative_to(path).as_posix().encode() + b"\0")
        with open(file, "rb") as handle:
            for block in iter(lambda: handle.read(1 << 20), b""):
                digest.update(block)
    return digest.hexdigest()


SOFTWARE = ("swarm-env", "numpy", "scipy", "pymunk", "gymnasium", "pettingzoo", "torch", "stable-baselines3")
"""The distributions whose versions a run records: the numbers of a run depend on them (a
numpy or torch of another version can change a long training run's last bits, and then its
trajectory)."""


def software_versions() -> dict[str, str]:
    """The Python version and the installed version of each of :data:`SOFTWARE` (``missing``
    if not installed)."""
    import platform
    from importlib.metadata import PackageNotFoundError, version

    versions = {"python": platform.python_version(), "machine": platform.machine()}
    for name in SOFTWARE:
        try:
            versions[name] = version(name)
        except PackageNotFoundError:
            versions[name] = "missing"
    return versions


class RunFolder:
    """The folder of a run while it trains: its records, its saved models and ``status.yml``.

    ``RunFolder(out)`` checks the folder first: a new run needs it empty (or absent), unless
    ``overwrite`` (the run's own files are removed; anything else in the folder stops it) or
    ``resume`` (the folder must hold a run that stopped with a checkpoint).
    """

    def __init__(self, path: str | Path, *, resume: bool = False, overwrite: bool = False) -> None:
        if resume and overwrite:
            raise RunFolderError("--resume and --overwrite exclude each other")
        self.path = Path(path)
        entries = sorted(p.name for p in self.path.iterdir()) if self.path.is_dir() else []
        if self.path.exists() and not self.path.is_dir():
            raise RunFolderError(f"--out {self.path}: is a file, not a folder")
        if resume:
            self.status = self._resumable_status()
            return
        if entries and not overwrite:
            raise RunFolderError(
                f"--out {self.path} is not empty (it holds {', '.join(entries[:6])}{', ...' if len(entries) > 6 else ''}): "
                "pass --resume to continue the run in it, or --overwrite to replace it"
            )
        if entries:
            self._refuse_a_live_run()
        foreign = [name for name in entries if name not in RUN_FILES and not is_run_temporary(name)]
        if foreign:
            raise RunFolderError(
                f"--out {self.path} holds files no run writes ({', '.join(foreign[:6])}): --overwrite only replaces a "
                "run folder; choose another --out"
            )
        for name in entries:
            target = self.path / name
            shutil.rmtree(target) if target.is_dir() else target.unlink()
        self.path.mkdir(parents=True, exist_ok=True)
        self.status: dict[str, Any] = {"state": "training", "run_id": uuid.uuid4().hex, "timesteps": 0,
                                       "files": {}, "resumes": [], "software": software_versions()}
        self.mark_process()
        self.write_status()

    def _refuse_a_live_run(self) -> None:
        """``--overwrite`` of a run still training in a process alive on this host (a study rerun
        while a killed study's ``swarm-train`` child goes on, say) would delete the files it writes."""
        import socket

        try:
            status = yaml.safe_load((self.path / STATUS_FILE).read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, yaml.YAMLError):
            return  # no readable record: nothing says a run is alive
        if not isinstance(status, dict) or status.get("state") != "training" or status.get("host") != socket.gethostname():
            return
        pid = status.get("pid")
        if isinstance(pid, int) and not isinstance(pid, bool) and process_alive(pid, status.get("host")):
            raise RunFolderError(f"--out {self.path}: the run in it is still training (process {pid} on "
                                 f"{status.get('host')}); stop it first, --overwrite would delete the files it writes")

    @staticmethod
    def read(path: str | os.PathLike[str]) -> RunRecords:
        """The records of the run folder at ``path`` as a reader sees them (a loader, a warm
        start, ``--resume``, the selection): :class:`RunRecords`, each record None when absent."""
        return RunRecords.of(Path(path))

    def mark_process(self) -> None:
        """Record this process (pid, host) as the one writing the folder: ``--resume`` refuses a
        ``training`` run whose process is alive."""
        import socket

        self.status.update(pid=os.getpid(), host=socket.gethostname())

    def _resumable_status(self) -> dict[str, Any]:
        status = RunFolder.read(self.path).status
        if status is None:
            raise RunFolderError(f"--resume {self.path}: no {STATUS_FILE} there, so no run to resume")
        _check_status(status, self.path / STATUS_FILE)
        checkpoint = status.get("checkpoint")
        # a periodic checkpoint is the one to resume from; an SB3 run that ended (complete, or
        # saved on Ctrl-C) dropped its record for the final model.zip
        if status.get("state") not in ("interrupted", "complete") or checkpoint:
            if not checkpoint:
                raise RunFolderError(
                    f"--resume {self.path}: the run is in state {status.get('state')!r} and recorded no checkpoint (it "
                    "is running, or it was killed before its first periodic checkpoint): nothing to resume from; use "
                    "--overwrite to start again"
                )
            if status.get("state") == "training" and process_alive(status.get("pid"), status.get("host")):
                raise RunFolderError(
                    f"--resume {self.path}: the run is still training (process {status.get('pid')} on "
                    f"{status.get('host')}); stop it first"
                )
            self.resume_from = self.path / checkpoint["path"]
            if not self.resume_from.is_dir() or sha256_of(self.resume_from) != checkpoint["sha256"]:
                raise RunFolderError(f"--resume {self.path}: the checkpoint {checkpoint['path']} that {STATUS_FILE} "
                                     "names is missing or differs from what the run recorded")
            # the run goes on from the checkpoint's step count (a run stopped later trained past it)
            status["timesteps"] = int(checkpoint["timesteps"])
        else:
            self.resume_from = self.path
            for name in ("model.zip", "vecnormalize.pkl"):
                if (self.path / name).exists() or name in status.get("files", {}):
                    check_model_belongs(self.path / name, status)
            if "model.zip" not in status.get("files", {}):
                raise RunFolderError(f"--resume {self.path}: {STATUS_FILE} names no checkpoint to resume from (no "
                                     "model.zip, no periodic checkpoint)")
        self.removed_temporaries = remove_stale_temporaries(self.path)
        status.setdefault("resumes", [])
        return status

    def write_yaml(self, name: str, data: Any) -> None:
        """Write the record ``name`` atomically."""
        write_yaml(self.path / name, data)

    def write_text(self, name: str, text: str) -> None:
        """Write the text file ``name`` atomically."""
        atomic_write_text(self.path / name, text)

    def write_status(self) -> None:
        self.write_yaml(STATUS_FILE, self.status)

    def save_model(self, model: Any, vecnorm: Any, prefix: str = "") -> None:
        """Save ``<prefix>model.zip`` (and ``<prefix>vecnormalize.pkl``) atomically and record
        their hashes in ``status.yml``."""
        saved = {f"{prefix}model.zip": model}
        if vecnorm is not None:
            saved[f"{prefix}vecnormalize.pkl"] = vecnorm
        for name, item in saved.items():
            with atomic_path(self.path / name) as temporary:
                item.save(temporary)
            self.status["files"][name] = sha256_of(self.path / name)
        self.write_status()

    def save_checkpoint(self, model: Any, vecnorm: Any, timesteps: int, extra: dict[str, bytes] | None = None) -> Path:
        """A periodic checkpoint, crash-safe: ``checkpoints/<timesteps>/`` (model, statistics and a
        copy of ``evaluations.yml``) is written as one folder (:func:`swarm_env.files.atomic_directory`),
        then ``status.yml`` names it with its hash and the step count, then older checkpoints are
        removed.  A SIGKILL at any point leaves ``status.yml`` naming a complete checkpoint.  ``extra``:
        more files of the checkpoint by name (the SB3 backend's ``resume_state.pkl``)."""
        def write(temporary: Path) -> None:
            buffer = io.BytesIO()  # SB3 leaves its file open when a write fails (a full disk)
            model.save(buffer)
            (temporary / "model.zip").write_bytes(buffer.getvalue())
            if vecnorm is not None:
                vecnorm.save(str(temporary / "vecnormalize.pkl"))
            for extra_name, data in (extra or {}).items():
                (temporary / extra_name).write_bytes(data)

        return self.save_checkpoint_files(timesteps, write)

    def save_checkpoint_files(self, timesteps: int, write: Any) -> Path:
        """A periodic checkpoint of any backend, by the rules of :meth:`save_checkpoint`:
        ``write(folder)`` puts the backend's files into the (temporary) checkpoint folder, which
        also gets a copy of ``evaluations.yml``; then ``status.yml`` names it."""
        name = f"{PERIODIC_DIR}/{int(timesteps):012d}"
        with atomic_directory(self.path / name) as temporary:
            write(temporary)
            if (self.path / "evaluations.yml").is_file():
                shutil.copyfile(self.path / "evaluations.yml", temporary / "evaluations.yml")
        self.status["checkpoint"] = {"path": name, "timesteps": int(timesteps), "sha256": sha256_of(self.path / name)}
        self.status["timesteps"] = int(timesteps)
        self.write_status()
        self.remove_old_checkpoints()
        return self.path / name

    def remove_old_checkpoints(self) -> None:
        """Remove every periodic checkpoint but the one ``status.yml`` names (all of them when it
        names none: the run ended with its final ``model.zip``)."""
        keep = (self.status.get("checkpoint") or {}).get("path")
        directory = self.path / PERIODIC_DIR
        if directory.is_dir():
            for entry in directory.iterdir():
                if f"{PERIODIC_DIR}/{entry.name}" != keep:
                    shutil.rmtree(entry, ignore_errors=True) if entry.is_dir() else entry.unlink(missing_ok=True)
            if keep is None:
                directory.rmdir()

    def record_saved(self, name: str) -> None:
        """Record the sha256 of ``name`` (a model file or folder the backend saved atomically
        itself: BenchMARL's ``policy.pt``, RLlib's ``checkpoint/``) in ``status.yml``."""
        self.status["files"][name] = sha256_of(self.path / name)
        self.write_status()

    def set_state(self, state: str, timesteps: int) -> None:
        """Record the run's state (``training``, ``interrupted``, ``complete``) and step count."""
        self.status.update(state=state, timesteps=int(timesteps))
        self.write_status()


class RunRecords:
    """A run folder's records, read once (:meth:`RunFolder.read`): what every reader of a run
    folder (the policy loaders, ``--init-from``, ``--resume``, the selection) takes from it.

    Each record is None when its file is absent (folders of earlier releases lack some).
    """

    def __init__(self, path: Path, status: dict[str, Any] | None, args: dict[str, Any] | None,
                 policy: dict[str, Any] | None, evaluations: dict[str, Any] | None) -> None:
        self.path = path
        """The run folder."""
        self.status = status
        """``status.yml``: state, step count, the sha256 of every saved model file."""
        self.args = args
        """``args.yml``: the resolved arguments."""
        self.policy = policy
        """``policy.yml``: observation layout, action semantics, ``backend``."""
        self.evaluations = evaluations
        """``evaluations.yml``: ``rule``, ``budget``, one row per evaluation."""

    @classmethod
    def of(cls, path: Path) -> RunRecords:
        def record(name: str) -> dict[str, Any] | None:
            return read_yaml(path / name) if (path / name).is_file() else None

        return cls(path, record(STATUS_FILE), record("args.yml"), record(POLICY_FILE), record("evaluations.yml"))

    @property
    def backend(self) -> str | None:
        """``policy.yml``'s ``backend`` (None: no record of it, a run of an earlier release)."""
        return (self.policy or {}).get("backend")

    def require_backend(self, name: str, default: str) -> None:
        """PolicyLayoutError unless the run is of backend ``name`` (``default``: the backend a
        folder without the record is taken for)."""
        backend = self.backend or default
        if backend != name:
            raise PolicyLayoutError(f"{str(self.path)!r} holds a {backend!r} run, not a {name!r} one")

    def check_model(self, model_path: Path) -> None:
        """RunFolderError unless ``status.yml`` names ``model_path`` (a file or folder of this run)
        with its current sha256 (:func:`check_model_belongs`; a folder without ``status.yml`` passes)."""
        if self.status is not None:
            check_model_belongs(model_path, self.status)

    def config(self) -> SwarmConfig | None:
        """The env config the run trained on (``config.yml``), or None if the folder has none."""
        config_file = self.path / "config.yml"
        if not config_file.is_file():
            return None
        return SwarmConfig.from_yaml(config_file.read_text(encoding="utf-8"), source=str(config_file))

    def expected_layout(self) -> dict[str, Any]:
        """The :func:`layout_record` the run's model was trained on (``policy.yml``, or from ``config.yml``)."""
        if self.policy is not None:
            return self.policy["observation"]
        config = self.config()
        if config is None:
            raise FileNotFoundError(
                f"run folder {str(self.path)!r} has neither {POLICY_FILE} nor config.yml: cannot tell which "
                "observation layout the model expects"
            )
        return layout_record(obs_layout(config))


def check_model_belongs(model_path: Path, status: dict[str, Any] | None = None) -> None:
    """Raise :class:`RunFolderError` unless the run folder's ``status.yml`` names ``model_path``
    (a model or statistics file) with its current sha256.

    A folder without ``status.yml`` (written by releases before it existed) is accepted as it is.
    """
    folder = model_path.parent
    if status is None:
        status = RunFolder.read(folder).status
        if status is None:
            return
    recorded = (status.get("files") or {}).get(model_path.name)
    if recorded is None:
        raise RunFolderError(
            f"{model_path}: the run recorded in {folder / STATUS_FILE} (state {status.get('state')!r}) did not save "
            "this file: it is left over from an earlier run in the same folder, or the run is still going"
        )
    if not model_path.exists():
        raise RunFolderError(f"{model_path}: missing, though {folder / STATUS_FILE} records it")
    if sha256_of(model_path) != recorded:
        raise RunFolderError(
            f"{model_path}: its contents differ from what the run recorded in {folder / STATUS_FILE} (changed or "
            "truncated after the run saved it)"
        )


def model_file(path: str | Path, *, selected: bool = False) -> Path:
    """The model file ``path`` names; FileNotFoundError if absent.  A run folder means its final
    ``model.zip``, or with ``selected`` its ``best_model.zip`` (the checkpoint the selection rule
    kept) where there is one: evaluation wants the kept model, a warm start the last one."""
    model_path = Path(path)
    if model_path.is_dir():
        best = model_path / "best_model.zip"
        model_path = best if selected and best.is_file() else model_path / "model.zip"
    if not model_path.is_file():
        raise FileNotFoundError(f"no model file at {str(model_path)!r}")
    return model_path


def recorded_path(path: str | os.PathLike[str] | None) -> str | None:
    """``path`` as a run folder's records store it: absolute, resolved when the record is written,
    so that it names the same file from any working directory (None stays None)."""
    return None if path is None else str(Path(path).resolve())


def stored_path(recorded: str | None, *fallback_dirs: Path) -> str | None:
    """A path read back from a run folder's record.  Absolute (as :func:`recorded_path` writes
    it): as it is.  Relative (records written before paths were resolved): from the current
    directory, as it was read then, if it exists there; else from the first of ``fallback_dirs``
    that holds it (the package's own files: an old ``training/hyperparams/ppo.yml`` from the
    directory holding ``training``); else unchanged, so the error names the path as recorded."""
    if recorded is None or Path(recorded).is_absolute() or Path(recorded).exists():
        return recorded
    for directory in fallback_dirs:
        candidate = directory / recorded
        if candidate.exists():
            return str(candidate)
    return recorded


def write_start_records(folder: RunFolder, config: SwarmConfig, args: dict[str, Any], command: str,
                        hp: dict[str, Any]) -> None:
    """The records a run writes before it trains: config, arguments, command, hyperparameters."""
    folder.write_text("config.yml", config.to_yaml())
    folder.write_yaml("args.yml", args)
    folder.write_text("command.txt", command + "\n")
    folder.write_yaml("hyperparams.yml", hp)
    folder.status["records"] = {name: sha256_of(folder.path / name) for name in CHECKED_RECORDS}
    folder.write_status()


def policy_record(algo: str, layout: ObsLayout, configs: list[SwarmConfig], reference: str | None,
                  residual_scale: float | None, gate: Any) -> dict[str, Any]:
    """``policy.yml``: what the model's inputs and outputs mean (checked when it is loaded)."""
    config = configs[0]
    return {
        "algo": algo,
        "observation": layout_record(layout),
        "action": "per robot (forward speed, turn rate) fractions in [-1, 1]"
        + (f"; residual on {reference} scaled by {residual_scale}" if reference is not None else "")
        + ("" if gate is None else "; none where the reference parked the robot"
           + (f" unless a neighbour is within {gate.clearance_m} m" if gate.clearance_m else "")),
        "residual": reference is not None,
        "reference": reference,
        "residual_scale": residual_scale,
        "trained_scenario": config.scenario,
        "trained_n_robots": config.n_robots,
        "also_trained_on": [config_label(c) for c in configs[1:]],
    }


def mix_record(configs: list[SwarmConfig], copy_config: tuple[int, ...]) -> list[dict[str, Any]]:
    """``mix.yml``: each config of a mixed run with its number of env copies."""
    return [
        {"label": config_label(c), "copies": copy_config.count(k), "config": c.to_dict()} for k, c in enumerate(configs)
    ]


TIMING_DEFINITIONS = (
    "env_fraction = env_time_s / (learn_wall_s - eval_time_s); env_time_s excludes "
    "reference_time_s, the reference controller's calls (residual mode); env_steps = steps of one env copy"
)


def timing_record(*, wall_s: float, learn_wall_s: float, eval_time_s: float, bc_time_s: float, env_time_s: float,
                  reference_time_s: float, env_steps: int, agent_steps: int, n_copies: int,
                  robots_per_copy: list[int], workers: int, torch_threads: int) -> dict[str, Any]:
    """``timing.yml``: wall times, the env's and the reference controller's shares, throughput."""
    loop_s = max(learn_wall_s - eval_time_s, 1e-9)
    return {
        "wall_time_s": round(wall_s, 3),
        "learn_wall_s": round(learn_wall_s, 3),
        "eval_time_s": round(eval_time_s, 3),
        "bc_time_s": bc_time_s,
        "env_time_s": round(env_time_s, 3),
        "reference_time_s": round(reference_time_s, 3),
        "env_fraction": round(env_time_s / loop_s, 4),
        "reference_fraction": round(reference_time_s / loop_s, 4),
        "env_and_reference_fraction": round((env_time_s + reference_time_s) / loop_s, 4),
        "env_fraction_of_learn_wall": round(env_time_s / learn_wall_s, 4),
        "agent_steps": int(agent_steps),
        "env_steps": int(env_steps),
        "agent_steps_per_s": round(agent_steps / learn_wall_s, 1),
        "env_steps_per_s": round(env_steps / learn_wall_s, 1),
        "env_steps_per_s_inside_env": round(env_steps / max(env_time_s, 1e-9), 1),
        "env_steps_per_s_inside_env_and_reference": round(env_steps / max(env_time_s + reference_time_s, 1e-9), 1),
        "n_copies": n_copies,
        "robots_per_copy": robots_per_copy,
        "workers": workers,
        "torch_threads": torch_threads,
        "cpu_count": os.cpu_count(),
        "definitions": TIMING_DEFINITIONS,
    }
