"""``daa-encounters``: encounter-model tools on the command line.

    daa-encounters sample MODEL --n N --seed S --out FILE.parquet [--alpha A]
    daa-encounters tracks MODEL --n N --seconds T --seed S --out FILE.parquet [--alpha A] [--conditioning current|first]

``degas-metrics NOMINAL.mat MITIGATED.mat WEIGHTS.mat --out DIR`` reads DEGAS's per-encounter
results (``formats.degas_results``) and writes this project's study tables for them:
``DIR/safety_metrics.csv`` (the columns of a study's: ratios, unresolved / induced, intervals, ESS)
and ``DIR/safety_alerting.csv`` (DO-365's corrective alerting times, ``--alerting-time``,
``--early-alerting-time``); the LoWC is DEGAS's ``wcv``.  Files not in DEGAS's format: one line naming
the file and field, exit 2, no table.

``sensor NAME --n N --seconds S --seed K --out FILE.parquet`` writes the raw measurement errors the
surveillance group ``NAME`` draws along straight tracks (:func:`sensor_frame`): columns ``track,
t_s, err_e_m, err_n_m, err_u_m, err_ve_mps, err_vn_mps, err_vu_mps``, NaN where no report (and for
velocities a sensor does not measure).

``MODEL`` (or ``--model MODEL``) is a shipped model's name (``encounter_models.MODELS``: the manned
intruder models and the HALE / MALE / LEPR ownship models) or a parameter file's path.

``sample`` draws ``N`` independent initial states from the model's initial network
(models.air.safety.encounter_model) and writes one row each: ``G, A, L, v, vdot, hdot, psidot`` in the
file's units (category, category, ft AGL, kt, kt/s, ft/min, deg/s) and the same names with
``_bin``, the 1-based bin of the file, so that anyone can check the draw against the file's
counts.  ``--alpha``: a Dirichlet prior added to every count (default 0: the counts as they
are).  The same seed gives the same bytes.

``tracks`` draws ``N`` tracks of ``T`` seconds after the initial state (``T + 1`` rows each) with the
model's dynamics (models.air.safety.encounter_model: the transition network every second, values
resampled inside their bins) and writes one row per track and second: ``track, t_s``, the static
bins ``G_bin, A_bin, L_bin, v_bin``, the rate bins ``vdot_bin, hdot_bin, psidot_bin`` (1-based)
and the model's values ``v_kt, vdot_kt_s, hdot_fpm, psidot_deg_s`` -- before any dynamics limit,
so that the file alone can be held to the model's transition counts.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pandas as pd

from config.errors import UserError, cli_main
from encounter_models import MODELS, path_of
from formats import degas_results
from formats.encounter_model import UNITS, read_model, require_track_labels
from models.air.safety import encounter_model as em
from reports import io, tables
from stages.safety import degas, metrics
from stages.safety.simulate import ALERT_OUTCOMES, alert_outcome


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


def track_frame(
    model: em.EncounterModel, n: int, seconds: int, seed: int, alpha: float = 0.0, conditioning: str = "current"
) -> pd.DataFrame:
    """``n`` tracks of ``seconds`` s: bins (1-based) and values in the file's units, one row per track
    and second."""
    rng = np.random.default_rng(seed)
    bins = em.sample_rates(model, em.sample_initial(model, n, rng, alpha), seconds, rng, alpha, conditioning)
    values = em.rate_values(model, bins, rng)
    T = seconds + 1
    cols = {"track": np.tile(np.arange(n), T), "t_s": np.repeat(np.arange(T), n)}
    for i, name in enumerate(model.labels):
        cols[f"{name}_bin"] = bins[:, :, i].ravel() + 1
    for name, col in (("v", "v_kt"), ("vdot", "vdot_kt_s"), ("hdot", "hdot_fpm"), ("psidot", "psidot_deg_s")):
        i = model.labels.index(name)
        cols[col] = values[:, :, i].ravel() / UNITS[name][1]
    frame = pd.DataFrame(cols)
    return frame.sort_values(["track", "t_s"], kind="stable", ignore_index=True)


def _common(args) -> None:
    if args.n < 1 or args.n > 10_000_000:
        raise UserError(f"--n: got {args.n}; expected 1 to 10000000 samples")
    if args.seed < 0:
        raise UserError(f"--seed: got {args.seed}; expected a seed >= 0")
    if not (np.isfinite(args.alpha) and args.alpha >= 0):
        raise UserError(f"--alpha: got {args.alpha}; expected a prior count >= 0")


def _out_file(path) -> Path:
    """``--out``: a file name in a writable folder (not an existing folder)."""
    out = Path(path)
    if out.is_dir():
        raise UserError(f"--out: {out} is a folder; expected the output Parquet file name")
    io.writable_dir(out.parent if str(out.parent) else Path("."), "--out")
    return out


def _model(args) -> em.EncounterModel:
    """The model named by the positional argument or ``--model`` (exactly one): a shipped model's name
    (encounter_models.MODELS) or a parameter file's path."""
    given = [m for m in (args.model, args.model_opt) if m is not None]
    if len(given) != 1:
        raise UserError(
            f"model: got {len(given)} ({', '.join(given) or 'none'}); expected one, a shipped model ("
            + ", ".join(MODELS)
            + ") or a parameter file's path"
        )
    return read_model(path_of(given[0]))


