"""Benchmark: the whole traffic simulation (scenario=traffic) -- every aircraft's DWC on one clock.

Rows: N = 1,000 / 5,000 / 20,000 aircraft, busy (1 per 100 nmi^2) and dense
(1 per 20 nmi^2) traffic of shared/peers/bluesky.md, DWC every 1 s, alerted
pairs streamed to Parquet.  Each row runs in its own process so that its
peak memory (max RSS, imports included) is its own.  Reported: wall seconds
of the simulation (start-up excluded), real-time factor (simulated s per wall
s), peak memory and the profile split (dynamics / grid / DWC / output).

Baseline, measured in the same run: the same simulation with every pair
evaluated (no grid) at N = 1,000 busy over --baseline-s simulated seconds,
against the grid over the same seconds.  Peer: BlueSky 1.1.1 runs its whole
simulation with detection and MVP resolution at 0.16x real time at N = 5,000
busy on this machine kind (shared/peers/bluesky.md).  Targets: N = 5,000
busy with DWC every 1 s >= 100x real time; N = 20,000 busy >= 20x.

Shared CPU (same run): N = 5,000 busy alone and beside three CPU-bound processes, for the shipped
grid-kernel choice and for the serial and threaded kernels on their own; target: at most 3x slower
than alone.

    python bench/traffic.py [--sizes 1000 5000 20000] [--duration 1800] [--duration-20k 600]
    python bench/traffic.py --only-shared [--shared-s 600]
    python bench/traffic.py --only-baseline [--baseline-commit b767ed3]

Baseline of an earlier commit (last, or ``--only-baseline``): dense 20,000 (600 s) and busy 20,000
(1,800 s) run by a git worktree of ``--baseline-commit`` and by this tree in the same run, with the
profile split of both and a check that the pair rows and LoWC episodes are the same.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def one(n, density, duration, brute, resolution=False, kernel="adaptive"):
    """Run one row in this process; prints a JSON line.  ``kernel``: the grid kernel, ``adaptive``
    (models.air.wellclear.neighbours.KernelChoice, as shipped) or always ``serial`` / ``parallel``."""
    from config.air import models as air_models
    from config.traffic import models as traffic_models
    from models.air.traffic import sim as traffic_sim
    from models.air.wellclear import neighbours

    if kernel != "adaptive":
        neighbours.CHOICE.pick = lambda n_aircraft: kernel if n_aircraft >= neighbours.PARALLEL_FROM else "serial"
    from pipeline import app
    from pipeline.compose import compose_raw
    from stages.traffic import simulate

    cfg = app.to_schema(
        compose_raw(
            [
                "scenario=traffic",
                f"scenario.n_aircraft={n}",
                f"scenario.density_nmi2={density}",
                f"scenario.duration_s={duration}",
            ]
            + (["solver=traffic_bands"] if resolution else [])
        )
    )
    resolver = traffic_models.resolver_of(cfg.solver) if resolution else None
    prm = traffic_models.traffic_of(cfg.scenario, cfg.vehicle)
    al = air_models.alerter_of(cfg.detector)
    warm = dataclasses.replace(prm, n_aircraft=200, duration=5.0)
    traffic_sim.run(warm, al)  # load the compiled kernels
    sink = simulate._PairSink()
    t0 = time.perf_counter()
    res = traffic_sim.run(prm, al, sink=sink, pair_finder=traffic_sim.all_pairs if brute else None, resolver=resolver)
    data = sink.close()
    wall = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # MiB (Linux: KiB)
    print(
        json.dumps(
            {
                "n": n,
                "density": density,
                "duration": duration,
                "wall": wall,
                "rss_mib": rss,
                "parts": res.seconds,
                "rows": sink.rows,
                "parquet_kib": len(data) / 1024.0,
                "lowc": len(res.lowc_durations),
                "steps": len(res.t),
                "resolution": res.resolution,
            }
        )
    )


def row(n, density, duration, brute=False, resolution=False, kernel="adaptive", competitors=0, tree=ROOT):
    """One row in a process of its own, run by ``tree``'s copy of this bench (a baseline's worktree);
    ``competitors``: CPU-bound processes running beside it (a busy loop each, stopped when the row ends
    and after 30 min at the latest)."""
    spin = "import time\nt = time.monotonic()\nwhile time.monotonic() - t < 1800: pass"
    others = [subprocess.Popen([sys.executable, "-c", spin]) for _ in range(competitors)]
    try:
        out = subprocess.run(
            [sys.executable, str(tree / "bench" / "traffic.py"), "--one", str(n), str(density), str(duration)]
            + (["--kernel", kernel] if kernel != "adaptive" else [])
            + (["--brute"] if brute else [])
            + (["--resolution"] if resolution else []),
            capture_output=True,
            text=True,
            check=True,
            cwd=tree,
        )
    finally:
        for p in others:
            p.kill()
            p.wait()
    return json.loads(out.stdout.strip().splitlines()[-1])


def shared_cpu(duration: float, competitors: int = 3):
    """N = 5,000 busy alone and beside ``competitors`` CPU-bound processes, per grid kernel, in one run."""
    print(
        f"\nshared CPU: N = 5,000 busy, {duration:.0f} s simulated, alone and beside {competitors} competing "
        "CPU-bound processes"
    )
    print(f"{'grid kernel':<12} {'alone s':>8} {'busy s':>8} {'busy/alone':>10} {'grid alone':>10} {'grid busy':>9}")
    alone_adaptive = None
    for kernel in ("adaptive", "parallel", "serial"):
        a = row(5000, 100.0, duration, kernel=kernel)
        b = row(5000, 100.0, duration, kernel=kernel, competitors=competitors)
        alone_adaptive = alone_adaptive or a["wall"]
        print(
            f"{kernel:<12} {a['wall']:>8.2f} {b['wall']:>8.2f} {b['wall'] / a['wall']:>10.2f} "
            f"{a['parts']['grid']:>10.2f} {b['parts']['grid']:>9.2f}"
        )
    print("target: busy <= 3x alone with the shipped (adaptive) kernel choice")


def against_baseline(rev: str, rows) -> None:
    """``rows`` ((name, N, density, simulated s)) run by commit ``rev`` (a git worktree) and by this tree,
    one after the other in the same run; the pair rows and LoWC episodes must be the same."""
    import tempfile

    from bench.checkout import checkout

    print(f"\nbaseline (same run): commit {rev} against this tree, detection only")
    print(
        f"{'traffic':<7} {'N':>6} {'sim s':>6} {'before s':>8} {'now s':>7} {'speed-up':>8} {'x real time':>11} "
        f"{'grid before / now':>17} {'DWC before / now':>16} {'output before / now':>19} {'same pairs, LoWC':>16}"
    )
    with tempfile.TemporaryDirectory() as tmp, checkout(ROOT, rev, Path(tmp) / "baseline") as tree:
        for name, n, density, dur in rows:
            b, a = row(n, density, dur, tree=tree), row(n, density, dur)
            pb, pa = b["parts"], a["parts"]
            same = b["rows"] == a["rows"] and b["lowc"] == a["lowc"]
            print(
                f"{name:<7} {n:>6} {dur:>6.0f} {b['wall']:>8.2f} {a['wall']:>7.2f} {b['wall'] / a['wall']:>7.2f}x "
                f"{dur / a['wall']:>11.1f} {pb['grid']:>8.2f} / {pa['grid']:<6.2f} {pb['dwc']:>7.2f} / {pa['dwc']:<6.2f} "
                f"{pb['output']:>9.2f} / {pa['output']:<7.2f} {str(same):>16}"
            )
    print("targets: dense 20,000 (600 s) >= 20x real time; busy 20,000 (1,800 s) >= 60x")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 5000, 20000])
    ap.add_argument("--duration", type=float, default=1800.0, help="simulated s (N < 20,000)")
    ap.add_argument("--duration-20k", type=float, default=600.0, help="simulated s at N >= 20,000")
    ap.add_argument("--baseline-s", type=float, default=30.0)
    ap.add_argument("--one", nargs=3, metavar=("N", "DENSITY", "DURATION"), help=argparse.SUPPRESS)
    ap.add_argument("--brute", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--resolution", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument(
        "--resolution-sizes",
        type=int,
        nargs="*",
        default=[1000, 5000],
        help="busy-traffic rows with solver=traffic_bands",
    )
    ap.add_argument(
        "--shared-s",
        type=float,
        default=600.0,
        help="simulated s of the shared-CPU rows (N = 5,000 alone vs beside 3 CPU-bound processes)",
    )
    ap.add_argument("--only-shared", action="store_true", help="the shared-CPU rows alone")
    ap.add_argument(
        "--baseline-commit",
        default="b767ed3",
        help="the commit before the speed work (issue 45): its dense and busy 20,000 rows in the same run",
    )
    ap.add_argument("--only-baseline", action="store_true", help="the baseline rows alone")
    ap.add_argument("--kernel", default="adaptive", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.one:
        n, d, s = args.one
        return one(int(n), float(d), float(s), args.brute, args.resolution, args.kernel)
    if args.only_shared:
        return shared_cpu(args.shared_s)
    headline = [("dense", 20000, 20.0, args.duration_20k), ("busy", 20000, 100.0, args.duration)]
    if args.only_baseline:
        return against_baseline(args.baseline_commit, headline)
    print(
        f"{'traffic':<7} {'DAA':<10} {'N':>6} {'sim s':>6} {'wall s':>7} {'x real time':>11} {'peak MiB':>8} "
        f"{'dynamics':>8} {'grid':>6} {'DWC':>6} {'bands':>6} {'output':>6} {'pair rows':>9} {'LoWC':>5} "
        f"{'resolutions':>11}"
    )
    todo = [(d, name, n, False) for d, name in ((100.0, "busy"), (20.0, "dense")) for n in args.sizes]
    todo += [(100.0, "busy", n, True) for n in args.resolution_sizes]
    for density, name, n, resolution in todo:
        dur = args.duration_20k if n >= 20000 else args.duration
        r = row(n, density, dur, resolution=resolution)
        p = r["parts"]
        res = r["resolution"]["issued"] if r["resolution"] else ""
        print(
            f"{name:<7} {'resolution' if resolution else 'detection':<10} {n:>6} {dur:>6.0f} {r['wall']:>7.2f} "
            f"{dur / r['wall']:>11.1f} {r['rss_mib']:>8.0f} {p['dynamics']:>8.2f} {p['grid']:>6.2f} "
            f"{p['dwc']:>6.2f} {p['bands']:>6.2f} {p['output']:>6.2f} {r['rows']:>9} {r['lowc']:>5} {res:>11}"
        )
    base = row(1000, 100.0, args.baseline_s, brute=True)
    ours = row(1000, 100.0, args.baseline_s)
    print(
        f"\nbaseline (same run): N = 1,000 busy, {args.baseline_s:.0f} s simulated: every pair "
        f"{base['wall']:.2f} s ({args.baseline_s / base['wall']:.1f}x real time) vs grid {ours['wall']:.2f} s "
        f"({args.baseline_s / ours['wall']:.1f}x); grid {base['wall'] / ours['wall']:.0f}x faster; "
        f"LoWC episodes equal: {base['lowc'] == ours['lowc']}"
    )
    print(
        "targets: N = 5,000 busy >= 100x real time (with resolution >= 20x); N = 20,000 busy >= 20x "
        "(BlueSky CD+MVP at 5,000: 0.16x)"
    )
    shared_cpu(args.shared_s)
    against_baseline(args.baseline_commit, headline)


if __name__ == "__main__":
    main()
