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
except the bin that straddles zero, which gives 0 (MIT LL's ``dediscretize.m``).

Over time (MIT LL's ``dbn_sample.m``): every second each rate's bin at t + 1 is drawn from the
transition network given the static variables and the rates' bins at t,

    P(x_i(t+1) = k | parents(t)) = (N'_i[k, j(t)] + alpha) / sum_k (N'_i[k, j(t)] + alpha),

and a bin change is an event that draws a new value inside the new bin.  Between bin changes a
rate's value is drawn again inside its current bin with its *resample rate* per second
(``resample_events.m``); a resample never changes a bin.  ``conditioning="first"`` is the public
code's fast path (the parent configuration of the first second kept for the whole track, valid
there because no t + 1 variable has a t + 1 parent); the default ``"current"`` is the network's
definition.  The file reader is ``formats.encounter_model``.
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


def sample_initial(
    model: EncounterModel, n: int, rng: np.random.Generator, alpha: float = 0.0, fixed: dict | None = None
) -> np.ndarray:
    """0-based bins (n, variables) of ``n`` independent draws from the initial network.

    ``fixed`` maps variable indices to 0-based bins held for every draw (MIT LL's ``start``, e.g.
    the geographic domain and the airspace class): the other variables are drawn conditioned on
    them, which is exact when the fixed variables come first in the order (no other parents).

    Parameters
    ----------
    model : EncounterModel
        The encounter model (:func:`formats.encounter_model.read_model`).
    n : int
        Number of draws.
    rng : numpy.random.Generator
        The random stream (seeded by the caller).
    alpha : float
        Dirichlet prior added to every count (0: the counts as given, MIT LL's default).
    fixed : dict, optional
        ``{variable index: 0-based bin}`` held for every draw.

    Returns
    -------
    numpy.ndarray
        int64 (n, variables): each draw's 0-based bin of every initial variable.
    """
    net = model.initial
    fixed = fixed or {}
    x = np.zeros((n, len(net.bins)), dtype=np.int64)
    for i in net.order():
        if i in fixed:
            if any(p not in fixed for p in net.parents[i]):
                raise ValueError(f"variable {model.labels[i]} can be fixed only with all its parents fixed")
            x[:, i] = int(fixed[i])
            continue
        k = _draw(rng, _conditional(net.counts[i], net.column(i, x), alpha))
        if (k < 0).any():  # a parent configuration the counts never saw: only reachable with alpha = 0 and bad data
            raise ValueError(f"variable {model.labels[i]}: a parent configuration without counts was drawn")
        x[:, i] = k
    return x


def values_of(model: EncounterModel, bins: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """SI values (n, variables) of 0-based ``bins``: uniform inside the bin's edges, 0 in the bin
    that straddles zero, the 1-based bin itself for a categorical variable.

    Parameters
    ----------
    model : EncounterModel
        The model whose bin edges (SI) give the values.
    bins : numpy.ndarray
        int (n, variables), 0-based bins (:func:`sample_initial`).
    rng : numpy.random.Generator
        The random stream of the uniform draws.

    Returns
    -------
    numpy.ndarray
        float (n, variables): m, m/s, rad, rad/s, m/s^2 as each variable's unit, or the category.
    """
    out = np.zeros(bins.shape, dtype=float)
    for i, edges in enumerate(model.edges):
        b = bins[:, i]
        if edges is None:
            out[:, i] = b + 1
            continue
        lo, hi = edges[b], edges[b + 1]
        out[:, i] = np.where(b == model.zero_bin[i], 0.0, lo + (hi - lo) * rng.random(len(b)))
    return out


def _cumulative(counts: np.ndarray, alpha: float) -> np.ndarray:
    """Cumulative conditional probabilities (q, r) of a count block (r, q); NaN rows where a parent
    configuration has no counts."""
    table = counts.T + alpha
    total = table.sum(axis=1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.cumsum(table / total, axis=1)


def sample_rates(
    model: EncounterModel,
    initial_bins: np.ndarray,
    seconds: int,
    rng: np.random.Generator,
    alpha: float = 0.0,
    conditioning: str = "current",
) -> np.ndarray:
    """Bins (seconds + 1, n, variables) over time: the initial draw, then every second each rate's
    bin at t + 1 from the transition network given the static bins and the rates' bins at t
    (``conditioning="current"``, the definition) or at t = 0 (``"first"``, MIT's fast path).
    Static variables keep their bins.  A parent configuration without counts keeps the bin.

    Parameters
    ----------
    model : EncounterModel
        The model (its transition network and the rates' initial / next indices).
    initial_bins : numpy.ndarray
        int (n, variables) from :func:`sample_initial`.
    seconds : int
        Length of the sequence (s; one transition per second).
    rng : numpy.random.Generator
        The random stream.
    alpha : float
        Dirichlet prior added to every transition count.
    conditioning : {"current", "first"}
        What the transitions are conditioned on (above).

    Returns
    -------
    numpy.ndarray
        int64 (seconds + 1, n, variables): the bins at t = 0, 1, ..., ``seconds`` s.
    """
    if conditioning not in ("current", "first"):
        raise ValueError(f"conditioning: got {conditioning!r}; expected 'current' or 'first'")
    net = model.transition
    n_init = initial_bins.shape[1]
    tables = {i_next: _cumulative(net.counts[i_next], alpha) for _, i_next in model.dynamic}
    out = np.empty((seconds + 1, *initial_bins.shape), dtype=np.int64)
    out[0] = initial_bins
    x = np.zeros((len(initial_bins), len(net.bins)), dtype=np.int64)
    x[:, :n_init] = initial_bins
    cols0 = {i_next: net.column(i_next, x) for _, i_next in model.dynamic}
    for t in range(1, seconds + 1):
        for i_init, i_next in model.dynamic:
            cum = tables[i_next][cols0[i_next] if conditioning == "first" else net.column(i_next, x)]
            k = (cum < rng.random(len(x))[:, None]).sum(axis=1)
            seen = np.isfinite(cum[:, -1])
            x[:, i_next] = np.where(seen, np.minimum(k, cum.shape[1] - 1), x[:, i_init])
        for i_init, i_next in model.dynamic:  # the rates at t + 1 become the rates at t
            x[:, i_init] = x[:, i_next]
        out[t] = x[:, :n_init]
    return out


def rate_values(
    model: EncounterModel, bins: np.ndarray, rng: np.random.Generator, initial: np.ndarray | None = None
) -> np.ndarray:
    """SI values (T, n, variables) of a bin sequence (T, n, variables): drawn inside the bin at the
    start and whenever the bin changes (an event of ``dbn_sample.m``); between changes each value
    is drawn again inside its bin with the variable's resample rate per second
    (``resample_events.m``), held otherwise.

    Parameters
    ----------
    model : EncounterModel
        The model (bin edges and per-variable resample rates, 1/s).
    bins : numpy.ndarray
        int (T, n, variables) from :func:`sample_rates`.
    rng : numpy.random.Generator
        The random stream.
    initial : numpy.ndarray, optional
        float (n, variables): the values at t = 0 (drawn with :func:`values_of` if None).

    Returns
    -------
    numpy.ndarray
        float (T, n, variables), SI.
    """
    out = np.empty(bins.shape, dtype=float)
    out[0] = values_of(model, bins[0], rng) if initial is None else initial
    for k in range(1, len(bins)):
        fresh = values_of(model, bins[k], rng)
        redraw = (bins[k] != bins[k - 1]) | (rng.random(bins[k].shape) < model.resample[None, :])
        out[k] = np.where(redraw, fresh, out[k - 1])
    return out


def joint_initial(model: EncounterModel) -> np.ndarray:
    """The exact joint distribution of the initial network's variables, an array with one axis per
    variable (chain-structured networks, as the uncorrelated model: each variable's parents are
    all the earlier ones, first parent fastest).

    Parameters
    ----------
    model : EncounterModel
        The model; its initial network must be chain-structured (else ValueError).

    Returns
    -------
    numpy.ndarray
        P(x_1, ..., x_k) with one axis per initial variable, in their topological order.
    """
    net = model.initial
    order = net.order()
    joint = np.ones(1)
    seen: list[int] = []
    for i in order:
        if list(net.parents[i]) != seen:
            raise ValueError(
                "joint_initial() handles chain-structured networks (each variable's parents: all before it)"
            )
        cond = _conditional(net.counts[i], np.arange(net.counts[i].shape[1]), 0.0)  # (q_i, r_i)
        joint = (joint[:, None] * cond).reshape(-1, order="F") if seen else cond[0].copy()
        seen.append(i)
    if order != list(range(len(net.bins))):
        raise ValueError("joint_initial() expects the variables in their topological order")
    return joint.reshape([net.bins[v] for v in order], order="F")


def first_change_probability(model: EncounterModel, alpha: float = 0.0) -> dict:
    """Per rate (initial index), the exact probability that its bin changes in the first second:

        P = sum_x P0(x) (1 - P(x_i(t+1) = x_i | parents of x_i(t+1) = x)),

    with P0 the initial network's joint (:func:`joint_initial`) and the transition counts read
    from the file; what a sampler of ``dbn_sample.m``'s dynamics must reproduce.

    Parameters
    ----------
    model : EncounterModel
        The model.
    alpha : float
        The Dirichlet prior count added to the transition counts.

    Returns
    -------
    dict
        Initial index of each rate -> the probability that its bin changes in the first second.
    """
    joint = joint_initial(model)
    x = np.stack(np.unravel_index(np.arange(joint.size), joint.shape, order="F"), axis=1)
    p0 = joint.reshape(-1, order="F")
    net = model.transition
    full = np.zeros((len(x), len(net.bins)), dtype=np.int64)
    full[:, : x.shape[1]] = x
    out = {}
    for i_init, i_next in model.dynamic:
        cond = _conditional(net.counts[i_next], net.column(i_next, full), alpha)  # (n, r)
        stay = cond[np.arange(len(x)), x[:, i_init]]
        out[i_init] = float((p0 * (1.0 - stay)).sum())
    return out


def marginals(model: EncounterModel) -> list[np.ndarray]:
    """Exact marginal probability of every bin of each initial variable, by the chain rule over the
    network (enumerating parent configurations in topological order).

    Parameters
    ----------
    model : EncounterModel
        The model; its initial network must be chain-structured (else ValueError).

    Returns
    -------
    list of numpy.ndarray
        Per initial variable, the probability of each of its bins.
    """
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