def _tracks(args) -> str:
    _common(args)
    if not 1 <= args.seconds <= 3600:
        raise UserError(f"--seconds: got {args.seconds}; expected 1 to 3600 s")
    if args.n * (args.seconds + 1) > 20_000_000:
        raise UserError(f"--n: got {args.n} tracks of {args.seconds} s; expected at most 20000000 rows in all")
    model = _model(args)
    require_track_labels(path_of(args.model or args.model_opt), model)
    out = _out_file(args.out)
    frame = track_frame(model, args.n, args.seconds, args.seed, args.alpha, args.conditioning)
    path = io.write_parquet(out, frame)
    return f"tracks: {path} ({args.n} tracks of {args.seconds} s, seed {args.seed})"


def _sample(args) -> str:
    _common(args)
    model = _model(args)
    out = _out_file(args.out)
    path = io.write_parquet(out, initial_frame(model, args.n, args.seed, args.alpha))
    return f"samples: {path} ({args.n} initial states, seed {args.seed})"


def _degas_metrics(args) -> str:
    """DEGAS's three results files -> this project's study tables (safety_metrics, safety_alerting)."""
    if not 0 <= args.early_alerting_time >= args.alerting_time > 0:
        raise UserError(
            f"--alerting-time / --early-alerting-time: got {args.alerting_time:g} / {args.early_alerting_time:g}; "
            "expected 0 < alerting time <= early alerting time"
        )
    if not 0 <= args.n_boot <= 100_000:
        raise UserError(f"--n-boot: got {args.n_boot}; expected 0 to 100000 resamples")
    nom, mit, w = degas_results.read_study(args.nominal, args.mitigated, args.weights)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UserError(f"--out: {out} is a file; expected a folder for the tables")
    io.writable_dir(out if out.is_dir() else (out.parent if str(out.parent) else Path(".")), "--out")
    frame = degas.frame_of(nom, mit, w)
    table = metrics.safety_metrics(frame, args.n_boot, args.seed, metrics.event_labels(500, 100)).assign(
        source="DEGAS results: " + ", ".join(Path(p).name for p in (args.nominal, args.mitigated, args.weights))
    )
    kind, lead = alert_outcome(
        SimpleNamespace(
            t_alert=frame.t_alert_unmitigated_s.to_numpy(),
            lowc=frame.lowc_unmitigated.to_numpy(),
            t_lowc=frame.t_lowc_unmitigated_s.to_numpy(),
        ),
        args.alerting_time,
        args.early_alerting_time,
    )
    frame = frame.assign(alert_outcome=np.asarray(ALERT_OUTCOMES)[kind], alert_lead_s=lead)
    title = f"DEGAS results {Path(args.nominal).parent}"
    files = tables.write_named(table, out, "safety_metrics", title)
    files += tables.write_named(metrics.alerting(frame), out, "safety_alerting", title)
    r = table.set_index("metric")
    return (
        f"safety: {out / 'safety_metrics.csv'} ({len(frame)} encounters; risk ratio {r.loc['nmac', 'ratio']:.4f}, "
        f"LoWC ratio {r.loc['lowc', 'ratio']:.4f})"
    )


SENSOR_COLUMNS = ("err_e_m", "err_n_m", "err_u_m", "err_ve_mps", "err_vn_mps", "err_vu_mps")
SENSOR_GEOMETRY = (100 * 1852 / 3600, 5 * 1852.0)  # ownship 100 kt north; intruder 5 NM east, the same velocity


def sensor_frame(sensor, n: int, seconds: int, seed: int) -> pd.DataFrame:
    """The raw measurement errors (report less truth, ENU, SI) a sensor draws on ``n`` pairs of straight
    tracks: the ownship flying north at 100 kt, the intruder 5 NM to its east on the same velocity
    (inside every shipped sensor's coverage), one row per track and second, NaN where no report."""
    from models.air.surveillance.sensors import measure  # lazy: start-up, only this command needs it

    speed, east = SENSOR_GEOMETRY
    t = np.arange(seconds + 1, dtype=float)
    own = np.zeros((len(t), n, 6))
    own[..., 1], own[..., 2], own[..., 4] = speed * t[:, None], 1000.0, speed
    intr = own.copy()
    intr[..., 0] = east
    z, _ = measure(sensor, own, intr, 1.0, np.random.default_rng(seed))
    err = np.full((len(t), n, 6), np.nan)
    err[..., : z.shape[-1]] = z - intr[..., : z.shape[-1]]
    frame = {"track": np.tile(np.arange(n), len(t)), "t_s": np.repeat(t, n)}
    frame |= {c: err[..., k].ravel() for k, c in enumerate(SENSOR_COLUMNS)}
    return pd.DataFrame(frame).sort_values(["track", "t_s"], kind="stable").reset_index(drop=True)


