"""DEGAS's example study as this project runs it, beside DEGAS's public sample results.

Two rows, every metric computed by this tree's ``stages.safety.metrics``:

* DEGAS's sample (``../shared/degas_sample``, 10^4 encounters, DEGAS's own set-up, undocumented):
  read by ``daa-encounters degas-metrics``;
* ``python run.py -m experiment=safety_degas_example`` with ``--batches`` x ``--n`` encounters (joblib,
  2 workers): perfect surveillance, LoWC on the 2,200 ft / 450 ft volume, turns only, DEGAS's alert
  filters and R6 (conf/experiment/safety_degas_example.yaml says what it cannot express).

A second table: what writing DEGAS's three files costs a batch (``stages.safety.degas.write``,
which every batch calls) against the batch's simulation measured in the same run.

    python bench/safety_degas.py [--n 5000] [--batches 2] [--export-n 5000] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.safety_defaults import _row, _sweep, batch_call, emit  # noqa: E402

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
    ap.add_argument("--export-n", type=int, default=5000, help="encounters of the batch the export is timed on")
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
        f"Written by `python bench/safety_degas.py --n {a.n} --batches {a.batches} --export-n {a.export_n}`; "
        "ratios with 95 % bootstrap intervals, both rows by the same code.\n\n"
        + table
        + "\n\n"
        + _export_cost(a.export_n)
    )
    return emit(text, a.markdown)


def _export_cost(n: int) -> str:
    """The DEGAS export's share of a batch: the batch simulated once (kernels compiled first), its
    three files written five times (the median kept)."""
    import dataclasses
    import statistics
    import time

    import pandas as pd

    from stages.safety import degas, metrics, simulate

    _, args = batch_call(["scenario=safety_uncor", f"scenario.n_encounters={n}", "scenario/altimetry=icao_annex10"])
    simulate.run(args[0], dataclasses.replace(args[1], n=20, max_candidates=20 * 400), *args[2:])
    t0 = time.perf_counter()
    frame, _ = simulate.run(*args)
    batch_s = time.perf_counter() - t0
    times = []
    with tempfile.TemporaryDirectory() as t:
        for k in range(5):
            t0 = time.perf_counter()
            degas.write(frame, Path(t) / str(k))
            times.append(time.perf_counter() - t0)
    export_s = statistics.median(times)
    row = {
        "encounters": n,
        "batch simulated (s)": f"{batch_s:.2f}",
        "DEGAS files written (s)": f"{export_s:.4f}",
        "share of the batch": f"{100 * export_s / batch_s:.2f} %",
    }
    m = metrics.safety_metrics(frame, 2000, 0, metrics.event_labels(500, 100)).set_index("metric")
    ci = lambda r: f"{m.loc[r, 'ratio']:.3f} [{m.loc[r, 'ratio_ci_low']:.3f}, {m.loc[r, 'ratio_ci_high']:.3f}]"  # noqa: E731
    alt = [
        {
            "NMAC": what,
            "P(NMAC) unmitigated": f"{m.loc[r, 'unmitigated']:.5f}",
            "P(NMAC) mitigated": f"{m.loc[r, 'mitigated']:.5f}",
            "risk ratio": ci(r),
        }
        for r, what in (
            ("nmac", "on the true altitudes"),
            ("nmac_altimetry", "under ICAO altimetry error (compute_pNMAC)"),
        )
    ]
    return (
        "The DEGAS export's cost (scenario=safety_uncor scenario/altimetry=icao_annex10, one batch):\n\n"
        + pd.DataFrame([row]).to_markdown(index=False)
        + "\n\nThe same batch's P(NMAC) on the true altitudes and under altimetry error (a Mode S ownship,"
        " a Mode C intruder):\n\n" + pd.DataFrame(alt).to_markdown(index=False) + "\n"
    )


if __name__ == "__main__":
    sys.exit(main())
