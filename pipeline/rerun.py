"""Re-run a finished run from its Hydra snapshot and check that it reproduces the manifest.

    python -m pipeline.rerun RUN_DIR [--out NEW_DIR]

Reads ``RUN_DIR/.hydra/config.yaml`` (the composed config Hydra saved: every
value the run used), runs the same chain into ``NEW_DIR`` (default
``RUN_DIR/rerun``) and compares the new ``manifest.json`` with the old one (every
entry but ``inputs``, the overrides file Hydra wrote for the original job); exit 0 when
identical, 1 with the differing entries otherwise, 2 on bad input.  (Hydra's own ``python run.py --experimental-rerun
RUN_DIR/.hydra/config.pickle`` re-runs in place.)
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from omegaconf import OmegaConf

from config import experiment
from config.errors import (
    InputError,
    UserError,
    ignore_further_interrupts,
    one_line,
    signal_of,
    stopped,
    terminate_as_interrupt,
)
from pipeline import app
from pipeline import run as pipeline_run
from pipeline.run_dirs import mark_interrupted


def rerun(run_dir, out_dir=None) -> tuple[Path, list[str]]:
    """(new manifest, differing manifest entries) of a rerun of ``run_dir``."""

    run_dir = Path(run_dir)
    snap, old = run_dir / ".hydra" / "config.yaml", run_dir / "manifest.json"
    for p in (snap, old):
        if not p.is_file():
            raise InputError(f"{p}: no such file; expected a complete run dir (Hydra snapshot and manifest)")
    try:  # read before the rerun: a broken manifest is found in a second, not after the whole run
        a = json.loads(old.read_text())
        if not isinstance(a, dict):
            raise ValueError("not an object")
    except (ValueError, UnicodeDecodeError):
        raise InputError(
            f"{old}: not a manifest (truncated or not JSON); expected the manifest.json a finished run wrote"
        ) from None
    out = Path(out_dir) if out_dir else run_dir / "rerun"
    if (out / "manifest.json").exists():
        raise InputError(f"--out: {out} holds a finished run already; expected a new folder")

    experiment.register()
    cfg = app.to_schema(OmegaConf.load(snap))
    new = pipeline_run.run(cfg, out)
    if new.read_bytes() == old.read_bytes():
        return new, []
    b = json.loads(new.read_text())
    diff = [f"stage {x['stage']}" for x, y in zip(a.get("stages", []), b.get("stages", [])) if x != y]
    files = set(a.get("files", {})) | set(b.get("files", {}))
    diff += [f for f in sorted(files) if a.get("files", {}).get(f) != b.get("files", {}).get(f)]
    # "inputs" are the Hydra files of the original job (its overrides), which a rerun from the snapshot
    # does not write: every other entry must be the same
    rest = {k for k in set(a) | set(b) if k not in ("stages", "files", "inputs") and a.get(k) != b.get(k)}
    return new, diff + sorted(rest) if (diff or rest) else []


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m pipeline.rerun", description=__doc__.split("\n\n")[0])
    p.add_argument("run_dir")
    p.add_argument("--out", default=None, help="folder of the rerun (default: RUN_DIR/rerun)")
    args = p.parse_args(argv)
    terminate_as_interrupt()
    try:
        new, diff = rerun(args.run_dir, args.out)
    except UserError as exc:
        sys.stderr.write(f"error: {one_line(str(exc))}\n")
        return exc.exit_code
    except KeyboardInterrupt as exc:
        ignore_further_interrupts()  # before marking the run: a late second interrupt must not cut it short
        out = Path(args.out) if args.out else Path(args.run_dir) / "rerun"
        mark_interrupted(out, signal_of(exc)[0])
        return stopped(exc, f"{out} is incomplete (no manifest.json)")
    if diff:
        print(f"differs: {new} ({len(diff)} entries: {', '.join(diff[:10])})")
        return 1
    print(f"identical: {new}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
