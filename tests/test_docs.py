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


def test_site_builds_strict_so_a_broken_link_fails(tmp_path):
    """mkdocs --strict turns every warning (a link to a missing page or anchor, a page outside
    the nav) into an error; the site goes to a temporary folder, never into the tree."""
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "--site-dir", str(tmp_path / "site")],
        cwd=ROOT, capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, f"mkdocs build --strict failed (needs the dev extra):\n{done.stdout}\n{done.stderr}"
    assert (tmp_path / "site" / "index.html").exists()
    assert (tmp_path / "site" / "img" / "concepts.png").exists()


def _bash_blocks(text: str) -> list[str]:
    return re.findall(r"^```bash\n(.*?)^```", text, flags=re.S | re.M)


def test_readme_is_short_and_its_links_resolve():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    assert targets, "no links found"
    missing = [t for t in targets if "://" not in t and not (ROOT / t).exists()]
    assert not missing, f"README links to missing files: {missing}"


def test_ci_installs_and_tests_exactly_as_the_readme_says():
    """The README's second command is the test command; .ci/run runs its install and its pytest."""
    main_job, tests = _bash_blocks((ROOT / "README.md").read_text())[:2]
    ci = (ROOT / ".ci/run").read_text()
    install = re.search(r"pip install (-c constraints.txt -e \"[^\"]+\")", tests).group(1)
    assert install == '-c constraints.txt -e ".[all,marl]"'
    assert re.search(rf"pip install (--quiet )?{re.escape(install)}\n", ci)
    assert tests.strip().endswith("python -m pytest -q") and "\npython -m pytest -q\n" in ci


def test_the_main_job_installs_no_torch():
    """The main job's extras (the README's first command) pull in no torch: torch 2.13.0 is the
    local CPU build, any other requirement downloads a CUDA build of several GB."""
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    main_job = _bash_blocks((ROOT / "README.md").read_text())[0]
    extras = re.search(r'-e "\.\[([a-z,]+)\]"', main_job).group(1).split(",")
    optional = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]

    def requirements(extra: str) -> list[str]:
        out = []
        for requirement in optional[extra]:
            inner = re.fullmatch(r"swarm-env\[([a-z,]+)\]", requirement)
            out += [r for e in inner.group(1).split(",") for r in requirements(e)] if inner else [requirement]
        return out

    names = {re.match(r"[A-Za-z0-9_.-]+", r).group(0).lower() for e in extras for r in requirements(e)}
    assert names and not names & {"torch", "stable-baselines3", "torchrl", "benchmarl", "ray"}


def test_readme_quick_start_runs_as_written(tmp_path, monkeypatch):
    """The README's python blocks (the random-action loop, then the controller loop), in order."""
    import textwrap

    blocks = re.findall(r"^( *)```python\n(.*?)^\1```", (ROOT / "README.md").read_text(), flags=re.S | re.M)
    assert len(blocks) == 2
    code = "\n".join(textwrap.dedent(body) for _, body in blocks)
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "readme"}
    exec(compile(code, str(ROOT / "README.md"), "exec"), namespace)
    env = namespace["env"]
    assert env.agents == [] and env.episode_summary().deviation_m < 0.2  # the controller formed the swarm
