"""The ship benchmark report over one sweep and over several sweeps together."""

import json

import pandas as pd
import pytest

from pipeline.studies import ship_benchmark


def _job(folder, name, distances, ms, seed=0):
    job = folder / name
    (job / "results").mkdir(parents=True)
    (job / "manifest.json").write_text("{}")
    pd.DataFrame(
        {
            "scenario": "ship_random",
            "encounter": [f"OS-TS{i + 1}: head_on" for i in range(len(distances))],
            "min_distance_m": distances,
            "safety_radius_m": 15.0,
            "collision": [d < 15.0 for d in distances],
            "colregs_compliant": True,
            "path_deviation_m": 20.0,
            "time_lost_s": 5.0,
            "track_error_at_cpa_m": 1.5,
        }
    ).to_csv(job / "results" / "ship_encounter_metrics.csv", index=False)
    (job / "results" / "events.json").write_text(
        json.dumps(
            {
                "arrived_t": 100.0,
                "events": [{"kind": "emergency"}] if min(distances) < 18 else [],
                "nmpc_failed_solves": 0,
            }
        )
    )
    (job / "config_resolved.yaml").write_text(f"scenario:\n  seed: {seed}\n")
    (job / "run_log.json").write_text(json.dumps({"timings": {"nmpc_solve_ms": {"median": ms, "p95": 3 * ms}}}))


def test_two_sweeps_make_one_benchmark(tmp_path):
    a, b, out = tmp_path / "a", tmp_path / "b", tmp_path / "joint"
    _job(a, "0_ship_random", [20.0], 10.0)
    _job(a, "1_ship_random", [12.0, 30.0], 12.0, seed=7)
    _job(b, "0_ship_random", [25.0, 17.0, 40.0], 14.0)
    assert ship_benchmark.main([str(a), str(b), "--out", str(out)]) == 0
    table = pd.read_csv(out / "ship_benchmark.csv").set_index("group")
    assert table.loc["all encounters", "encounters"] == 3
    assert table.loc["all encounters", "collision_free_pct"] == pytest.approx(200 / 3)
    assert table.loc["all encounters", "last_resort_pct"] == pytest.approx(200 / 3)
    assert table.loc["pair: head_on", "encounters"] == 6
    jobs = set(pd.read_csv(out / "ship_benchmark_pairs.csv").job)
    assert jobs == {"a/0_ship_random", "a/1_ship_random", "b/0_ship_random"}
    assert (out / "ship_benchmark.png").is_file() and not (a / "ship_benchmark.csv").exists()
    lost = pd.read_csv(out / "ship_benchmark_losses.csv")  # the one pair under 15 m, with what re-runs it
    assert lost[["job", "seed", "n_targets", "min_distance_m"]].values.tolist() == [["a/1_ship_random", 7, 2, 12.0]]


def test_several_sweeps_need_an_output_folder(tmp_path, capsys):
    _job(tmp_path / "a", "0_ship_random", [20.0], 10.0)
    _job(tmp_path / "b", "0_ship_random", [20.0], 10.0)
    assert ship_benchmark.main([str(tmp_path / "a"), str(tmp_path / "b")]) == 2
    assert "--out" in capsys.readouterr().err
    assert ship_benchmark.main([str(tmp_path / "missing")]) == 2
