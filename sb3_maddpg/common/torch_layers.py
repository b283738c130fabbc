"""Layers that hold one network per agent, stacked along a leading dimension.

N small per-agent networks evaluated one after the other spend most of their time in Python and in
launching tiny kernels; stacking their weights as ``[n, in, out]`` runs all of them in one batched
matmul (as CORL's ``VectorizedLinear``). Every parameter keeps the network index as its first
dimension, so per-network operations (gradient-norm clipping) reduce over the remaining dimensions.

Agents can share a network (parameter sharing): the layers then take an ``index`` that says which
network each input row uses; its weights are gathered per row, and their gradients add up.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence

import torch as th
from torch import nn


class StackedLinear(nn.Module):
    """``n`` independent linear layers applied as one batched matmul.

    :param n: number of stacked layers (networks)
    :param in_features: input size (the largest one when the networks' inputs are padded)
    :param out_features: output size
    :param fan_in: the real input size of each network, for ``nn.Linear``'s uniform initialisation
        (padded inputs would otherwise shrink the initial weights); ``in_features`` by default
    """

    def __init__(self, n: int, in_features: int, out_features: int, fan_in: Sequence[int] | None = None) -> None:
        super().__init__()
        self.weight = nn.Parameter(th.empty(n, in_features, out_features))
        self.bias = nn.Parameter(th.empty(n, 1, out_features))
        bounds = th.tensor([1.0 / math.sqrt(max(f, 1)) for f in (fan_in or [in_features] * n)])
        with th.no_grad():
            # nn.Linear's default init: U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weight and bias
            self.weight.uniform_(-1.0, 1.0).mul_(bounds.view(n, 1, 1))
            self.bias.uniform_(-1.0, 1.0).mul_(bounds.view(n, 1, 1))

    def forward(self, x: th.Tensor, index: th.Tensor | None = None) -> th.Tensor:
        """:param x: ``[n, batch, in_features]`` (any number of rows when ``n == 1``); ``[len(index), batch,
        in_features]`` with ``index``
        :param index: the network of each input row (None: row j uses network j)
        """
        weight, bias = self.weight, self.bias
        if weight.shape[0] == 1:
            # one network for every row, as a view: each row's weight gradient is its own product (batch-long
            # sums, the rows' products then added), so that no matmul sums over all rows' samples at once, which
            # BLAS splits between threads: the results do not depend on the thread count
            weight = weight.expand(x.shape[0], -1, -1)
        elif index is not None:
            weight, bias = weight.index_select(0, index), bias.index_select(0, index)
        return th.baddbmm(bias, x, weight)  # the bias added by the matmul (broadcast), not in a pass of its own


def gather_rows(weight: th.Tensor, nets: th.Tensor, rows: th.Tensor) -> th.Tensor:
    """``weight[nets, rows]`` of a stacked ``[n, in, out]`` weight, through ``index_select``: the gradient of a
    row gathered several times (one network shared by several agents) is then summed in an order that does
    not depend on the thread count, which advanced indexing's is not.

    :param weight: the stacked weight
    :param nets: the network of each gathered row (broadcast against ``rows``)
    :param rows: the row of each gathered row
    :return: ``[*broadcast(nets, rows), out]``
    """
    flat = nets * weight.shape[1] + rows
    gathered = weight.reshape(-1, weight.shape[-1]).index_select(0, flat.flatten())
    return gathered.view(*flat.shape, weight.shape[-1])


class StackedBatchNorm(nn.Module):
    """``n`` independent ``BatchNorm1d`` layers over inputs of shape ``[n, batch, features]``.

    Statistics are taken over the batch dimension only, so networks never share statistics; input
    rows that share a network (``index``) pool theirs.

    :param n: number of stacked networks
    :param num_features: features per network
    :param eps: added to the variance, as in ``nn.BatchNorm1d``
    :param momentum: running statistics momentum, as in ``nn.BatchNorm1d``
    """

    def __init__(self, n: int, num_features: int, eps: float = 1e-5, momentum: float = 0.1) -> None:
        super().__init__()
        self.eps = eps
        self.momentum = momentum
        self.weight = nn.Parameter(th.ones(n, 1, num_features))
        self.bias = nn.Parameter(th.zeros(n, 1, num_features))
        self.register_buffer("running_mean", th.zeros(n, 1, num_features))
        self.register_buffer("running_var", th.ones(n, 1, num_features))

    def forward(self, x: th.Tensor, index: th.Tensor | None = None) -> th.Tensor:
        """:param x: ``[n, batch, num_features]``, or ``[len(index), batch, num_features]`` with ``index``
        :param index: the network of each input row (None: row j uses network j); a network shared
            by several rows takes its statistics over all of their batches
        """
        if index is None:
            if self.training:
                mean = x.mean(dim=1, keepdim=True)
                var = x.var(dim=1, unbiased=False, keepdim=True)
                self._update_running(mean, var, x.shape[1] / max(x.shape[1] - 1, 1))
            else:
                mean, var = self.running_mean, self.running_var
            return (x - mean) / th.sqrt(var + self.eps) * self.weight + self.bias
        if self.training:
            n = self.weight.shape[0]
            rows = th.bincount(index, minlength=n).view(n, 1, 1)
            count = (rows * x.shape[1]).clamp_min(1).to(x.dtype)
            mean = x.new_zeros(n, 1, x.shape[-1]).index_add_(0, index, x.sum(dim=1, keepdim=True)) / count
            sq = (x - mean.index_select(0, index)).pow(2).sum(dim=1, keepdim=True)
            var = x.new_zeros(n, 1, x.shape[-1]).index_add_(0, index, sq) / count
            used = rows > 0  # a network no row uses keeps its running statistics
            self._update_running(
                th.where(used, mean, self.running_mean),
                th.where(used, var, self.running_var),
                count / (count - 1).clamp_min(1),
            )
            mean, var = mean.index_select(0, index), var.index_select(0, index)
        else:
            mean, var = self.running_mean.index_select(0, index), self.running_var.index_select(0, index)
        weight, bias = self.weight.index_select(0, index), self.bias.index_select(0, index)
        return (x - mean) / th.sqrt(var + self.eps) * weight + bias

    def _update_running(self, mean: th.Tensor, var: th.Tensor, bessel: float | th.Tensor) -> None:
        with th.no_grad():
            unbiased = var * bessel
            self.running_mean.lerp_(mean, self.momentum)
            self.running_var.lerp_(unbiased, self.momentum)


def stacked_mlp(
    n: int, in_features: int, hidden: Sequence[int], activation_fn: type[nn.Module], fan_in: Sequence[int] | None = None
) -> nn.Sequential:
    """Hidden layers (linear + activation) of ``n`` stacked MLPs.

    :param n: number of stacked networks
    :param in_features: input size
    :param hidden: hidden layer sizes
    :param activation_fn: activation after each hidden layer
    :param fan_in: real input size of each network (see :class:`StackedLinear`)
    """
    layers: list[nn.Module] = []
    sizes = [in_features, *hidden]
    for i, (d_in, d_out) in enumerate(itertools.pairwise(sizes)):
        layers += [StackedLinear(n, d_in, d_out, fan_in if i == 0 else None), activation_fn()]
    return nn.Sequential(*layers)


def stacked_forward(layers: nn.Sequential, x: th.Tensor, index: th.Tensor | None) -> th.Tensor:
    """Apply stacked layers (and element-wise activations) with each input row's network ``index``.

    :param layers: stacked layers and activations, as :func:`stacked_mlp` builds
    :param x: ``[rows, batch, features]``
    :param index: the network of each row (None: row j uses network j)
    """
    for layer in layers:
        x = layer(x, index) if isinstance(layer, (StackedLinear, StackedBatchNorm)) else layer(x)
    return x


def soft_update(params: list[th.Tensor], target_params: list[th.Tensor], tau: float) -> None:
    """SB3's ``polyak_update`` (``target = (1 - tau) target + tau param``) in one foreach call per list instead
    of two calls per tensor: the same bits on CPU.

    :param params: the online tensors
    :param target_params: their targets, in the same order
    :param tau: the soft update coefficient (1: copy)
    """
    if target_params:  # foreach calls refuse empty lists
        with th.no_grad():
            th._foreach_mul_(target_params, 1.0 - tau)
            th._foreach_add_(target_params, params, alpha=tau)


def clip_grad_norm_per_network(parameters: Iterable[nn.Parameter], max_norm: float) -> th.Tensor:
    """Clip gradients so that each stacked network's gradient norm is at most ``max_norm``.

    Equivalent to calling ``th.nn.utils.clip_grad_norm_`` on every network separately: the norm of
    network ``j`` is taken over index ``j`` of the first dimension of every parameter.

    :param parameters: stacked parameters, all with the network index as first dimension
    :param max_norm: largest gradient norm of one network
    :return: the norm of each network before clipping
    """
    grads = [p.grad for p in parameters if p.grad is not None]
    # each last-dimension row summed first: a single sum over a large parameter would be split between threads,
    # and so would depend on their count
    rows = [g.pow(2).reshape(g.shape[0], -1, g.shape[-1] if g.dim() > 1 else 1) for g in grads]
    sq_norms = th.stack([r.sum(dim=-1).sum(dim=-1) for r in rows]).sum(dim=0)
    norms = sq_norms.sqrt()
    scale = (max_norm / (norms + 1e-6)).clamp(max=1.0)
    for g in grads:
        g.mul_(scale.view(-1, *([1] * (g.dim() - 1))))
    return norms
