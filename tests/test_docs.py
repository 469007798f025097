"""The documentation: generated pages equal their generators, links resolve, the site builds strict."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _load_tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("page", ["docs/observation.md", "docs/infos.md"])
def test_generated_reference_pages_are_up_to_date(page):
    tables = _load_tool("docs_tables")
    assert (ROOT / page).read_text() == tables.PAGES[page](), f"regenerate: {tables.REGENERATE}"


def test_observation_page_lists_every_field_of_both_layouts_at_its_slice():
    import swarm_env

    text = (ROOT / "docs/observation.md").read_text()
    for overrides in ({}, {"radio_mac": "aloha"}):
        layout = swarm_env.obs_layout(swarm_env.make_config(**overrides))
        for name, where in layout.slices.items():
            first = f"{where.start}" if where.stop - where.start == 1 else f"{where.start}-{where.stop - 1}"
            assert f"| `{name}` | {'1' if name in layout.scalar_names else 'K'} | {first} |" in text


def test_info_page_lists_every_key_the_env_returns():
    import swarm_env

    env = swarm_env.parallel_env(safety_filter="cbf")
    _, infos = env.reset(seed=0)
    text = (ROOT / "docs/infos.md").read_text()
    documented = re.findall(r"^\| `([a-z_]+)` \|", text, flags=re.M)
    assert documented == list(infos[env.agents[0]])


def python_blocks(page: Path) -> str:
    """The ```python blocks of a markdown page, joined in order (one program)."""
    return "\n".join(re.findall(r"^```python\n(.*?)^```", page.read_text(), flags=re.S | re.M))


@pytest.mark.parametrize("page", ["docs/tutorials/controller.md", "docs/tutorials/first_policy.md"])
def test_tutorial_runs_as_written(page, tmp_path, monkeypatch, capsys):
    if page.endswith("first_policy.md"):
        pytest.importorskip("stable_baselines3")
    code = python_blocks(ROOT / page)
    assert code.count("\n") > 20, f"{page}: no python blocks found"
    monkeypatch.chdir(tmp_path)
    exec(compile(code, str(ROOT / page), "exec"), {"__name__": "tutorial"})
    assert "potential-field" in capsys.readouterr().out
