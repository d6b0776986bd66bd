"""Benchmark: DAIDALUS-style bands for one ownship against 1, 10 and 50 intruders.

Random encounters around one ownship (seeded): intruders uniform within
10 nmi and +-2000 ft, half of them placed to pass close (as the DAIDALUS
oracle's cpa_seeded draws), so most snapshots have corrective or warning
bands and some need recovery bands.  All four dimensions, DO_365A_no_SUM
parameters (conf/solver/daidalus_bands.yaml), kinematic and instantaneous.

Baseline, measured in the same run on the first --baseline-cases snapshots:
the regular (corrective-region) green masks of track, ground speed and
vertical speed, both sides, computed by the compiled loops
(models.air.bands.kernels) and by plain numpy over candidates x intruders with
the DWC model of models.air.wellclear.dwc.  Targets (median of the whole band
computation, kinematic): 1 intruder <= 2 ms, 50 intruders <= 25 ms.

Batch rows (``--batch N``, default 3000; 0 skips): N random pairs drawn the
way the DAIDALUS oracle's pairs are (half uniform, half placed to pass close
at t_c), written as a pairs CSV and replayed by the whole CLI command
``python -m pipeline.replay.cli daa PAIRS --bands kinematic`` (alerting, last
times to manoeuvre, kinematic bands, resolutions) with one worker and with every CPU,
``--repeat`` times each, interleaved with DAIDALUS Java on the same pairs (``--daidalus-jar``:
bench/java/PairsReplay.java does the same work per pair, JVM start included); wall seconds include
start-up, our outputs must be identical, the one-worker output is compared with DAIDALUS' on the grid
value, and the machine's speed (a pure-Python loop) is printed before and after.  The target: one
worker >= 5x DAIDALUS Java.

    python bench/bands.py [--cases 30] [--sizes 1 10 50] [--batch 3000] [--repeat 3] [--daidalus-jar JAR]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
JAVA_DRIVER = ROOT / "bench" / "java" / "PairsReplay.java"
sys.path.insert(0, str(ROOT))

from config.air import models as air_models
from config.resolvers import models as resolver_models  # noqa: E402
from models import units as u  # noqa: E402
from models.air.bands import solver as bands
from models.air.wellclear import dwc as wellclear
from models.air.wellclear import ulps
from models.fork_pool import available_cpus  # noqa: E402
from pipeline.replay.inputs import load_bands, load_detector  # noqa: E402


def encounter(rng, n):
    own = np.array([0.0, 0.0, rng.uniform(8000, 12000) * u.FT, 0, 0, rng.uniform(-3000, 3000) * u.FPM])
    trk, gs = rng.uniform(0, 2 * np.pi), rng.uniform(100, 500) * u.KT
    own[3:5] = gs * np.sin(trk), gs * np.cos(trk)
    intr = np.zeros((n, 6))
    for k in range(n):
        trk, gs = rng.uniform(0, 2 * np.pi), rng.uniform(100, 500) * u.KT
        v = np.array([gs * np.sin(trk), gs * np.cos(trk), rng.uniform(-3000, 3000) * u.FPM])
        if k % 2 == 0:  # passes close at t_c
            tc = rng.uniform(10, 150)
            off = np.array([*rng.uniform(-0.8, 0.8, 2) * u.NMI, rng.uniform(-600, 600) * u.FT])
            p = own[:3] + tc * own[3:] + off - tc * v
        else:
            r, a = 10 * u.NMI * np.sqrt(rng.uniform()), rng.uniform(0, 2 * np.pi)
            p = own[:3] + np.array([r * np.sin(a), r * np.cos(a), rng.uniform(-2000, 2000) * u.FT])
        intr[k] = [*p, *v]
    return own, intr


def _np_cd(th, s, v, B, T, tsk, lookahead):
    """CD_future_traj with the numpy DWC model."""
    T = np.minimum(T, lookahead)
    shape = np.broadcast(s[0], np.maximum(B, tsk), T).shape
    lo = np.broadcast_to(np.maximum(B, tsk), shape)
    T = np.broadcast_to(T, shape)
    at = wellclear.violation(tuple(a + lo * b for a, b in zip(s, v)), v, th)
    win = wellclear.loss_interval(s, v, th, T, lo)[2]
    return (tsk <= T) & (B <= T) & np.where(ulps.almost_equals(lo, T), at, win)


def numpy_side(dim, own, si, vi, chk, d, mx):
    """Baseline: one side of a regular (no recovery) band search in plain numpy over candidates x intruders."""
    th, la = chk.det.th, dim.prm.lookahead
    k = np.arange(mx + 1)
    if dim.instantaneous():
        vel = dim.instant_velocity(own, d * k * dim.step())
        pos = np.broadcast_to(own[:3], vel.shape)
        t = np.zeros(mx + 1)
    else:
        t = k * dim.step() / dim.rate()
        pos, vel = dim.trajectory(own, t, d)
        pos = pos - t[:, None] * vel
    s = tuple(pos[:, None, i] - si[None, :, i] for i in range(3))
    v = tuple(vel[:, None, i] - vi[None, :, i] for i in range(3))
    tk = t[:, None]
    red = _np_cd(th, s, v, chk.B, chk.T[None, :] + (0 if dim.instantaneous() else tk), tk, la)
    if dim.instantaneous():
        return ~red.T
    los = (tk < la) & wellclear.loss_interval(s, v, th, tk + dim.step() / dim.rate(), tk)[2]
    first = np.where(los.any(axis=0), los.argmax(axis=0), mx + 1)
    return ((k[:, None] < first[None, :]) & ~red).T


def regular_masks(solver, cases, al, side):
    """Median time of the conflict-region masks of hdir, hs and vs (both sides) per snapshot."""
    times = []
    for own, intr in cases:
        chk = bands.Check(bands.WCV(al.levels[1]), 0.0, np.full(len(intr), 180.0))
        t0 = time.perf_counter()
        for name in ("hdir", "hs", "vs"):
            dim = solver.dims[name]
            maxl, maxr = dim.max_steps(own)
            for d, mx in ((-1, maxl), (1, maxr)):
                side(dim, own, intr[:, :3], intr[:, 3:], chk, d, mx)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def timed(solver, cases, al):
    times, rec = [], 0
    for own, intr in cases:
        t0 = time.perf_counter()
        res = solver.compute(own, intr, [al] * len(intr))
        times.append(time.perf_counter() - t0)
        rec += any(r.recovery_computed for r in res.values())
    return statistics.median(times), float(np.percentile(times, 95)), rec


PAIR_COLUMNS = (
    "encounter_id,gen_mode,own_x_nmi,own_y_nmi,own_alt_ft,own_trk_deg,own_gs_kt,own_vs_fpm,intr_x_nmi,"
    "intr_y_nmi,intr_alt_ft,intr_trk_deg,intr_gs_kt,intr_vs_fpm,intr_alerter,seed_tc_s,seed_hoffset_nmi,"
    "seed_voffset_ft"
)


def random_pairs(n, seed=7):
    """Pairs CSV text: ownship in a 5 nmi disc at 8000-12000 ft, tracks U(0, 360) deg, speeds U(100, 500) kt,
    vertical speeds U(-3000, 3000) fpm; even rows an intruder uniform within 10 nmi / +-2000 ft, odd rows one
    placed to be within 1.2 nmi / 600 ft at t_c ~ U(10, 150) s (redrawn beyond 10 nmi / 2000 ft)."""
    import random

    r = random.Random(seed)
    rows = [PAIR_COLUMNS]
    for i in range(n):
        while True:
            a, d = r.uniform(0, 2 * np.pi), 5 * np.sqrt(r.random())
            ox, oy, oz = d * np.sin(a), d * np.cos(a), r.uniform(8000, 12000)
            ot, og, ov = r.uniform(0, 360), r.uniform(100, 500), r.uniform(-3000, 3000)
            it, ig, iv = r.uniform(0, 360), r.uniform(100, 500), r.uniform(-3000, 3000)
            if i % 2 == 0:
                a, d = r.uniform(0, 2 * np.pi), 10 * np.sqrt(r.random())
                ix, iy, iz, tc, ho, vo = (
                    ox + d * np.sin(a),
                    oy + d * np.cos(a),
                    oz + r.uniform(-2000, 2000),
                    *[np.nan] * 3,
                )
                break
            tc, a, ho, vo = r.uniform(10, 150), r.uniform(0, 2 * np.pi), 1.2 * np.sqrt(r.random()), r.uniform(-600, 600)
            vo_, vi_ = (
                og / 3600 * np.array([np.sin(np.radians(ot)), np.cos(np.radians(ot))]),
                ig / 3600 * np.array([np.sin(np.radians(it)), np.cos(np.radians(it))]),
            )
            ix, iy = np.array([ox, oy]) + tc * vo_ + ho * np.array([np.sin(a), np.cos(a)]) - tc * vi_
            iz = oz + tc * ov / 60 + vo - tc * iv / 60
            if np.hypot(ix - ox, iy - oy) <= 10 and abs(iz - oz) <= 2000:
                break
        mode = "uniform" if i % 2 == 0 else "cpa_seeded"
        vals = (ox, oy, oz, ot, og, ov, ix, iy, iz, it, ig, iv)
        rows.append(f"B{i:05d},{mode}," + ",".join(f"{x:.6f}" for x in vals) + f",1,{tc:.6f},{ho:.6f},{vo:.6f}")
    return "\n".join(rows) + "\n"


def _replay(src, dst, jobs):
    """Wall seconds of the whole replay command on ``src`` into ``dst``."""
    import subprocess

    cmd = [sys.executable, "-m", "pipeline.replay.cli", "daa", str(src), "--out", str(dst)]
    t0 = time.perf_counter()
    subprocess.run([*cmd, "--bands", "kinematic", "--jobs", str(jobs)], check=True, capture_output=True, cwd=ROOT)
    return time.perf_counter() - t0


def _java(jar, src, dst, classes):
    """Wall seconds of DAIDALUS Java (bench/java/PairsReplay.java, compiled into ``classes`` once) on
    ``src``, JVM start included, with the oracle's DO_365A_no_SUM.conf."""
    import subprocess

    if not (classes / "PairsReplay.class").is_file():
        subprocess.run(["javac", "-cp", str(jar), "-d", str(classes), str(JAVA_DRIVER)], check=True)
    conf = ROOT.parent / "shared" / "oracle" / "daidalus" / "DO_365A_no_SUM.conf"
    t0 = time.perf_counter()
    subprocess.run(["java", "-cp", f"{jar}:{classes}", "PairsReplay", str(conf), str(src), str(dst)], check=True)
    return time.perf_counter() - t0


