"""Policies with memory (``swarm-train --policy-memory``, issue 33 item 2): the option's values,
which backend has which, and their check.  Pure: imports no learning library.

- ``none``: the feed-forward MLP (every documented run).
- ``lstm``: a recurrent policy; sb3: sb3-contrib's ``RecurrentPPO`` with ``MlpLstmPolicy`` (an
  LSTM before the actor's and the critic's MLPs); benchmarl: an LSTM layer before the MLP
  (BenchMARL's ``LstmConfig`` in a model sequence ``[lstm, mlp]``).
- ``gru``: benchmarl only, BenchMARL's ``GruConfig`` in a sequence ``[gru, mlp]``.
- ``framestack:K``: sb3 only, the last ``K`` observations side by side (SB3's ``VecFrameStack``
  on the training env; the loaded policy keeps the same stack): memory at the cost of a K times
  wider input, no recurrence.

Every memory is per robot and reset at the start of each of its episodes.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["BACKEND_MEMORIES", "MEMORY_KINDS", "PolicyMemory", "check_memory_backend", "parse_policy_memory"]

MEMORY_KINDS = ("none", "lstm", "gru", "framestack")
"""The kinds of ``--policy-memory`` (``framestack`` takes ``:K``)."""

BACKEND_MEMORIES = {"sb3": ("none", "lstm", "framestack"), "benchmarl": ("none", "gru", "lstm"), "rllib": ("none",)}
"""Which backend trains which kind."""

MAX_FRAMES = 64
"""The largest frame stack accepted (the input grows K times)."""


@dataclass(frozen=True)
class PolicyMemory:
    """A parsed ``--policy-memory``."""

    kind: str
    """One of :data:`MEMORY_KINDS`."""
    frames: int = 1
    """Observations stacked (``framestack:K``: K >= 2; else 1)."""

    def __str__(self) -> str:
        return f"framestack:{self.frames}" if self.kind == "framestack" else self.kind


def _allowed() -> str:
    table = "; ".join(f"{backend}: {', '.join('framestack:K' if k == 'framestack' else k for k in kinds)}"
                      for backend, kinds in BACKEND_MEMORIES.items())
    return f"one of none, lstm, gru, framestack:K (K an integer in 2..{MAX_FRAMES}); by backend: {table}"


def parse_policy_memory(text: str | None) -> PolicyMemory:
    """``--policy-memory TEXT`` (None, as an ``args.yml`` of an earlier release has it, is
    ``none``); ValueError naming the allowed values otherwise."""
    if text is None:
        return PolicyMemory("none")
    kind, sep, frames = str(text).partition(":")
    if kind == "framestack" and sep and frames.isdigit() and 2 <= int(frames) <= MAX_FRAMES:
        return PolicyMemory("framestack", int(frames))
    if kind in ("none", "lstm", "gru") and not sep:
        return PolicyMemory(kind)
    raise ValueError(f"--policy-memory {text!r} is invalid: must be {_allowed()}")


def check_memory_backend(memory: PolicyMemory, backend: str) -> None:
    """ValueError unless ``backend`` trains ``memory``, naming what each backend has."""
    if memory.kind not in BACKEND_MEMORIES.get(backend, ("none",)):
        raise ValueError(f"--policy-memory {memory}: the {backend} backend has no such policy; {_allowed()}")
