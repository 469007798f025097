"""The process env: the vector env's copies in worker processes, each copy exactly the in-process one's."""

from __future__ import annotations

import gc
import os
import pickle
import signal
import subprocess
import sys
import textwrap
from multiprocessing import shared_memory
from pathlib import Path

import numpy as np
import pytest

import swarm_env
from swarm_env.processes import AnsweredPipe, ProcessVectorEnv, WorkerTraceback
from swarm_env.vector import SwarmVectorEnv

REPO = Path(__file__).resolve().parents[1]


def _same_info(got: dict, expected: dict, where: object) -> None:
    """Same keys in the same order, and every array the same bytes and dtype (-0.0 is not 0.0)."""
    assert list(got) == list(expected), where
    for key, value in expected.items():
        if isinstance(value, dict):
            _same_info(got[key], value, (where, key))
        else:
            assert got[key].dtype == value.dtype and got[key].shape == value.shape, (where, key)
            assert got[key].tobytes() == value.tobytes(), (where, key)


def _segment_exists(name: str) -> bool:
    try:
        segment = shared_memory.SharedMemory(name=name)
    except FileNotFoundError:
        return False
    segment.close()
    return True


def test_each_copy_is_the_in_process_vector_env_bit_for_bit():
    # Copy 1 restarts mid-episode, so at step 20 only the first worker's group autoresets: the
    # final observations and infos are then assembled from a group that reset and one that did not.
    config = swarm_env.make_config(max_cycles=15, terminate_on_success=True, convergence_tol_m=0.6)
    venv = ProcessVectorEnv(config, n_envs=4, n_workers=2, autoreset_mode="same_step")
    twin = SwarmVectorEnv(config, n_envs=4, autoreset_mode="same_step")
    assert venv.observation_space == twin.observation_space and venv.action_space == twin.action_space
    assert venv.single_observation_space == twin.single_observation_space
    assert venv.single_action_space == twin.single_action_space
    assert (venv.info_keys, venv.obs_layout, venv.metadata) == (twin.info_keys, twin.obs_layout, twin.metadata)
    assert (venv.num_envs, venv.n_robots, venv.state_size) == (4, 10, twin.state_size)
    obs, info = venv.reset(seed=7)
    expected_obs, expected_info = twin.reset(seed=7)
    assert obs.tobytes() == expected_obs.tobytes()
    _same_info(info, expected_info, "reset")
    rng = np.random.default_rng(1)
    mixed_autoresets = 0
    for t in range(36):
        if t == 5:
            got, expected = venv.reset(copies=[1]), twin.reset(copies=[1])
        elif t == 9:  # one copy in each group, with seeds given
            mask = np.array([False, True, True, False])
            got = venv.reset(seed=[11, 12], options={"reset_mask": mask})
            expected = twin.reset(seed=[11, 12], options={"reset_mask": mask})
        else:
            got = expected = None
        if got is not None:
            assert got.observations.tobytes() == expected.observations.tobytes(), t
            _same_info(got.info, expected.info, t)
        actions = rng.uniform(-1.2, 1.2, (4, 10, 2))
        active = rng.random((4, config.n_nodes)) < 0.5 if t % 7 == 3 else None
        out, expected = venv.step(actions, active), twin.step(actions, active)
        for name in ("observations", "rewards", "terminated", "truncated"):
            got_array, expected_array = getattr(out, name), getattr(expected, name)
            assert got_array.dtype == expected_array.dtype and got_array.tobytes() == expected_array.tobytes(), (t, name)
        _same_info(out.info, expected.info, t)
        if "final_obs" in expected.info:
            ended = expected.info["_final_obs"]
            mixed_autoresets += bool(ended[:2].any() != ended[2:].any())
        assert repr(venv.episode_summaries()) == repr(twin.episode_summaries()), t
        assert repr(venv.episode_summaries([3, 0])) == repr(twin.episode_summaries([3, 0])), t
        assert venv.state().tobytes() == twin.state().tobytes(), t
        for name in ("positions_m", "headings_rad", "slots_m", "slot_distance_m", "ghost_m", "node_of_robot",
                     "active_nodes", "step_count", "ended", "time_s", "observations"):
            assert getattr(venv, name).tobytes() == getattr(twin, name).tobytes(), (t, name)
    assert mixed_autoresets >= 1  # the case the comment above describes did happen
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(venv)
    venv.close()


def _error_of(call):
    with pytest.raises((ValueError, RuntimeError)) as caught:
        call()
    return type(caught.value), str(caught.value)


