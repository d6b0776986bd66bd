"""Write the encounter models the project ships (``encounter_models/``) from MIT Lincoln Laboratory's
public repositories, so that every shipped byte can be made again.

* The intruder models of em-model-manned-bayes ``model/`` are copied byte for byte, gzip-compressed
  (``mtime`` 0, so the same input gives the same bytes); the MD5 of each uncompressed file is in the
  catalogue (``encounter_models/__init__.py``) and checked by the tests.
* The example trajectory set of em-pairing-uncor-importancesampling (``Example_Trajectory_Encounters/``):
  ``metadata.csv`` as it is, each trajectory gzip-compressed.
* The UAS ownship models of em-pairing-uncor-importancesampling ``Example_Inputs/`` are MATLAB
  functions (``{hale,male,lepr}_uncor_statistics.m`` give the counts, ``uncor_variables*.m`` the
  graph, bins, zero bins and resample rates): they are parsed here and written in the parameter-file
  format of em-model-manned-bayes (``formats.encounter_model``), with the one section that format
  lacks, ``# zero_bins`` (MIT's variables files hold them; its text files infer them from the edges).

    python scripts/ship_encounter_models.py BAYES_REPO PAIRING_REPO

(the two repositories' work trees or ``git`` directories: files are read with ``git show HEAD:`` when
the folder has no work tree).
"""

from __future__ import annotations

import argparse
import gzip
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from encounter_models import MODELS, OWNSHIP_SOURCES, TRAJECTORY_SETS  # noqa: E402

OUT = ROOT / "encounter_models"


def read_text(repo: Path, rel: str) -> str:
    """``rel`` of a repository: from its work tree, or from ``HEAD`` of a bare one."""
    if (repo / rel).is_file():
        return (repo / rel).read_text()
    return subprocess.run(
        ["git", "--git-dir", str(repo), "show", f"HEAD:{rel}"], check=True, capture_output=True, text=True
    ).stdout


def _strip(src: str) -> str:
    """MATLAB source without ``%`` comments and line continuations."""
    return "\n".join(ln.split("%", 1)[0] for ln in src.splitlines()).replace("...", " ")


def matrix(text: str) -> np.ndarray:
    """A MATLAB literal matrix body (between ``[`` and ``]``): rows end at ``;`` or a line break."""
    rows = [r.replace(",", " ").split() for r in re.split(r"[;\n]", text)]
    rows = [[float(x) for x in r] for r in rows if r]
    if len({len(r) for r in rows}) != 1:
        raise ValueError(f"ragged MATLAB matrix: {text!r}")
    return np.array(rows)


def statistics(src: str) -> tuple[dict, dict]:
    """``N_initial{k}`` and ``N_transition{k}`` blocks (1-based k -> array) of a statistics file."""
    body = _strip(src)
    out: dict[str, dict] = {"N_initial": {}, "N_transition": {}}
    for name, k, rhs in re.findall(
        r"(N_initial|N_transition)\{(\d+)\}\s*=\s*(\[[^\]]*\]|eye\([^;]*\)|[-\d.]+)\s*;", body
    ):
        rhs = rhs.strip()
        eye = re.fullmatch(r"eye\(\s*size\(N_initial\{(\d+)\},\s*1\)\s*\)", rhs)
        if eye:
            out[name][int(k)] = np.eye(out["N_initial"][int(eye.group(1))].shape[0])
        elif rhs.startswith("[") and rhs.endswith("]"):
            out[name][int(k)] = matrix(rhs[1:-1])
        elif re.fullmatch(r"[-\d.]+", rhs):
            out[name][int(k)] = np.array([[float(rhs)]])
        else:
            raise ValueError(f"{name}{{{k}}}: unreadable right-hand side {rhs!r}")
    return out["N_initial"], out["N_transition"]


def _cell_rows(body: str, name: str) -> list[str]:
    m = re.search(rf"{name}\s*=\s*\{{(.+?)\}};", body, re.S)
    if not m:
        raise ValueError(f"no {name} cell")
    return re.findall(r"\[([^\]]*)\]", m.group(1))


