"""Reader of MIT Lincoln Laboratory encounter-model parameter files (``uncor_1200code_v2p1.txt``).

Sections, each after a ``# name`` line: ``labels_initial``, ``G_initial`` (adjacency matrix,
row = parent), ``r_initial`` (bins per variable), ``N_initial`` (every variable's counts, in
order, each block ``r_i x q_i`` column-major), the same four for the transition network,
``boundaries`` (one line of bin edges per initial variable, ``*`` for a categorical one) and
``resample_rates``; optionally ``zero_bins`` (one line per initial variable: the 1-based bin whose
value is 0, or ``*``; MIT's MATLAB variables files carry them, its text files leave them to be
inferred as the bin that straddles zero, which is what a file without the section gets).  A name
ending in ``.gz`` is read through gzip.  The transition network's counts cover only the variables at t + 1 (the
others have no parents and no block).  Values are converted to SI with the unit each variable
of the uncorrelated model is documented in (ft AGL, kt, kt/s, ft/min, deg/s).
"""

from __future__ import annotations

import gzip
import re
from pathlib import Path

import numpy as np

from config.errors import InputError
from models import units as u
from models.air.safety.encounter_model import EncounterModel, Network

SECTIONS = (
    "labels_initial",
    "G_initial",
    "r_initial",
    "N_initial",
    "labels_transition",
    "G_transition",
    "r_transition",
    "N_transition",
    "boundaries",
    "resample_rates",
)
# the file's unit of each variable of the uncorrelated model, and its SI factor
UNITS = {
    "G": ("category", None),
    "A": ("category", None),
    "L": ("ft", u.FT),
    "v": ("kt", u.KT),
    "vdot": ("kt/s", u.KT),
    "hdot": ("ft/min", u.FPM),
    "psidot": ("deg/s", u.DEG),
}


def _name(label: str) -> str:
    """``"\\dot v"`` -> ``vdot``; ``"\\dot h(t+1)"`` -> ``hdot(t+1)``."""
    text = label.strip().strip('"').strip()
    m = re.fullmatch(r"\\dot\s*\\?(\w+)\s*(\(t\+?1?\))?", text)
    return f"{m.group(1)}dot{m.group(2) or ''}" if m else text


def _sections(path: Path) -> dict:
    try:
        raw = gzip.decompress(path.read_bytes()) if path.name.endswith(".gz") else path.read_bytes()
        lines = raw.decode().splitlines()
    except (OSError, UnicodeDecodeError, EOFError, gzip.BadGzipFile) as exc:
        raise InputError(f"{path}: cannot read the encounter model ({exc})") from None
    out, name = {}, None
    for ln in lines:
        if ln.startswith("# "):
            name = ln[2:].strip()
            if name in out:
                raise InputError(f"{path}: section '# {name}' appears twice; expected each section once")
            out[name] = []
        elif name is not None and ln.strip():
            out[name].append(ln.strip())
    empty = [s for s in SECTIONS if s in out and not out[s]]
    if empty:
        raise InputError(
            f"{path}: section(s) {', '.join('# ' + s for s in empty)} empty; expected its values below the header"
        )
    missing = [s for s in SECTIONS if s not in out]
    if missing:
        raise InputError(
            f"{path}: missing section(s) {', '.join('# ' + s for s in missing)}; expected an MIT LL "
            "encounter-model parameter file"
        )
    return out


MAX_COUNT = 1e15  # a count above it is no observation count (MIT's largest are about 1e6), and its sums lose precision

TRACK_LABELS = ("L", "v", "vdot", "hdot", "psidot")  # what a model must name to be flown as tracks


def require_track_labels(path, model) -> None:
    """A model flown as tracks (``daa-encounters tracks``, the safety kind) names the altitude layer,
    the airspeed and the three rates; InputError naming the missing ones."""
    missing = [x for x in TRACK_LABELS if x not in model.labels]
    if missing:
        raise InputError(
            f"{path}: labels_initial lacks {', '.join(missing)} (has {', '.join(model.labels)}); "
            f"expected the variables {', '.join(TRACK_LABELS)} of an MIT LL encounter model"
        )


# plausible bin edges per unit of the file: beyond them a file is not an aircraft model
PLAUSIBLE = {"ft": 100_000.0, "kt": 2_000.0, "kt/s": 50.0, "ft/min": 30_000.0, "deg/s": 90.0}


def _numbers(path, section, line) -> np.ndarray:
    try:
        out = np.array([float(t) for t in line.split()])
    except ValueError:
        raise InputError(f"{path}: section '{section}' holds a non-number") from None
    if not np.isfinite(out).all():
        raise InputError(f"{path}: section '{section}' holds NaN or an infinite value; expected finite numbers")
    return out