def batch_rows(n, repeat=1, jar=None):
    """Whole replay command on n pairs: one worker ``repeat`` times, then every CPU ``repeat`` times, and
    (with a DAIDALUS jar) DAIDALUS Java ``repeat`` times, interleaved: [(who, wall s)] and, with the jar,
    the mismatches of the one-worker output against DAIDALUS' (band edges and resolutions on the grid
    value). The outputs of every run of ours must be identical."""
    import tempfile

    import pandas as pd

    from pipeline.studies.sum_agreement import mismatches

    out, texts, bad = [], [], None
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "pairs.csv"
        src.write_text(random_pairs(n))
        for k in range(repeat):
            for jobs in (1, 0):
                dst = Path(tmp) / f"out{k}_{jobs}"
                out.append(("1" if jobs == 1 else f"all ({available_cpus()})", _replay(src, dst, jobs)))
                texts.append([(dst / f).read_bytes() for f in ("alerts.csv", "bands.csv", "resolutions.csv")])
            if jar is not None:
                out.append(("DAIDALUS Java", _java(jar, src, Path(tmp) / "java.csv", Path(tmp) / "classes")))
        assert all(t == texts[0] for t in texts), "the outputs depend on the number of workers"
        if jar is not None:
            ours = (pd.read_csv(Path(tmp) / "out0_1" / f) for f in ("alerts.csv", "bands.csv", "resolutions.csv"))
            bad = [len(m) for m in mismatches(*ours, pd.read_csv(Path(tmp) / "java.csv"), ["case_id"], steps=0.01)]
    return out, bad


