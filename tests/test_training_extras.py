"""Optional extras: one exception type and one message (swarm_env/extras.py, re-exported by
training/extras.py), used by every install hint of the package and by ``swarm-train``."""

from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import pytest

from training.extras import MissingExtraError, install_command, require_extra

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("swarm_env", "baselines", "training", "experiments", "tools")


def test_the_message_names_what_needs_the_extra_the_extra_and_the_pip_command():
    error = MissingExtraError("the RLlib backend", "rllib", "No module named 'ray'")
    assert isinstance(error, ImportError)
    assert str(error) == ('the RLlib backend needs the optional extra [rllib]: '
                          'pip install -c constraints.txt -e ".[rllib]" (No module named \'ray\')')
    assert (error.needed_by, error.extra) == ("the RLlib backend", "rllib")
    assert install_command("marl") == 'pip install -c constraints.txt -e ".[marl]"'


def test_require_extra_raises_for_the_first_missing_module_and_passes_present_ones(monkeypatch):
    require_extra("nothing", "dev", "json", "math")  # present: no error
    monkeypatch.setitem(sys.modules, "json", None)  # an import of json now fails
    with pytest.raises(MissingExtraError, match=re.escape('pip install -c constraints.txt -e ".[dev]"')) as info:
        require_extra("a test", "dev", "math", "json")
    assert isinstance(info.value.__cause__, ImportError) and "json" in info.value.cause


def _spelled_pip_commands(path: Path) -> list[int]:
    """Lines of ``path`` where a string that is not a docstring spells a pip command."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docstrings = {id(node.body[0].value) for node in ast.walk(tree)
                  if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                  and node.body and isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant)}
    return [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Constant) and isinstance(node.value, str)
            and "pip install" in node.value and id(node) not in docstrings]


def test_every_install_hint_of_the_package_is_the_helper_s():
    """One format: no module of swarm_env, baselines, training, experiments or tools but
    swarm_env/extras.py spells a pip command in a message itself."""
    spelled = {str(path.relative_to(REPO)): lines for package in PACKAGES for path in (REPO / package).rglob("*.py")
               if path != REPO / "swarm_env" / "extras.py" and (lines := _spelled_pip_commands(path))}
    assert spelled == {}


def test_the_checker_finds_a_spelled_hint_but_not_a_docstring(tmp_path):
    module = tmp_path / "m.py"
    module.write_text('"""Install with pip install x."""\n\ndef f():\n    raise ImportError("pip install x")\n')
    assert _spelled_pip_commands(module) == [4]


def test_training_extras_is_the_engine_s_helper():
    import swarm_env.extras

    assert MissingExtraError is swarm_env.extras.MissingExtraError and require_extra is swarm_env.extras.require_extra


def test_the_renderer_raises_the_same_exception(monkeypatch, tmp_path):
    from swarm_env import render

    monkeypatch.setitem(sys.modules, "pygame", None)
    with pytest.raises(MissingExtraError) as info:
        render._import_pygame("rgb_array")
    assert info.value.extra == "render" and install_command("render") in str(info.value)
    monkeypatch.setitem(sys.modules, "imageio.v3", None)
    frame = [render.np.zeros((16, 16, 3), dtype=render.np.uint8)]
    with pytest.raises(MissingExtraError) as info:
        render.save_animation(frame, tmp_path / "a.gif", fps=10)
    assert info.value.extra == "render" and not (tmp_path / "a.gif").exists()


def test_the_torchrl_face_raises_the_same_exception(monkeypatch):
    torchrl_face = pytest.importorskip("swarm_env.torchrl")
    monkeypatch.setitem(sys.modules, "torchrl", None)
    with pytest.raises(MissingExtraError) as info:
        torchrl_face.require_torchrl()
    assert info.value.extra == "torchrl" and "torchrl" in info.value.cause


@pytest.mark.parametrize("backend, module, extra", [("rllib", "ray", "rllib"), ("benchmarl", "benchmarl", "benchmarl")])
def test_swarm_train_stops_with_one_line_naming_the_extra(backend, module, extra, monkeypatch, capsys, tmp_path):
    from training import train as train_cli

    monkeypatch.setitem(sys.modules, module, None)
    algo = ["--algo", "mappo"] if backend == "benchmarl" else []
    with pytest.raises(SystemExit) as stop:
        train_cli.main(["--backend", backend, *algo, "--timesteps", "10", "--out", str(tmp_path / "run")])
    assert stop.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"swarm-train: the {'RLlib' if backend == 'rllib' else 'BenchMARL'} backend needs the optional extra "
                   f"[{extra}]: {install_command(extra)} (import of {module} halted; None in sys.modules)"]
    assert not (tmp_path / "run").exists()  # refused before the run folder


def test_the_policy_loaders_raise_the_same_exception(monkeypatch, tmp_path):
    from training.benchmarl_policy import load_policy as load_benchmarl
    from training.rllib_backend import load_policy as load_rllib

    env = None  # the extra is checked before the env is looked at
    # the loader's own module None (an import of it fails even when Ray was imported before)
    monkeypatch.setitem(sys.modules, "ray.rllib.core.rl_module.rl_module", None)
    with pytest.raises(MissingExtraError, match=r"\[rllib\]"):
        load_rllib(tmp_path, env)
    monkeypatch.setitem(sys.modules, "torch", None)
    with pytest.raises(MissingExtraError, match=r"\[benchmarl\]"):
        load_benchmarl(tmp_path, env)
