"""DEGAS's example study as this project runs it, beside DEGAS's public sample results.

Two rows, every metric computed by this tree's ``stages.safety.metrics``:

* DEGAS's sample (``../shared/degas_sample``, 10^4 encounters, DEGAS's own set-up, undocumented):
  read by ``daa-encounters degas-metrics``;
* ``python run.py -m experiment=safety_degas_example`` with ``--batches`` x ``--n`` encounters (joblib,
  2 workers): perfect surveillance, LoWC on the 2,200 ft / 450 ft volume, turns only, DEGAS's alert
  filters and R6 (conf/experiment/safety_degas_example.yaml says what it cannot express).

    python bench/safety_degas.py [--n 5000] [--batches 2] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.safety_defaults import _row, _sweep, emit  # noqa: E402

SAMPLE = ROOT.parent / "shared" / "degas_sample"


def main(argv=None) -> int:
    import pandas as pd

    from formats import degas_results
    from stages.safety import degas

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=5000)
    ap.add_argument("--batches", type=int, default=2)
    ap.add_argument("--n-boot", type=int, default=2000)
    ap.add_argument("--sample", type=Path, default=SAMPLE)
    ap.add_argument("--markdown")
    a = ap.parse_args(argv)
    files = [a.sample / n for n in ("results_nom.mat", "results_mit.mat", "weights.mat")]
    theirs = degas.frame_of(*degas_results.read_study(*files))
    with tempfile.TemporaryDirectory() as t:
        ours = _sweep(ROOT, [], a.n, a.batches, Path(t), experiment="safety_degas_example")
    rows = [
        _row("DEGAS's public sample (degas-core code/metrics_code/sample_results)", theirs, a.n_boot),
        _row("experiment=safety_degas_example (this project)", ours, a.n_boot),
    ]
    table = pd.DataFrame(rows).rename(columns={"defaults": "study"}).to_markdown(index=False)
    text = (
        f"Written by `python bench/safety_degas.py --n {a.n} --batches {a.batches}`; ratios with 95 % "
        "bootstrap intervals, both rows by the same code.\n\n" + table + "\n"
    )
    return emit(text, a.markdown)


if __name__ == "__main__":
    sys.exit(main())