def variables(src: str) -> dict:
    """Graph, bins, edges, zero bins and resample rates of an ``uncor_variables*.m`` file."""
    body = _strip(src)
    n0 = int(re.search(r"n_initial\s*=\s*(\d+);", body).group(1))
    n1 = int(re.search(r"n_transition\s*=\s*(\d+);", body).group(1))
    graphs = {}
    for name, n in (("G_initial", n0), ("G_transition", n1)):
        g = np.zeros((n, n), dtype=int)
        for i, j in re.findall(rf"{name}\((\d+),\s*(\d+)\)\s*=\s*1;", body):
            g[int(i) - 1, int(j) - 1] = 1
        graphs[name] = g
    cuts = [np.array([float(x) for x in c.replace(",", " ").split()]) for c in _cell_rows(body, "cutpoints_initial")]
    bounds = matrix(re.search(r"bounds_initial\s*=\s*\[(.+?)\];", body, re.S).group(1))
    zero = [c.strip().strip("[]").split() for c in re.search(r"zero_bins\s*=\s*\{(.+?)\};", body).group(1).split(",")]
    change = matrix(re.search(r"all_change\s*=\s*\[(.+?)\];", body).group(1))[0]
    repeat = matrix(re.search(r"all_repeat\s*=\s*\[(.+?)\];", body).group(1))[0]
    labels0 = re.search(r"labels_initial\s*=\s*\{(.+?)\};", body, re.S).group(1)
    labels1 = re.search(r"labels_transition\s*=\s*\{(.+?)\};", body, re.S).group(1)
    if not (len(cuts) == len(zero) == len(change) == n0 and bounds.shape == (n0, 2)):
        raise ValueError("the variables file's cutpoints, bounds, zero bins and rates disagree on the variables")
    edges = [None if b[0] == b[1] else np.concatenate([[b[0]], c, [b[1]]]) for b, c in zip(bounds, cuts)]
    r0 = [len(c) + 1 for c in cuts]
    return {
        "labels_initial": re.findall(r"'([^']*)'", labels0),
        "labels_transition": re.findall(r"'([^']*)'", labels1),
        "G_initial": graphs["G_initial"],
        "G_transition": graphs["G_transition"],
        "r_initial": r0,
        "r_transition": r0 + r0[n0 - (n1 - n0) :],
        "edges": edges,
        "zero_bins": [int(z[0]) if z else None for z in zero],
        "resample_rates": change / repeat,
    }


def _g(x: float) -> str:
    return f"{x:.10g}"


def _blocks(N: dict, G: np.ndarray, r: list[int], first: int, what: str) -> str:
    """Every modelled variable's counts, in order, each ``r_i x q_i`` written column-major."""
    flat = []
    for i in range(first, len(r)):
        parents = np.flatnonzero(G[:, i])
        q = int(np.prod([r[p] for p in parents])) if len(parents) else 1
        block = np.atleast_2d(N[i + 1])
        if block.shape == (1, r[i]) and q == 1 and r[i] > 1:  # a column written as a row
            block = block.T
        if block.shape != (r[i], q):
            raise ValueError(f"{what}{{{i + 1}}} is {block.shape}; the graph and bins need {(r[i], q)}")
        flat += [_g(x) for x in block.ravel(order="F")]
    return " ".join(flat)


def model_text(stats_src: str, vars_src: str) -> str:
    """The parameter file of a statistics file and its variables file."""
    v = variables(vars_src)
    n_init, n_trans = statistics(stats_src)
    n0 = len(v["labels_initial"])
    label = lambda xs: ", ".join(f'"{x}"' for x in xs)  # noqa: E731
    mat = lambda g: "\n".join(" ".join(str(int(x)) for x in row) for row in g)  # noqa: E731
    parts = [
        ("labels_initial", label(v["labels_initial"])),
        ("G_initial", mat(v["G_initial"])),
        ("r_initial", " ".join(map(str, v["r_initial"]))),
        ("N_initial", _blocks(n_init, v["G_initial"], v["r_initial"], 0, "N_initial")),
        ("labels_transition", label(v["labels_transition"])),
        ("G_transition", mat(v["G_transition"])),
        ("r_transition", " ".join(map(str, v["r_transition"]))),
        ("N_transition", _blocks(n_trans, v["G_transition"], v["r_transition"], n0, "N_transition")),
        ("boundaries", "\n".join("*" if e is None else " ".join(_g(x) for x in e) for e in v["edges"])),
        ("resample_rates", " ".join(_g(x) for x in v["resample_rates"])),
        ("zero_bins", "\n".join("*" if z is None else str(z) for z in v["zero_bins"])),
    ]
    return "".join(f"# {name}\n{text}\n" for name, text in parts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bayes", type=Path, help="em-model-manned-bayes (work tree or git directory)")
    ap.add_argument("pairing", type=Path, help="em-pairing-uncor-importancesampling (work tree or git directory)")
    args = ap.parse_args(argv)
    for name, m in MODELS.items():
        if m.file.endswith(".gz"):
            raw = read_text(args.bayes, f"model/{name}.txt").encode()
            (OUT / m.file).write_bytes(gzip.compress(raw, compresslevel=9, mtime=0))
            print(f"{m.file}: {len(raw)} bytes of model/{name}.txt")
    for name, (stats, varfile) in OWNSHIP_SOURCES.items():
        text = model_text(
            read_text(args.pairing, f"Example_Inputs/{stats}"), read_text(args.pairing, f"Example_Inputs/{varfile}")
        )
        (OUT / MODELS[name].file).write_text(text)
        print(f"{MODELS[name].file}: from {stats} and {varfile}")
    folder = OUT / TRAJECTORY_SETS["em_pairing_example"]
    folder.mkdir(parents=True, exist_ok=True)
    meta = read_text(args.pairing, "Example_Trajectory_Encounters/metadata.csv")
    (folder / "metadata.csv").write_text(meta)
    names = [ln.split(",")[0] for ln in meta.splitlines()[1:] if ln.strip()]
    for name in names:
        raw = read_text(args.pairing, f"Example_Trajectory_Encounters/{name}").encode()
        (folder / f"{name}.gz").write_bytes(gzip.compress(raw, compresslevel=9, mtime=0))
    print(f"{folder}: metadata.csv and {len(names)} trajectories")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
