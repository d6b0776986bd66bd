"""Safety by surveillance: one batch of encounters flown with each sensor (the same encounters: the
sensors draw from their own random stream), its risk and LoWC ratios, the track's declaration time
and errors at the first alert, and what the batch costs against perfect surveillance in the same run.

    python bench/safety_surveillance.py [--n 10000] [--detector do365b_sum] [--markdown FILE] [--figure-dir DIR]

Each row is ``stages.safety.simulate.run`` in this process (no cache), timed; the sensors' values are
the ``conf/surveillance/`` options' (radar: the non-cooperative alerter 3 of the detector).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.safety_defaults import batch_call, emit  # noqa: E402

SENSORS = ("perfect", "adsb", "adsb_sc228", "radar", "radar_sc228", "active", "active_sc228")


def _assumptions(sv) -> str:
    if sv.kind.value == "perfect":
        return "the true states"
    parts = [
        f"{sv.update_s:g} s, {sv.range_nmi:g} NM, FOR {sv.field_of_regard_az_deg:g}x{sv.field_of_regard_el_deg:g} deg"
    ]
    if sv.kind.value == "adsb":
        parts.append(f"NACp {sv.nacp}, NACv {sv.nacv}, latency {sv.latency_s:g} s")
        if sv.error_tau_s is not None:
            parts.append(f"Gauss-Markov {sv.error_tau_s:g} s")
    else:
        bearing = f"bearing {sv.azimuth_sd_deg:g} deg"
        if sv.azimuth_sd_nose_deg is not None:
            bearing += f" ({sv.azimuth_sd_nose_deg:g} within +-{sv.nose_half_width_deg:g} deg of the nose)"
        parts.append(f"range {sv.range_sd_ft:g} ft, {bearing}")
        if sv.elevation_sd_deg is not None:
            parts.append(f"elevation {sv.elevation_sd_deg:g} deg")
        if sv.range_bias_max_ft is not None:
            parts.append(
                f"uniform biases +-{sv.range_bias_max_ft:g} ft, +-{sv.azimuth_bias_max_deg:g} deg; min range {sv.min_range_ft:g} ft"
            )
        if sv.range_offset_ft is not None:
            parts.append(f"range offset {sv.range_offset_ft:g} ft, Gauss-Markov {sv.error_tau_s:g} s")
    if sv.kind.value != "radar" and sv.altitude_quantum_ft is not None:
        parts.append(f"altitude in {sv.altitude_quantum_ft:g} ft steps")
    if sv.kind.value != "radar" and sv.altimetry_error is not None:
        parts.append(f"altimetry {sv.altimetry_error}")
    parts.append(f"Pd {sv.p_detect:g}, alerter {sv.alerter_index}")
    return "; ".join(parts)


def main(argv=None) -> int:
    import pandas as pd

    from stages.safety import metrics, simulate

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--detector", default="do365b_sum")
    ap.add_argument("--n-boot", type=int, default=1000)
    ap.add_argument("--markdown")
    ap.add_argument("--figure-dir", help="folder for safety_surveillance_ratios.png (the ratios by sensor)")
    a = ap.parse_args(argv)
    rows, base, tables = [], None, []
    for name in SENSORS:
        over = [
            "scenario=safety_uncor",
            f"scenario.n_encounters={a.n}",
            f"detector={a.detector}",
            f"surveillance={name}",
        ]
        cfg, args = batch_call(over)
        if base is None:  # numba's kernels compiled before any timing
            small = dataclasses.replace(args[1], n=20, max_candidates=20 * 400)
            simulate.run(args[0], small, *args[2:])
        t0 = time.perf_counter()
        frame, _ = simulate.run(*args)
        seconds = time.perf_counter() - t0
        base = base or seconds
        full = metrics.safety_metrics(frame, a.n_boot, 0, metrics.event_labels(500, 100))
        tables.append(full.assign(surveillance=name))
        m = full.set_index("metric")
        ci = lambda r: f"{m.loc[r, 'ratio']:.3f} [{m.loc[r, 'ratio_ci_low']:.3f}, {m.loc[r, 'ratio_ci_high']:.3f}]"  # noqa: E731
        alerted = frame.t_alert_unmitigated_s.notna()
        rows.append(
            {
                "surveillance": name,
                "encounters": len(frame),
                "risk ratio": ci("nmac"),
                "LoWC ratio": ci("lowc"),
                "P(LoWC) unmitigated": f"{m.loc['lowc', 'unmitigated']:.3f}",
                "declared (median s)": f"{np.nanmedian(frame.t_declared_s):.0f}",
                "track error at alert, median h ft / hvel kt": f"{frame.track_err_h_ft[alerted].median():.0f} / {frame.track_err_hvel_kt[alerted].median():.1f}",
                "seconds": f"{seconds:.1f}",
                "x perfect": f"{seconds / base:.2f}",
                "assumptions": _assumptions(cfg.surveillance),
            }
        )
        print(rows[-1], flush=True)
    table = pd.DataFrame(rows).to_markdown(index=False)
    text = (
        f"Written by `python bench/safety_surveillance.py --n {a.n} --detector {a.detector}` on this machine "
        f"(one batch per sensor, the same encounters; ratios with 95 % bootstrap intervals; seconds: the batch "
        f"flown and tracked, x perfect: against the perfect-surveillance batch of the same run).\n\n{table}\n"
    )
    emit(text, a.markdown)
    if a.figure_dir:
        from stages.safety import plot

        title = f"By surveillance ({a.detector})"
        plot.draw_ratios(
            pd.concat(tables, ignore_index=True), "surveillance", "safety_surveillance", title, Path(a.figure_dir), 120
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