def _sensor(args) -> str:
    """``daa-encounters sensor NAME``: a surveillance group's raw errors as Parquet."""
    from config.surveillance.models import sensor_of  # lazy: start-up, only this command needs it
    from pipeline.compose import project_config  # lazy: start-up (hydra), only this command needs it

    if not 1 <= args.n <= 100_000:
        raise UserError(f"--n: got {args.n}; expected 1 to 100000 tracks")
    if not 1 <= args.seconds <= 3600:
        raise UserError(f"--seconds: got {args.seconds}; expected 1 to 3600 s")
    if args.n * (args.seconds + 1) > 20_000_000:
        raise UserError(f"--n: got {args.n} tracks of {args.seconds} s; expected at most 20000000 rows in all")
    if args.seed < 0:
        raise UserError(f"--seed: got {args.seed}; expected a seed >= 0")
    sensor = sensor_of(
        project_config(["scenario=safety_uncor", "detector=do365b", f"surveillance={args.name}"]).surveillance
    )
    if sensor is None:
        raise UserError(f"name: got {args.name!r} (perfect surveillance draws no error); expected a sensor")
    out = _out_file(args.out)
    path = io.write_parquet(out, sensor_frame(sensor, args.n, args.seconds, args.seed))
    return f"sensor errors: {path} ({args.n} tracks of {args.seconds} s, surveillance={args.name}, seed {args.seed})"


MODEL_HELP = "a shipped encounter model's name (e.g. uncor_1200code_v2p1, male_uncor) or a parameter file's path"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="daa-encounters", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("sample", help="initial states from the initial network, as Parquet")
    s.add_argument("model", nargs="?", help=MODEL_HELP)
    s.add_argument("--model", dest="model_opt", metavar="MODEL", help="the same, as an option")
    s.add_argument("--n", type=int, required=True)
    s.add_argument("--seed", type=int, required=True)
    s.add_argument("--out", required=True)
    s.add_argument("--alpha", type=float, default=0.0)
    t = sub.add_parser("tracks", help="tracks (bins and values per second) from the model's dynamics, as Parquet")
    t.add_argument("model", nargs="?", help=MODEL_HELP)
    t.add_argument("--model", dest="model_opt", metavar="MODEL", help="the same, as an option")
    t.add_argument("--n", type=int, required=True)
    t.add_argument("--seconds", type=int, required=True)
    t.add_argument("--seed", type=int, required=True)
    t.add_argument("--out", required=True)
    t.add_argument("--alpha", type=float, default=0.0)
    t.add_argument("--conditioning", choices=("current", "first"), default="current")
    d = sub.add_parser(
        "degas-metrics", help="DEGAS's results files (nominal, mitigated, weights) -> this project's study tables"
    )
    d.add_argument("nominal", help="DEGAS's results_nom.mat")
    d.add_argument("mitigated", help="DEGAS's results_mit.mat")
    d.add_argument("weights", help="DEGAS's weights.mat")
    d.add_argument("--out", required=True, help="the folder of safety_metrics.csv and safety_alerting.csv")
    d.add_argument("--n-boot", type=int, default=2000, help="bootstrap resamples of the intervals")
    d.add_argument("--seed", type=int, default=0)
    d.add_argument("--alerting-time", type=float, default=55.0, help="s: DO-365's corrective alerting time")
    d.add_argument("--early-alerting-time", type=float, default=75.0, help="s: DO-365's corrective early alerting time")
    z = sub.add_parser(
        "sensor", help="the raw measurement errors of a surveillance group on straight tracks, as Parquet"
    )
    z.add_argument(
        "name",
        help="a surveillance group (conf/surveillance/: adsb, adsb_sc228, radar, radar_sc228, active, active_sc228)",
    )
    z.add_argument("--n", type=int, required=True)
    z.add_argument("--seconds", type=int, required=True)
    z.add_argument("--seed", type=int, required=True)
    z.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    run = {"tracks": _tracks, "sample": _sample, "degas-metrics": _degas_metrics, "sensor": _sensor}[args.command]
    return cli_main(lambda: run(args))


if __name__ == "__main__":
    sys.exit(main())