def test_bad_input_raises_the_in_process_env_errors_and_changes_no_copy():
    config = swarm_env.make_config(max_cycles=3)
    venv = ProcessVectorEnv(config, n_envs=4, n_workers=2)
    twin = SwarmVectorEnv(config, n_envs=4)
    assert _error_of(lambda: venv.step(np.zeros((4, 10, 2)))) == (RuntimeError, "call reset() first")
    assert _error_of(lambda: venv.reset(copies=[2])) == _error_of(lambda: twin.reset(copies=[2]))
    venv.reset(seed=0)
    twin.reset(seed=0)
    nan_in_the_second_group = np.zeros((4, 10, 2))
    nan_in_the_second_group[3, 4, 1] = np.nan
    bad_calls = [
        lambda env: env.step(nan_in_the_second_group),
        lambda env: env.step(np.zeros((4, 10))),
        lambda env: env.step("left"),
        lambda env: env.step(np.zeros((4, 10, 2)), active_nodes=np.zeros((4, 3), dtype=bool)),
        lambda env: env.step(np.zeros((4, 10, 2)), active_nodes=np.full((4, config.n_nodes), 2)),
        lambda env: env.reset(copies=[4]),
        lambda env: env.reset(copies=[1, 1]),
        lambda env: env.reset(copies=[0, 3], seed=[5]),
        lambda env: env.reset(seed=-3),
        lambda env: env.reset(options={"reset_mask": np.ones(3, dtype=bool)}),
        lambda env: env.episode_summaries([5]),
    ]
    errors = [_error_of(lambda: call(venv)) for call in bad_calls]
    assert errors == [_error_of(lambda: call(twin)) for call in bad_calls]
    assert "(copy, robot) [(3, 4)]" in errors[0][1]  # the copy's global index, not its index in its group
    assert venv.step_count.tolist() == [0, 0, 0, 0]
    for _ in range(3):
        actions = np.full((4, 10, 2), 0.5)
        assert venv.step(actions).observations.tobytes() == twin.step(actions).observations.tobytes()
    venv.reset(copies=[0, 2])
    twin.reset(copies=[0, 2])
    ended = _error_of(lambda: venv.step(np.zeros((4, 10, 2))))
    assert ended == _error_of(lambda: twin.step(np.zeros((4, 10, 2)))) and "copies [1, 3] have ended" in ended[1]
    assert venv.step_count.tolist() == [0, 3, 0, 3]
    venv.close()
    assert _error_of(lambda: venv.reset(seed=0)) == (RuntimeError, "this ProcessVectorEnv is closed: build a new one")


def test_an_error_in_a_worker_is_raised_here_with_its_message_and_a_dead_worker_is_named():
    venv = ProcessVectorEnv(swarm_env.make_config(), n_envs=3, n_workers=2, start_method="spawn")  # the other method
    venv.reset(seed=0)
    second = venv._workers[1]
    with pytest.raises(ValueError, match="unknown worker command 'explode'") as caught:
        venv._call([(second, "explode", None)])
    assert isinstance(caught.value.__cause__, WorkerTraceback)
    assert "Traceback" in str(caught.value.__cause__) and "_run" in str(caught.value.__cause__)
    assert venv.step(np.zeros((3, 10, 2))).observations.shape == (3, 10, venv.obs_layout.size)  # still usable
    second.process.kill()
    second.process.join(timeout=10)
    with pytest.raises(RuntimeError, match=rf"worker process 1 \(pid {second.process.pid}\) .* has exited"):
        venv.step(np.zeros((3, 10, 2)))
    name = venv._memory_name
    venv.close()
    assert not any(worker.process.is_alive() for worker in venv._workers) and not _segment_exists(name)


def test_close_and_garbage_collection_stop_the_workers_and_unlink_the_shared_memory():
    for ending in ("close", "garbage collection"):
        venv = swarm_env.vector_env(n_envs=2, n_workers=2)
        venv.reset(seed=0)
        processes, name = [worker.process for worker in venv._workers], venv._memory_name
        assert all(process.is_alive() for process in processes) and _segment_exists(name)
        if ending == "close":
            venv.close()
        else:
            del venv
            gc.collect()
        for process in processes:
            process.join(timeout=10)
        assert [process.exitcode for process in processes] == [0, 0], ending  # they left on the command
        assert not _segment_exists(name), ending


