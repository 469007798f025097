"""Learned messages over the radio: what each robot last heard from each sensed neighbour.

With ``message_dim = D > 0`` every robot's continuous action carries D values in [-1, 1] after
its two motion values (clipped like them).  The message chosen in the action of step t rides in
every packet the robot sends during step t's radio stage, so robot i knows robot j's message of
step t exactly when i decoded a packet from j at step t.  Which packets are decoded is the
channel's business (:mod:`swarm_env.radio`, :mod:`swarm_env.channel`): this module reads it from
the sensing stage's packet ages, which record when each listed link was last heard.

Why packet ages suffice: a link's age ``nbr_age_s`` is (step - the last step a packet of that
sender was decoded) x dt, for every link in the neighbour table (a link unheard for
``radio_expire_s`` leaves the table).  The last decoded packet carried the message the sender
chose in that step, so the message a robot holds from neighbour j is j's message of step
``t - age / dt``.  Each copy keeps the messages its robots sent in the last
``floor(radio_expire_s / dt) + 1`` steps (:class:`MessageHistory`, a ring buffer), and one gather
reads every (receiver, neighbour slot) pair: no per-packet work, no random number (a run with
messages sees the same channel and sensor draws as one without).  On the ideal channel every age
is 0: every listed link delivers every step.

The observation's ``nbr_message`` (K, D) and ``nbr_message_age_s`` (K,): a slot with no message
yet (padding, or a neighbour whose only decoded packets were sent at the reset, before any
action) reads zeros and the age bound ``radio_expire_s``.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["MessageHistory", "history_steps", "message_codebook", "silent_messages", "split_actions", "split_indices"]


def history_steps(expire_s: float, dt_s: float) -> int:
    """Steps of sent messages each copy keeps: one per packet age a tracked link can have,
    0 .. floor(``expire_s`` / ``dt_s``) (the radio's own expiry test, with its tolerance)."""
    return math.floor(expire_s / dt_s + 1e-9) + 1


def split_actions(actions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rows, 2) motion actions and (rows, D) float32 messages clipped to [-1, 1] of (rows, 2 + D) actions."""
    return actions[:, :2], np.clip(actions[:, 2:], -1.0, 1.0).astype(np.float32)


def message_codebook(message_dim: int, levels: int) -> np.ndarray:
    """(S, D) float32 the discrete message alphabet, S = ``levels ** message_dim``: row s holds the
    base-``levels`` digits of s, most significant first, as evenly spaced values in [-1, 1]
    (``levels`` = 2, D = 2: (-1, -1), (-1, 1), (1, -1), (1, 1))."""
    values = np.linspace(-1.0, 1.0, levels)
    digits = np.unravel_index(np.arange(levels**message_dim), (levels,) * message_dim)
    return values[np.stack(digits, axis=1)].astype(np.float32).reshape(-1, message_dim)


def split_indices(indices: np.ndarray, codebook: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rows,) action-table rows and (rows, D) messages of (rows,) discrete indices ``row S + symbol``
    (S = ``len(codebook)`` symbols per table row)."""
    rows, symbols = np.divmod(indices, len(codebook))
    return rows, codebook[symbols]


def silent_messages(actions: np.ndarray, message_dim: int) -> np.ndarray:
    """(rows, 2 + D) actions from a controller's: its (rows, 2) motion values get D zero messages
    (a controller that does not talk, such as the reference ones, says 0); any other array as given."""
    if message_dim and actions.ndim == 2 and actions.shape[1] == 2:
        return np.concatenate([actions, np.zeros((actions.shape[0], message_dim))], axis=1)
    return actions


class MessageHistory:
    """The messages each robot of M copies sent in the last H steps, and what the others heard of them."""

    def __init__(self, n_copies: int, n_robots: int, message_dim: int, n_steps: int, age_bound_s: float) -> None:
        self.n_robots = n_robots
        self.n_copies = n_copies
        self.message_dim = message_dim
        self.n_steps = n_steps
        """H, the steps kept (:func:`history_steps`; 1 on the ideal channel, where every age is 0)."""
        self.age_bound_s = age_bound_s
        """Age reported where no message has arrived, s."""
        self.sent = np.zeros((n_copies * n_robots + 1, n_steps, message_dim), dtype=np.float32)
        """(M N + 1, H, D) the message robot row r sent at step s, at [r, s % H] (rows copy by copy);
        the last row stays zero: the padding index -1 of a whole batch reads it, no mask needed."""
        self._rows = np.arange(n_copies * n_robots)

    def reset_copies(self, copies: list[int]) -> None:
        """Forget the messages of ``copies`` (their episodes restart at step 0)."""
        n = self.n_robots
        for copy in copies:
            self.sent[copy * n : (copy + 1) * n] = 0.0

    def send(self, messages: np.ndarray, step: np.ndarray) -> None:
        """Record (M N, D) ``messages`` as sent at each copy's (M,) ``step``."""
        sent = self.sent[:-1]
        if self.n_steps == 1:
            sent[:, 0] = messages
        elif (step == step[0]).all():  # the copies in lockstep: one slice
            sent[:, int(step[0]) % self.n_steps] = messages
        else:
            sent[self._rows, np.repeat(step % self.n_steps, self.n_robots)] = messages

    def received(
        self, first: int, stop: int, step: int | np.ndarray, sender: np.ndarray, valid: np.ndarray,
        age_s: np.ndarray, dt_s: float,
    ) -> tuple[np.ndarray, np.ndarray]:
        """(rows, K, D) the last message each robot of copies ``first .. stop - 1`` received from
        each neighbour slot, and (rows, K) its age, s.

        ``step`` (copies,) each copy's step count, or one int when they all are at the same step; ``sender`` (rows, K) the slot's robot as a row
        counted from copy ``first``'s first robot (-1 = none); ``valid`` (rows, K) the slot holds
        a sensed robot (so ``sender`` >= 0); ``age_s`` (rows, K) its packet age, s (0 on the ideal
        channel).
        """
        n, h, d = self.n_robots, self.n_steps, self.message_dim
        rows, k = sender.shape
        whole = first == 0 and stop == self.n_copies
        block = (self.sent if whole else self.sent[first * n : stop * n]).reshape(-1, d)
        lockstep = isinstance(step, (int, np.integer))
        row_step = step if lockstep else np.repeat(step, n)[:, None]
        if h == 1:  # the ideal channel: every listed link delivered this step's message
            index, sent_step = sender, row_step
        else:
            # ages are whole steps times dt (>= 0): adding 0.5 before the cast rounds them
            sent_step = row_step - (age_s * (1.0 / dt_s) + 0.5).astype(np.intp)
            index = sender * h + sent_step % h
        # A tracked link's packet is at most H - 1 steps old: once every copy is past step H,
        # each valid slot holds a message of step >= 1 and padding reads the zero row.
        # (builtins on the lockstep int: np.min of a Python int costs more than the gather)
        if whole and (step if lockstep else int(step.min())) >= h:
            values = block.take(index.reshape(-1), axis=0).reshape(rows, k, d)
            return values, np.where(valid, age_s, self.age_bound_s)
        has_message = valid & (sent_step >= 1)  # step 0 is the reset: no action, no message yet
        values = block.take(np.where(has_message, index, 0).reshape(-1), axis=0).reshape(rows, k, d)
        return np.where(has_message[:, :, None], values, np.float32(0.0)), np.where(has_message, age_s, self.age_bound_s)
