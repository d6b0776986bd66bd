"""A statistical encounter model: Bayesian networks of aircraft states and rates (SI).

MIT Lincoln Laboratory's encounter models describe one aircraft track by an *initial network*
over discrete variables (for the uncorrelated model: geographic domain G, airspace class A,
altitude layer L, airspeed v, acceleration v-dot, vertical rate h-dot, turn rate psi-dot) and a
*transition network* giving the rates at t + 1 from the static variables and the rates at t.
Each variable ``i`` has ``r_i`` bins and a table of counts ``N_i`` of shape ``(r_i, q_i)``, one
column per configuration of its parents, numbered column-major with the first parent varying
fastest.  A sample draws each variable in topological order from its column, normalised:

    P(x_i = k | parents = j) = (N_i[k, j] + alpha) / sum_k (N_i[k, j] + alpha)

(``alpha = 0``: the counts as they are).  A bin becomes a value uniformly inside its edges,
except the bin that straddles zero, which gives 0 (the public sampler's reading).  Over time
each rate is redrawn from the transition network with its own probability per second (the
resample rates).  The file reader is ``formats.encounter_model``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Network:
    """A discrete Bayesian network: ``parents[i]`` (indices), ``bins[i]`` and ``counts[i]``
    (``(bins[i], q_i)`` float arrays; None for a variable the network does not model)."""

    parents: tuple
    bins: tuple
    counts: tuple

    def order(self) -> list[int]:
        """Variables in a topological order (parents first); modelled ones only."""
        todo = [i for i, c in enumerate(self.counts) if c is not None]
        done: list[int] = []
        while todo:
            ready = [i for i in todo if all(p in done or self.counts[p] is None for p in self.parents[i])]
            if not ready:
                raise ValueError("the network's graph has a cycle")
            done += ready
            todo = [i for i in todo if i not in ready]
        return done

    def column(self, i: int, x: np.ndarray) -> np.ndarray:
        """Parent configuration index (0-based, first parent fastest) of variable ``i`` for each row
        of 0-based bins ``x`` (n, variables)."""
        j = np.zeros(len(x), dtype=np.int64)
        stride = 1
        for p in self.parents[i]:
            j += x[:, p] * stride
            stride *= self.bins[p]
        return j


@dataclass(frozen=True)
class EncounterModel:
    """An encounter model's networks and value bins, SI.

    ``edges[i]`` are the bin edges of variable ``i`` in SI (None: categorical, the value is the
    1-based bin); ``zero_bin[i]`` the 0-based bin that straddles zero (or -1); ``resample[i]`` the
    probability per second that a rate is redrawn; ``dynamic`` maps each rate of the initial
    network to its variable at t + 1 in the transition network."""

    labels: tuple
    units: tuple  # the file's unit of each initial variable, for reports
    initial: Network
    transition: Network
    edges: tuple
    zero_bin: tuple
    resample: np.ndarray
    dynamic: tuple  # ((initial index, transition index at t + 1), ...)


def _draw(rng: np.random.Generator, probs: np.ndarray) -> np.ndarray:
    """One category per row of ``probs`` (n, r), rows summing to 1 (rows of zeros: -1)."""
    cum = np.cumsum(probs, axis=1)
    total = cum[:, -1]
    u = rng.random(len(probs)) * total
    k = (cum <= u[:, None]).sum(axis=1)
    return np.where(total > 0, np.minimum(k, probs.shape[1] - 1), -1)


def _conditional(counts: np.ndarray, cols: np.ndarray, alpha: float) -> np.ndarray:
    table = counts[:, cols].T + alpha  # (n, r)
    total = table.sum(axis=1, keepdims=True)
    return np.divide(table, total, out=np.zeros_like(table), where=total > 0)


def sample_initial(model: EncounterModel, n: int, rng: np.random.Generator, alpha: float = 0.0) -> np.ndarray:
    """0-based bins (n, variables) of ``n`` independent draws from the initial network."""
    net = model.initial
    x = np.zeros((n, len(net.bins)), dtype=np.int64)
    for i in net.order():
        k = _draw(rng, _conditional(net.counts[i], net.column(i, x), alpha))
        if (k < 0).any():  # a parent configuration the counts never saw: only reachable with alpha = 0 and bad data
            raise ValueError(f"variable {model.labels[i]}: a parent configuration without counts was drawn")
        x[:, i] = k
    return x


def values_of(model: EncounterModel, bins: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """SI values (n, variables) of 0-based ``bins``: uniform inside the bin's edges, 0 in the bin
    that straddles zero, the 1-based bin itself for a categorical variable."""
    out = np.zeros(bins.shape, dtype=float)
    for i, edges in enumerate(model.edges):
        b = bins[:, i]
        if edges is None:
            out[:, i] = b + 1
            continue
        lo, hi = edges[b], edges[b + 1]
        out[:, i] = np.where(b == model.zero_bin[i], 0.0, lo + (hi - lo) * rng.random(len(b)))
    return out


def sample_rates(
    model: EncounterModel, initial_bins: np.ndarray, seconds: int, rng: np.random.Generator, alpha: float = 0.0
) -> np.ndarray:
    """Bins (seconds + 1, n, variables) over time: the initial draw, then each second every rate is
    redrawn from the transition network with its resample probability (static variables keep
    their bins).  A redraw whose parent configuration has no counts keeps the current bin."""
    net = model.transition
    n_init = initial_bins.shape[1]
    out = np.empty((seconds + 1, *initial_bins.shape), dtype=np.int64)
    out[0] = initial_bins
    x = np.zeros((len(initial_bins), len(net.bins)), dtype=np.int64)
    x[:, :n_init] = initial_bins
    for t in range(1, seconds + 1):
        for i_init, i_next in model.dynamic:
            k = _draw(rng, _conditional(net.counts[i_next], net.column(i_next, x), alpha))
            redraw = (rng.random(len(x)) < model.resample[i_init]) & (k >= 0)
            x[:, i_next] = np.where(redraw, k, x[:, i_init])
        for i_init, i_next in model.dynamic:  # the rates at t + 1 become the rates at t
            x[:, i_init] = x[:, i_next]
        out[t] = x[:, :n_init]
    return out


def marginals(model: EncounterModel) -> list[np.ndarray]:
    """Exact marginal probability of every bin of each initial variable, by the chain rule over the
    network (enumerating parent configurations in topological order)."""
    net = model.initial
    order = net.order()
    # joint over all variables is too large; propagate the distribution of each variable's parents
    # through the counts: P(x_i) = sum_j P(parents = j) P(x_i | j), with P(parents = j) from the
    # joint of the variables before it.  The uncorrelated model is a chain (each variable's parents
    # are all the earlier ones), so the joint of the first k variables is built incrementally.
    joint = np.ones(1)
    seen: list[int] = []
    out: list = [None] * len(net.bins)
    for i in order:
        parents = list(net.parents[i])
        if parents != seen[: len(parents)] or len(parents) != len(seen):
            raise ValueError("marginals() handles chain-structured networks (each variable's parents: all before it)")
        cond = _conditional(net.counts[i], np.arange(net.counts[i].shape[1]), 0.0)  # (q_i, r_i)
        joint = (joint[:, None] * cond).reshape(-1, order="F") if seen else cond[0].copy()
        seen.append(i)
        dims = [net.bins[v] for v in seen]
        out[i] = joint.reshape(dims, order="F").sum(axis=tuple(range(len(dims) - 1)))
    return out