def test_a_ctrl_c_leaves_the_workers_running_and_interpreter_exit_stops_them_and_frees_the_memory():
    # Ctrl-C goes to the whole process group, workers included (a session of its own here); the
    # script steps until it is interrupted, steps on, then exits without closing the env.
    script = textwrap.dedent(
        """
        import multiprocessing.forkserver, os, signal, threading
        import numpy as np
        import swarm_env

        if __name__ == "__main__":
            # started outside the env's start-up guard, as another library may have done: the
            # workers do not inherit a blocked Ctrl-C from it, so they must ignore it themselves
            multiprocessing.forkserver.ensure_running()
            venv = swarm_env.vector_env(n_envs=4, n_workers=2, autoreset_mode="same_step")
            venv.reset(seed=0)
            threading.Timer(0.5, lambda: os.killpg(os.getpgid(0), signal.SIGINT)).start()
            try:
                while True:
                    venv.step(np.zeros((4, 10, 2)))
            except KeyboardInterrupt:
                interrupted = venv.step_count
            venv.step(np.zeros((4, 10, 2)))
            print(venv._memory_name, *venv.worker_pids, *interrupted, *(venv.step_count - interrupted))
        """
    )
    env = dict(os.environ, PYTHONPATH=str(REPO))
    # Ctrl-C's default action even where this suite runs with SIGINT ignored (a job started in
    # the background by a non-interactive shell inherits SIG_IGN, and Python then never raises
    # KeyboardInterrupt: the script would step forever)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=60, cwd=REPO,
                          start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert done.returncode == 0, done.stderr
    name, *numbers = done.stdout.split()
    pids, interrupted, stepped_on = numbers[:2], numbers[2:6], numbers[6:]
    assert len(set(interrupted)) == 1 and int(interrupted[0]) > 0  # the interrupted step ran in both groups or in neither
    assert stepped_on == ["1"] * 4
    assert "Traceback" not in done.stderr and "leaked" not in done.stderr, done.stderr
    assert not _segment_exists(name)
    for pid in map(int, pids):
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


@pytest.mark.parametrize(("n_workers", "pattern"), [(0, r"n_workers = 0"), (1.5, r"n_workers = 1\.5"),
                                                    (True, "n_workers = True"), (3, r"\[1, n_envs = 2\]")])
def test_bad_n_workers_names_the_argument(n_workers, pattern):
    with pytest.raises(ValueError, match=pattern):
        swarm_env.vector_env(n_envs=2, n_workers=n_workers)


def test_one_worker_is_the_in_process_env_and_fork_is_refused():
    assert type(swarm_env.vector_env(n_envs=2, n_workers=1)) is SwarmVectorEnv
    with pytest.raises(ValueError, match="start_method = 'fork' is invalid; allowed: forkserver, spawn"):
        ProcessVectorEnv(swarm_env.make_config(), n_envs=2, n_workers=2, start_method="fork")
    with pytest.raises(ValueError, match="autoreset_mode = 'next_step' is not supported"):
        swarm_env.vector_env(n_envs=2, n_workers=2, autoreset_mode="next_step")


class _CtrlCAfterEach:
    """A connection on which a Ctrl-C arrives the moment each send or recv has completed."""

    def __init__(self, connection) -> None:
        self.connection = connection

    def send(self, message) -> None:
        self.connection.send(message)
        signal.raise_signal(signal.SIGINT)

    def recv(self):
        answer = self.connection.recv()
        signal.raise_signal(signal.SIGINT)
        return answer


def test_a_ctrl_c_at_the_end_of_a_pipe_write_or_read_leaves_the_count_of_answers_owed_exact():
    # Raised between the read and the count, it left the count one too high: the next command's
    # drain then waited forever for an answer (swarm-train --workers 1 hung after a Ctrl-C).
    import multiprocessing

    previous = signal.signal(signal.SIGINT, signal.default_int_handler)  # the suite may run with it ignored
    parent, worker_end = multiprocessing.Pipe()
    try:
        pipe = AnsweredPipe(_CtrlCAfterEach(parent))
        with pytest.raises(KeyboardInterrupt):
            pipe.send(("step", 1))
        assert pipe.unanswered == 1 and worker_end.recv() == ("step", 1)  # sent whole, and counted
        worker_end.send(("ok", "first"))
        with pytest.raises(KeyboardInterrupt):
            pipe.receive()
        assert pipe.unanswered == 0  # read, and counted
        pipe.connection = parent  # no more Ctrl-C
        pipe.send(("step", 2))  # a caller stopped here, before its receive, leaves an answer owed
        assert worker_end.recv() == ("step", 2)
        worker_end.send(("ok", "stale"))
        pipe.send(("step", 3))  # drops the stale answer first
        assert worker_end.recv() == ("step", 3) and not parent.poll() and pipe.unanswered == 1
        worker_end.send(("ok", "third"))
        assert pipe.receive() == ("ok", "third") and pipe.unanswered == 0
    finally:
        signal.signal(signal.SIGINT, previous)
        parent.close()
        worker_end.close()
