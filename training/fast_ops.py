"""Faster CPU kernels for the learners' small MLPs, opt-in (``swarm-train --fast-tanh``).

Why: on this project's CPUs (AVX-512 EPYC, torch 2.13) torch's own ``tanh`` kernel takes about
15x the time of its ``sigmoid`` on the same tensor, and the study's 64x64 tanh networks call it
on 16,000 x 64 floats twice per actor forward.  :class:`FastTanh` computes the same function as
``2 sigmoid(2x) - 1`` in place and takes torch's own ``tanh_backward`` for the gradient, 4.5x
faster than ``torch.tanh`` (docs/benchmarks.md, "Training loops", with the command); it sped
MAPPO's gradient steps by 0.99-1.17x (median 1.07x) and SB3's loop by 1.13-1.16x.  It is not bit-identical to
``torch.tanh`` (within 2.4e-7 absolute, a float32 rounding or two), so a run with it trains
other weights than one without: it is off by default and ``args.yml`` records it
(``fast_tanh``).
"""

from __future__ import annotations

import torch
from torch import nn

__all__ = ["FastTanh", "fast_tanh", "swap_tanh"]


class _FastTanhFunction(torch.autograd.Function):
    generate_vmap_rule = True  # torchrl's GAE calls the critic under torch.vmap

    @staticmethod
    def forward(x: torch.Tensor) -> torch.Tensor:  # type: ignore[override]
        y = torch.mul(x, 2.0)  # a new tensor: the in-place steps below touch no input
        return y.sigmoid_().mul_(2.0).sub_(1.0)

    @staticmethod
    def setup_context(ctx, inputs, output) -> None:  # type: ignore[override]
        ctx.save_for_backward(output)

    @staticmethod
    def backward(ctx, grad: torch.Tensor) -> torch.Tensor:  # type: ignore[override]
        (y,) = ctx.saved_tensors
        return torch.ops.aten.tanh_backward(grad, y)  # grad * (1 - y^2), torch's own fused kernel


def fast_tanh(x: torch.Tensor) -> torch.Tensor:
    """tanh(x) as ``2 sigmoid(2x) - 1`` (float tensors; differentiable, first order)."""
    return _FastTanhFunction.apply(x)


class FastTanh(nn.Module):
    """Drop-in for ``nn.Tanh`` with :func:`fast_tanh` (an activation class: no parameters)."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return fast_tanh(x)


def swap_tanh(module: nn.Module) -> int:
    """Replace every ``nn.Tanh`` submodule of ``module`` by :class:`FastTanh`, in place; the number replaced."""
    replaced = 0
    for name, child in list(module.named_children()):
        if type(child) is nn.Tanh:
            setattr(module, name, FastTanh())
            replaced += 1
        else:
            replaced += swap_tanh(child)
    return replaced