def _network(path, sec, which: str, n_modelled_from: int):
    labels = [_name(t) for t in sec[f"labels_{which}"][0].split(",")]
    n = len(labels)
    twice = sorted({x for x in labels if labels.count(x) > 1})
    if twice:
        raise InputError(f"{path}: labels_{which} names {', '.join(twice)} more than once; expected each variable once")
    G = np.array([_numbers(path, f"G_{which}", ln) for ln in sec[f"G_{which}"]])
    r = _numbers(path, f"r_{which}", sec[f"r_{which}"][0]).astype(int)
    if G.shape != (n, n) or len(r) != n:
        raise InputError(f"{path}: G_{which} is {G.shape} and r_{which} has {len(r)} entries for {n} variables")
    flat = _numbers(path, f"N_{which}", " ".join(sec[f"N_{which}"]))
    parents = tuple(tuple(int(p) for p in np.flatnonzero(G[:, i])) for i in range(n))
    counts, pos = [], 0
    for i in range(n):
        if i < n_modelled_from:
            counts.append(None)
            continue
        q = int(np.prod([r[p] for p in parents[i]])) if parents[i] else 1
        size = r[i] * q
        if pos + size > len(flat):
            raise InputError(f"{path}: N_{which} has {len(flat)} counts; the graph needs more")
        counts.append(flat[pos : pos + size].reshape((r[i], q), order="F"))
        pos += size
    if pos != len(flat):
        raise InputError(f"{path}: N_{which} has {len(flat)} counts; the graph and bins need {pos}")
    if (flat < 0).any():
        raise InputError(f"{path}: N_{which} holds a negative count")
    if not np.isfinite(flat.sum()) or flat.max(initial=0.0) > MAX_COUNT:
        raise InputError(
            f"{path}: N_{which} holds a count of {flat.max():g}; expected counts below {MAX_COUNT:g} (their sums overflow)"
        )
    for i, c in enumerate(counts):
        if c is not None and not c.sum() > 0:
            raise InputError(f"{path}: N_{which}: variable {labels[i]} has no counts; expected a trained network")
    return labels, Network(parents=parents, bins=tuple(int(b) for b in r), counts=tuple(counts))


def _zero_bins(path, lines: list, bins: tuple) -> list:
    """The 0-based zero bin of each variable from a ``zero_bins`` section (-1: none)."""
    if len(lines) != len(bins):
        raise InputError(f"{path}: zero_bins has {len(lines)} lines for {len(bins)} variables")
    out = []
    for line, r in zip(lines, bins):
        if line.strip() == "*":
            out.append(-1)
            continue
        z = _numbers(path, "zero_bins", line)
        if len(z) != 1 or z[0] != int(z[0]) or not 1 <= z[0] <= r:
            raise InputError(f"{path}: zero_bins: '{line}'; expected '*' or one 1-based bin of at most {r}")
        out.append(int(z[0]) - 1)
    return out


def read_model(path) -> EncounterModel:
    """The encounter model of ``path`` in SI (models.air.safety.encounter_model.EncounterModel)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    sec = _sections(path)
    labels, initial = _network(path, sec, "initial", 0)
    n = len(labels)
    t_labels, transition = _network(path, sec, "transition", n)
    dynamic = []
    for i, name in enumerate(t_labels[:n]):
        if name.endswith("(t)"):
            nxt = name[:-3] + "(t+1)"
            if nxt not in t_labels:
                raise InputError(f"{path}: labels_transition has {name} but no {nxt}")
            dynamic.append((i, t_labels.index(nxt)))
    if not dynamic:
        raise InputError(f"{path}: labels_transition names no rate at t and t+1; expected a dynamic network")
    bounds = sec["boundaries"]
    if len(bounds) != n:
        raise InputError(f"{path}: boundaries has {len(bounds)} lines for {n} variables")
    edges, zero, units = [], [], []
    for i, (name, line) in enumerate(zip(labels, bounds)):
        unit, factor = UNITS.get(name, ("unspecified", 1.0))
        units.append(unit)
        if line.strip() == "*":
            edges.append(None)
            zero.append(-1)
            continue
        e = _numbers(path, "boundaries", line)
        if len(e) != initial.bins[i] + 1 or (np.diff(e) <= 0).any():
            raise InputError(
                f"{path}: boundaries of {name}: {len(e)} increasing edges expected for {initial.bins[i]} bins"
            )
        limit = PLAUSIBLE.get(unit)
        if limit is not None and np.abs(e).max() > limit:
            raise InputError(
                f"{path}: boundaries of {name}: got an edge of {np.abs(e).max():g} {unit}; expected at most {limit:g} {unit}"
            )
        edges.append(e * (factor if factor is not None else 1.0))
        z = [k for k in range(1, len(e)) if e[k - 1] < 0 < e[k]] if len(e) > 2 else []
        zero.append(z[-1] - 1 if z else -1)
    if "zero_bins" in sec:
        zero = _zero_bins(path, sec["zero_bins"], initial.bins)
    rates = _numbers(path, "resample_rates", sec["resample_rates"][0])
    if len(rates) != n or not ((rates >= 0) & (rates <= 1)).all():
        raise InputError(f"{path}: resample_rates: {n} probabilities in [0, 1] expected")
    return EncounterModel(
        labels=tuple(labels),
        units=tuple(units),
        initial=initial,
        transition=transition,
        edges=tuple(edges),
        zero_bin=tuple(zero),
        resample=rates,
        dynamic=tuple(dynamic),
    )
