"""``daa-encounters``: encounter-model tools on the command line.

    daa-encounters sample MODEL_FILE --n N --seed S --out FILE.parquet [--alpha A]

``sample`` draws ``N`` independent initial states from the model's initial network
(models.air.encounter_model) and writes one row each: ``G, A, L, v, vdot, hdot, psidot`` in the
file's units (category, category, ft AGL, kt, kt/s, ft/min, deg/s) and the same names with
``_bin``, the 1-based bin of the file, so that anyone can check the draw against the file's
counts.  ``--alpha``: a Dirichlet prior added to every count (default 0: the counts as they
are).  The same seed gives the same bytes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from config.errors import UserError, cli_main
from formats.encounter_model import UNITS, read_model
from models.air import encounter_model as em
from reports import io


def initial_frame(model: em.EncounterModel, n: int, seed: int, alpha: float = 0.0) -> pd.DataFrame:
    """``n`` initial draws in the file's units with their 1-based bins."""
    rng = np.random.default_rng(seed)
    bins = em.sample_initial(model, n, rng, alpha)
    values = em.values_of(model, bins, rng)
    cols = {}
    for i, name in enumerate(model.labels):
        factor = UNITS.get(name, ("", None))[1]
        if model.edges[i] is None:  # categorical: the 1-based category
            cols[name] = bins[:, i] + 1
        else:
            cols[name] = values[:, i] / (factor if factor is not None else 1.0)
    for i, name in enumerate(model.labels):
        cols[f"{name}_bin"] = bins[:, i] + 1
    return pd.DataFrame(cols)


def _sample(args) -> str:
    if args.n < 1 or args.n > 10_000_000:
        raise UserError(f"--n: got {args.n}; expected 1 to 10000000 samples")
    if args.seed < 0:
        raise UserError(f"--seed: got {args.seed}; expected a seed >= 0")
    if not (np.isfinite(args.alpha) and args.alpha >= 0):
        raise UserError(f"--alpha: got {args.alpha}; expected a prior count >= 0")
    model = read_model(args.model)
    out = Path(args.out)
    io.writable_dir(out.parent if str(out.parent) else Path("."), "--out")
    path = io.write_parquet(out, initial_frame(model, args.n, args.seed, args.alpha))
    return f"samples: {path} ({args.n} initial states, seed {args.seed})"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="daa-encounters", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sample", help="initial states from the initial network, as Parquet")
    s.add_argument("model", help="encounter-model parameter file (e.g. uncor_1200code_v2p1.txt)")
    s.add_argument("--n", type=int, required=True)
    s.add_argument("--seed", type=int, required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--alpha", type=float, default=0.0)
    args = ap.parse_args(argv)
    return cli_main(lambda: _sample(args))


if __name__ == "__main__":
    sys.exit(main())