def machine_speed() -> float:
    """Seconds of a 10**7-step pure-Python loop (in a function: local variables): this machine's
    speed moves by 2x between hours, so the batch rows print it beside their times."""
    t0 = time.perf_counter()
    s = 0
    for i in range(10**7):
        s += i
    return time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=30)
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 10, 50])
    ap.add_argument("--baseline-cases", type=int, default=10)
    ap.add_argument("--batch", type=int, default=3000, help="pairs of the whole-command batch rows (0: skip)")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each whole command")
    ap.add_argument(
        "--daidalus-jar",
        type=Path,
        help="DAIDALUSv2.0.4.jar (nasa/daidalus Java: make lib): DAIDALUS Java on the same pairs, same run",
    )
    ap.add_argument("--markdown", type=Path, help="also write the tables as Markdown to this file")
    args = ap.parse_args(argv)
    md = [
        f"Written by `python bench/bands.py --cases {args.cases} --batch {args.batch} --repeat {args.repeat}"
        + (" --daidalus-jar DAIDALUSv2.0.4.jar" if args.daidalus_jar else "")
        + "` on this machine.",
        "",
        "| bands | intruders | median ms | p95 ms | snapshots with recovery | masks compiled / numpy |",
        "|---|---|---|---|---|---|",
    ]
    conf = load_bands()
    al = air_models.alerter_of(load_detector(), 1)
    rng = np.random.default_rng(365)
    warm = encounter(rng, 2)
    rows = []
    for mode in ("kinematic", "instantaneous"):
        prm = resolver_models.bands_params_of(conf, kinematic=(mode == "kinematic"))
        solver = bands.BandsSolver(prm)
        solver.compute(warm[0], warm[1], [al, al])  # compile the kernels
        base = None
        for n in args.sizes:
            cases = [encounter(rng, n) for _ in range(args.cases)]
            med, p95, rec = timed(solver, cases, al)
            sub = cases[: args.baseline_cases]
            ours = regular_masks(solver, sub, al, lambda dim, *a: dim._side(*a, False))
            base = regular_masks(solver, sub, al, numpy_side)
            rows.append(
                (
                    mode,
                    n,
                    med * 1e3,
                    p95 * 1e3,
                    rec,
                    args.cases,
                    f"{ours * 1e3:.2f} / {base * 1e3:.2f} ms ({base / ours:.0f}x)",
                )
            )
    print(
        f"{'bands':<14} {'intruders':>9} {'median ms':>10} {'p95 ms':>8} {'recovery':>9} {'masks compiled / numpy':>30}"
    )
    for mode, n, med, p95, rec, nc, ratio in rows:
        print(f"{mode:<14} {n:>9} {med:>10.2f} {p95:>8.2f} {rec:>5}/{nc:<3} {ratio:>30}")
        md.append(f"| {mode} | {n} | {med:.2f} | {p95:.2f} | {rec}/{nc} | {ratio.replace('x)', '×)')} |")
    one = [r for r in rows if r[0] == "kinematic" and r[1] == 1]
    if one:
        print(f"target: 1 intruder, all four dimensions <= 2 ms (kinematic median {one[0][2]:.2f} ms)")
    fifty = [r for r in rows if r[0] == "kinematic" and r[1] == 50]
    if fifty:
        print(f"target: 50 intruders <= 25 ms (kinematic median {fifty[0][2]:.2f} ms)")
    if args.batch:
        print(f"\nwhole command, {args.batch} pairs (alerts + last times + kinematic bands + resolutions), wall s")
        before = machine_speed()
        rows, bad = batch_rows(args.batch, args.repeat, args.daidalus_jar)
        after = machine_speed()
        print(f"{'who':>14} {'wall s':>8} {'ms/pair':>8}")
        for who, wall in rows:
            print(f"{who:>14} {wall:>8.2f} {wall / args.batch * 1e3:>8.2f}")
        speed = (
            f"a 10**7-step Python loop took {before:.2f} s before these runs and {after:.2f} s after "
            "(0.36-0.45 s in a quiet hour, about twice that in a slow one)"
        )
        print(f"machine speed: {speed}")
        md += ["", f"Whole command, {args.batch} pairs, wall s, in run order ({speed}):", ""]
        md += ["| run | who | wall s | ms / pair |", "|---|---|---|---|"]
        md += [
            f"| {k + 1} | {who} | {wall:.2f} | {wall / args.batch * 1e3:.2f} |" for k, (who, wall) in enumerate(rows)
        ]
        one = statistics.median(w for who, w in rows if who == "1")
        if bad is None:
            line = "target: one worker >= 5x DAIDALUS Java (--daidalus-jar JAR to measure it in this run)"
        else:
            java = statistics.median(w for who, w in rows if who == "DAIDALUS Java")
            line = (
                f"DAIDALUS Java / one worker (medians): {java:.2f} / {one:.2f} s = {java / one:.2f}x (target >= 5x); "
                f"differences from DAIDALUS (alert levels, band sets, resolutions, last times): {bad}"
            )
        print(line)
        md += ["", line.replace("x (target", "× (target")]
    if args.markdown:
        args.markdown.write_text("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
