"""Hyperparameters of ``swarm-train``: the YAML table (``training/hyperparams/ppo.yml``), its
merge per scenario, dotted overrides (``--hp ppo.n_steps=64``) and their validation.  The other
backends' tables (``rllib.yml``, ``benchmarl.yml``) go through the same :func:`read_table`,
:func:`apply_overrides` and :func:`check_hyperparams`, with their own rules.

``load_hyperparams`` returns plain data; the few names in it that stand for objects (the
activation function) are resolved with :func:`activations` by the trainer.
"""

from __future__ import annotations

import copy
import inspect
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from swarm_env.vector import PHYSICS_PATHS, SENSING_PATHS

from .residual import ParkedGate

__all__ = [
    "ACTIVATION_NAMES",
    "BENCHMARL_RULES",
    "GROUP_BY_CHOICES",
    "PHYSICS_CHOICES",
    "SENSING_CHOICES",
    "EVAL_KEYS",
    "HYPERPARAMS_FILE",
    "RLLIB_RULES",
    "activations",
    "apply_overrides",
    "check_hyperparams",
    "check_physics_available",
    "check_sensing_available",
    "deep_merge",
    "load_hyperparams",
    "read_table",
    "residual_gate",
]

HYPERPARAMS_FILE = Path(__file__).with_name("hyperparams") / "ppo.yml"
"""The packaged hyperparameter table."""


def activations() -> dict[str, Any]:
    """``policy.activation_fn`` names -> ``torch.nn`` classes (imports torch)."""
    from torch import nn

    return {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU, "leaky_relu": nn.LeakyReLU, "silu": nn.SiLU}


ACTIVATION_NAMES = ("tanh", "relu", "elu", "leaky_relu", "silu")
"""Names accepted for ``policy.activation_fn`` (mapped to ``torch.nn`` classes)."""


PHYSICS_CHOICES = PHYSICS_PATHS
"""Names accepted for ``physics`` (the training envs' engine; the vector env's own list):
``exact``, one pymunk space per env copy (the documented runs, bit for bit); ``shared``, the
copies share pymunk spaces (``SwarmVectorEnv(..., physics="shared")``: faster at many copies,
deterministic for a fixed seed and copy count, statistically the exact path's, not bit-identical);
``shared_force``, shared spaces with a force drive instead of joints (faster still, but about
30 % more robot contacts than ``exact``: docs/benchmarks.md, physics paths).  Evaluations always
step the exact physics."""
SENSING_CHOICES = SENSING_PATHS
"""Names accepted for ``sensing`` (the training envs' sensing path; the vector env's own list):
``exact``, each copy draws its own sensor noise with numpy's float64 trigonometry (the documented
runs, bit for bit); ``fast``, one noise stream per vector env, float32 Box-Muller normals and
arithmetic angle wraps (``SwarmVectorEnv(..., sensing="fast")``: cheaper sensing, deterministic
for a fixed seed and copy count, statistically the exact path's, not bit-identical).  Evaluations
and the checkpoint selection always sense exactly."""
GROUP_BY_CHOICES = ("all", "type")
"""``swarm-train --group-by`` (benchmarl): one agent group of every robot (one shared policy), or
one group per robot type (per-type policies); :data:`swarm_env.torchrl.GROUP_BY`."""


_PHYSICS = (lambda v: v in PHYSICS_CHOICES, f"one of {', '.join(PHYSICS_CHOICES)}")


def check_physics_available(physics: str) -> None:
    """ValueError unless ``physics`` is a :data:`~training.hyperparameters.PHYSICS_CHOICES` name that
    this :class:`swarm_env.SwarmVectorEnv` offers (``exact`` always; others need its ``physics=``)."""
    if physics not in PHYSICS_CHOICES:
        raise ValueError(f"physics = {physics!r} is invalid: must be one of {', '.join(PHYSICS_CHOICES)}")
    from swarm_env import SwarmVectorEnv

    if physics != "exact" and "physics" not in inspect.signature(SwarmVectorEnv).parameters:
        raise ValueError(f"physics = {physics!r} is not available: this swarm_env.SwarmVectorEnv has only the exact "
                         "physics (no physics= argument)")


