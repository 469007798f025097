"""tools/instruction_count.py sorts callgrind's function lines by where they run,
tools/arithmetic_floor.py times the step and its three floors on arrays of the step's shapes,
tools/fingerprint.py's --compare tells identical, differing and new rows apart, and
tools/numba_sensing.py's kernel reads what the numpy path reads (skipped without numba)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(("line", "label"), [
    (" 59,222,100 ( 5.48%)  ???:ufunc_generic_fastcall [/venv/site-packages/numpy/_core/_multiarray_umath.so]",
     "numpy dispatch, allocation, indexing"),
    (" 6,092,997 ( 0.56%)  ???:DOUBLE_multiply_X86_V3 [/venv/site-packages/numpy/_core/_multiarray_umath.so]",
     "numpy inner loops and copies"),
    (" 22,111,147 ( 2.05%)  /tmp/Python-3.11.7/Python/ceval.c:_PyEval_EvalFrameDefault [/lib/libpython3.11.so.1.0]",
     "Python interpreter and objects"),
    (" 7,458,800 ( 0.69%)  /project/Munk2D/include/chipmunk/cpVect.h:applyImpulse", "pymunk (C)"),
    (" 6,836,397 ( 0.63%)  ./math/../sysdeps/ieee754/dbl-64/e_atan2.c:__ieee754_atan2_fma [/lib/libm.so.6]",
     "libm (transcendentals)"),
    (" 3,536,139 ( 0.33%)  ???:random_standard_normal [/venv/site-packages/numpy/random/_generator.so]", "random draws"),
    (" 9,163,821 ( 0.85%)  ./malloc/./malloc/malloc.c:_int_free [/lib/libc.so.6]", "malloc and free"),
    (" 6,639,160 ( 0.61%)  ./string/../sysdeps/x86_64/multiarch/strcmp-avx2.S:__strcmp_avx2 [/lib/libc.so.6]", "other"),
])
def test_instruction_categories(line, label):
    assert _load("instruction_count").category(line) == label


def test_instruction_count_refuses_a_bad_workload():
    with pytest.raises(SystemExit, match="--work"):
        _load("instruction_count").main(["--work", "triple10"])


def test_arithmetic_floor_times_the_step_and_its_three_floors(capsys):
    _load("arithmetic_floor").main(["--copies", "2", "--turns", "1"])
    lines = capsys.readouterr().out.splitlines()
    assert [line.split("  ")[0] for line in lines] == [
        "whole step", "sensor noise draws", "transcendental ufuncs", "stable argsorts"]
    assert all(float(line.split()[-4]) >= 0.0 for line in lines)  # microseconds per copy-step


def test_instruction_count_workload_imports_the_checkout_it_names(tmp_path):
    # `python -c` puts the working folder first on sys.path: run from this repository, a base
    # checkout's workload would import this repository's swarm_env unless it runs in the checkout.
    import subprocess
    import sys

    (tmp_path / "swarm_env").mkdir()
    (tmp_path / "swarm_env" / "__init__.py").write_text("")
    found = subprocess.run([sys.executable, "-c", "import swarm_env; print(swarm_env.__file__)"],
                           **_load("instruction_count").checkout_process(tmp_path), capture_output=True, text=True,
                           check=True).stdout
    assert Path(found.strip()).resolve() == (tmp_path / "swarm_env" / "__init__.py").resolve()


def test_fingerprint_compare_names_differing_and_new_rows(tmp_path, monkeypatch, capsys):
    """Stub parts stand for the real ones (each run of which takes minutes): a row the baseline
    lacks is new (not a difference), a changed hash fails the comparison."""
    import json
    import sys

    fingerprint = _load("fingerprint")
    baseline = tmp_path / "base.json"
    baseline.write_text(json.dumps({"vector/kept": "aaa", "vector/changed": "bbb", "env/skipped": "ccc"}))
    argv = ["fingerprint.py", "--skip", "env,adapter,cli,train", "--out", str(tmp_path / "out.json"),
            "--compare", str(baseline)]
    monkeypatch.setattr(sys, "argv", argv)
    monkeypatch.setattr(fingerprint, "vector_part", lambda: {"vector/kept": "aaa", "vector/changed": "bbb",
                                                             "vector/added": "ddd"})
    assert fingerprint.main() == 0
    out = capsys.readouterr().out
    assert f"new (not in {baseline}): vector/added" in out and "2 of 2 identical, 1 new" in out
    assert "not computed: env/skipped" in out and "DIFFERS" not in out
    assert json.loads((tmp_path / "out.json").read_text())["vector/added"] == "ddd"
    monkeypatch.setattr(fingerprint, "vector_part", lambda: {"vector/kept": "aaa", "vector/changed": "eee"})
    assert fingerprint.main() == 1
    out = capsys.readouterr().out
    assert "DIFFERS vector/changed: bbb -> eee" in out and "1 of 2 identical" in out and "new" not in out


def test_numba_sensing_kernel_reads_what_the_numpy_path_reads(monkeypatch):
    """The kernel of tools/numba_sensing.py (not part of the library: numba is no dependency)
    gives the numpy path's readings, table and state bit for bit, on random inputs and on
    the vector env; it matches numpy's complex product as this CPU rounds it, so bit for bit
    holds on any CPU."""
    pytest.importorskip("numba")
    import sys

    import swarm_env.vector

    monkeypatch.syspath_prepend(str(ROOT / "tools"))  # numba's cache finds its kernels' module by name
    monkeypatch.delitem(sys.modules, "numba_sensing", raising=False)
    import numba_sensing as tool

    monkeypatch.setattr(swarm_env.vector, "sense_table", tool._dispatch)
    compared, differing = tool.random_block_check(2, seed=5)
    assert compared == 2 * 1280 * 20 and differing == 0  # 20 fields of 2 batches of 1,280 robots
    before = tool.KERNEL_BLOCKS[0]
    assert tool.env_hash("kernel", 3, 8, "shared_force", 1) == tool.env_hash("numpy", 3, 8, "shared_force", 1)
    assert tool.KERNEL_BLOCKS[0] > before  # the kernel did sense