_SENSING = (lambda v: v in SENSING_CHOICES, f"one of {', '.join(SENSING_CHOICES)}")


def check_sensing_available(sensing: str) -> None:
    """ValueError unless ``sensing`` is a :data:`~training.hyperparameters.SENSING_CHOICES` name that
    this :class:`swarm_env.SwarmVectorEnv` offers (``exact`` always; ``fast`` needs its ``sensing=``)."""
    if sensing not in SENSING_CHOICES:
        raise ValueError(f"sensing = {sensing!r} is invalid: must be one of {', '.join(SENSING_CHOICES)}")
    from swarm_env import SwarmVectorEnv

    if sensing != "exact" and "sensing" not in inspect.signature(SwarmVectorEnv).parameters:
        raise ValueError(f"sensing = {sensing!r} is not available: this swarm_env.SwarmVectorEnv has only the exact "
                         "sensing (no sensing= argument)")


def deep_merge(base: dict[str, Any], update: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in (update or {}).items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def load_hyperparams(path: str | Path, scenario: str, overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """SB3's hyperparameters: ``default`` merged with ``scenario``'s entry, then dotted
    ``overrides`` applied, then checked (:func:`check_hyperparams`)."""
    hp = apply_overrides(read_table(path, scenario), overrides)
    check_hyperparams(hp)
    return hp


def read_table(path: str | Path, scenario: str) -> dict[str, Any]:
    """A hyperparameter table's ``default`` merged with ``scenario``'s entry (any backend's file)."""
    with open(path, encoding="utf-8") as handle:
        table = yaml.safe_load(handle) or {}
    if not isinstance(table, dict) or "default" not in table:
        raise ValueError(f"{path}: hyperparameter file needs a 'default' key")
    return deep_merge(table["default"], table.get(scenario) or {})


def apply_overrides(hp: dict[str, Any], overrides: list[tuple[str, Any]] = ()) -> dict[str, Any]:
    """``hp`` with dotted ``--hp`` overrides applied (in place; returned): ``section.key=value``
    must name an existing key; ValueError naming the known keys otherwise."""
    for dotted, value in overrides:
        node = hp
        *parents, leaf = dotted.split(".")
        for key in parents:
            if not isinstance(node.get(key), dict):
                raise ValueError(f"--hp {dotted}: {key!r} is not a section; sections: {sorted(k for k, v in node.items() if isinstance(v, dict))}")
            node = node[key]
        if leaf not in node and dotted not in OPTIONAL_KEYS:
            raise ValueError(f"--hp {dotted}: unknown key {leaf!r}; known here: {sorted(node)}")
        node[leaf] = value
    return hp


OPTIONAL_KEYS = ("eval.stop_rule",)
"""Dotted keys that ``--hp`` may set though the packaged tables leave them out (absent = off, so
a run without them records the hyperparameters it always did): the study's stop rule."""


def _number(low: float, high: float, *, low_open: bool = False, integer: bool = False) -> Callable[[Any], bool]:
    def ok(value: Any) -> bool:
        if isinstance(value, bool) or not isinstance(value, int if integer else (int, float)):
            return False
        return math.isfinite(value) and (low < value if low_open else low <= value) and value <= high

    return ok


def _flag(value: Any) -> bool:
    return isinstance(value, bool)


def _stop_rule(value: Any) -> bool:
    from .stopping import parse_stop_rule

    try:
        parse_stop_rule(value)
    except ValueError:
        return False
    return True


_LAYER_SIZES = "a list of layer widths (integers 1..4096)"


def _layers(value: Any) -> bool:
    return isinstance(value, list) and all(_number(1, 4096, integer=True)(v) for v in value)


def _net_arch(value: Any) -> bool:
    return _layers(value) or (isinstance(value, dict) and set(value) <= {"pi", "vf"} and all(map(_layers, value.values())))


_RULES: dict[str, tuple[Callable[[Any], bool], str]] = {
    "n_copies": (_number(1, 4096, integer=True), "an integer in 1..4096"),
    "physics": _PHYSICS,
    "sensing": _SENSING,
    "reference": (lambda v: isinstance(v, str) and bool(v), "a controller name (baselines.REGISTRY)"),
    "ppo.n_steps": (_number(1, 1_000_000, integer=True), "an integer >= 1"),
    "ppo.batch_size": (_number(1, 10_000_000, integer=True), "an integer >= 1"),
    "ppo.n_epochs": (_number(1, 1000, integer=True), "an integer in 1..1000"),
    "ppo.learning_rate": (_number(0.0, 1.0, low_open=True), "a number in (0, 1]"),
    "ppo.gamma": (_number(0.0, 1.0, low_open=True), "a discount in (0, 1]"),
    "ppo.gae_lambda": (_number(0.0, 1.0), "a number in [0, 1]"),
    "ppo.clip_range": (_number(0.0, 10.0, low_open=True), "a number > 0"),
    "ppo.ent_coef": (_number(0.0, 1e3), "a number >= 0"),
    "ppo.vf_coef": (_number(0.0, 1e3), "a number >= 0"),
    "ppo.max_grad_norm": (_number(0.0, 1e6, low_open=True), "a number > 0"),
    "policy.net_arch": (_net_arch, f"{_LAYER_SIZES}, or a dict with pi and vf as such lists"),
    "policy.activation_fn": (lambda v: v in ACTIVATION_NAMES, f"one of {', '.join(ACTIVATION_NAMES)}"),
    "policy.log_std_init": (_number(-20.0, 5.0), "a number in [-20, 5]"),
    "policy.ortho_init": (_flag, "true or false"),
    "policy.lstm_hidden_size": (_number(1, 4096, integer=True), "an integer in 1..4096 (--policy-memory lstm)"),
    "policy.n_lstm_layers": (_number(1, 16, integer=True), "an integer in 1..16 (--policy-memory lstm)"),
    "normalize.norm_obs": (_flag, "true or false"),
    "normalize.norm_reward": (_flag, "true or false"),
    "normalize.clip_obs": (_number(0.0, 1e6, low_open=True), "a number > 0"),
    "residual.scale": (_number(0.0, 2.0, low_open=True), "a number in (0, 2] (action units)"),
    "residual.log_std_init": (_number(-20.0, 5.0), "a number in [-20, 5]"),
    "residual.zero_init": (_flag, "true or false"),
    "bc.episodes_per_copy": (_number(1, 10_000, integer=True), "an integer >= 1"),
    "bc.batch_size": (_number(1, 10_000_000, integer=True), "an integer >= 1"),
    "bc.learning_rate": (_number(0.0, 1.0, low_open=True), "a number in (0, 1]"),
    "bc.value_weight": (_number(0.0, 1e3), "a number >= 0"),
    "bc.log_std_init": (_number(-20.0, 5.0), "a number in [-20, 5]"),
    "eval.freq_timesteps": (_number(1, 10**12, integer=True), "an integer >= 1"),
    "eval.episodes": (_number(1, 100_000, integer=True), "an integer >= 1"),
    "eval.seed": (_number(0, 2**63 - 1, integer=True), "an integer >= 0"),
    "eval.budget_from": (lambda v: v is None or (isinstance(v, str) and bool(v)), "null or a controller name"),
    "eval.stop_rule": (_stop_rule, "null or a mapping of min_timesteps (integer >= 0), window_fraction (in (0, 1)) "
                       "and min_improvement (in [0, 1))"),
}
"""What each hyperparameter may be (checked where present; the residual gate has its own check)."""

EVAL_KEYS = ("eval.freq_timesteps", "eval.episodes", "eval.seed", "eval.budget_from", "eval.stop_rule")
"""The checkpoint-selection hyperparameters (``eval`` section) of the sb3 and benchmarl backends."""

_COUNT = (_number(1, 10_000_000, integer=True), "an integer >= 1")
_EPOCHS = (_number(1, 1000, integer=True), "an integer in 1..1000")
_COPIES = (_number(1, 4096, integer=True), "an integer in 1..4096")
_RATE = (_number(0.0, 1.0, low_open=True), "a number in (0, 1]")
_POSITIVE = (_number(0.0, 1e6, low_open=True), "a number > 0")
_WEIGHT = (_number(0.0, 1e3), "a number >= 0")
_FLAG = (_flag, "true or false")
_LAYERS = (_layers, _LAYER_SIZES)
_DEVICE = (lambda v: isinstance(v, str) and bool(v), "a torch device name (cpu)")

RLLIB_RULES: dict[str, tuple[Callable[[Any], bool], str]] = {
    "env_runners": (_number(0, 1024, integer=True), "an integer in 0..1024"),
    "copies_per_runner": _COPIES,
    "ppo.train_batch_size_per_learner": _COUNT,
    "ppo.minibatch_size": _COUNT,
    "ppo.num_epochs": _EPOCHS,
    "ppo.lr": _RATE,
    "ppo.gamma": _RULES["ppo.gamma"],
    "ppo.lambda_": _RULES["ppo.gae_lambda"],
    "ppo.clip_param": _RULES["ppo.clip_range"],
    "ppo.vf_loss_coeff": _WEIGHT,
    "ppo.vf_clip_param": _POSITIVE,
    "ppo.entropy_coeff": _WEIGHT,
    "ppo.grad_clip": (lambda v: v is None or _number(0.0, 1e6, low_open=True)(v), "null or a number > 0"),
    "ppo.use_kl_loss": _FLAG,
    "model.fcnet_hiddens": _LAYERS,
    # RLlib's own activation names (ray.rllib.models.utils.get_activation_fn, torch)
    "model.fcnet_activation": (lambda v: v in ("tanh", "relu", "elu", "swish", "silu", "linear"),
                               "one of tanh, relu, elu, swish, silu, linear"),
    "model.vf_share_layers": _FLAG,
    "runner.rollout_fragment_length": (lambda v: v == "auto" or _number(1, 10_000_000, integer=True)(v),
                                       "auto or an integer >= 1"),
    "runner.num_cpus_per_env_runner": (_number(0.0, 1024.0), "a number of CPUs >= 0"),
    "eval.episodes": _RULES["eval.episodes"],
    "eval.seed": _RULES["eval.seed"],
    # RLlib's learner evaluates its final policy only: there is no curve for a stopping rule to read
    "eval.stop_rule": (lambda v: v is None, "null (the rllib backend evaluates only its final policy; the stopping "
                       "rule needs the sb3 or benchmarl backend's periodic evaluations)"),
}
"""What each hyperparameter of ``hyperparams/rllib.yml`` may be (``--backend rllib``)."""

BENCHMARL_RULES: dict[str, tuple[Callable[[Any], bool], str]] = {
    "n_copies": _COPIES,
    "physics": _PHYSICS,
    "sensing": _SENSING,
    **{f"experiment.{key}": _DEVICE for key in ("sampling_device", "train_device", "buffer_device")},
    **{f"experiment.{key}": _FLAG for key in (
        "share_policy_params", "prefer_continuous_actions", "clip_grad_norm", "evaluation", "evaluation_static",
        "evaluation_deterministic_actions", "render", "create_json", "checkpoint_at_end",
        "exclude_buffer_from_checkpoint")},
    "experiment.gamma": _RULES["ppo.gamma"],
    "experiment.lr": _RATE,
    "experiment.clip_grad_val": (lambda v: v is None or _number(0.0, 1e6, low_open=True)(v), "null or a number > 0"),
    **{f"experiment.{key}": _COUNT for key in (
        "on_policy_collected_frames_per_batch", "on_policy_minibatch_size", "off_policy_collected_frames_per_batch",
        "off_policy_n_optimizer_steps", "off_policy_train_batch_size", "off_policy_memory_size",
        "evaluation_interval", "evaluation_episodes", "keep_checkpoints_num")},
    "experiment.on_policy_n_minibatch_iters": _EPOCHS,
    **{f"{model}.{key}": rule for model in ("model", "critic_model") for key, rule in (
        ("num_cells", _LAYERS), ("activation", _RULES["policy.activation_fn"]))},
    "algorithm.clip_epsilon": _RULES["ppo.clip_range"],
    "algorithm.entropy_coef": _WEIGHT,
    "algorithm.critic_coef": _WEIGHT,
    "algorithm.lmbda": _RULES["ppo.gae_lambda"],
    **{f"algorithm.{key}": _FLAG for key in ("share_param_critic", "use_tanh_normal", "minibatch_advantage")},
    # the value-based family (qmix, vdn, iql) and its epsilon-greedy schedule
    **{f"experiment.{key}": (_number(0.0, 1.0), "a number in [0, 1]") for key in (
        "exploration_eps_init", "exploration_eps_end")},
    "experiment.exploration_anneal_frames": (lambda v: v is None or _COUNT[0](v), "null or an integer >= 1"),
    "algorithm.mixing_embed_dim": _COUNT,
    "algorithm.delay_value": _FLAG,
    "algorithm.loss_function": (lambda v: v in ("l1", "l2", "smooth_l1"), "one of l1, l2, smooth_l1"),
    **{key: _RULES[key] for key in EVAL_KEYS},
}
"""What each hyperparameter of ``hyperparams/benchmarl.yml`` may be (``--backend benchmarl``;
``algorithm`` is the ``algorithms.<algo>`` section of the run's ``--algo``; ``eval`` has SB3's
rules)."""


def _text_number_hint(value: Any) -> str:
    """A hint for numbers that YAML read as text (``3e-4``: YAML 1.1 needs ``3.0e-4``)."""
    if isinstance(value, str):
        try:
            float(value)
        except ValueError:
            return ""
        return f" (YAML read {value!r} as text: write it with a decimal point, e.g. {float(value)!r})"
    return ""


def check_hyperparams(hp: dict[str, Any], rules: dict[str, tuple[Callable[[Any], bool], str]] | None = None) -> None:
    """ValueError naming the first hyperparameter whose value is not allowed: ``rules`` (SB3's
    ``_RULES`` by default; :data:`RLLIB_RULES`, :data:`BENCHMARL_RULES`) name each key's allowed
    values, checked where present; every section they name must be a mapping."""
    for dotted, (ok, allowed) in (_RULES if rules is None else rules).items():
        section, _, leaf = dotted.rpartition(".")
        node = hp.get(section) if section else hp
        if section == "normalize" and node is None:  # normalize: null switches VecNormalize off
            continue
        if not isinstance(node, dict):
            raise ValueError(f"{section}: must be a mapping of its hyperparameters, got {node!r}")
        if leaf in node and not ok(node[leaf]):
            raise ValueError(f"{dotted} = {node[leaf]!r} is invalid: must be {allowed}{_text_number_hint(node[leaf])}")
    residual_gate(hp.get("residual") or {})


def residual_gate(residual: dict[str, Any]) -> ParkedGate | None:
    """The parked gate that the ``residual`` hyperparameters ask for (None without
    ``gate_parked``); ValueError naming the key for a bad value."""
    parked = residual.get("gate_parked", False)
    if not isinstance(parked, bool):
        raise ValueError(f"residual.gate_parked = {parked!r}: must be true or false")
    clearance = residual.get("gate_clearance_m", 0.0)
    try:
        ParkedGate(clearance)
    except ValueError:
        raise ValueError(f"residual.gate_clearance_m = {clearance!r}: must be a finite number of metres >= 0") from None
    if not parked:
        if clearance:
            raise ValueError(f"residual.gate_clearance_m = {clearance!r} needs residual.gate_parked: true")
        return None
    return ParkedGate(float(clearance))
